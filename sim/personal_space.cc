#include "sim/personal_space.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace footfall {
namespace {

struct Walker {
  AgentSample* agent{nullptr};
  // SUMO's position plus the last offset, drifted back for this step: the
  // passes are foreseen from there, so a sidestep makes up for the drift.
  Eigen::Vector2d p_W{0.0, 0.0};
  Eigen::Vector2d v_W{0.0, 0.0};  // SUMO's velocity
  Eigen::Vector2d last_offset_W{0.0, 0.0};
  Eigen::Vector2d offset_W{0.0, 0.0};  // drifted back
  Eigen::Vector2d push_W{0.0, 0.0};    // this step's sidesteps, summed
};

}  // namespace

PersonalSpace::PersonalSpace(const PersonalSpaceConfig& config, double step_s)
    : config_(config), step_s_(step_s) {}

Eigen::Vector2d PersonalSpace::offset_W(int id) const {
  const auto it = offsets_W_.find(id);
  return it == offsets_W_.end() ? Eigen::Vector2d::Zero() : it->second;
}

void PersonalSpace::Apply(std::vector<AgentSample>& agents) {
  if (config_.min_distance_m <= 0.0) return;
  const double kept = std::exp(-step_s_ / config_.return_time_s);
  std::vector<Walker> walkers;
  double fastest_mps = 0.0;
  for (AgentSample& a : agents) {
    if (a.cls != AgentClass::kPerson) continue;
    const Eigen::Vector2d last_offset = offset_W(a.id);
    walkers.push_back(Walker{
        .agent = &a,
        .p_W = a.p_W + kept * last_offset,
        .v_W = a.speed_mps * Eigen::Vector2d(std::cos(a.heading_rad), std::sin(a.heading_rad)),
        .last_offset_W = last_offset,
        .offset_W = kept * last_offset});
    fastest_mps = std::max(fastest_mps, a.speed_mps);
  }

  // Two persons farther apart than `reach` cannot close to min_distance_m
  // within the horizon: sweep the walkers sorted by x and stop there.
  const double reach_m = config_.min_distance_m + 2.0 * fastest_mps * config_.horizon_s;
  std::vector<std::size_t> by_x(walkers.size());
  std::iota(by_x.begin(), by_x.end(), std::size_t{0});
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) {
    return walkers[a].p_W.x() < walkers[b].p_W.x() ||
           (walkers[a].p_W.x() == walkers[b].p_W.x() && a < b);
  });
  for (std::size_t a = 0; a < by_x.size(); ++a) {
    Walker& first = walkers[by_x[a]];
    for (std::size_t b = a + 1;
         b < by_x.size() && walkers[by_x[b]].p_W.x() - first.p_W.x() < reach_m; ++b) {
      Walker& second = walkers[by_x[b]];
      if (first.agent->partner_id == second.agent->id) continue;
      // The closest pass within the horizon, at their current velocities.
      const Eigen::Vector2d r_W = second.p_W - first.p_W;
      const Eigen::Vector2d w_W = second.v_W - first.v_W;
      const double w2 = w_W.squaredNorm();
      const double tau_s = w2 > 1e-12 ? std::clamp(-r_W.dot(w_W) / w2, 0.0, config_.horizon_s)
                                      : 0.0;
      const Eigen::Vector2d miss_W = r_W + tau_s * w_W;
      const double miss_m = miss_W.norm();
      if (miss_m >= config_.min_distance_m) continue;
      Eigen::Vector2d across_W;
      if (miss_m > 1e-6) {
        across_W = miss_W / miss_m;
      } else if (w2 > 1e-12) {
        // Head on: the relative velocity turned clockwise sends each person
        // to its own right (the same whichever of the two is `first`).
        across_W = Eigen::Vector2d(w_W.y(), -w_W.x()) / std::sqrt(w2);
      } else {
        // Standing on the same spot: apart along the first one's heading.
        const double heading_rad = first.agent->heading_rad;
        across_W = Eigen::Vector2d(std::cos(heading_rad), std::sin(heading_rad));
      }
      const double share_m =
          0.5 * (config_.min_distance_m - miss_m) * step_s_ / std::max(tau_s, step_s_);
      first.push_W -= share_m * across_W;
      second.push_W += share_m * across_W;
    }
  }

  const double max_change_m = config_.max_sidestep_mps * step_s_;
  std::unordered_map<int, Eigen::Vector2d> offsets_W;
  for (Walker& w : walkers) {
    Eigen::Vector2d change_W = w.offset_W + w.push_W - w.last_offset_W;
    const double change_m = change_W.norm();
    if (change_m > max_change_m) change_W *= max_change_m / change_m;
    Eigen::Vector2d offset = w.last_offset_W + change_W;
    const double offset_m = offset.norm();
    // Under a micrometre the drift back is over: the person is on SUMO's path.
    if (offset_m < 1e-6) continue;
    if (offset_m > config_.max_offset_m) offset *= config_.max_offset_m / offset_m;
    w.agent->p_W += offset;
    offsets_W.emplace(w.agent->id, offset);
  }
  offsets_W_ = std::move(offsets_W);
}

}  // namespace footfall
