#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/agent_state.h"
#include "sim/crowd_config.h"
#include "sim/demand.h"

namespace footfall {

/// One moving object at one SUMO step, in footfall's terms: world frame (x
/// east, y north, metres), heading counter-clockwise from +x in radians.
struct AgentSample {
  /// >= 1, by order of first appearance (same step: demand order), never
  /// reused; persons and vehicles share one id space.
  int id{0};
  AgentClass cls{AgentClass::kPerson};
  /// Body centre on the ground: a person's centre, a vehicle's box centre.
  /// SUMO reports a person's front point and a vehicle's front bumper; Crowd
  /// moves both back by half their length along the heading.
  Eigen::Vector2d p_W{0.0, 0.0};
  /// Direction of travel (a waiting person: the way it faces). SUMO's compass
  /// heading, degrees clockwise from north, converted once: 90 deg - compass.
  /// In (-pi, pi].
  double heading_rad{0.0};
  double speed_mps{0.0};  ///< >= 0, along heading_rad.
  /// Vehicles: the box along the heading, across it and up (the SUMO vType).
  /// Persons: zero; bodies are sampled elsewhere (sim/body_shape.h).
  Eigen::Vector3d box_size_m{0.0, 0.0, 0.0};
  /// The id of the other person of a pair walking side by side, else 0.
  int partner_id{0};
  /// SUMO's id ("p12", "v13"); the two persons of pair "p12" are "p12.left" and
  /// "p12.right" (sides as seen when they set off).
  std::string sumo_id;
};

/// The crowd of one run: one in-process SUMO simulation through libsumo (no
/// server, no TraCI socket), stepped by the caller, mirrored each step into
/// AgentSamples with stable integer ids.
///
/// What it does on construction:
///  1. loads the network alone and checks every edge the config names (gates,
///     stops, persons, vehicle routes) exists and allows pedestrians or
///     passenger cars, and that positions lie on their edges;
///  2. draws the demand (SampleDemand, from `master_seed`), checks with SUMO's
///     router that every person can walk where it is sent and that vehicle
///     routes are chains of connected edges (SUMO itself would only fail when
///     the person or vehicle departs), and writes the demand to
///     `work_dir`/crowd.rou.xml (and the stops to crowd.add.xml);
///  3. restarts SUMO with them, seeded with DeriveSeed31(master_seed,
///     "crowd/sumo"), at time 0 with no one on the network yet.
/// SUMO's messages, warnings and errors go to `work_dir`/sumo.log and never to
/// stdout (what it prints on stderr while loading, too).
/// The same config and seed give identical samples at every step.
///
/// Time: step k ends at time_s() = k * step_s() (counted in steps, never
/// accumulated); agents() is the state at that instant. A person departing at
/// t appears in the first step that ends after t; a person arriving at the end
/// of its last edge is gone from the next sample on. After duration_s nobody
/// new departs, and those on their way walk on if stepped further.
///
/// Positions are SUMO's, continuous, with two corrections: kJumpTolerance_m
/// (SUMO's own jumps) and a sidestep where SUMO walks persons through each
/// other (CrowdConfig::personal_space, sim/personal_space.h).
///
/// Pairs (GroupConfig): one SUMO person, two agents, each at spacing_m / 2 to
/// the side of SUMO's position across a heading that follows SUMO's with a
/// 0.5 s lag (kPairTurnTime_s), so the pair swings round corners instead of
/// jumping; their speeds are the speeds of those two points.
///
/// libsumo is a process-wide singleton: only one Crowd may be alive at a time
/// (a second one throws), and a Crowd is neither copyable nor movable. Not
/// thread-safe.
///
///   Crowd crowd(scenario.crowd, scenario.seed, scenario.duration_s, out / "sumo");
///   while (crowd.time_s() < scenario.duration_s) {
///     crowd.Step();
///     for (const AgentSample& a : crowd.agents()) Use(crowd.time_s(), a);
///   }
class Crowd {
 public:
  /// How fast a pair's heading follows SUMO's (first-order lag).
  static constexpr double kPairTurnTime_s = 0.5;
  /// SUMO moves a person further than its own step in places: where its path
  /// turns at a corner while it walks off the path's centre line (sideways
  /// jumps up to 0.8 m measured on the test plaza), where it passes between a
  /// lane and a walking area, and when it takes its waiting spot at a stop.
  /// Crowd keeps all but kJumpTolerance_m of such a jump as an offset that
  /// fades with time constant kJumpFade_s, so positions stay continuous.
  static constexpr double kJumpTolerance_m = 0.05;
  static constexpr double kJumpFade_s = 1.0;

  /// @throws InputError when the config is invalid or has no network, names
  ///   an edge the network does not have (or one pedestrians or cars may not
  ///   use), sends someone where no route leads, or SUMO refuses the network
  ///   or the demand (its message and the log file are named).
  /// @throws std::logic_error when another Crowd is alive.
  Crowd(const CrowdConfig& config, std::uint64_t master_seed, double duration_s,
        const std::filesystem::path& work_dir);
  ~Crowd();
  Crowd(const Crowd&) = delete;
  Crowd& operator=(const Crowd&) = delete;
  Crowd(Crowd&&) = delete;
  Crowd& operator=(Crowd&&) = delete;

  /// Advances SUMO by one step and refreshes agents().
  /// @throws InputError when SUMO fails mid-run (e.g. no route for a person).
  void Step();

  double time_s() const;
  double step_s() const;
  std::int64_t steps() const;
  /// Everyone on the network at time_s(), sorted by id.
  const std::vector<AgentSample>& agents() const;
  /// The trips sent to SUMO.
  const Demand& demand() const;
  /// Agent ids handed out so far (persons of pairs count twice).
  int agents_seen() const;
  /// Where SUMO's messages go.
  const std::filesystem::path& log_file() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace footfall
