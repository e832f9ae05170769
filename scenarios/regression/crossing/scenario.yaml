# Regression case (footfall regress): two people cross close together in front of
# one LD-A near the floor (Cui et al. 2005, situation 2), then a third walks
# through alone. Fixed: hand-placed persons, 24 s. Its expected metrics are in
# ../expected.yaml; do not tune this file, add a new case instead.
description: Two close walkers crossing, then one alone, before one LD-A.
duration_s: 24
seed: 1
crowd:
  network: ../../ci_close_crossing/net/ci_close_crossing.net.xml
  persons:
    - {depart_s: 0, from: ws, to: en, speed_mps: 1.3}
    - {depart_s: 0.3, from: wn, to: es, speed_mps: 1.3}
    - {depart_s: 6, from: es, to: wn, speed_mps: 1.1}
scene:
  walls:
    - {name: back_wall, from_m: [-12, 4.5], to_m: [12, 4.5], height_m: 2.5}
roi: [[-10, -3], [10, -3], [10, 3], [-10, 3]]
sensors:
  - {name: floor_scanner, type: lda, pose: {position_m: [0, -5, 0.16], yaw_deg: 90}}
tracker: {type: cui_laser}
