#include "app/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "base/input_error.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A camera entry with a tsai block: Willson's pose (camera from world, mm),
// here a camera 4 m up at the origin looking straight down (Rx = 180 deg
// turns OpenCV's z forward to world -z).
const char* const kTsaiEntry =
    "name: cam\ntype: camera\ntsai: {rx_rad: 3.141592653589793, tz_mm: 4000}\n";

TEST(ScenarioCameraTest, TsaiBlockGivesThePose) {
  const SensorSpec spec = ReadYamlText<SensorSpec>(kTsaiEntry);
  ASSERT_TRUE(spec.camera.tsai.has_value());
  const CameraCalibration c = MakeCameraCalibration(spec.camera, spec.pose.ToIsometry());
  EXPECT_NEAR((c.position_W() - Eigen::Vector3d(0, 0, 4)).norm(), 0.0, 1e-12);
  // The ground point below it is at the image centre.
  const auto uv = c.Project({0, 0, 0});
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), 319.5, 1e-9);
  EXPECT_NEAR(uv->y(), 239.5, 1e-9);
  // Written without a pose, and read back the same.
  const std::string written = WriteYaml(spec);
  EXPECT_THAT(written, ::testing::Not(HasSubstr("pose")));
  EXPECT_EQ(ReadYamlText<SensorSpec>(written).camera.tsai->tz_mm, 4000.0);
}

TEST(ScenarioCameraTest, TsaiBlockAndPoseAreRejectedTogether) {
  EXPECT_THAT([] { ReadYamlText<SensorSpec>(std::string(kTsaiEntry) + "pose: {yaw_deg: 90}\n"); },
              ThrowsMessage<InputError>(HasSubstr("remove the entry's pose")));
}

// A mapping vehicle's HDL-64E driving east, then turning north.
const char* const kMovingEntry =
    "name: roof\ntype: hdl64e\ntrajectory:\n"
    "  - {t_s: 0, position_m: [0, 0, 1.8]}\n"
    "  - {t_s: 2, position_m: [20, 0, 1.8]}\n"
    "  - {t_s: 4, position_m: [20, 20, 1.8], yaw_deg: 90}\n";

TEST(ScenarioSensorTest, TrajectoryGivesTheMountsPoseOverTime) {
  const SensorSpec spec = ReadYamlText<SensorSpec>(kMovingEntry);
  const MountTrajectory m = spec.Trajectory();
  ASSERT_EQ(m.waypoints().size(), 3u);
  EXPECT_TRUE(m.PoseAt(1.0).translation().isApprox(Eigen::Vector3d(10, 0, 1.8)));
  EXPECT_TRUE(
      m.PoseAt(4.0).isApprox(PoseConfig{.position_m = {20, 20, 1.8}, .yaw_deg = 90}.ToIsometry()));
  // Written without a pose, and read back the same.
  const std::string written = WriteYaml(spec);
  EXPECT_THAT(written, ::testing::Not(HasSubstr("pose")));
  EXPECT_EQ(ReadYamlText<SensorSpec>(written).trajectory.size(), 3u);
  // A static sensor is written without a trajectory, as before.
  EXPECT_THAT(WriteYaml(ReadYamlText<SensorSpec>("{name: s, type: lda}")),
              ::testing::Not(HasSubstr("trajectory")));
  EXPECT_TRUE(ReadYamlText<SensorSpec>("{name: s, type: lda}").Trajectory().empty());
}

TEST(ScenarioSensorTest, RejectsBadTrajectoriesByName) {
  EXPECT_THAT([] { ReadYamlText<SensorSpec>(std::string(kMovingEntry) + "pose: {yaw_deg: 9}\n"); },
              ThrowsMessage<InputError>(HasSubstr(
                  "<text>:4:3: trajectory: give either pose (a static mount) or trajectory")));
  EXPECT_THAT(
      [] {
        ReadYamlText<SensorSpec>(
            "name: s\ntype: lda\ntrajectory: [{t_s: 0, position_m: [0, 0, 0]}]\n");
      },
      ThrowsMessage<InputError>(HasSubstr(
          "<text>:3:13: trajectory: a trajectory has 1 waypoints; expected at least two")));
  EXPECT_THAT(
      [] {
        ReadYamlText<SensorSpec>(
            "name: s\ntype: lda\ntrajectory:\n  - {t_s: 1, position_m: [0, 0, 0]}\n"
            "  - {t_s: 1, position_m: [1, 0, 0]}\n");
      },
      ThrowsMessage<InputError>(HasSubstr(
          "waypoint 1 has t_s 1, not after waypoint 0's 1; expected strictly increasing times")));
  EXPECT_THAT(
      [] {
        ReadYamlText<SensorSpec>(
            "name: s\ntype: lda\ntrajectory:\n  - {position_m: [0, 0, 0]}\n"
            "  - {t_s: 1, position_m: [1, 0, 0]}\n");
      },
      ThrowsMessage<InputError>(
          HasSubstr("<text>:4:5: trajectory.0: a trajectory waypoint needs t_s")));
  EXPECT_THAT(
      [] {
        ReadYamlText<SensorSpec>(
            "name: c\ntype: camera\ntrajectory:\n  - {t_s: 0, position_m: [0, 0, 0]}\n"
            "  - {t_s: 1, position_m: [1, 0, 0]}\n");
      },
      ThrowsMessage<InputError>(HasSubstr("a camera is mounted static (pose)")));
}

}  // namespace
}  // namespace footfall
