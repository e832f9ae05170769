#include "sensors/sim/ray_coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "base/check.h"

namespace footfall {

namespace {
// Below this horizontal length a direction counts as vertical (0.006 degrees).
constexpr double kVerticalXy = 1e-4;

}  // namespace

double ApproxAtan2(double y, double x) {
  // Rajan, Wang, Inkol & Joyal (2006), "Efficient approximations for the
  // arctangent function", IEEE Signal Processing Magazine 23(3):108, on [0, 1],
  // extended by the octant symmetries.
  const auto atan01 = [](double r) {
    return std::numbers::pi / 4.0 * r - r * (r - 1.0) * (0.2447 + 0.0663 * r);
  };
  const double ax = std::abs(x), ay = std::abs(y);
  if (ax == 0.0 && ay == 0.0) return 0.0;
  double a = ax >= ay ? atan01(ay / ax) : std::numbers::pi / 2.0 - atan01(ax / ay);
  if (x < 0.0) a = std::numbers::pi - a;
  return y < 0.0 ? -a : a;
}

RayCoverage::RayCoverage(const Eigen::Vector2d& origin_W, double join_s)
    : origin_W_(origin_W), join_s_(join_s), bins_(kNumBins), slopes_(kNumBins) {
  FOOTFALL_CHECK(join_s >= 0.0);
}

int RayCoverage::BinOf(double azimuth_rad) const {
  const double turns = azimuth_rad / (2.0 * std::numbers::pi);
  const double fraction = turns - std::floor(turns);
  return std::min(kNumBins - 1, static_cast<int>(fraction * kNumBins));
}

void RayCoverage::Clear(const Eigen::Vector2d& origin_W) {
  origin_W_ = origin_W;
  spread2_m2_ = 0.0;
  for (std::vector<TimeInterval>& bin : bins_) bin.clear();
  std::fill(slopes_.begin(), slopes_.end(), Slopes{});
  vertical_.clear();
}

void RayCoverage::Merge(const RayCoverage& later) {
  FOOTFALL_CHECK(later.origin_W_ == origin_W_ && later.join_s_ == join_s_);
  spread2_m2_ = std::max(spread2_m2_, later.spread2_m2_);
  for (int b = 0; b < kNumBins; ++b) {
    for (const TimeInterval& i : later.bins_[b]) AddTo(bins_[b], i);
    Slopes& s = slopes_[b];
    const Slopes& o = later.slopes_[b];
    s.z_min = std::min(s.z_min, o.z_min);
    s.z_max = std::max(s.z_max, o.z_max);
    s.slope_min = std::min(s.slope_min, o.slope_min);
    s.slope_max = std::max(s.slope_max, o.slope_max);
  }
  for (const TimeInterval& i : later.vertical_) AddTo(vertical_, i);
}

// An interval of later rays joins the last one as its first ray would have
// (and then every other: they lie within join_s of each other).
void RayCoverage::AddTo(std::vector<TimeInterval>& intervals, const TimeInterval& later) const {
  AddTo(intervals, later.first);
  intervals.back().first = std::min(intervals.back().first, later.first);
  intervals.back().second = std::max(intervals.back().second, later.second);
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
  spread2_m2_ = std::max(spread2_m2_, (origin_W.head<2>() - origin_W_).squaredNorm());
  const double xy = direction_W.head<2>().norm();
  if (xy < kVerticalXy) {
    AddTo(vertical_, t_s);
    return;
  }
  const int bin = BinOf(ApproxAtan2(direction_W.y(), direction_W.x()));
  AddTo(bins_[bin], t_s);
  Slopes& s = slopes_[bin];
  const double slope = direction_W.z() / xy;
  s.z_min = std::min(s.z_min, origin_W.z());
  s.z_max = std::max(s.z_max, origin_W.z());
  s.slope_min = std::min(s.slope_min, slope);
  s.slope_max = std::max(s.slope_max, slope);
}

RayCoverage::BinRange RayCoverage::BinsOver(const Eigen::Vector2d& centre_W,
                                            double radius_m) const {
  const Eigen::Vector2d d = centre_W - origin_W_;
  const double reach_m = radius_m + std::sqrt(spread2_m2_);
  const double distance_m = d.norm();
  BinRange r;  // the sensor inside the disc: every direction
  r.far_m = distance_m + reach_m;
  if (distance_m > reach_m) {
    const double centre_rad = std::atan2(d.y(), d.x());
    const double half_rad = std::asin(reach_m / distance_m);
    const int first_bin = BinOf(centre_rad - half_rad);
    const int last_bin = BinOf(centre_rad + half_rad);
    // One bin more on each side holds the rays ApproxAtan2 put beside their bin.
    r.first = (first_bin + kNumBins - 1) % kNumBins;
    r.count = std::min(kNumBins, (last_bin - first_bin + kNumBins) % kNumBins + 3);
    r.near_m = distance_m - reach_m;
  }
  return r;
}

void RayCoverage::Intervals(const Eigen::Vector2d& centre_W, double radius_m,
                            std::vector<TimeInterval>* out) const {
  std::vector<TimeInterval> mine = vertical_;
  const BinRange r = BinsOver(centre_W, radius_m);
  for (int i = 0; i < r.count; ++i) {
    const std::vector<TimeInterval>& bin = bins_[(r.first + i) % kNumBins];
    mine.insert(mine.end(), bin.begin(), bin.end());
  }
  MergeIntervals(&mine, join_s_);
  out->insert(out->end(), mine.begin(), mine.end());
}

std::pair<double, double> RayCoverage::Heights(const Eigen::Vector2d& centre_W,
                                               double radius_m) const {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  if (!vertical_.empty()) return {-kInfinity, kInfinity};
  std::pair<double, double> heights{kInfinity, -kInfinity};
  const BinRange r = BinsOver(centre_W, radius_m);
  for (int i = 0; i < r.count; ++i) {
    const Slopes& s = slopes_[(r.first + i) % kNumBins];
    if (s.z_min > s.z_max) continue;  // no ray in the bin
    heights.first = std::min(heights.first,
                             s.z_min + std::min(s.slope_min * r.near_m, s.slope_min * r.far_m));
    heights.second = std::max(heights.second,
                              s.z_max + std::max(s.slope_max * r.near_m, s.slope_max * r.far_m));
  }
  return heights;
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
