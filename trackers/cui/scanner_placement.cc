#include "trackers/cui/scanner_placement.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "base/input_error.h"

namespace footfall {

namespace {

// A registration must pin the pose down at least this well in its weakest
// direction (ScanRegistration::weakest_constraint): one straight wall gives
// 0, the tests' hall about 0.17.
constexpr double kMinConstraint = 0.01;
// Two poses of a scanner that stands still agree to rounding.
constexpr double kSamePoseTolerance = 1e-9;

// The pose on the ground plane of a scanner that scans horizontally.
Eigen::Isometry2d Ground(const Eigen::Isometry3d& X_WS) {
  const Eigen::Matrix3d& r = X_WS.linear();
  return Eigen::Translation2d(X_WS.translation().head<2>()) *
         Eigen::Rotation2Dd(std::atan2(r(1, 0), r(0, 0)));
}

// "(x, y) m, yaw deg" to the centimetre and tenth of a degree.
std::string PoseText(const Eigen::Isometry2d& X) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << "(" << X.translation().x() << ", "
    << X.translation().y() << ") m, yaw " << std::setprecision(1)
    << YawRad(X) * 180.0 / std::numbers::pi << " deg";
  return s.str();
}

std::string Percent(double share) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 100.0 * share << " %";
  return s.str();
}

}  // namespace

ScannerPlacement::ScannerPlacement(const CuiLaserConfig& config) : config_(config) {}

std::optional<Eigen::Isometry2d> ScannerPlacement::Correction(
    const LaserScan& scan, const std::map<int, ScannerBackground>& backgrounds) {
  auto it = std::find_if(scanners_.begin(), scanners_.end(),
                         [&](const Scanner& s) { return s.sensor_id == scan.sensor_id; });
  if (it == scanners_.end()) {
    scanners_.push_back({.sensor_id = scan.sensor_id,
                         .name = scan.sensor_name,
                         .X_WS = scan.X_WS,
                         .correction = std::nullopt});
    it = std::prev(scanners_.end());
  }
  if ((scan.X_WS.matrix() - it->X_WS.matrix()).cwiseAbs().maxCoeff() > kSamePoseTolerance) {
    throw InputError("register_scanners: scanner '" + scan.sensor_name + "' (id " +
                     std::to_string(scan.sensor_id) + "), scan " + std::to_string(scan.index) +
                     ": its pose differs from its first scan's; placing scanners by their "
                     "backgrounds needs scanners that stand still");
  }
  if (!it->correction) PlaceReady(backgrounds);
  return it->correction;
}

void ScannerPlacement::PlaceReady(const std::map<int, ScannerBackground>& backgrounds) {
  for (Scanner& s : scanners_) {
    if (s.correction) continue;
    const ScannerBackground& background = backgrounds.at(s.sensor_id);
    if (!background.learned()) {
      if (&s == &scanners_.front()) return;  // nobody is placed before the reference
      continue;
    }
    std::vector<Eigen::Vector2d> points = background.BackgroundPoints_S();
    Placed placed = Register(s, points);
    s.correction = placed.X_WS * placed.given_X_WS.inverse();
    for (Eigen::Vector2d& p : points) p = placed.X_WS * p;  // now in the world frame
    surface_W_.AddScan(points, ScanRegistrationOptions{}.normal_radius_m);
    placed_.push_back(std::move(placed));
  }
}

ScannerPlacement::Placed ScannerPlacement::Register(
    const Scanner& scanner, std::span<const Eigen::Vector2d> background_S) const {
  Placed placed{.sensor_id = scanner.sensor_id,
                .name = scanner.name,
                .reference = &scanner == &scanners_.front(),
                .given_X_WS = Ground(scanner.X_WS),
                .X_WS = Ground(scanner.X_WS),
                .registration = {}};
  if (placed.reference) return placed;
  ScanRegistrationOptions options;
  options.max_distance_m = config_.registration_max_distance_m;
  options.final_distance_m = config_.registration_final_distance_m;
  const PoseSearch search{.max_offset_m = config_.registration_search_offset_m,
                          .max_yaw_deg = config_.registration_search_yaw_deg};
  const ScanRegistration& r = placed.registration =
      SearchScanPose(surface_W_, background_S, placed.given_X_WS, search, options);
  const std::string what = "register_scanners: scanner '" + scanner.name + "' (id " +
                           std::to_string(scanner.sensor_id) + "), given at " +
                           PoseText(placed.given_X_WS) + ", best match at " + PoseText(r.X_WS) +
                           ": ";
  if (r.matched_fraction < config_.registration_min_overlap) {
    throw InputError(what + "its background matches the other scanners' on " +
                     Percent(r.matched_fraction) + " of its points; expected at least " +
                     "registration_min_overlap " + Percent(config_.registration_min_overlap) +
                     " (do the scanners see common walls? is its pose off by more than " +
                     "registration_search_offset_m and registration_search_yaw_deg?)");
  }
  if (r.weakest_constraint < kMinConstraint) {
    throw InputError(what + "the surfaces it shares with the other scanners leave its pose free " +
                     "(weakest constraint " + std::to_string(r.weakest_constraint) +
                     ", expected at least " + std::to_string(kMinConstraint) +
                     "): one straight wall does not fix a pose along it");
  }
  if (!r.converged) {
    throw InputError(what + "the matching did not settle in " + std::to_string(r.iterations) +
                     " iterations");
  }
  placed.X_WS = r.X_WS;
  return placed;
}

}  // namespace footfall
