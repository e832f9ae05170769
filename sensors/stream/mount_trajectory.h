#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace footfall {

/// One waypoint of a moving mount: the sensor's pose X_WS at time t_s.
struct TimedPose {
  double t_s{0.0};
  Eigen::Isometry3d X_WS{Eigen::Isometry3d::Identity()};
};

/// The pose of a sensor mounted on a moving vehicle, world from sensor, as a
/// function of time: timed waypoints, the position interpolated linearly and
/// the orientation by spherical linear interpolation (slerp, the shortest
/// rotation between two waypoints, so a yaw from 170 to -170 degrees turns 20
/// degrees through 180), held at the first waypoint before it and at the last
/// after it (a vehicle that waits, then parks). Both the simulator (each firing
/// cast from the pose at its own time) and a reader of a capture (each point
/// placed in the world with it) use this one interpolation.
///
/// An empty trajectory (default) is no trajectory: a static mount, whose pose
/// is given elsewhere (LaserSensor::X_WS).
class MountTrajectory {
 public:
  MountTrajectory() = default;
  /// @pre at least two waypoints, t_s finite and strictly increasing, each
  /// X_WS a rigid transform.
  explicit MountTrajectory(std::vector<TimedPose> waypoints);

  bool empty() const { return waypoints_.empty(); }
  const std::vector<TimedPose>& waypoints() const { return waypoints_; }

  /// X_WS(t_s). @pre !empty()
  Eigen::Isometry3d PoseAt(double t_s) const;

 private:
  std::vector<TimedPose> waypoints_;
  std::vector<Eigen::Quaterniond> rotations_;  // of waypoints_, for the slerp
};

}  // namespace footfall
