#include <gtest/gtest.h>

#include "cui_test_util.h"
#include "trackers/cui/seed_finder.h"

namespace footfall {
namespace {

using testing::Walker;

constexpr double kRateHz = 30.0;

std::vector<FootCandidate> Feet(std::initializer_list<Eigen::Vector2d> points) {
  std::vector<FootCandidate> feet;
  for (const Eigen::Vector2d& p : points) feet.push_back({.p_W = p, .num_points = 5});
  return feet;
}

std::vector<FootCandidate> WalkerFeet(const Walker& w, double t_s) {
  return Feet({w.Foot(0, t_s), w.Foot(1, t_s)});
}

TEST(SeedFinderTest, AWalkerBecomesASeedAfterNFramesWithItsMidpoints) {
  const CuiLaserConfig config;  // N = 4
  SeedFinder finder(config);
  const Walker w{.start_W = {0, 2}, .velocity_W = {1.3, 0}};
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(finder.AddFrame(k / kRateHz, WalkerFeet(w, k / kRateHz), {}).empty())
        << "frame " << k << ": fewer than N frames";
  }
  const std::vector<Seed> seeds = finder.AddFrame(3 / kRateHz, WalkerFeet(w, 3 / kRateHz), {});
  ASSERT_EQ(seeds.size(), 1u);
  const Seed& s = seeds[0];
  ASSERT_EQ(s.mid_W.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(s.t_s[k], k / kRateHz);
    EXPECT_NEAR((s.mid_W[k] - w.Body(k / kRateHz)).norm(), 0.0, 1e-9);
  }
  // In [0, 0.35 s) foot 0 stands and foot 1 swings.
  EXPECT_EQ(s.swing, 1);
  EXPECT_EQ(s.feet_W[s.swing], w.Foot(1, 3 / kRateHz));
  // Its foot candidates are used: the next frame gives no second seed.
  EXPECT_TRUE(finder.AddFrame(4 / kRateHz, WalkerFeet(w, 4 / kRateHz), {}).empty());
}

TEST(SeedFinderTest, AStepChangeOfStanceFootIsStillSmooth) {
  // Frames 9..12 at 30 Hz straddle t = 0.35 s, where foot 1 lands and foot 0
  // lifts: the swing foot's motion vector goes on at the same 8.7 cm per frame.
  SeedFinder finder(CuiLaserConfig{});
  const Walker w{.start_W = {0, 2}, .velocity_W = {1.3, 0}};
  std::vector<Seed> seeds;
  for (int k = 9; k <= 12; ++k)
    seeds = finder.AddFrame(k / kRateHz, WalkerFeet(w, k / kRateHz), {});
  EXPECT_EQ(seeds.size(), 1u);
}

TEST(SeedFinderTest, StandingFeetAreNoSeed) {
  SeedFinder finder(CuiLaserConfig{});
  std::vector<Seed> seeds;
  for (int k = 0; k < 8; ++k) seeds = finder.AddFrame(k / kRateHz, Feet({{0, 2}, {0.2, 2}}), {});
  EXPECT_TRUE(seeds.empty());  // condition 1 holds, but the midpoint does not move
}

TEST(SeedFinderTest, FeetThatBothJumpDoNotOverlap) {
  // Both feet move 15 cm every frame (a pair of objects gliding, not walking):
  // no foot stands, so condition 1 fails although the motion is smooth.
  SeedFinder finder(CuiLaserConfig{});
  std::vector<Seed> seeds;
  for (int k = 0; k < 6; ++k) {
    const double x = 0.15 * k;
    seeds = finder.AddFrame(k / kRateHz, Feet({{x, 2}, {x + 0.3, 2}}), {});
  }
  EXPECT_TRUE(seeds.empty());
}

TEST(SeedFinderTest, AJerkingSwingFootIsNoSeed) {
  // One foot stands; the other moves +25 cm, -25 cm, +25 cm per frame: its
  // motion vector changes by 50 cm per frame, over 4 m/s * 1/30 s = 13 cm.
  SeedFinder finder(CuiLaserConfig{});
  std::vector<Seed> seeds;
  const double swing_x[] = {0.2, 0.45, 0.2, 0.45, 0.2};
  for (int k = 0; k < 5; ++k) {
    seeds = finder.AddFrame(k / kRateHz, Feet({{0, 2}, {swing_x[k], 2.1}}), {});
  }
  EXPECT_TRUE(seeds.empty());
}

TEST(SeedFinderTest, NoSeedWhereATrajectoryAlreadyIs) {
  SeedFinder finder(CuiLaserConfig{});
  const Walker w{.start_W = {0, 2}, .velocity_W = {1.3, 0}};
  std::vector<Seed> seeds;
  for (int k = 0; k < 4; ++k) {
    seeds = finder.AddFrame(k / kRateHz, WalkerFeet(w, k / kRateHz), {w.Body(k / kRateHz)});
  }
  EXPECT_TRUE(seeds.empty());
}

TEST(SeedFinderTest, TwoWalkersSideBySideAreTwoSeeds) {
  // 60 cm apart: their near feet (40 cm) also pair up into step candidates,
  // but those chains cost more (their "stance" moves) and lose the greedy choice.
  SeedFinder finder(CuiLaserConfig{});
  const Walker a{.start_W = {0, 2}, .velocity_W = {1.3, 0}};
  // (b's feet at t = 0 are 2 * 1.2 * 0.3 / 2 = 36 cm apart along, 20 cm across:
  // 41 cm, a step candidate.)
  const Walker b{.start_W = {0.2, 2.6}, .velocity_W = {1.2, 0}, .step_s = 0.3};
  std::vector<Seed> seeds;
  for (int k = 0; k < 4; ++k) {
    const double t = k / kRateHz;
    seeds = finder.AddFrame(t, Feet({a.Foot(0, t), a.Foot(1, t), b.Foot(0, t), b.Foot(1, t)}), {});
  }
  ASSERT_EQ(seeds.size(), 2u);
  const double t = 3 / kRateHz;
  const bool a_first = (seeds[0].mid_W.back() - a.Body(t)).norm() < 1e-9;
  EXPECT_NEAR((seeds[a_first ? 0 : 1].mid_W.back() - a.Body(t)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((seeds[a_first ? 1 : 0].mid_W.back() - b.Body(t)).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace footfall
