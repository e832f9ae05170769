#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "base/archive.h"

namespace footfall {

/// The `crowd:` key of a scenario: the SUMO network the crowd walks on and the
/// demand, that is who enters where and when, how fast they walk and where they
/// go. Crowd (sim/crowd.h) runs it; docs/crowds.md shows the shipped networks.
///
/// Names of SUMO objects (edges, gates, stops) are lists written as one string
/// separated by spaces, as SUMO itself writes routes: `edges: "n0 n1 n2"`.
///
/// Network conventions (scenarios/build-nets builds networks that keep them):
///  - The network's frame is the world frame (x east, y north, metres): build it
///    with `netconvert --offset.disable-normalization`.
///  - Open areas (a hall floor, a terrace, a square) are junctions whose walking
///    area is reached by many short pedestrian "access" edges around its border:
///    SUMO walks a person across a walking area on a straight path from where it
///    enters to where it leaves, so many access edges give crossing paths in
///    many directions, where one wide edge would give single file.
///  - A gate edge points into the area: persons enter at its outer end
///    (position 0) and leave the area by walking back along an exit gate edge to
///    its outer end (position 0), where SUMO removes them.
///
///   crowd:
///     network: net/plaza.net.xml
///     gates:
///       - {name: west, edges: "w0 w1 w2"}
///       - {name: east, edges: "e0 e1 e2"}
///     pedestrian_flows:
///       - {from: west, to: east, rate_per_min: 12}

/// Desired (free) walking speed of generated persons: a normal distribution
/// truncated to [min_mps, max_mps] (draws outside are redrawn). The defaults are
/// Weidmann's (1993) survey of free walking speeds, 1.34 +- 0.26 m/s.
struct WalkingSpeedConfig {
  double mean_mps{1.34};  ///< @pre min_mps <= mean_mps <= max_mps
  double sd_mps{0.26};    ///< @pre >= 0
  double min_mps{0.5};    ///< @pre > 0
  double max_mps{2.2};    ///< @pre <= 3
  void Serialize(Archive& a);
};

/// Groups of two who walk side by side. SUMO's striping model cannot keep two
/// persons abreast (they fall into single file), so a pair is one SUMO person
/// as wide as both (shoulder width 0.48 m + spacing_m), and Crowd reports two
/// agents, each spacing_m / 2 to one side of it. SUMO thus keeps others clear
/// of the pair as a whole. Pairs do not stop at stops (StopConfig): SUMO's
/// waiting places are one person wide.
struct GroupConfig {
  /// Share of generated arrivals (pedestrian_flows) that are pairs. @pre in [0, 1]
  double fraction{0.0};
  /// Distance between the two body centres, across the walking direction.
  /// @pre in [0.3, 2]
  double spacing_m{0.7};
  void Serialize(Archive& a);
};

/// The room a body takes, which SUMO does not always leave: on a walking area
/// its striping model lets persons on crossing paths walk through each other
/// (measured on polyterrasse, seed 1, first 60 s: 11 pairs of persons came
/// closer than 0.4 m between body centres, 4 closer than 0.2 m, for 0.4-1.1 s
/// each). Crowd adds a sidestep (sim/personal_space.h) that keeps body centres
/// min_distance_m apart: two persons heading for a closer pass each step aside,
/// half the shortfall each, spread over the time left before it, and drift
/// back onto SUMO's path once clear.
///
///   personal_space: {min_distance_m: 0.5, horizon_s: 1.5}
struct PersonalSpaceConfig {
  /// Closest distance between two body centres: the 0.44 m shoulder breadth of
  /// a 1.70 m body (sim/body_shape.h) and a few centimetres of clearance.
  /// 0 turns the sidestep off (SUMO's positions as they are). @pre in [0, 2]
  double min_distance_m{0.5};
  /// How far ahead a pass is foreseen, at both persons' current velocities: a
  /// pedestrian starts to give way a second or two before meeting someone.
  /// @pre in [0.1, 10]
  double horizon_s{1.5};
  /// Fastest sidestep, on top of walking. @pre in (0, 2]
  double max_sidestep_mps{1.0};
  /// Farthest from SUMO's position a sidestep takes a person: open areas keep
  /// walls and obstacles out of walking areas, not an arm's length from them.
  /// @pre in (0, 2]
  double max_offset_m{0.6};
  /// Time constant of the drift back onto SUMO's path. @pre in (0, 60]
  double return_time_s{1.0};
  void Serialize(Archive& a);
};

/// A named set of access edges through which persons enter or leave. Each
/// generated person picks one edge of its origin gate and one of its
/// destination gate, uniformly, never the same edge twice.
struct GateConfig {
  std::string name;   ///< @pre unique, not empty
  std::string edges;  ///< Edge ids separated by spaces. @pre at least one
  KeyPlaces places;   ///< Of `edges`, for the network's checks.
  void Serialize(Archive& a);
};

/// A place where persons stand still for a while: a booth front, a shop window,
/// the balustrade of a terrace. It is a SUMO bus stop on the pedestrian lane of
/// `edge`, from start_pos_m to end_pos_m along it. SUMO lines the waiting
/// persons up 0.8 m apart along the right-hand border of the lane (as seen
/// along the edge's direction), facing across the lane to its left, so draw
/// the edge with what people look at on its left; when `capacity` persons
/// stand there, the next ones queue on the lane until a place frees.
struct StopConfig {
  std::string name;   ///< @pre unique, not empty
  std::string edge;   ///< @pre an edge of the network that allows pedestrians
  double start_pos_m{0.0};  ///< @pre >= 0
  double end_pos_m{4.0};    ///< @pre > start_pos_m, <= the edge's length
  int capacity{5};          ///< Persons standing at once. @pre >= 1
  KeyPlaces places;         ///< Of `edge` and `end_pos_m`, for the network's checks.
  void Serialize(Archive& a);
};

/// Persons arriving at a gate as a Poisson process and walking to another gate,
/// optionally standing at one stop on the way. Arrival times are drawn by
/// footfall, not SUMO (DeriveRng(seed, "crowd/demand/pedestrian_flows/INDEX")).
struct PedestrianFlowConfig {
  std::string from;  ///< Origin gate. @pre names a gate
  std::string to;    ///< Destination gate. @pre names a gate
  /// Mean persons per minute. With groups.fraction = g, arrivals come at
  /// rate_per_min / (1 + g) per minute and a share g of them are pairs, so the
  /// persons per minute stay rate_per_min. @pre >= 0
  double rate_per_min{10.0};
  double begin_s{0.0};    ///< First possible arrival. @pre >= 0
  double end_s{86400.0};  ///< No arrival at or after this (nor after the run). @pre > begin_s
  /// Stops (names separated by spaces) of which a visiting person picks one,
  /// uniformly; empty for none.
  std::string visit;
  double visit_fraction{1.0};  ///< Share of single persons who visit. @pre in [0, 1]
  double dwell_min_s{10.0};    ///< Standing time, uniform in [min, max]. @pre >= 0
  double dwell_max_s{60.0};    ///< @pre >= dwell_min_s
  KeyPlaces places;            ///< Of `from`, for the routes' checks.
  void Serialize(Archive& a);
};

/// One person placed by hand, for scenarios that must not change when the
/// random demand does (the CI situations). Gives either `edges` (the route,
/// consecutive edges) or `from` and `to` (SUMO finds the route).
struct PersonConfig {
  double depart_s{0.0};  ///< @pre >= 0
  std::string edges;     ///< Route edge ids separated by spaces.
  std::string from;
  std::string to;
  double speed_mps{1.34};     ///< Desired walking speed. @pre in (0, 3]
  double depart_pos_m{0.0};   ///< Position along the first edge. @pre >= 0
  double arrival_pos_m{0.0};  ///< Position along the last edge. @pre >= 0
  bool pair{false};           ///< A pair side by side (GroupConfig::spacing_m).
  /// Of the route's and positions' keys, for the network's and routes' checks.
  KeyPlaces places;
  void Serialize(Archive& a);
};

/// Vehicles on a fixed route of road edges, arriving as a Poisson process
/// (DeriveRng(seed, "crowd/demand/vehicle_flows/INDEX")). They are SUMO
/// passenger vehicles of the given box size: the "other moving objects" of
/// Xiao et al. 2016.
struct VehicleFlowConfig {
  std::string route;  ///< Edge ids separated by spaces, consecutive. @pre not empty
  double rate_per_min{6.0};  ///< Mean vehicles per minute. @pre >= 0
  double begin_s{0.0};       ///< @pre >= 0
  double end_s{86400.0};     ///< @pre > begin_s
  double length_m{4.5};      ///< @pre in (0, 30]
  double width_m{1.8};       ///< @pre in (0, 4]
  double height_m{1.5};      ///< @pre in (0, 5]
  double max_speed_mps{13.89};  ///< 50 km/h. @pre in (0, 70]
  KeyPlaces places;             ///< Of `route`, for the network's checks.
  void Serialize(Archive& a);
};

struct CrowdConfig {
  /// The SUMO network (.net.xml), resolved against the scenario's folder. Empty
  /// means no crowd at all; then there must be no demand either.
  std::filesystem::path network;
  /// SUMO's pedestrian model: "striping" (persons keep apart on stripes of the
  /// lanes and walking areas and avoid each other) or "nonInteracting" (each
  /// walks its path at its own speed, through the others). SUMO 1.15's
  /// nonInteracting model does not walk walking areas at walking speed
  /// (measured: a person crossed the 20 m test plaza in about 2 s and vanished
  /// before the end of its last edge), so use it only on networks of plain
  /// footpaths.
  std::string pedestrian_model{"striping"};
  /// SUMO's step. Crowd positions are SUMO's at whole steps; sim/ interpolates
  /// between them. @pre in [0.001, 1] and a whole number of milliseconds
  double step_s{0.1};
  /// SUMO striping "dawdling": each step, a person walks up to this fraction
  /// slower than its desired speed, uniformly at random. That is white noise
  /// on every 0.1 s step, not the slow sway of a human pace, hence 0 by
  /// default (SUMO's own default is 0.2). @pre in [0, 1]
  double dawdling{0.0};
  /// SUMO striping "walkingarea-detail": points of the curve on which a person
  /// turns from the way it entered a walking area to the way it leaves. SUMO's
  /// default, 4, leaves sharp corners where a person off the path's centre
  /// jumps sideways (up to 0.8 m in one step, measured on the test plaza);
  /// 16 rounds them off (docs/crowds.md). @pre in [1, 64]
  int walkingarea_detail{16};
  /// SUMO striping "jamtime": after standing jammed this long, a person walks
  /// on through the others. Dense crossing flows on walking areas lock up
  /// otherwise (measured: the exhibition hall's peak hour jammed for good
  /// with SUMO's default of 300 s). @pre in (0, 3600]
  double jam_time_s{10.0};
  WalkingSpeedConfig walking_speed;
  GroupConfig groups;
  PersonalSpaceConfig personal_space;
  std::vector<GateConfig> gates;
  std::vector<StopConfig> stops;
  std::vector<PedestrianFlowConfig> pedestrian_flows;
  std::vector<PersonConfig> persons;
  std::vector<VehicleFlowConfig> vehicle_flows;

  void Serialize(Archive& a);
  /// Checks a config built in code exactly as reading it from YAML would.
  /// Edge names are checked against the network by Crowd.
  /// @throws InputError naming the key, the value and what was expected.
  void ValidateOrThrow() const;
  /// Whether the config asks for anyone to walk or drive.
  bool HasDemand() const;
};

/// The names in a space-separated list ("n0 n1  n2" -> {"n0", "n1", "n2"}).
std::vector<std::string> SplitNames(const std::string& names);

}  // namespace footfall
