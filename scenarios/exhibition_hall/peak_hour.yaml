# Peak hour in the corner of the exhibition hall of scenario.yaml (same network and
# static scene): dense visitor flows cross the tracked 20 m x 20 m area, 50 or more
# persons in it at once most of the time (Cui et al. 2005 mention their earlier
# laser-only system seeing about 100 at once at the peak hour in a larger area).
# docs/crowds.md has the measured figures.
#
# At this density SUMO's striping model locks up where flows cross, unless jammed
# persons walk on after a while: jam_time_s (10 s by default) does that.
name: exhibition_hall_peak_hour
description: >-
  Peak hour in the corner of the exhibition hall: about 1650 visitors in 10 minutes,
  50 or more in the 20 m x 20 m tracked area at once.
duration_s: 600
seed: 1
crowd:
  network: net/exhibition_hall.net.xml
  walking_speed: {mean_mps: 1.0, sd_mps: 0.2, min_mps: 0.5, max_mps: 1.7}
  groups: {fraction: 0.2, spacing_m: 0.7}
  gates:
    - {name: north, edges: "n0 n1 n2 n3 n4 n5 n6"}
    - {name: east, edges: "e0 e1 e2 e3 e4 e5 e6"}
    # The parts of the north and east gates from which paths cross the tracked
    # area rather than cut its far corner.
    - {name: north_west, edges: "n0 n1 n2 n3"}
    - {name: east_south, edges: "e0 e1 e2 e3"}
    - {name: west_aisle, edges: "wa0 wa1"}
    - {name: south_aisle, edges: "sa0 sa1"}
  stops:
    - {name: booth_w1, edge: w1_front, start_pos_m: 0.2, end_pos_m: 4.3}
    - {name: booth_w2, edge: w2_front, start_pos_m: 0.2, end_pos_m: 4.3}
    - {name: booth_s1, edge: s1_front, start_pos_m: 0.2, end_pos_m: 4.3}
    - {name: booth_s2, edge: s2_front, start_pos_m: 0.2, end_pos_m: 4.3}
  pedestrian_flows:
    - {from: north_west, to: east_south, rate_per_min: 36, visit: "booth_w1 booth_w2 booth_s1 booth_s2",
       visit_fraction: 0.3, dwell_min_s: 30, dwell_max_s: 120}
    - {from: east_south, to: north_west, rate_per_min: 36, visit: "booth_w1 booth_w2 booth_s1 booth_s2",
       visit_fraction: 0.3, dwell_min_s: 30, dwell_max_s: 120}
    - {from: west_aisle, to: east, rate_per_min: 24}
    - {from: east, to: west_aisle, rate_per_min: 24}
    - {from: south_aisle, to: north, rate_per_min: 24}
    - {from: north, to: south_aisle, rate_per_min: 24}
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
