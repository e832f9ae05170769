#include "trackers/sdat/ransac.h"

#include <cmath>

#include <gtest/gtest.h>

#include "base/random.h"

namespace footfall {
namespace {

// Two people in one 0.5 s window seen as rings of radius 0.15 m: 5 sweeps of 20
// points each, the points of sweep s at t = 0.1 s + j * 5 ms and angles
// 2 pi j / 20 + s (so the ring's centroid is its centre), plus uniform clutter.
struct TwoWalkers {
  static Eigen::Vector2d A(double t) { return Eigen::Vector2d(0, 0) + t * Eigen::Vector2d(1.0, 0.5); }
  static Eigen::Vector2d B(double t) { return Eigen::Vector2d(3, 1) + t * Eigen::Vector2d(-1.2, 0.0); }

  static ControlWindow Window(int clutter) {
    ControlWindow w{.index = 0, .t_begin_s = 0.0, .t_end_s = 0.5, .scan_period_s = 0.1, .points = {}};
    for (int s = 0; s < 5; ++s) {
      for (int j = 0; j < 20; ++j) {
        const double t = 0.1 * s + 0.005 * j;
        const double angle = 2 * M_PI * j / 20 + s;
        const Eigen::Vector2d ring = 0.15 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        w.points.push_back({.p_W = A(t) + ring, .t_s = t});
        w.points.push_back({.p_W = B(t) + ring, .t_s = t});
      }
    }
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> x(-2, 5), y(-2, 4), t(0, 0.4999);
    for (int i = 0; i < clutter; ++i) w.points.push_back({.p_W = {x(rng), y(rng)}, .t_s = t(rng)});
    return w;
  }
};

// 100 inliers per person against lambda_track * 0.5 s = 30: both are found; the
// 100 clutter points are 2.4 per m^2 over the window, about 2 inside a 0.5 m
// disc: far too few for a third tracklet. The refit puts each tracklet
// through its ring's centre; one clutter point 0.5 m off at the window's edge
// (0.25 s from its middle) shifts the least-squares centre by 0.5 / 100 m and
// the slope by 0.5 * 0.25 / (100 * 0.25^2 / 3) = 0.06 m/s, so an endpoint by
// up to 2 cm; two such points: the 5 cm bound.
TEST(ExtractTrackletsTest, RecoversTwoStraightWalkersAmongClutter) {
  const SdatConfig config;
  const SdatEnergy energy(config);
  std::mt19937_64 rng = DeriveRng(1, "test");
  const std::vector<Tracklet> found = ExtractTracklets(TwoWalkers::Window(100), energy, rng);
  ASSERT_EQ(found.size(), 2u);
  for (const Tracklet& t : found) {
    const bool is_a = (t.begin_W - TwoWalkers::A(0)).norm() < (t.begin_W - TwoWalkers::B(0)).norm();
    const auto truth = is_a ? TwoWalkers::A : TwoWalkers::B;
    EXPECT_LT((t.begin_W - truth(0.0)).norm(), 0.05) << (is_a ? "A" : "B");
    EXPECT_LT((t.end_W - truth(0.5)).norm(), 0.05) << (is_a ? "A" : "B");
    EXPECT_GE(t.num_inliers, 100);
    EXPECT_LT(t.delta_energy, -60.0);
    EXPECT_EQ(t.window, 0);
  }
}

TEST(ExtractTrackletsTest, ClutterAloneGivesNoTracklet) {
  ControlWindow w = TwoWalkers::Window(300);
  w.points.erase(w.points.begin(), w.points.begin() + 200);  // the walkers' points
  const SdatEnergy energy{SdatConfig{}};
  std::mt19937_64 rng = DeriveRng(1, "test");
  EXPECT_TRUE(ExtractTracklets(w, energy, rng).empty());
}

// A car-like cluster moving at 10 m/s: every segment through it is faster
// than max_speed_mps (3 m/s), so none is a pedestrian.
TEST(ExtractTrackletsTest, FastClusterIsNoPedestrian) {
  ControlWindow w{.index = 0, .t_begin_s = 0.0, .t_end_s = 0.5, .scan_period_s = 0.1, .points = {}};
  for (int i = 0; i < 500; ++i) {
    const double t = 0.001 * i;
    w.points.push_back({.p_W = {10.0 * t + 0.1 * std::cos(i), 0.1 * std::sin(i)}, .t_s = t});
  }
  const SdatEnergy energy{SdatConfig{}};
  std::mt19937_64 rng = DeriveRng(1, "test");
  EXPECT_TRUE(ExtractTracklets(w, energy, rng).empty());
}

// Two people walking side by side along x at 1.2 m/s, their centres 0.5 m
// apart, each seen as the half of a 0.15 m ring facing -y (a scanner far to
// the south; occlusion left out): 5 sweeps of 20 points each over +-1.2 rad,
// whose centroid lies 0.15 sin(1.2) / 1.2 = 0.117 m south of the centre. Mid-
// window a diagonal from one at t_c to the other at t_c+1 passes within 0.25
// m of both, and with the first seed the greedy extraction takes one and
// then the other: an X. Exchanging their far ends gives the two walkers.
struct SideBySide {
  static constexpr double kCentroidOffsetM = 0.15 * 0.93203908596722629 / 1.2;  // sin(1.2)
  static Eigen::Vector2d A(double t) { return {1.2 * t, 0.0}; }
  static Eigen::Vector2d B(double t) { return {1.2 * t, 0.5}; }
  static ControlWindow Window() {
    ControlWindow w{
        .index = 0, .t_begin_s = 0.0, .t_end_s = 0.5, .scan_period_s = 0.1, .points = {}};
    for (int s = 0; s < 5; ++s) {
      for (int j = 0; j < 20; ++j) {
        const double t = 0.1 * s + 0.005 * j;
        const double angle = -M_PI / 2 + (j / 19.0 - 0.5) * 2.4;
        const Eigen::Vector2d arc = 0.15 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        w.points.push_back({.p_W = A(t) + arc, .t_s = t});
        w.points.push_back({.p_W = B(t) + arc, .t_s = t});
      }
    }
    return w;
  }
  // Whether t begins nearer one walker and ends nearer the other.
  static bool Crosses(const Tracklet& t) {
    const bool begins_a = (t.begin_W - A(0.0)).norm() < (t.begin_W - B(0.0)).norm();
    const bool ends_a = (t.end_W - A(0.5)).norm() < (t.end_W - B(0.5)).norm();
    return begins_a != ends_a;
  }
};

TEST(ExtractTrackletsTest, GreedyExtractionCrossesPeopleSideBySide) {
  SdatConfig config;
  config.ransac_swap_ends = false;
  const SdatEnergy energy(config);
  std::mt19937_64 rng = DeriveRng(1, "test");
  const std::vector<Tracklet> found = ExtractTracklets(SideBySide::Window(), energy, rng);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_TRUE(SideBySide::Crosses(found[0]));
  EXPECT_TRUE(SideBySide::Crosses(found[1]));
}

TEST(ExtractTrackletsTest, SwappedEndsFollowPeopleSideBySide) {
  const SdatConfig config;
  ASSERT_TRUE(config.ransac_swap_ends);
  const SdatEnergy energy(config);
  std::mt19937_64 rng = DeriveRng(1, "test");
  const std::vector<Tracklet> found = ExtractTracklets(SideBySide::Window(), energy, rng);
  ASSERT_EQ(found.size(), 2u);
  const Eigen::Vector2d offset(0.0, -SideBySide::kCentroidOffsetM);
  for (const Tracklet& t : found) {
    const bool is_a = (t.begin_W - SideBySide::A(0)).norm() < (t.begin_W - SideBySide::B(0)).norm();
    const auto truth = is_a ? SideBySide::A : SideBySide::B;
    EXPECT_FALSE(SideBySide::Crosses(t)) << (is_a ? "A" : "B");
    EXPECT_LT((t.begin_W - truth(0.0) - offset).norm(), 0.05) << (is_a ? "A" : "B");
    EXPECT_LT((t.end_W - truth(0.5) - offset).norm(), 0.05) << (is_a ? "A" : "B");
    EXPECT_EQ(t.num_inliers, 100) << (is_a ? "A" : "B");
    EXPECT_LT(t.delta_energy, -60.0);
  }
}

TEST(ExtractTrackletsTest, SameSeedSameTracklets) {
  const SdatEnergy energy{SdatConfig{}};
  std::mt19937_64 rng1 = DeriveRng(5, "w"), rng2 = DeriveRng(5, "w");
  const std::vector<Tracklet> a = ExtractTracklets(TwoWalkers::Window(100), energy, rng1);
  const std::vector<Tracklet> b = ExtractTracklets(TwoWalkers::Window(100), energy, rng2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].begin_W, b[i].begin_W);
    EXPECT_EQ(a[i].end_W, b[i].end_W);
  }
}

}  // namespace
}  // namespace footfall
