#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sensors/stream/laser_return.h"
#include "trackers/cui/cui_laser_config.h"

namespace footfall {

/// One scanner's background model and background subtraction (Cui et al. 2005,
/// Sec. III: "Moving objects are obtained by background subtraction").
///
/// The scanner stands still, so every beam sees the same static surface scan
/// after scan unless something moves through it. The model accumulates each
/// beam's range over the first `background_learning_s` of the scanner's scans
/// and takes the median (no return counting as infinitely far): people crossing
/// a beam occupy it in a minority of the scans and drop out of the median.
/// After that the model is fixed, and a return is moving when it lies more than
/// `background_margin_m` in front of its beam's background range.
///
/// Memory: the learning scans' ranges and points (beams x learning scans x 3
/// floats) until the background is fixed, then one range and point per beam.
class ScannerBackground {
 public:
  explicit ScannerBackground(const CuiLaserConfig& config);

  /// Learns from `scan` while the learning period lasts (and returns no
  /// points), then returns the world-frame ground-plane positions (x, y) of its
  /// moving returns, in beam order.
  /// @throws InputError when the scan's number of beams differs from the
  /// scanner's first scan (a model is per beam).
  std::vector<Eigen::Vector2d> Subtract(const LaserScan& scan);

  bool learned() const { return learned_; }
  /// Background range per beam (infinity: none); empty until learned().
  const std::vector<double>& background_range_m() const { return background_range_m_; }
  /// The background as points in the sensor frame on its scanning plane (x,
  /// y of each beam's median return), in beam order, for every beam with a
  /// background, also beyond max_range_m (far walls pin a scanner's yaw down
  /// best): what the scanners are placed by (RegisterScan). Empty until
  /// learned().
  std::vector<Eigen::Vector2d> BackgroundPoints_S() const;

 private:
  void Learn(const LaserScan& scan);
  void Fix();

  CuiLaserConfig config_;
  bool started_{false};
  bool learned_{false};
  double learning_end_s_{0.0};
  std::size_t num_beams_{0};
  std::vector<float> learning_ranges_m_;  ///< scan-major, beams per scan
  std::vector<Eigen::Vector2f> learning_points_S_;  ///< as learning_ranges_m_
  std::vector<double> background_range_m_;
  std::vector<Eigen::Vector2d> background_point_S_;  ///< by beam, where the range is finite
};

}  // namespace footfall
