#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "trackers/cui/step_candidates.h"

namespace footfall {
namespace {

using ::testing::ElementsAre;

TEST(PairStepsTest, PairsEveryTwoFeetCloserThanAStep) {
  // Feet at x = 0, 0.3, 0.75, 2: 0-1 (0.3) and 1-2 (0.45) pair, 0-2 (0.75) does
  // not; foot 1 is in two step candidates, as the paper allows; foot 3 is alone.
  std::vector<FootCandidate> feet(4);
  feet[0].p_W = {0.0, 0.0};
  feet[1].p_W = {0.3, 0.0};
  feet[2].p_W = {0.75, 0.0};
  feet[3].p_W = {2.0, 0.0};
  EXPECT_THAT(PairSteps(feet, 0.5), ElementsAre(StepCandidate{0, 1}, StepCandidate{1, 2}));
  EXPECT_TRUE(PairSteps(feet, 0.3).empty());  // strictly closer than the step
}

}  // namespace
}  // namespace footfall
