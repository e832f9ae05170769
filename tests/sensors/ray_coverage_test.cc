#include "sensors/sim/ray_coverage.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace footfall {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d Horizontal(double azimuth_rad) {
  return {std::cos(azimuth_rad), std::sin(azimuth_rad), 0.0};
}

// A sensor at the origin turning counter-clockwise once per 0.1 s, one ray per
// 0.1 degree, for two turns.
RayCoverage TwoTurns() {
  RayCoverage c({0.0, 0.0}, 0.0025);
  for (int i = 0; i < 7200; ++i) {
    const double t_s = i * 0.1 / 3600;
    c.Add({0.0, 0.0, 0.0}, Horizontal(2.0 * kPi * i / 3600), t_s);
  }
  return c;
}

TEST(RayCoverageTest, ADiscIsSeenOncePerTurnWhileTheRaysPointAtIt) {
  const RayCoverage c = TwoTurns();
  std::vector<TimeInterval> intervals;
  // 1 m disc 10 m away along +y: within asin(0.1) = 5.74 degrees of 90.
  c.Intervals({0.0, 10.0}, 1.0, &intervals);
  ASSERT_EQ(intervals.size(), 2u);
  const double half_s = std::asin(0.1) / (2.0 * kPi) * 0.1;
  for (int turn = 0; turn < 2; ++turn) {
    const double centre_s = 0.025 + 0.1 * turn;
    // Whole 0.5 degree bins count, and one more each side (ApproxAtan2), so the
    // interval is up to two bins wider each side.
    EXPECT_LE(intervals[turn].first, centre_s - half_s);
    EXPECT_GE(intervals[turn].first, centre_s - half_s - 2 * 0.1 / 720);
    EXPECT_GE(intervals[turn].second, centre_s + half_s);
    EXPECT_LE(intervals[turn].second, centre_s + half_s + 2 * 0.1 / 720);
  }
}

TEST(RayCoverageTest, ADiscAcrossTheAzimuthWrapIsOneIntervalPerCrossing) {
  const RayCoverage c = TwoTurns();
  std::vector<TimeInterval> intervals;
  c.Intervals({10.0, 0.0}, 1.0, &intervals);  // around azimuth 0 = 360 degrees
  // The first turn's start, the crossing between the turns, the second turn's end.
  ASSERT_EQ(intervals.size(), 3u);
  EXPECT_EQ(intervals[0].first, 0.0);
  EXPECT_LT(intervals[1].first, 0.1);
  EXPECT_GT(intervals[1].second, 0.1);
  EXPECT_NEAR(intervals[2].second, 7199 * 0.1 / 3600, 1e-12);
}

TEST(RayCoverageTest, ASensorInsideTheDiscLooksAtItAllTheTime) {
  const RayCoverage c = TwoTurns();
  std::vector<TimeInterval> intervals;
  c.Intervals({0.3, 0.0}, 1.0, &intervals);
  ASSERT_EQ(intervals.size(), 1u);
  EXPECT_EQ(intervals[0].first, 0.0);
  EXPECT_NEAR(intervals[0].second, 7199 * 0.1 / 3600, 1e-12);
}

TEST(RayCoverageTest, RayOriginsBesideTheSensorWidenTheInterval) {
  RayCoverage narrow({0.0, 0.0}, 0.0025), wide({0.0, 0.0}, 0.0025);
  for (int i = 0; i < 3600; ++i) {
    const double t_s = i * 0.1 / 3600;
    narrow.Add({0.0, 0.0, 0.0}, Horizontal(2.0 * kPi * i / 3600), t_s);
    wide.Add({0.0, 0.5, 0.0}, Horizontal(2.0 * kPi * i / 3600), t_s);
  }
  std::vector<TimeInterval> a, b;
  narrow.Intervals({10.0, 5.0}, 1.0, &a);
  wide.Intervals({10.0, 5.0}, 1.0, &b);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_LT(b[0].first, a[0].first);
  EXPECT_GT(b[0].second, a[0].second);
}

