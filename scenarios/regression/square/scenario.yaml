# Regression case (footfall regress): a short, fixed part of the Paris square of
# Xiao et al. 2016 (../../paris_square has the full scene): pedestrians on the
# sidewalk and into the square past a fence and trees, cars on the street, one
# HDL-64E on a parked vehicle's roof. Hand-placed persons, 16 s. Its expected
# metrics are in ../expected.yaml; do not tune this file, add a new case instead.
description: Pedestrians past a fence and trees beside a street, one HDL-64E.
duration_s: 16
seed: 1
crowd:
  network: ../../paris_square/net/paris_square.net.xml
  persons:
    # The sidewalk edges start 50 m out: depart_pos_m puts these walkers in view.
    - {depart_s: 0, from: side_w, to: side_e, speed_mps: 1.3, depart_pos_m: 30}
    - {depart_s: 0.5, from: side_e, to: side_w, speed_mps: 1.2, depart_pos_m: 31}
    - {depart_s: 1, from: side_w, to: north2, speed_mps: 1.4, depart_pos_m: 30}
    - {depart_s: 0, from: north2, to: side_e, speed_mps: 1.3}
    - {depart_s: 3, from: side_e, to: side_w, speed_mps: 1.5, depart_pos_m: 28}
  vehicle_flows:
    - {route: street_e, rate_per_min: 8}
    - {route: street_w, rate_per_min: 8}
scene:
  fences:
    - {name: fence_mw, from_m: [-12.5, 7.8], to_m: [-2.5, 7.8], height_m: 1.1}
    - {name: fence_me, from_m: [2.5, 7.8], to_m: [12.5, 7.8], height_m: 1.1}
  trees:
    - {name: tree_s4, center_m: [-7.5, 6.6], trunk_radius_m: 0.2}
    - {name: tree_s5, center_m: [7.5, 6.6], trunk_radius_m: 0.2}
  boxes:
    - {name: stereopolis, center_m: [0, -4.3], size_m: [5.0, 2.0, 2.4]}
    - {name: buildings_south, center_m: [0, -9.5], size_m: [100, 4, 12]}
roi: [[-25, -5.5], [25, -5.5], [25, 28], [-25, 28]]
sensors:
  - {name: roof, type: hdl64e, pose: {position_m: [0, -4.3, 2.9]}}
tracker: {type: sdat}
