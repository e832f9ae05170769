#include "trackers/sdat/sdat_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "base/input_error.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(SdatConfigTest, DefaultsAreValidAndRoundTrip) {
  const SdatConfig defaults;
  const std::string yaml = Archive::ForWriting().WriteRoot(defaults);
  const SdatConfig read = ReadYamlText<SdatConfig>(yaml);
  EXPECT_EQ(Archive::ForWriting().WriteRoot(read), yaml);
  EXPECT_NEAR(defaults.nearest_point.window_begin_s(), 2.0 / 3.0, 1e-12);  // sz / sp
  EXPECT_NEAR(defaults.nearest_point.window_end_s(), 2.0 / 3.0 + 0.5, 1e-12);
}

TEST(SdatConfigTest, RejectsBadValuesByName) {
  EXPECT_THAT([] { ReadYamlText<SdatConfig>("r_in_m: 0.7\nr_out_m: 0.6\n"); },
              ThrowsMessage<InputError>(HasSubstr("r_out_m must exceed r_in_m")));
  EXPECT_THAT([] { ReadYamlText<SdatConfig>("detector: magic\n"); },
              ThrowsMessage<InputError>(HasSubstr("detector")));
  EXPECT_THAT([] { ReadYamlText<SdatConfig>("nearest_point: {min_gap_s: 0}\n"); },
              ThrowsMessage<InputError>(HasSubstr("min_gap_s")));
  EXPECT_THAT([] { ReadYamlText<SdatConfig>("endpoint_merge: mean\n"); },
              ThrowsMessage<InputError>(HasSubstr("endpoint_merge")));
  EXPECT_THAT([] { ReadYamlText<SdatConfig>("window_s: 0.01\n"); },
              ThrowsMessage<InputError>(HasSubstr("window_s")));
  EXPECT_THAT([] { ReadYamlText<SdatConfig>("num_threads: -1\n"); },
              ThrowsMessage<InputError>(HasSubstr("num_threads")));
  EXPECT_THAT([] { ReadYamlText<SdatConfig>("gap_data_bin_s: 0\n"); },
              ThrowsMessage<InputError>(HasSubstr("gap_data_bin_s")));
  EXPECT_THAT([] { ReadYamlText<SdatConfig>("gap_data_bin_s: 1\n"); },
              ThrowsMessage<InputError>(HasSubstr("gap_data_bin_s must not exceed window_s")));
  EXPECT_THAT([] { ReadYamlText<SdatConfig>("lambda_trak_per_s: 1\n"); },
              ThrowsMessage<InputError>(HasSubstr("lambda_trak_per_s")));
}

}  // namespace
}  // namespace footfall
