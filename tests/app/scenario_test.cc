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

}  // namespace
}  // namespace footfall
