# A public square with fences and trees beside a street with car traffic, after the
# Paris data of Xiao et al. 2016 (shared/seeds/): their Stereopolis mapping vehicle,
# parked at the kerb, scanned the square with an HDL-64E on its roof; fences and
# trees are where Max-Distance moving-point detection fails, and cars are the other
# moving objects their tracker must not take for pedestrians. docs/crowds.md has the
# measured crowd figures and the heat map.
#
# Frame: the street runs east-west (eastbound lane y = -1.6, westbound y = 1.6),
# a parking strip south of it, a 3 m sidewalk north of it (y = 4.7). A fence along
# y = 7.8, open at x = -15, 0 and 15, and a row of trees separate the sidewalk from
# the square [-25, 25] x [8, 38], which streets enter from the north, west and east.
# Nothing stands inside a walking area: SUMO's walking areas do not avoid obstacles.
#
# Sensor: the mapping vehicle parked at (0, -4.3) (the box stereopolis below), its
# HDL-64E on the roof at (0, -4.3, 2.9), facing east along the street.
name: paris_square
description: >-
  Public square with fences and trees beside a street with car traffic (Xiao et al.
  2016, Stereopolis data): pedestrians on the sidewalk and across the square, cars,
  vans and a bus on the street.
duration_s: 300
seed: 1
crowd:
  network: net/paris_square.net.xml
  groups: {fraction: 0.3, spacing_m: 0.7}
  gates:
    - {name: sidewalk_west, edges: side_w}
    - {name: sidewalk_east, edges: side_e}
    - {name: north, edges: "north0 north1 north2 north3 north4 north5"}
    - {name: west, edges: "west0 west1 west2 west3"}
    - {name: east, edges: "east0 east1 east2 east3"}
  pedestrian_flows:
    - {from: sidewalk_west, to: sidewalk_east, rate_per_min: 7}
    - {from: sidewalk_east, to: sidewalk_west, rate_per_min: 7}
    - {from: sidewalk_west, to: north, rate_per_min: 4.5}
    - {from: north, to: sidewalk_east, rate_per_min: 4.5}
    - {from: sidewalk_east, to: west, rate_per_min: 3}
    - {from: west, to: sidewalk_west, rate_per_min: 3}
    - {from: north, to: east, rate_per_min: 4.5}
    - {from: east, to: west, rate_per_min: 4.5}
    - {from: west, to: north, rate_per_min: 4.5}
  vehicle_flows:
    # Cars, vans and a bus; each flow is one SUMO vehicle type of its box size.
    - {route: street_e, rate_per_min: 8}
    - {route: street_w, rate_per_min: 8}
    - {route: street_e, rate_per_min: 1.5, length_m: 6.5, width_m: 2.1, height_m: 2.7}
    - {route: street_w, rate_per_min: 1.5, length_m: 6.5, width_m: 2.1, height_m: 2.7}
    - {route: street_e, rate_per_min: 0.4, length_m: 12, width_m: 2.55, height_m: 3.1,
       max_speed_mps: 11}
scene:
  fences:
    # Railings of thin bars between the sidewalk and the square, open at the links.
    - {name: fence_w, from_m: [-50, 7.8], to_m: [-17.5, 7.8], height_m: 1.1}
    - {name: fence_mw, from_m: [-12.5, 7.8], to_m: [-2.5, 7.8], height_m: 1.1}
    - {name: fence_me, from_m: [2.5, 7.8], to_m: [12.5, 7.8], height_m: 1.1}
    - {name: fence_e, from_m: [17.5, 7.8], to_m: [50, 7.8], height_m: 1.1}
  trees:
    # A row along the north edge of the sidewalk, and trees at the square's sides,
    # between its access edges.
    - {name: tree_s1, center_m: [-45, 6.6], trunk_radius_m: 0.2}
    - {name: tree_s2, center_m: [-35, 6.6], trunk_radius_m: 0.2}
    - {name: tree_s3, center_m: [-22.5, 6.6], trunk_radius_m: 0.2}
    - {name: tree_s4, center_m: [-7.5, 6.6], trunk_radius_m: 0.2}
    - {name: tree_s5, center_m: [7.5, 6.6], trunk_radius_m: 0.2}
    - {name: tree_s6, center_m: [22.5, 6.6], trunk_radius_m: 0.2}
    - {name: tree_s7, center_m: [35, 6.6], trunk_radius_m: 0.2}
    - {name: tree_s8, center_m: [45, 6.6], trunk_radius_m: 0.2}
    - {name: tree_w1, center_m: [-26.5, 16], trunk_radius_m: 0.25, crown_radius_m: 2.5}
    - {name: tree_w2, center_m: [-26.5, 24], trunk_radius_m: 0.25, crown_radius_m: 2.5}
    - {name: tree_e1, center_m: [26.5, 16], trunk_radius_m: 0.25, crown_radius_m: 2.5}
    - {name: tree_e2, center_m: [26.5, 24], trunk_radius_m: 0.25, crown_radius_m: 2.5}
    - {name: tree_n1, center_m: [-8, 39.5], trunk_radius_m: 0.25, crown_radius_m: 2.5}
    - {name: tree_n2, center_m: [8, 39.5], trunk_radius_m: 0.25, crown_radius_m: 2.5}
  boxes:
    # The mapping vehicle, parked; and the buildings' ground floors south of the
    # street (a facade for the scanner to see behind the parking strip).
    - {name: stereopolis, center_m: [0, -4.3], size_m: [5.0, 2.0, 2.4]}
    - {name: buildings_south, center_m: [0, -9.5], size_m: [100, 4, 12]}
  pillars:
    - {name: street_lamp_w, center_m: [-20, 6.6], radius_m: 0.1, height_m: 6}
    - {name: street_lamp_e, center_m: [20, 6.6], radius_m: 0.1, height_m: 6}
roi: [[-25, -5.5], [25, -5.5], [25, 28], [-25, 28]]
sensors:
  - {name: roof, type: hdl64e, pose: {position_m: [0, -4.3, 2.9]}}
tracker: {type: sdat}
