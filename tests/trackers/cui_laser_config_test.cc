#include "trackers/cui/cui_laser_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "base/input_error.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(CuiLaserConfigTest, DefaultsAreValidAndTheirYamlReadsBack) {
  const CuiLaserConfig defaults;
  const CuiLaserConfig back = ReadYamlText<CuiLaserConfig>(WriteYaml(defaults));
  EXPECT_EQ(WriteYaml(back), WriteYaml(defaults));
  EXPECT_EQ(defaults.foot_radius_m, 0.15);  // paper
  EXPECT_EQ(defaults.max_step_m, 0.5);      // paper
  EXPECT_GT(defaults.seed_frames, 3);       // paper: N > 3
  EXPECT_FALSE(defaults.register_scanners);  // a simulation's poses are exact
}

TEST(CuiLaserConfigTest, RejectsBadValuesByName) {
  EXPECT_THAT([] { ReadYamlText<CuiLaserConfig>("seed_frames: 3\n", "cui.yaml"); },
              ThrowsMessage<InputError>(HasSubstr("seed_frames")));
  EXPECT_THAT([] { ReadYamlText<CuiLaserConfig>("foot_radius_m: 0\n", "cui.yaml"); },
              ThrowsMessage<InputError>(HasSubstr("foot_radius_m")));
  EXPECT_THAT(
      [] { ReadYamlText<CuiLaserConfig>("seed_min_speed_mps: 4\nseed_max_speed_mps: 3\n"); },
      ThrowsMessage<InputError>(HasSubstr("seed_max_speed_mps must exceed")));
  EXPECT_THAT(
      [] {
        ReadYamlText<CuiLaserConfig>(
            "registration_max_distance_m: 0.1\nregistration_final_distance_m: 0.2\n", "cui.yaml");
      },
      ThrowsMessage<InputError>(HasSubstr(
          "registration_max_distance_m must exceed registration_final_distance_m; got "
          "registration_max_distance_m 0.1, registration_final_distance_m 0.2")));
  EXPECT_THAT([] { ReadYamlText<CuiLaserConfig>("registration_min_overlap: 0\n"); },
              ThrowsMessage<InputError>(HasSubstr("registration_min_overlap")));
  EXPECT_THAT([] { ReadYamlText<CuiLaserConfig>("foot_radius: 0.1\n"); },
              ThrowsMessage<InputError>(HasSubstr("foot_radius")));
}

}  // namespace
}  // namespace footfall
