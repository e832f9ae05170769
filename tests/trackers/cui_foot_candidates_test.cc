#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "trackers/cui/foot_candidates.h"

namespace footfall {
namespace {

// Points on the front half of a circle of radius 6 cm around `c`, as a scanner
// south of it sees a foot.
std::vector<Eigen::Vector2d> FootArc(const Eigen::Vector2d& c, int n) {
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) {
    const double a = std::numbers::pi * (1.0 + (i + 0.5) / n);
    p.push_back(c + 0.06 * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return p;
}

TEST(ClusterFeetTest, TwoFeetHalfAStepApartAreTwoCandidatesAtTheirArcCentres) {
  std::vector<Eigen::Vector2d> points = FootArc({0.0, 2.0}, 10);
  const std::vector<Eigen::Vector2d> b = FootArc({0.3, 2.0}, 8);
  points.insert(points.end(), b.begin(), b.end());
  const std::vector<FootCandidate> feet = ClusterFeet(points, 0.15, 2);
  ASSERT_EQ(feet.size(), 2u);
  // The mean of a half-circle arc of radius r lies 2r/pi = 3.8 cm towards the
  // scanner from the circle's centre (points evenly spaced in angle).
  EXPECT_NEAR(feet[0].p_W.x(), 0.0, 1e-9);
  EXPECT_NEAR(feet[0].p_W.y(), 2.0 - 2 * 0.06 / std::numbers::pi, 2e-3);  // 10-point sum
  EXPECT_EQ(feet[0].num_points, 10);
  EXPECT_NEAR(feet[1].p_W.x(), 0.3, 1e-9);
  EXPECT_EQ(feet[1].num_points, 8);
}

TEST(ClusterFeetTest, FeetTogetherAreOneCandidateAndLonePointsAreNoise) {
  std::vector<Eigen::Vector2d> points = FootArc({0.0, 2.0}, 10);
  const std::vector<Eigen::Vector2d> b = FootArc({0.05, 2.0}, 10);
  points.insert(points.end(), b.begin(), b.end());
  points.push_back({3.0, 3.0});  // a lone noise point
  const std::vector<FootCandidate> feet = ClusterFeet(points, 0.15, 2);
  ASSERT_EQ(feet.size(), 1u);
  EXPECT_NEAR(feet[0].p_W.x(), 0.025, 1e-9);
  EXPECT_EQ(ClusterFeet(points, 0.15, 1).size(), 2u);  // with min_points 1 it counts
}

TEST(ClusterFeetTest, DoesNotDependOnTheOrderOfThePoints) {
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 5; ++k) {
    const std::vector<Eigen::Vector2d> f = FootArc({0.4 * k, 0.1 * k}, 6 + k);
    points.insert(points.end(), f.begin(), f.end());
  }
  const std::vector<FootCandidate> a = ClusterFeet(points, 0.15, 2);
  std::reverse(points.begin(), points.end());
  const std::vector<FootCandidate> b = ClusterFeet(points, 0.15, 2);
  ASSERT_EQ(a.size(), 5u);
  ASSERT_EQ(b.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(a[i].p_W, b[i].p_W);
    EXPECT_EQ(a[i].num_points, 6 + i);
  }
}

}  // namespace
}  // namespace footfall
