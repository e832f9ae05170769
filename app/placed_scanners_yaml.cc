#include "app/placed_scanners_yaml.h"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

namespace footfall {

std::string PlacedScannersYaml(const std::vector<ScannerPlacement::Placed>& placed) {
  if (placed.empty()) return "";
  const auto pose = [](const Eigen::Isometry2d& X) {
    const double yaw_deg = YawRad(X) * 180.0 / std::numbers::pi;
    std::ostringstream s;
    s << std::setprecision(10) << "[" << X.translation().x() << ", " << X.translation().y()
      << ", " << yaw_deg << "]";
    return s.str();
  };
  std::ostringstream yaml;
  yaml << "placed_scanners:  # x_m, y_m, yaw_deg\n";
  for (const ScannerPlacement::Placed& p : placed) {
    yaml << "  - {sensor: " << p.name << ", id: " << p.sensor_id
         << ", given: " << pose(p.given_X_WS) << ", found: " << pose(p.X_WS);
    if (p.reference) {
      yaml << ", reference: true}\n";
      continue;
    }
    const ScanRegistration& r = p.registration;
    yaml << ", matched_fraction: " << r.matched_fraction << ", rms_m: " << r.rms_m
         << ", weakest_constraint: " << r.weakest_constraint << ", iterations: " << r.iterations
         << "}\n";
  }
  return yaml.str();
}

}  // namespace footfall
