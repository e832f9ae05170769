#pragma once

#include <Eigen/Geometry>

#include "base/archive.h"

namespace footfall {

/// A rigid pose in a scenario: X_WB, body B in world W. Rotation as yaw about z,
/// then pitch about the new y, then roll about the new x (z-y'-x'', the usual
/// vehicle convention), angles in degrees because people write them that way.
///
///   pose: {position_m: [2.0, -1.5, 0.16], yaw_deg: 90}
struct PoseConfig {
  Eigen::Vector3d position_m{0.0, 0.0, 0.0};
  double roll_deg{0.0};   ///< @pre in [-180, 180]
  double pitch_deg{0.0};  ///< @pre in [-90, 90]
  double yaw_deg{0.0};    ///< @pre in [-360, 360]

  /// X_WB as an isometry.
  Eigen::Isometry3d ToIsometry() const;
  /// The pose of a rigid X_WB (pitch in [-90, 90]; at +-90 degrees, gimbal
  /// lock, roll and yaw share the rotation and come out as atan2 gives them).
  static PoseConfig FromIsometry(const Eigen::Isometry3d& X_WB);

  void Serialize(Archive& a) {
    a.Visit("position_m", &position_m);
    a.Visit("roll_deg", &roll_deg, Between(-180, 180));
    a.Visit("pitch_deg", &pitch_deg, Between(-90, 90));
    a.Visit("yaw_deg", &yaw_deg, Between(-360, 360));
  }
};

}  // namespace footfall
