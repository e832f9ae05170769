#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "sim/agent_state.h"
#include "sim/body_mesh.h"
#include "sim/body_shape.h"
#include "sim/crowd.h"
#include "sim/gait.h"
#include "sim/trajectory.h"

namespace footfall {

/// The moving part of the world as a function of time: the SUMO crowd mirrored
/// into smooth trajectories, each person with a sampled body and a walking gait,
/// each vehicle a box. It answers "where is everything at time t" for any t, not
/// only at SUMO steps, which is what per-ray sensor timing needs.
///
/// Time only moves forward: AdvanceTo(t) runs SUMO far enough ahead that every
/// answer up to t is final (the interpolation and the gait look ahead, see
/// lookahead_s()), then StateAt(t') answers for any t' in [forgotten_before, t].
///
///   World world(config, seed, duration_s, work_dir);
///   for (int k = 0; k <= frames; ++k) {
///     world.AdvanceTo(k / rate_hz);
///     for (const AgentState& a : world.StateAt(k / rate_hz)) ...
///   }
///
/// Deterministic: the same configs and seed give the same states bit for bit.
/// Owns the process's one libsumo run (see Crowd); not copyable.
class World {
 public:
  struct Config {
    CrowdConfig crowd;
    BodyShapeDistribution bodies;
    GaitConfig gait;
  };

  /// A crowd config without a network gives an empty world (no SUMO run).
  /// @param work_dir where SUMO's route file and log go (the run's output folder).
  /// @throws InputError when SUMO rejects the network or demand.
  World(const Config& config, std::uint64_t master_seed, double duration_s,
        const std::filesystem::path& work_dir);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Makes every state up to `t_s` final. @pre t_s >= every earlier call's.
  void AdvanceTo(double t_s);
  /// Persons and vehicles present at `t_s`, sorted by id.
  /// @pre forgotten_before_s() <= t_s <= the last AdvanceTo.
  std::vector<AgentState> StateAt(double t_s) const;
  /// The state of object `id` at `t_s`, or nothing when it is not present then
  /// (not yet departed, arrived, or unknown). @pre as StateAt.
  std::optional<AgentState> AgentAt(int id, double t_s) const;
  /// Drops history before `t_s` (memory stays bounded in long runs).
  void ForgetBefore(double t_s);

  /// Whether object `id` is present at `t_s` (false for an unknown id). @pre as StateAt.
  bool PresentAt(int id, double t_s) const;
  /// Ids of the persons present at `t_s`, ascending. @pre as StateAt.
  std::vector<int> PersonsAt(double t_s) const;
  /// The full walking pose of person `id` at `t_s` (feet, arms, phase), to pose
  /// its mesh. @pre `id` is in PersonsAt(t_s).
  GaitPose PersonPoseAt(int id, double t_s) const;
  /// The articulated mesh of person `id` (fixed topology; pose it with
  /// PersonPoseAt). @pre the person has appeared and is not forgotten.
  const BodyMesh& mesh(int id) const;
  /// The body of person `id`. @pre as mesh().
  const BodyShape& body(int id) const;
  /// Seconds SUMO runs ahead of the latest final time.
  double lookahead_s() const;

  int persons_seen() const { return persons_seen_; }
  int vehicles_seen() const { return vehicles_seen_; }

 private:
  struct Agent;
  void Ingest();
  const Agent& person(int id) const;
  static AgentState StateOf(int id, const Agent& a, double t_s);

  Config config_;
  std::uint64_t seed_;
  std::unique_ptr<Crowd> crowd_;  // null without a network
  std::map<int, std::unique_ptr<Agent>> agents_;  // by id: iteration order is id order
  double lookahead_s_{0.0};
  double advanced_to_s_{0.0};
  int persons_seen_{0};
  int vehicles_seen_{0};
};

}  // namespace footfall