TEST(RayCoverageTest, MergingTheHalvesOfARunGivesTheWhole) {
  const RayCoverage whole = TwoTurns();
  RayCoverage first({0.0, 0.0}, 0.0025), second({0.0, 0.0}, 0.0025);
  for (int i = 0; i < 7200; ++i) {
    // Cut mid-turn, inside the bins the discs below are seen in.
    (i < 4000 ? first : second)
        .Add({0.0, 0.0, 0.1 * (i % 3)}, Horizontal(2.0 * kPi * i / 3600), i * 0.1 / 3600);
  }
  first.Merge(second);
  for (const Eigen::Vector2d& centre : {Eigen::Vector2d(0.0, 10.0), Eigen::Vector2d(-10.0, 0.5),
                                        Eigen::Vector2d(10.0, 0.0)}) {
    std::vector<TimeInterval> expected, merged;
    whole.Intervals(centre, 1.0, &expected);
    first.Intervals(centre, 1.0, &merged);
    EXPECT_EQ(merged, expected);
    EXPECT_EQ(first.Heights(centre, 1.0), std::make_pair(0.0, 0.2));
  }
}

TEST(RayCoverageTest, ClearForgetsEveryRay) {
  RayCoverage c = TwoTurns();
  c.Clear({0.0, 0.0});
  std::vector<TimeInterval> intervals;
  c.Intervals({0.3, 0.0}, 1.0, &intervals);
  EXPECT_TRUE(intervals.empty());
  const auto [low_m, high_m] = c.Heights({0.3, 0.0}, 1.0);
  EXPECT_GT(low_m, high_m);
}

// A sensor 1.8 m up with rays 10 degrees down and 2 degrees up: over a disc of
// 1 m radius 10 m away, at horizontal distances 9 to 11 m from the sensor.
TEST(RayCoverageTest, HeightsBoundTheRaysOverTheDisc) {
  RayCoverage c({0.0, 0.0}, 0.0025);
  for (int i = 0; i < 3600; ++i) {
    const double a = 2.0 * kPi * i / 3600;
    for (const double elevation_deg : {-10.0, 2.0}) {
      const double e = elevation_deg * kPi / 180.0;
      c.Add({0.0, 0.0, 1.8}, {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)},
            i * 0.1 / 3600);
    }
  }
  const auto [low_m, high_m] = c.Heights({10.0, 0.0}, 1.0);
  EXPECT_NEAR(low_m, 1.8 - 11.0 * std::tan(10.0 * kPi / 180.0), 1e-9);
  EXPECT_NEAR(high_m, 1.8 + 11.0 * std::tan(2.0 * kPi / 180.0), 1e-9);
  // A horizontal scanner 16 cm up sees the disc at 16 cm only.
  RayCoverage level({0.0, 0.0}, 0.0025);
  for (int i = 0; i < 3600; ++i) level.Add({0.0, 0.0, 0.16}, Horizontal(2.0 * kPi * i / 3600), 0.0);
  const auto [level_low_m, level_high_m] = level.Heights({10.0, 0.0}, 1.0);
  EXPECT_DOUBLE_EQ(level_low_m, 0.16);
  EXPECT_DOUBLE_EQ(level_high_m, 0.16);
}

TEST(ApproxAtan2Test, StaysWithinItsBoundAllRound) {
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double a = -kPi + 2.0 * kPi * (i + 0.5) / 100000;
    for (const double r : {1e-3, 1.0, 50.0}) {
      const double y = r * std::sin(a), x = r * std::cos(a);
      worst = std::max(worst, std::abs(ApproxAtan2(y, x) - std::atan2(y, x)));
    }
  }
  EXPECT_LT(worst, 0.0016);
}

TEST(MergeIntervalsTest, MergesOverlapsAndShortGaps) {
  std::vector<TimeInterval> v{{5, 6}, {0, 1}, {0.5, 2}, {2.2, 3}, {4, 4.5}};
  MergeIntervals(&v, 0.25);
  EXPECT_EQ(v, (std::vector<TimeInterval>{{0, 3}, {4, 4.5}, {5, 6}}));
}

}  // namespace
}  // namespace footfall
