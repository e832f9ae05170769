#pragma once

#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "sim/crowd.h"
#include "sim/crowd_config.h"

namespace footfall {

/// Keeps persons' bodies apart where SUMO lets them walk through each other
/// (PersonalSpaceConfig says where and how often). Crowd runs it once a step
/// on the persons it reports, after its own corrections.
///
/// Model: each person carries an offset from SUMO's position, which drifts
/// back to zero with time constant return_time_s, so a person rejoins SUMO's
/// path once clear. Every step, for each two persons (not the two of a pair,
/// who walk abreast on purpose), the closest pass within horizon_s is foreseen
/// from their drifted-back positions and SUMO's velocities (speed along
/// heading). When it comes closer than min_distance_m, both step aside along
/// the line of that closest pass, half the shortfall each, spread evenly over
/// the time left before it; when they would meet head on, each steps to its
/// own right. A step changes an offset by at most max_sidestep_mps * step_s,
/// and no offset grows beyond max_offset_m: positions stay continuous.
///
/// Deterministic: the same persons in the same order give the same offsets.
///
///   PersonalSpace space(config.personal_space, config.step_s);
///   every step: space.Apply(agents);  // agents sorted by id
class PersonalSpace {
 public:
  PersonalSpace(const PersonalSpaceConfig& config, double step_s);

  /// Moves every person of `agents` (vehicles are left alone) by its offset,
  /// updated for this step, and forgets the offsets of persons no longer in
  /// it. @pre agents sorted by id, as Crowd::agents() is.
  void Apply(std::vector<AgentSample>& agents);

  /// The offset last applied to person `id` (zero for an unknown id).
  Eigen::Vector2d offset_W(int id) const;

 private:
  PersonalSpaceConfig config_;
  double step_s_;
  std::unordered_map<int, Eigen::Vector2d> offsets_W_;
};

}  // namespace footfall
