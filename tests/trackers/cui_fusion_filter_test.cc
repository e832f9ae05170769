#include "trackers/cui/fusion_filter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace footfall {
namespace {

// Start: p = (0, 0), v = (0.1, 0) per step, covariance delta I_4 with
// delta = -ln 0.8. After one prediction (Phi = [I I; 0 I], process noise
// delta I_4) the prior is p = (0.1, 0), v = (0.1, 0) with covariance
// delta [3I I; I 2I]. Every expected number below follows from that by hand
// and does not depend on delta: the paper's noises act by their ratios.
constexpr double kTol = 1e-9;  // a handful of floating-point operations

TEST(CuiFusionFilterTest, PredictionIsConstantVelocity) {
  FusionFilter f({0, 0}, {0.1, 0}, CuiFusionConfig{});
  f.Predict();
  EXPECT_NEAR(f.position_W().x(), 0.1, kTol);
  const double delta = -std::log(0.8);
  EXPECT_NEAR(f.covariance()(0, 0), 3 * delta, kTol);
  EXPECT_NEAR(f.covariance()(0, 2), delta, kTol);
  EXPECT_NEAR(f.covariance()(2, 2), 2 * delta, kTol);
}

TEST(CuiFusionFilterTest, LaserAloneCorrectsWithTheGainOfItsNoiseRatio) {
  // Laser noise delta_L = delta: innovation variance 4 delta, gains 3/4 on p
  // and 1/4 on v. z = (0.4, 0): p = 0.1 + 0.75 * 0.3, v = 0.1 + 0.25 * 0.3.
  FusionFilter f({0, 0}, {0.1, 0}, CuiFusionConfig{});
  f.Predict();
  const FusionConfidence c = f.Correct(Eigen::Vector2d(0.4, 0), std::nullopt, 0.0);
  EXPECT_NEAR(f.position_W().x(), 0.325, kTol);
  EXPECT_NEAR(f.velocity_per_step().x(), 0.175, kTol);
  // P_L = exp(-0.075^2 / (2 * 0.3^2)); no vision: P* = P_L.
  EXPECT_NEAR(c.laser, std::exp(-0.075 * 0.075 / 0.18), kTol);
  EXPECT_EQ(c.vision, 0.0);
  EXPECT_NEAR(c.overall, c.laser, kTol);
}

TEST(CuiFusionFilterTest, LaserAndVisionFuseByTheirConfidences) {
  // Vision with P_M = 0.8 has the laser's noise: the two observations act as
  // their mean (0.25, 0.15) with noise delta / 2, gain 3 / 3.5 on p and
  // 1 / 3.5 on v. Then P_L = exp(-|z_L - p|^2 / 0.18) = 0.774837 and
  // P* = P_L + 0.8 - 0.8 P_L = 0.954967.
  FusionFilter f({0, 0}, {0.1, 0}, CuiFusionConfig{});
  f.Predict();
  const FusionConfidence c = f.Correct(Eigen::Vector2d(0.4, 0), Eigen::Vector2d(0.1, 0.3), 0.8);
  EXPECT_NEAR(f.position_W().x(), 0.1 + 0.15 * 3 / 3.5, kTol);
  EXPECT_NEAR(f.position_W().y(), 0.15 * 3 / 3.5, kTol);
  EXPECT_NEAR(f.velocity_per_step().x(), 0.1 + 0.15 / 3.5, kTol);
  EXPECT_NEAR(f.velocity_per_step().y(), 0.15 / 3.5, kTol);
  EXPECT_NEAR(c.laser, 0.7748374289, 1e-9);
  EXPECT_NEAR(c.vision, 0.8, kTol);
  EXPECT_NEAR(c.overall, 0.9549674858, 1e-9);
}

TEST(CuiFusionFilterTest, AConfidentVisionResultWeighsMoreThanTheLaser) {
  // P_M = 0.95 gives delta_V = 0.0513 against the laser's 0.2231: the fused
  // position lies nearer the vision result.
  FusionFilter f({0, 0}, {0, 0}, CuiFusionConfig{});
  f.Predict();
  f.Correct(Eigen::Vector2d(1.0, 0), Eigen::Vector2d(0.0, 0), 0.95);
  EXPECT_LT(f.position_W().x(), 0.3);
  EXPECT_GT(f.position_W().x(), 0.0);
}

// A vision noise shape S = diag(1, 16) (CuiFusionConfig::vision_noise_from_image:
// four times the noise's spread along y): vision alone, P_M = 0.8 so that
// delta_V = delta. Along x the gain on p is 3 / 4 as with I; along y the
// innovation variance is 3 delta + 16 delta, the gain 3 / 19.
TEST(CuiFusionFilterTest, AShapedVisionNoiseWeighsEachDirectionByItsOwn) {
  FusionFilter f({0, 0}, {0, 0}, CuiFusionConfig{});
  f.Predict();
  Eigen::Matrix2d shape;
  shape << 1, 0, 0, 16;
  f.Correct(std::nullopt, Eigen::Vector2d(0.4, 0.4), 0.8, shape);
  EXPECT_NEAR(f.position_W().x(), 0.4 * 3 / 4, kTol);
  EXPECT_NEAR(f.position_W().y(), 0.4 * 3 / 19, kTol);
}

TEST(CuiFusionFilterTest, CorrectAgainStartsFromThePrediction) {
  FusionFilter a({0, 0}, {0.1, 0}, CuiFusionConfig{});
  FusionFilter b({0, 0}, {0.1, 0}, CuiFusionConfig{});
  a.Predict();
  b.Predict();
  a.Correct(Eigen::Vector2d(3.0, 0), Eigen::Vector2d(0.1, 0.3), 0.8);
  a.Correct(std::nullopt, Eigen::Vector2d(0.1, 0.3), 0.8);
  b.Correct(std::nullopt, Eigen::Vector2d(0.1, 0.3), 0.8);
  EXPECT_NEAR((a.position_W() - b.position_W()).norm(), 0.0, kTol);
  EXPECT_NEAR((a.covariance() - b.covariance()).norm(), 0.0, kTol);
  // Nothing observed: the estimate is the prediction.
  a.Correct(std::nullopt, std::nullopt, 0.0);
  EXPECT_NEAR(a.position_W().x(), 0.1, kTol);
}

}  // namespace
}  // namespace footfall
