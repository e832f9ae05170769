# An open terrace with pedestrians crossing it in several directions, after the ETH
# Zurich Polyterrasse data Xiao et al. 2016 (shared/seeds/) evaluate their tracker
# on, for a static panoramic scanner (Velodyne HDL-64E). About 10-40 persons are
# within the tracked area at once (docs/crowds.md has the measured figures and the
# heat map).
#
# Frame: the scanner stands at the origin, on a stand in a row of planters that
# runs east-west along y = 0 and splits the open ground into the terrace (north,
# [-25, 25] x [1.5, 24]) and a walkway (south, [-25, 25] x [-12, -1.5]), joined by
# two passages at x = -15 and 15 (the walkway is two junctions, west and east,
# joined south of the scanner); people are all around it. The main building's
# doors are to the north, the way to the funicular and the street to the east,
# stairs down to the city through the balustrade to the west, steps to the tram to
# the south. Some stop at the balustrade to look at the view. Nothing stands on the
# open ground: SUMO's walking areas do not avoid obstacles.
#
# Sensor: one static HDL-64E at 10 Hz, as in Xiao et al.'s evaluation on the
# Polyterrasse data (their Sec. 4: the scanner stationed at an observation point,
# "around 10Hz"). Xiao et al. find it effective within about 20 m, hence the
# region of interest.
name: polyterrasse
description: >-
  Open terrace (ETH Polyterrasse, Xiao et al. 2016) around a static panoramic
  scanner: crossing flows in several directions, 10-40 persons at once.
duration_s: 300
seed: 1
crowd:
  network: net/polyterrasse.net.xml
  groups: {fraction: 0.25, spacing_m: 0.7}
  gates:
    - {name: building, edges: "door0 door1 door2 door3 door4 door5 door6"}
    - {name: east, edges: "east0 east1 east2 east3 east4"}
    - {name: stairs, edges: "stairs0 stairs1"}
    - {name: walkway_west, edges: "wwest0 wwest1 wwest2"}
    - {name: walkway_east, edges: "weast0 weast1 weast2"}
    - {name: tram, edges: "tramw0 tramw1 trame0 trame1"}
  # People look out over the city from the balustrade (north-west), facing west.
  stops:
    - {name: view, edge: view, start_pos_m: 0.3, end_pos_m: 9.2, capacity: 10}
  pedestrian_flows:
    - {from: building, to: east, rate_per_min: 8.4}
    - {from: east, to: building, rate_per_min: 8.4}
    - {from: building, to: stairs, rate_per_min: 5.6, visit: view, visit_fraction: 0.3,
       dwell_min_s: 20, dwell_max_s: 90}
    - {from: stairs, to: building, rate_per_min: 5.6}
    - {from: building, to: tram, rate_per_min: 7}
    - {from: tram, to: building, rate_per_min: 7}
    - {from: east, to: stairs, rate_per_min: 4.2, visit: view, visit_fraction: 0.3,
       dwell_min_s: 20, dwell_max_s: 90}
    - {from: stairs, to: tram, rate_per_min: 4.2}
    - {from: walkway_west, to: walkway_east, rate_per_min: 5.6}
    - {from: walkway_east, to: walkway_west, rate_per_min: 5.6}
    - {from: tram, to: east, rate_per_min: 4.2}
