#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

namespace footfall {

/// A closed time interval [first, second], seconds.
using TimeInterval = std::pair<double, double>;

/// When one sensor's rays look in which horizontal direction, so that the scene
/// poses a person or vehicle only for the times some ray can meet it.
///
/// A spinning sensor looks at any one direction for a moment of each turn: an
/// HDL-64E at 10 Hz sweeps a person 5 m away (about 1 m wide with swinging arms
/// and stride) in about 3.5 ms of its 100 ms, an LD-A in under 1 ms of 33 ms.
/// Posing every body at every motion-blur step of the whole window (the obvious
/// way) therefore costs some thirty times what the rays need.
///
/// The rays of a window are binned by the horizontal azimuth of their direction
/// (kNumBins equal bins; the azimuth from ApproxAtan2, so that queries take one
/// bin more on each side), each bin keeping the time intervals of its rays: a ray
/// within `join_s` of the bin's latest extends its last interval, a later one
/// opens a new interval (the sensor looking that way again one turn later). An
/// object whose horizontal extent lies within the disc (c, r) can be met by a
/// ray only if that ray's horizontal line passes within r of c; a ray
/// leaving from at most `spread` beside the sensor's reference point o then has
/// its azimuth within asin((r + spread) / |c - o|) of the direction from o to
/// c, so the times of the bins of that angular interval contain every ray that
/// can meet the object. Conservative by construction: the vertical and the
/// rays' reach are ignored, bins touched at all count whole. `spread` is the
/// farthest horizontal origin of the rays actually added, so the bound holds
/// for any origins, also those of a sensor on a moving mount: centred (Clear)
/// at the mount's position in the middle of the window, its spread is the
/// lasers' offsets plus half the distance travelled in the window.
class RayCoverage {
 public:
  /// 0.5 degree bins: finer than any object's angular width within 100 m.
  static constexpr int kNumBins = 720;

  /// @param origin_W the sensor's reference point (its horizontal position).
  /// @param join_s see above. @pre join_s >= 0.
  RayCoverage(const Eigen::Vector2d& origin_W, double join_s);

  /// Forgets every ray (keeping the memory, for the next window's) and takes
  /// `origin_W` as the reference point of the rays to come.
  void Clear(const Eigen::Vector2d& origin_W);
  /// Adds the rays of `later`, a coverage of the same sensor whose rays all
  /// came after this one's: the result is as if they had been added here.
  /// @pre the same origin and join_s.
  void Merge(const RayCoverage& later);

  /// Records a ray from `origin_W` in direction `direction_W` fired at `t_s`;
  /// rays should come in firing order (others only cost more intervals).
  void Add(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& direction_W, double t_s);

  /// Appends to `out` the time intervals, sorted and more than join_s apart, of
  /// the rays that may pass over the disc of `radius_m` around `centre_W`.
  void Intervals(const Eigen::Vector2d& centre_W, double radius_m,
                 std::vector<TimeInterval>* out) const;

  /// The heights [first, second] at which those rays may pass over that disc
  /// (an empty range, first > second, if none does): each bin keeps the
  /// extremes of its rays' origin heights and slopes (rise per horizontal
  /// metre), and a ray crosses the disc at horizontal distances from its origin
  /// within the disc's distance from the sensor, plus or minus radius and
  /// spread. What a horizontal LD-A can meet of a person is the ankles; an
  /// HDL-64E's fan reaches every height.
  std::pair<double, double> Heights(const Eigen::Vector2d& centre_W, double radius_m) const;

 private:
  // The bins whose rays may pass over the disc: bins_[(first + i) % kNumBins]
  // for i < count; and the horizontal distances at which they can.
  struct BinRange {
    int first{0};
    int count{kNumBins};
    double near_m{0.0};
    double far_m{0.0};
  };
  struct Slopes {
    double z_min{1e300};
    double z_max{-1e300};
    double slope_min{1e300};
    double slope_max{-1e300};
  };
  int BinOf(double azimuth_rad) const;
  BinRange BinsOver(const Eigen::Vector2d& centre_W, double radius_m) const;
  void AddTo(std::vector<TimeInterval>& intervals, double t_s) const;
  void AddTo(std::vector<TimeInterval>& intervals, const TimeInterval& later) const;

  Eigen::Vector2d origin_W_;
  double join_s_;
  // The squared horizontal distance from origin_W_ of the farthest ray origin
  // (squared: no root per ray; the root of the largest is the largest root).
  double spread2_m2_{0.0};
  std::vector<std::vector<TimeInterval>> bins_;
  std::vector<Slopes> slopes_;  // by bin
  // Rays with no horizontal direction (straight up or down) meet only what is
  // above or below the sensor: they count in every direction.
  std::vector<TimeInterval> vertical_;
};

/// atan2(y, x) within 0.0016 rad (0.09 degrees, under a bin), at a fraction of
/// its cost: RayCoverage bins every ray with it.
double ApproxAtan2(double y, double x);

/// Sorts `intervals` and merges those that overlap or lie less than `gap_s`
/// apart. @pre gap_s >= 0.
void MergeIntervals(std::vector<TimeInterval>* intervals, double gap_s);

}  // namespace footfall
