#include "trackers/cui/cui_fusion_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "base/input_error.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(CuiFusionConfigTest, DefaultsAreThePapersAndTheirYamlReadsBack) {
  const CuiFusionConfig defaults;
  const CuiFusionConfig back = ReadYamlText<CuiFusionConfig>(WriteYaml(defaults));
  EXPECT_EQ(WriteYaml(back), WriteYaml(defaults));
  EXPECT_EQ(defaults.body_height_m, 1.70);         // paper
  EXPECT_EQ(defaults.body_width_m, 0.50);          // paper
  EXPECT_EQ(defaults.matching_lambda, 10.0);       // paper
  EXPECT_EQ(defaults.prediction_confidence, 0.8);  // paper
  EXPECT_EQ(defaults.laser_confidence, 0.8);       // paper
  EXPECT_EQ(defaults.accept_confidence, 0.7);      // paper
  EXPECT_EQ(defaults.inactive_timeout_s, 1.5);     // paper
  EXPECT_EQ(defaults.colour_bits, 4);              // paper: 4-bit quantization
}

TEST(CuiFusionConfigTest, RejectsBadValuesByName) {
  EXPECT_THAT([] { ReadYamlText<CuiFusionConfig>("laser_confidence: 1\n", "cui.yaml"); },
              ThrowsMessage<InputError>(HasSubstr("laser_confidence must lie strictly between")));
  EXPECT_THAT([] { ReadYamlText<CuiFusionConfig>("accept_confidence: 0\n"); },
              ThrowsMessage<InputError>(HasSubstr("accept_confidence")));
  EXPECT_THAT([] { ReadYamlText<CuiFusionConfig>("matching_lambda: 0\n"); },
              ThrowsMessage<InputError>(HasSubstr("matching_lambda")));
  EXPECT_THAT([] { ReadYamlText<CuiFusionConfig>("mean_shift_max_iterations: 0\n"); },
              ThrowsMessage<InputError>(HasSubstr("mean_shift_max_iterations")));
  EXPECT_THAT([] { ReadYamlText<CuiFusionConfig>("colour_bits: 5\n"); },
              ThrowsMessage<InputError>(HasSubstr("colour_bits")));
  EXPECT_THAT([] { ReadYamlText<CuiFusionConfig>("colour_bits: 0\n"); },
              ThrowsMessage<InputError>(HasSubstr("colour_bits")));
  EXPECT_THAT([] { ReadYamlText<CuiFusionConfig>("vision_max_offset_m: 0\n"); },
              ThrowsMessage<InputError>(HasSubstr("vision_max_offset_m")));
  EXPECT_THAT([] { ReadYamlText<CuiFusionConfig>("laser_conflict_neighbour_m: -0.1\n"); },
              ThrowsMessage<InputError>(HasSubstr("laser_conflict_neighbour_m")));
  EXPECT_THAT([] { ReadYamlText<CuiFusionConfig>("relink_min_score: 1\n"); },
              ThrowsMessage<InputError>(HasSubstr("relink_min_score must lie strictly between")));
  EXPECT_THAT([] { ReadYamlText<CuiFusionConfig>("relink_memory_s: -1\n"); },
              ThrowsMessage<InputError>(HasSubstr("relink_memory_s")));
  EXPECT_THAT([] { ReadYamlText<CuiFusionConfig>("relink_speed_mps: -0.5\n"); },
              ThrowsMessage<InputError>(HasSubstr("relink_speed_mps")));
  EXPECT_THAT([] { ReadYamlText<CuiFusionConfig>("lambda: 10\n"); },
              ThrowsMessage<InputError>(HasSubstr("lambda")));
}

}  // namespace
}  // namespace footfall
