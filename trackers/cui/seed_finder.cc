#include "trackers/cui/seed_finder.h"

#include <algorithm>
#include <limits>

namespace footfall {

namespace {

Eigen::Vector2d Mid(const std::vector<FootCandidate>& feet, const StepCandidate& s) {
  return 0.5 * (feet[s.a].p_W + feet[s.b].p_W);
}

}  // namespace

SeedFinder::SeedFinder(const CuiLaserConfig& config) : config_(config) {}

void SeedFinder::Search(int frame, int step, const Eigen::Vector2d* newer_motion, Chain* partial,
                        Chain* best) const {
  const int newest = static_cast<int>(history_.size()) - 1;
  if (frame == 0) {
    const Frame& first = history_.front();
    const Frame& last = history_.back();
    const Eigen::Vector2d from = Mid(first.feet, first.steps[step]);
    const Eigen::Vector2d to = Mid(last.feet, last.steps[partial->steps.back()]);
    const double speed_mps = (to - from).norm() / (last.t_s - first.t_s);
    if (speed_mps >= config_.seed_min_speed_mps && speed_mps <= config_.seed_max_speed_mps &&
        partial->cost < best->cost) {
      *best = *partial;
      best->steps.insert(best->steps.begin(), step);  // steps are kept oldest first
    }
    return;
  }
  const Frame& newer = history_[frame];
  const Frame& older = history_[frame - 1];
  const StepCandidate& sn = newer.steps[step];
  const int newer_feet[2] = {sn.a, sn.b};
  const double max_change_m = config_.seed_max_motion_change_mps * (newer.t_s - older.t_s);
  for (int s = 0; s < static_cast<int>(older.steps.size()); ++s) {
    const StepCandidate& so = older.steps[s];
    if (older.taken[so.a] || older.taken[so.b]) continue;
    const int older_feet[2] = {so.a, so.b};
    // Two ways to pair the feet, and in each either pair may be the stance foot.
    for (int flip = 0; flip < 2; ++flip) {
      for (int stance = 0; stance < 2; ++stance) {
        const int swing = 1 - stance;
        const Eigen::Vector2d& stance_old = older.feet[older_feet[stance ^ flip]].p_W;
        const Eigen::Vector2d& stance_new = newer.feet[newer_feet[stance]].p_W;
        const double stance_m = (stance_new - stance_old).norm();
        if (stance_m >= config_.seed_overlap_m) continue;
        const Eigen::Vector2d motion =
            newer.feet[newer_feet[swing]].p_W - older.feet[older_feet[swing ^ flip]].p_W;
        double change_m = 0.0;
        if (newer_motion != nullptr) {
          change_m = (*newer_motion - motion).norm();
          if (change_m > max_change_m) continue;
        }
        const double added = stance_m + change_m;
        if (partial->cost + added >= best->cost) continue;  // cannot beat the best
        partial->cost += added;
        partial->steps.insert(partial->steps.begin(), step);
        if (frame == newest) partial->stance_in_newer.assign(1, stance);
        Search(frame - 1, s, &motion, partial, best);
        partial->steps.erase(partial->steps.begin());
        partial->cost -= added;
      }
    }
  }
}

std::vector<Seed> SeedFinder::AddFrame(double t_s, std::vector<FootCandidate> free_feet,
                                       const std::vector<Eigen::Vector2d>& live_mid_W) {
  Frame frame;
  frame.t_s = t_s;
  frame.steps = PairSteps(free_feet, config_.max_step_m);
  frame.taken.assign(free_feet.size(), 0);
  frame.feet = std::move(free_feet);
  history_.push_back(std::move(frame));
  while (static_cast<int>(history_.size()) > config_.seed_frames) history_.pop_front();
  std::vector<Seed> seeds;
  if (static_cast<int>(history_.size()) < config_.seed_frames) return seeds;

  const int newest = static_cast<int>(history_.size()) - 1;
  struct Found {
    Chain chain;
    Seed seed;
  };
  std::vector<Found> found;
  const Frame& last = history_.back();
  for (int s = 0; s < static_cast<int>(last.steps.size()); ++s) {
    Chain partial, best;
    best.cost = std::numeric_limits<double>::infinity();
    Search(newest, s, nullptr, &partial, &best);
    if (best.steps.empty()) continue;
    Seed seed;
    for (int f = 0; f <= newest; ++f) {
      seed.t_s.push_back(history_[f].t_s);
      seed.mid_W.push_back(Mid(history_[f].feet, history_[f].steps[best.steps[f]]));
    }
    const StepCandidate& sc = last.steps[s];
    seed.feet_W[0] = last.feet[sc.a].p_W;
    seed.feet_W[1] = last.feet[sc.b].p_W;
    seed.swing = 1 - best.stance_in_newer.front();
    // Rank by the chain's cost plus its mean step width: where another
    // person's foot also makes a smooth chain (people walking side by side),
    // a person's own two feet are usually the closer pair.
    double width_m = 0.0;
    for (int f = 0; f <= newest; ++f) {
      const StepCandidate& st = history_[f].steps[best.steps[f]];
      width_m += (history_[f].feet[st.a].p_W - history_[f].feet[st.b].p_W).norm();
    }
    seed.cost = best.cost + width_m / (newest + 1);
    found.push_back({std::move(best), std::move(seed)});
  }
  // Least cost first; ties by position, so the order never depends on luck.
  std::sort(found.begin(), found.end(), [](const Found& x, const Found& y) {
    if (x.seed.cost != y.seed.cost) return x.seed.cost < y.seed.cost;
    const Eigen::Vector2d& a = x.seed.mid_W.back();
    const Eigen::Vector2d& b = y.seed.mid_W.back();
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Eigen::Vector2d> occupied = live_mid_W;
  for (Found& f : found) {
    bool free = true;
    for (int i = 0; i <= newest && free; ++i) {
      const StepCandidate& sc = history_[i].steps[f.chain.steps[i]];
      free = !history_[i].taken[sc.a] && !history_[i].taken[sc.b];
    }
    for (const Eigen::Vector2d& p : occupied) {
      free = free && (p - f.seed.mid_W.back()).norm() >= config_.foot_gate_m;
    }
    if (!free) continue;
    for (int i = 0; i <= newest; ++i) {
      const StepCandidate& sc = history_[i].steps[f.chain.steps[i]];
      history_[i].taken[sc.a] = history_[i].taken[sc.b] = 1;
    }
    occupied.push_back(f.seed.mid_W.back());
    seeds.push_back(std::move(f.seed));
  }
  return seeds;
}

}  // namespace footfall
