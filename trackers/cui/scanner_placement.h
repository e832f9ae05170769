#pragma once

#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sensors/stream/laser_return.h"
#include "trackers/cui/background_model.h"
#include "trackers/cui/cui_laser_config.h"
#include "trackers/cui/scan_registration.h"

namespace footfall {

/// Where each scanner of the laser subsystem stands, when register_scanners
/// asks for the poses to be found by matching the scanners' backgrounds (Cui
/// et al. 2005, Sec. III): the first scanner in the data keeps the pose its
/// scans carry; each other one, once its own background and the first one's
/// are learned, is registered against the backgrounds of all scanners placed
/// before it, searching around its scans' pose (SearchScanPose within
/// registration_search_offset_m and registration_search_yaw_deg). Its moving
/// points then move by the correction from the given pose to the found one.
///
/// Scanners are placed in order of their first scan, so the result does not
/// depend on sensor ids. A scanner whose background is learned before the
/// first one's waits (its moving points are dropped meanwhile, at most a scan
/// or two when the scanners start together).
class ScannerPlacement {
 public:
  explicit ScannerPlacement(const CuiLaserConfig& config);

  /// Called after `backgrounds` has taken `scan`: the correction (world from
  /// world, on the ground plane) for the scan's moving points, or nothing
  /// while the scanner is not placed yet.
  /// @throws InputError when a scanner's pose changes from scan to scan (the
  /// matching needs scanners that stand still) or its registration fails (too
  /// little overlap, the pose left free, no convergence), naming the scanner.
  std::optional<Eigen::Isometry2d> Correction(
      const LaserScan& scan, const std::map<int, ScannerBackground>& backgrounds);

  /// One placed scanner, in the order placed.
  struct Placed {
    int sensor_id{0};
    std::string name;
    bool reference{false};  ///< The first scanner: its given pose kept.
    Eigen::Isometry2d given_X_WS{Eigen::Isometry2d::Identity()};
    Eigen::Isometry2d X_WS{Eigen::Isometry2d::Identity()};
    ScanRegistration registration;  ///< Not for the reference.
  };
  const std::vector<Placed>& placed() const { return placed_; }

 private:
  struct Scanner {
    int sensor_id{0};
    std::string name;
    Eigen::Isometry3d X_WS{Eigen::Isometry3d::Identity()};  ///< Its scans' pose.
    std::optional<Eigen::Isometry2d> correction;             ///< Once placed.
  };
  void PlaceReady(const std::map<int, ScannerBackground>& backgrounds);
  // `background_S`: the scanner's background points (ScannerBackground).
  Placed Register(const Scanner& scanner, std::span<const Eigen::Vector2d> background_S) const;

  CuiLaserConfig config_;
  std::vector<Scanner> scanners_;  ///< In order of first scan; [0] is the reference.
  std::vector<Placed> placed_;
  SurfacePoints surface_W_;  ///< The placed scanners' backgrounds.
};

}  // namespace footfall
