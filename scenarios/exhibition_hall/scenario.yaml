# The corner of an exhibition hall, after Cui et al. 2005 ("Tracking multiple people
# using laser and vision", shared/seeds/): a 20 m x 20 m tracked area in front of
# their own booth, with visitor flows crossing it. They report 167 people in a
# 10-minute recording and more than ten at once; this scenario gives about 165
# persons entering the tracked area in 10 minutes, 10-20 of them at once most of the
# time (docs/crowds.md has the measured figures and the heat map). The peak-hour
# variant is peak_hour.yaml.
#
# Frame: the hall's corner at the origin, its walls along x = 0 (west) and y = 0
# (south). Booths against the walls (W1, W2 on the west wall, S1, S2 on the south
# wall); the open floor [5, 24] x [5, 24] is a SUMO walking area reached from the
# rest of the hall (north and east) and from the aisles behind the booths. Nothing
# stands on the floor: SUMO's walking areas do not avoid obstacles.
#
# Sensors: a camera on the booth's outer corner post, 3.5 m up, looking at the floor's
# centre, slanted 20 degrees down (the paper: 30-45; flatter here to reach the far
# side of a 20 m floor), 640x480 at 15 fps (docs/camera.md).
# Cui et al. set two IBEO LD-A scanners on the floor (16 cm) around their
# booth, which is the corner [0, 4.5] x [0, 4.5] here: at (4.7, 1.0) and (1.0, 4.7),
# each turned so that its 270-degree field of view spans the floor and its blind
# quarter faces the booth; unsynchronised (different phases). Their scan logs
# (320 MB per scanner and minute) are not recorded here: `--set
# sensors.1.record=true` writes the first.
name: exhibition_hall
description: >-
  Corner of an exhibition hall (Cui et al. 2005): visitors crossing a 20 m x 20 m
  area and standing at four booths; about 165 in 10 minutes, 10-20 at once.
duration_s: 600
seed: 1
crowd:
  network: net/exhibition_hall.net.xml
  # Visitors stroll: slower than Weidmann's 1.34 m/s of free walking.
  walking_speed: {mean_mps: 1.0, sd_mps: 0.2, min_mps: 0.5, max_mps: 1.7}
  groups: {fraction: 0.2, spacing_m: 0.7}
  gates:
    - {name: north, edges: "n0 n1 n2 n3 n4 n5 n6"}
    - {name: east, edges: "e0 e1 e2 e3 e4 e5 e6"}
    - {name: west_aisle, edges: "wa0 wa1"}
    - {name: south_aisle, edges: "sa0 sa1"}
  # Visitors stand along the right-hand border of each booth's strip (1.6 m in
  # front of the desk), facing the booth.
  stops:
    - {name: booth_w1, edge: w1_front, start_pos_m: 0.2, end_pos_m: 4.3}
    - {name: booth_w2, edge: w2_front, start_pos_m: 0.2, end_pos_m: 4.3}
    - {name: booth_s1, edge: s1_front, start_pos_m: 0.2, end_pos_m: 4.3}
    - {name: booth_s2, edge: s2_front, start_pos_m: 0.2, end_pos_m: 4.3}
  pedestrian_flows:
    - {from: north, to: east, rate_per_min: 5, visit: "booth_w1 booth_w2 booth_s1 booth_s2",
       visit_fraction: 0.6, dwell_min_s: 30, dwell_max_s: 120}
    - {from: east, to: north, rate_per_min: 5, visit: "booth_w1 booth_w2 booth_s1 booth_s2",
       visit_fraction: 0.6, dwell_min_s: 30, dwell_max_s: 120}
    - {from: north, to: west_aisle, rate_per_min: 1.8, visit: "booth_w1 booth_w2 booth_s1 booth_s2",
       visit_fraction: 0.6, dwell_min_s: 30, dwell_max_s: 120}
    - {from: east, to: south_aisle, rate_per_min: 1.8, visit: "booth_w1 booth_w2 booth_s1 booth_s2",
       visit_fraction: 0.6, dwell_min_s: 30, dwell_max_s: 120}
    - {from: west_aisle, to: east, rate_per_min: 1.8}
    - {from: south_aisle, to: north, rate_per_min: 1.8}
    - {from: north, to: south_aisle, rate_per_min: 1.8}
    - {from: east, to: west_aisle, rate_per_min: 1.8}
    - {from: west_aisle, to: south_aisle, rate_per_min: 1}