scene:
  walls:
    # The main building's facade, north, with a 2.5 m opening at each door.
    - {name: facade_w, from_m: [-32, 27.3], to_m: [-13.25, 27.3], height_m: 12, thickness_m: 0.6}
    - {name: facade_1, from_m: [-10.75, 27.3], to_m: [-9.25, 27.3], height_m: 12, thickness_m: 0.6}
    - {name: facade_2, from_m: [-6.75, 27.3], to_m: [-5.25, 27.3], height_m: 12, thickness_m: 0.6}
    - {name: facade_3, from_m: [-2.75, 27.3], to_m: [-1.25, 27.3], height_m: 12, thickness_m: 0.6}
    - {name: facade_4, from_m: [1.25, 27.3], to_m: [2.75, 27.3], height_m: 12, thickness_m: 0.6}
    - {name: facade_5, from_m: [5.25, 27.3], to_m: [6.75, 27.3], height_m: 12, thickness_m: 0.6}
    - {name: facade_6, from_m: [9.25, 27.3], to_m: [10.75, 27.3], height_m: 12, thickness_m: 0.6}
    - {name: facade_e, from_m: [13.25, 27.3], to_m: [32, 27.3], height_m: 12, thickness_m: 0.6}
    # The stone balustrade, west, open at the stairs and at the walkway's west end.
    - {name: balustrade_n, from_m: [-27.5, 9.75], to_m: [-27.5, 26.9], height_m: 1.1, thickness_m: 0.3}
    - {name: balustrade_m, from_m: [-27.5, -2.75], to_m: [-27.5, 4.25], height_m: 1.1, thickness_m: 0.3}
    - {name: balustrade_s, from_m: [-27.5, -14], to_m: [-27.5, -11.25], height_m: 1.1, thickness_m: 0.3}
    # A low wall south of the walkway, open at the tram steps.
    - {name: south_wall_w, from_m: [-27.5, -12.3], to_m: [-11.25, -12.3], height_m: 1.0, thickness_m: 0.3}
    - {name: south_wall_1, from_m: [-8.75, -12.3], to_m: [-5.25, -12.3], height_m: 1.0, thickness_m: 0.3}
    - {name: south_wall_2, from_m: [-2.75, -12.3], to_m: [2.75, -12.3], height_m: 1.0, thickness_m: 0.3}
    - {name: south_wall_3, from_m: [5.25, -12.3], to_m: [8.75, -12.3], height_m: 1.0, thickness_m: 0.3}
    - {name: south_wall_e, from_m: [11.25, -12.3], to_m: [28, -12.3], height_m: 1.0, thickness_m: 0.3}
  boxes:
    # The planter row along y = 0, open at the two passages and around the
    # scanner's stand.
    - {name: planter_w, center_m: [-20.3, 0], size_m: [7.4, 1.0, 0.5]}
    - {name: planter_mw, center_m: [-7.2, 0], size_m: [12.4, 1.0, 0.5]}
    - {name: planter_me, center_m: [7.2, 0], size_m: [12.4, 1.0, 0.5]}
    - {name: planter_e, center_m: [20.3, 0], size_m: [7.4, 1.0, 0.5]}
  pillars:
    # The scanner's stand, and lamp posts in the planters.
    - {name: scanner_stand, center_m: [0, 0], radius_m: 0.1, height_m: 1.6}
    - {name: lamp_w, center_m: [-10, 0], radius_m: 0.08, height_m: 4.5}
    - {name: lamp_e, center_m: [10, 0], radius_m: 0.08, height_m: 4.5}
roi: [[-20, -12], [20, -12], [20, 20], [-20, 20]]
sensors:
  # On the stand (1.6 m) in the gap of the planter row, optical centre 1.8 m up.
  # Why there: in the middle of the open ground, both the terrace and the walkway
  # lie within the 20 m Xiao et al. find effective. Why 1.8 m: about head height,
  # the height of a tripod-mounted scanner, where the lasers above the horizon
  # (up to +5 degrees, shipped S2.1 table) pass over the heads of the nearest
  # people to those behind them; the steepest laser (-24.8 degrees) meets the
  # ground 3.9 m away and knee height (0.5 m) 2.8 m away, so closer people are
  # seen above the knees only. The stand's top (0.2 m below, 0.1 m radius) is
  # outside every beam (the steepest drops 5 cm over 0.1 m).
  - {name: stand, type: hdl64e, pose: {position_m: [0, 0, 1.8]}}
tracker: {type: sdat}
