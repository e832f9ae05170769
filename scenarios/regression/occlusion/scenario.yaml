# Regression case (footfall regress): two people occluding each other in turn for a
# scanner near the floor (Cui et al. 2005, situation 1), with a camera behind the
# scanner, raised and tilted down: the laser-only tracker fragments the tracks at the
# occlusions, the laser + vision fusion should link them. Fixed: hand-placed
# persons, 30 s. Its expected metrics, for both trackers, are in ../expected.yaml;
# do not tune this file, add a new case instead.
description: Two people occluding each other in turn before an LD-A and a camera.
duration_s: 30
seed: 1
crowd:
  network: ../../ci_occlusion/net/ci_occlusion.net.xml
  persons:
    - {depart_s: 0, edges: "west_in near right far west_out", speed_mps: 1.2}
    - {depart_s: 0, edges: "east_in far left near east_out", speed_mps: 1.2}
scene:
  walls:
    - {name: back_wall, from_m: [-14, 10], to_m: [14, 10], height_m: 2.5}
roi: [[-10, 1], [10, 1], [10, 9], [-10, 9]]
sensors:
  - {name: floor_scanner, type: lda, pose: {position_m: [0, 0, 0.16], yaw_deg: 90}}
  - {name: cam, type: camera, pose: {position_m: [0, -6, 5], yaw_deg: 90, pitch_deg: 30}}
tracker: {type: cui_fusion}
