#include "trackers/cui/foot_candidates.h"

#include <algorithm>

#include "base/check.h"

namespace footfall {

std::vector<FootCandidate> ClusterFeet(std::vector<Eigen::Vector2d> points_W, double radius_m,
                                       int min_points) {
  FOOTFALL_CHECK(radius_m > 0 && min_points >= 1);
  std::sort(points_W.begin(), points_W.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
              return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
            });
  // Enough rounds for a centre to settle on clusters of a foot's size; the
  // membership rarely changes after the second.
  constexpr int kMaxRounds = 5;
  const double r2 = radius_m * radius_m;
  std::vector<char> used(points_W.size(), 0);
  std::vector<std::size_t> members;
  std::vector<FootCandidate> feet;
  for (std::size_t seed = 0; seed < points_W.size(); ++seed) {
    if (used[seed]) continue;
    Eigen::Vector2d centre = points_W[seed];
    for (int round = 0; round < kMaxRounds; ++round) {
      std::vector<std::size_t> next;
      Eigen::Vector2d sum(0.0, 0.0);
      for (std::size_t i = seed; i < points_W.size(); ++i) {
        if (!used[i] && (points_W[i] - centre).squaredNorm() <= r2) {
          next.push_back(i);
          sum += points_W[i];
        }
      }
      // The seed point always belongs to its own cluster, so that every round
      // makes progress even when the centre drifts away from it.
      if (std::find(next.begin(), next.end(), seed) == next.end()) {
        next.push_back(seed);
        sum += points_W[seed];
      }
      const Eigen::Vector2d mean = sum / static_cast<double>(next.size());
      const bool settled = next == members;
      members = std::move(next);
      centre = mean;
      if (settled) break;
    }
    for (std::size_t i : members) used[i] = 1;
    if (static_cast<int>(members.size()) >= min_points) {
      feet.push_back({.p_W = centre, .num_points = static_cast<int>(members.size())});
    }
    members.clear();
  }
  return feet;
}

}  // namespace footfall
