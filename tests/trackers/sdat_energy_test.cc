#include "trackers/sdat/energy.h"

#include <gtest/gtest.h>

namespace footfall {
namespace {

// Eq. 5 at the defaults r_in = 0.1, r_out = 0.35, E_m = 1.
TEST(SdatEnergyTest, TruncatedDataTermOfEquationFive) {
  const SdatEnergy e{SdatConfig{}};
  EXPECT_DOUBLE_EQ(e.PointEnergy(0.0), 0.0);
  EXPECT_DOUBLE_EQ(e.PointEnergy(0.1), 0.0);
  EXPECT_NEAR(e.PointEnergy(0.225), 0.25, 1e-12);  // ((0.225 - 0.1) / 0.25)^2
  EXPECT_NEAR(e.PointEnergy(0.35), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.PointEnergy(5.0), 1.0);
}

// Eq. 6 terms: a point on the segment adds -E_m, one beyond r_out nothing;
// lambda_rigid ||(b - a) - (c - b)||.
TEST(SdatEnergyTest, DataAndSmoothnessTerms) {
  const SdatEnergy e{SdatConfig{}};
  const std::vector<SpaceTimePoint> points = {{{0.5, 0.0}, 0.25}, {{0.5, 2.0}, 0.25}};
  EXPECT_DOUBLE_EQ(e.DataTerm(points, {0, 0}, {1, 0}, 0.0, 0.5), -1.0);
  EXPECT_DOUBLE_EQ(e.SmoothnessTerm({0, 0}, {1, 0}, {2, 0}), 0.0);
  EXPECT_NEAR(e.SmoothnessTerm({0, 0}, {1, 0}, {2, 0.2}), 150.0 * 0.2, 1e-9);
  EXPECT_DOUBLE_EQ(e.DensityTerm(0.5), 30.0);
  EXPECT_TRUE(e.SpeedAllowed({0, 0}, {1.5, 0}, 0.5));
  EXPECT_FALSE(e.SpeedAllowed({0, 0}, {1.6, 0}, 0.5));
}

}  // namespace
}  // namespace footfall
