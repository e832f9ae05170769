#include "base/pose_config.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace footfall {

Eigen::Isometry3d PoseConfig::ToIsometry() const {
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(position_m);
  X.rotate(Eigen::AngleAxisd(yaw_deg * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(pitch_deg * kRadPerDeg, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(roll_deg * kRadPerDeg, Eigen::Vector3d::UnitX()));
  return X;
}

PoseConfig PoseConfig::FromIsometry(const Eigen::Isometry3d& X_WB) {
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  const Eigen::Matrix3d R = X_WB.linear();
  return {.position_m = X_WB.translation(),
          .roll_deg = std::atan2(R(2, 1), R(2, 2)) * kDegPerRad,
          .pitch_deg = std::asin(std::clamp(-R(2, 0), -1.0, 1.0)) * kDegPerRad,
          .yaw_deg = std::atan2(R(1, 0), R(0, 0)) * kDegPerRad};
}

}  // namespace footfall