scene:
  walls:
    # The hall's walls; their inner faces are x = 0 and y = 0, and x = 30 and
    # y = 30 beyond the floor, where both scanners see them (what places the
    # scanners by their backgrounds, the tracker's register_scanners).
    - {name: west_wall, from_m: [-0.1, -0.2], to_m: [-0.1, 30.2], height_m: 6}
    - {name: south_wall, from_m: [-0.2, -0.1], to_m: [30.2, -0.1], height_m: 6}
    - {name: east_wall, from_m: [30.1, -0.2], to_m: [30.1, 30.2], height_m: 6}
    - {name: north_wall, from_m: [-0.2, 30.1], to_m: [30.2, 30.1], height_m: 6}
    # Side panels of the booths, 2.5 m high.
    - {name: w1_side_s, from_m: [0, 6.5], to_m: [2.5, 6.5], height_m: 2.5, thickness_m: 0.05}
    - {name: w1_side_n, from_m: [0, 11.5], to_m: [2.5, 11.5], height_m: 2.5, thickness_m: 0.05}
    - {name: w2_side_s, from_m: [0, 13.5], to_m: [2.5, 13.5], height_m: 2.5, thickness_m: 0.05}
    - {name: w2_side_n, from_m: [0, 18.5], to_m: [2.5, 18.5], height_m: 2.5, thickness_m: 0.05}
    - {name: s1_side_w, from_m: [6.5, 0], to_m: [6.5, 2.5], height_m: 2.5, thickness_m: 0.05}
    - {name: s1_side_e, from_m: [11.5, 0], to_m: [11.5, 2.5], height_m: 2.5, thickness_m: 0.05}
    - {name: s2_side_w, from_m: [13.5, 0], to_m: [13.5, 2.5], height_m: 2.5, thickness_m: 0.05}
    - {name: s2_side_e, from_m: [18.5, 0], to_m: [18.5, 2.5], height_m: 2.5, thickness_m: 0.05}
  boxes:
    # Desks at the booth fronts (their fronts on the strips' left borders) and a
    # display stand in each booth.
    - {name: w1_desk, center_m: [2.2, 9.0], size_m: [0.6, 3.0, 0.9]}
    - {name: w2_desk, center_m: [2.2, 16.0], size_m: [0.6, 3.0, 0.9]}
    - {name: s1_desk, center_m: [9.0, 2.2], size_m: [3.0, 0.6, 0.9]}
    - {name: s2_desk, center_m: [16.0, 2.2], size_m: [3.0, 0.6, 0.9]}
    - {name: w1_display, center_m: [0.8, 9.0], size_m: [0.6, 0.6, 1.8]}
    - {name: w2_display, center_m: [0.8, 16.0], size_m: [0.6, 0.6, 1.8]}
    - {name: s1_display, center_m: [9.0, 0.8], size_m: [0.6, 0.6, 1.8]}
    - {name: s2_display, center_m: [16.0, 0.8], size_m: [0.6, 0.6, 1.8]}
    # The trackers' own booth in the corner: an L of counters.
    - {name: corner_counter_e, center_m: [4.2, 2.0], size_m: [0.5, 4.0, 1.0]}
    - {name: corner_counter_n, center_m: [2.0, 4.2], size_m: [4.0, 0.5, 1.0]}
  pillars:
    - {name: hall_column, center_m: [26.5, 26.5], radius_m: 0.4, height_m: 6}
roi: [[0, 0], [20, 0], [20, 20], [0, 20]]
sensors:
  - {name: booth, type: camera, pose: {position_m: [4.6, 4.6, 3.5], yaw_deg: 45, pitch_deg: 20}}
  - {name: south, type: lda, pose: {position_m: [4.7, 1.0, 0.16], yaw_deg: 60},
     record: false}
  - {name: west, type: lda, pose: {position_m: [1.0, 4.7, 0.16], yaw_deg: 30},
     record: false, phase_s: 0.0125}
# The laser-only tracker of Cui et al. on both scanners, scored into metrics.json;
# `--set tracker.type=cui_fusion` runs their laser + vision fusion on both scanners and
# the booth camera instead (docs/cui.md).
tracker: {type: cui_laser}
