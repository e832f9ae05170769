#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "base/input_error.h"
#include "cui_test_util.h"
#include "trackers/cui/background_model.h"

namespace footfall {
namespace {

using testing::CastScan;
using ::testing::HasSubstr;
using testing::Scanner;
using testing::Scene;
using ::testing::ThrowsMessage;
using testing::Walker;

// A scanner at the origin looks north (+y) at a wall along y = 5, x in [-5, 5].
Scene WallScene() {
  Scene scene;
  scene.walls.push_back({{-5, 5}, {5, 5}});
  return scene;
}

TEST(ScannerBackgroundTest, LearnsTheWallAndKeepsOnlyWhatIsInFrontOfIt) {
  const CuiLaserConfig config;  // 2 s of learning: scans 0..59 at 30 Hz
  ScannerBackground bg(config);
  const Scanner scanner;
  Scene scene = WallScene();
  for (int n = 0; n < 60; ++n) {
    EXPECT_TRUE(bg.Subtract(CastScan(scene, scanner, n)).empty()) << "learning, scan " << n;
  }
  EXPECT_FALSE(bg.learned());
  // The wall alone: nothing moves.
  EXPECT_TRUE(bg.Subtract(CastScan(scene, scanner, 60)).empty());
  ASSERT_TRUE(bg.learned());
  // Beam 539/540 straddle +x_S = north: the wall 5 m away (within its slant).
  EXPECT_NEAR(bg.background_range_m()[540], 5.0, 0.01);
  // Beams to the south see nothing: no background.
  EXPECT_TRUE(std::isinf(bg.background_range_m()[0]));
  // The background's points, in the sensor frame (+x_S north): on the wall,
  // x_S = 5, |y_S| <= 5; the wall spans 45 degrees on each side of north, 360
  // beams of 0.25 degrees.
  const std::vector<Eigen::Vector2d> wall_S = bg.BackgroundPoints_S();
  EXPECT_NEAR(static_cast<double>(wall_S.size()), 360.0, 1.0);
  for (const Eigen::Vector2d& p : wall_S) {
    EXPECT_NEAR(p.x(), 5.0, 1e-9);
    EXPECT_LE(std::abs(p.y()), 5.0);
  }

  // A standing person's feet 2 m north: exactly their returns, on the feet.
  // (Walking north at a crawl: the feet stand side by side, 20 cm apart in x.)
  scene.walkers.push_back(
      {.start_W = {0.0, 2.0}, .velocity_W = {0.0, 1e-9}, .step_s = 0.35, .half_width_m = 0.1});
  const std::vector<Eigen::Vector2d> moving = bg.Subtract(CastScan(scene, scanner, 61));
  ASSERT_FALSE(moving.empty());
  for (const Eigen::Vector2d& p : moving) {
    const double d = std::min((p - scene.walkers[0].Foot(0, 2.0)).norm(),
                              (p - scene.walkers[0].Foot(1, 2.0)).norm());
    EXPECT_NEAR(d, scene.foot_radius_m, 1e-6);  // on a foot's surface, noise off
  }
  // 6 cm feet at 2 m, beams 0.25 degrees (8.7 mm) apart: about 12 beams each.
  EXPECT_GT(moving.size(), 16u);
  EXPECT_LT(moving.size(), 32u);
}

// The mean of a foot's returns lies pi r / 4 in front of its axis (beams
// spread evenly across it); leg_depth_offset_m moves each return that far
// along its beam, which puts the mean on the axis.
TEST(ScannerBackgroundTest, LegDepthOffsetMovesTheReturnsOntoTheLegsAxis) {
  const auto foot_means = [](double offset_m) {
    CuiLaserConfig config;
    config.leg_depth_offset_m = offset_m;
    ScannerBackground bg(config);
    const Scanner scanner;
    Scene scene = WallScene();
    for (int n = 0; n <= 60; ++n) bg.Subtract(CastScan(scene, scanner, n));
    scene.walkers.push_back(
        {.start_W = {0.0, 2.0}, .velocity_W = {0.0, 1e-9}, .step_s = 0.35, .half_width_m = 0.1});
    const Walker& w = scene.walkers[0];
    std::array<Eigen::Vector2d, 2> sum{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
    std::array<int, 2> count{0, 0};
    for (const Eigen::Vector2d& p : bg.Subtract(CastScan(scene, scanner, 61))) {
      const int f = (p - w.Foot(0, 2.0)).norm() < (p - w.Foot(1, 2.0)).norm() ? 0 : 1;
      sum[f] += p;
      ++count[f];
    }
    return std::array<Eigen::Vector2d, 2>{sum[0] / count[0] - w.Foot(0, 2.0),
                                          sum[1] / count[1] - w.Foot(1, 2.0)};
  };
  const double r_m = Scene{}.foot_radius_m;
  for (const Eigen::Vector2d& off : foot_means(0.0)) {
    EXPECT_NEAR(off.norm(), std::numbers::pi * r_m / 4, 0.005);  // towards the scanner
    EXPECT_LT(off.y(), 0.0);
  }
  for (const Eigen::Vector2d& off : foot_means(std::numbers::pi * r_m / 4)) {
    EXPECT_LT(off.norm(), 0.005);
  }
}

TEST(ScannerBackgroundTest, IgnoresPeopleCrossingDuringLearningAndNearTheWall) {
  CuiLaserConfig config;
  ScannerBackground bg(config);
  const Scanner scanner;
  Scene scene = WallScene();
  // A walker crosses 3 m north during the whole learning period; the median
  // still finds the wall behind him on every beam.
  scene.walkers.push_back({.start_W = {-2.0, 3.0}, .velocity_W = {1.3, 0.0}});
  for (int n = 0; n < 60; ++n) bg.Subtract(CastScan(scene, scanner, n));
  scene.walkers.clear();
  EXPECT_TRUE(bg.Subtract(CastScan(scene, scanner, 60)).empty());
  // Beams 365..715 point at the wall (world angles 46..134 degrees).
  for (int j = 365; j <= 715; ++j) {
    EXPECT_LT(bg.background_range_m()[j], 7.1) << "beam " << j;  // the wall, not the walker
    EXPECT_GT(bg.background_range_m()[j], 4.9) << "beam " << j;
  }
  // A foot touching the wall (its front 12 cm before it) is within the 20 cm
  // margin: not moving; one whose front is 40 cm before the wall is.
  scene.walkers.push_back(
      {.start_W = {0.0, 5.0 - 0.06}, .velocity_W = {0.0, 1e-9}, .half_width_m = 0.0});
  EXPECT_TRUE(bg.Subtract(CastScan(scene, scanner, 61)).empty());
  scene.walkers[0].start_W.y() = 5.0 - 0.4 + 0.06;
  EXPECT_FALSE(bg.Subtract(CastScan(scene, scanner, 62)).empty());
}

TEST(ScannerBackgroundTest, RejectsAScanWithAnotherBeamCount) {
  ScannerBackground bg(CuiLaserConfig{});
  Scanner scanner;
  bg.Subtract(CastScan(WallScene(), scanner, 0));
  scanner.num_beams = 100;
  EXPECT_THAT([&] { bg.Subtract(CastScan(WallScene(), scanner, 1)); },
              ThrowsMessage<InputError>(HasSubstr("100 beams; expected 1080")));
}

}  // namespace
}  // namespace footfall
