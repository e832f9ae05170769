#include "sensors/stream/mount_trajectory.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "base/pose_config.h"
#include "sensors/io/mount_trajectory_csv.h"

namespace footfall {
namespace {

Eigen::Isometry3d At(double x_m, double y_m, double yaw_deg) {
  return PoseConfig{.position_m = {x_m, y_m, 1.8}, .yaw_deg = yaw_deg}.ToIsometry();
}

double YawDeg(const Eigen::Isometry3d& X) { return PoseConfig::FromIsometry(X).yaw_deg; }

// Position linear, yaw by slerp (the rotation about z at a quarter of the
// way turns a quarter of the angle), held before the first and after the last.
TEST(MountTrajectoryTest, InterpolatesBetweenWaypointsAndHoldsAtTheEnds) {
  const MountTrajectory m({{.t_s = 1.0, .X_WS = At(0, 0, 0)},
                           {.t_s = 3.0, .X_WS = At(20, 0, 0)},
                           {.t_s = 5.0, .X_WS = At(20, 10, 90)}});
  EXPECT_TRUE(m.PoseAt(2.0).translation().isApprox(Eigen::Vector3d(10, 0, 1.8), 1e-12));
  EXPECT_NEAR(YawDeg(m.PoseAt(2.0)), 0.0, 1e-12);
  const Eigen::Isometry3d q = m.PoseAt(3.5);
  EXPECT_TRUE(q.translation().isApprox(Eigen::Vector3d(20, 2.5, 1.8), 1e-12));
  EXPECT_NEAR(YawDeg(q), 22.5, 1e-9);
  EXPECT_TRUE(m.PoseAt(0.0).isApprox(At(0, 0, 0)));
  EXPECT_TRUE(m.PoseAt(9.0).isApprox(At(20, 10, 90)));
}

// 170 to -170 degrees is 20 degrees through 180, not 340 through 0.
TEST(MountTrajectoryTest, TurnsTheShortWay) {
  const MountTrajectory m(
      {{.t_s = 0.0, .X_WS = At(0, 0, 170)}, {.t_s = 1.0, .X_WS = At(0, 0, -170)}});
  EXPECT_NEAR(std::abs(YawDeg(m.PoseAt(0.5))), 180.0, 1e-9);
  EXPECT_NEAR(YawDeg(m.PoseAt(0.25)), 175.0, 1e-9);
}

TEST(MountTrajectoryCsvTest, WritesTheWaypointsAsInScenarioFiles) {
  const MountTrajectory m(
      {{.t_s = 0.0, .X_WS = At(1.5, -2, 0)}, {.t_s = 2.5, .X_WS = At(26.5, -2, 90)}});
  const auto file = std::filesystem::temp_directory_path() /
                    ("footfall_mount_" + std::to_string(::getpid()) + ".csv");
  WriteMountTrajectoryCsv(m, file);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  // The angles come back from the rotation matrix, within rounding (the
  // scan log's pose columns are computed the same way).
  const std::string expected_head =
      "t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg\n"
      "0,1.5,-2,1.8,0,-0,0\n"
      "2.5,26.5,-2,1.8,0,-0,";
  ASSERT_EQ(text.str().substr(0, expected_head.size()), expected_head);
  EXPECT_NEAR(std::stod(text.str().substr(expected_head.size())), 90.0, 1e-12);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace footfall
