#include "base/number_text.h"

#include <gtest/gtest.h>

namespace footfall {
namespace {

// Text that reads back exactly, and the shortest that does.
TEST(NumberTextTest, ShortestTextRoundTrips) {
  EXPECT_EQ(ShortestText(0.1), "0.1");
  EXPECT_EQ(ShortestText(60.0), "60");
  EXPECT_EQ(std::stod(ShortestText(1.0 / 3.0)), 1.0 / 3.0);
}

// Fixed decimals, rounded to nearest: a run at 0.29x real time reads 0.3, not 0.
TEST(NumberTextTest, FixedTextKeepsItsDecimals) {
  EXPECT_EQ(FixedText(0.29, 1), "0.3");
  EXPECT_EQ(FixedText(106.4, 0), "106");
  EXPECT_EQ(FixedText(0.5, 4), "0.5000");
  EXPECT_EQ(FixedText(-0.00001, 4), "-0.0000");
}

}  // namespace
}  // namespace footfall
