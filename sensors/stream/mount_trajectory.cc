#include "sensors/stream/mount_trajectory.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "base/check.h"

namespace footfall {

MountTrajectory::MountTrajectory(std::vector<TimedPose> waypoints)
    : waypoints_(std::move(waypoints)) {
  FOOTFALL_CHECK(waypoints_.size() >= 2);
  for (std::size_t i = 0; i < waypoints_.size(); ++i) {
    FOOTFALL_CHECK(std::isfinite(waypoints_[i].t_s));
    FOOTFALL_CHECK(i == 0 || waypoints_[i].t_s > waypoints_[i - 1].t_s);
    rotations_.emplace_back(waypoints_[i].X_WS.linear());
  }
}

Eigen::Isometry3d MountTrajectory::PoseAt(double t_s) const {
  FOOTFALL_CHECK(!empty());
  if (t_s <= waypoints_.front().t_s) return waypoints_.front().X_WS;
  if (t_s >= waypoints_.back().t_s) return waypoints_.back().X_WS;
  const auto after = std::upper_bound(waypoints_.begin(), waypoints_.end(), t_s,
                                      [](double t, const TimedPose& w) { return t < w.t_s; });
  const auto i = static_cast<std::size_t>(after - waypoints_.begin());
  const TimedPose& a = waypoints_[i - 1];
  const TimedPose& b = waypoints_[i];
  const double s = (t_s - a.t_s) / (b.t_s - a.t_s);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = (1.0 - s) * a.X_WS.translation() + s * b.X_WS.translation();
  // A segment that only translates (the common case) needs no slerp.
  X.linear() = rotations_[i - 1].coeffs() == rotations_[i].coeffs()
                   ? a.X_WS.linear()
                   : rotations_[i - 1].slerp(s, rotations_[i]).toRotationMatrix();
  return X;
}

}  // namespace footfall
