#include "sensors/sim/ray_coverage.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "base/check.h"

namespace footfall {

namespace {
// Below this horizontal length a direction counts as vertical (0.006 degrees).
constexpr double kVerticalXy = 1e-4;
}  // namespace

RayCoverage::RayCoverage(const Eigen::Vector2d& origin_W, double join_s)
    : origin_W_(origin_W), join_s_(join_s), bins_(kNumBins) {
  FOOTFALL_CHECK(join_s >= 0.0);
}

int RayCoverage::BinOf(double azimuth_rad) const {
  const double turns = azimuth_rad / (2.0 * std::numbers::pi);
  const double fraction = turns - std::floor(turns);
  return std::min(kNumBins - 1, static_cast<int>(fraction * kNumBins));
}

void RayCoverage::AddTo(std::vector<TimeInterval>& intervals, double t_s) const {
  // Rays come in firing order, give or take the lasers of one column.
  if (!intervals.empty() && t_s >= intervals.back().first - join_s_ &&
      t_s <= intervals.back().second + join_s_) {
    intervals.back().first = std::min(intervals.back().first, t_s);
    intervals.back().second = std::max(intervals.back().second, t_s);
  } else {
    intervals.push_back({t_s, t_s});
  }
}

void RayCoverage::Add(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& direction_W,
                      double t_s) {
  spread_m_ = std::max(spread_m_, (origin_W.head<2>() - origin_W_).norm());
  if (std::hypot(direction_W.x(), direction_W.y()) < kVerticalXy) {
    AddTo(vertical_, t_s);
  } else {
    AddTo(bins_[BinOf(std::atan2(direction_W.y(), direction_W.x()))], t_s);
  }
}

void RayCoverage::Intervals(const Eigen::Vector2d& centre_W, double radius_m,
                            std::vector<TimeInterval>* out) const {
  std::vector<TimeInterval> mine = vertical_;
  const Eigen::Vector2d d = centre_W - origin_W_;
  const double reach_m = radius_m + spread_m_;
  const double distance_m = d.norm();
  int first_bin = 0, num_bins = kNumBins;  // the sensor inside the disc: every direction
  if (distance_m > reach_m) {
    const double centre_rad = std::atan2(d.y(), d.x());
    const double half_rad = std::asin(reach_m / distance_m);
    first_bin = BinOf(centre_rad - half_rad);
    const int last_bin = BinOf(centre_rad + half_rad);
    num_bins = (last_bin - first_bin + kNumBins) % kNumBins + 1;
  }
  for (int i = 0; i < num_bins; ++i) {
    const std::vector<TimeInterval>& bin = bins_[(first_bin + i) % kNumBins];
    mine.insert(mine.end(), bin.begin(), bin.end());
  }
  MergeIntervals(&mine, join_s_);
  out->insert(out->end(), mine.begin(), mine.end());
}

void MergeIntervals(std::vector<TimeInterval>* intervals, double gap_s) {
  FOOTFALL_CHECK(gap_s >= 0.0);
  std::vector<TimeInterval>& v = *intervals;
  std::sort(v.begin(), v.end());
  std::size_t n = 0;
  for (const TimeInterval& i : v) {
    if (n > 0 && i.first <= v[n - 1].second + gap_s) {
      v[n - 1].second = std::max(v[n - 1].second, i.second);
    } else {
      v[n++] = i;
    }
  }
  v.resize(n);
}

}  // namespace footfall
