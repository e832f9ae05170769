#include "trackers/cui/cui_laser_tracker.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "cui_test_util.h"

namespace footfall {
namespace {

using testing::CastAll;
using testing::Scanner;
using testing::Scene;
using testing::Walker;

// The position of `track` at t_s, interpolated as tracks.csv does; nullopt
// outside its samples.
std::optional<Eigen::Vector2d> At(const Track& track, double t_s) {
  const auto& s = track.samples;
  if (s.empty() || t_s < s.front().t_s || t_s > s.back().t_s) return std::nullopt;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (t_s <= s[i].t_s) {
      const double a = (t_s - s[i - 1].t_s) / (s[i].t_s - s[i - 1].t_s);
      return (1 - a) * s[i - 1].p_W + a * s[i].p_W;
    }
  }
  return s.back().p_W;
}

// Two people walk past one another, 60 cm apart (their near feet 40 cm apart,
// closer than a step, so that cross-person step candidates exist), in front
// of a wall, seen by two LD-A scanners from opposite sides, 1 cm range noise.
struct Crossing {
  Scene scene;
  std::vector<Scanner> scanners;
  Crossing() {
    scene.walkers.push_back({.start_W = {-4.0, 2.0}, .velocity_W = {1.3, 0.0}, .step_s = 0.35});
    scene.walkers.push_back({.start_W = {4.0, 2.6}, .velocity_W = {-1.2, 0.1}, .step_s = 0.38});
    scene.walls.push_back({{6, -2}, {6, 7}});
    scene.noise_sigma_m = 0.01;
    scanners.push_back({.id = 0, .p_W = {0.0, -1.0}, .yaw_deg = 90.0});
    scanners.push_back({.id = 1, .p_W = {0.5, 6.0}, .yaw_deg = -90.0, .phase_s = 0.011});
  }
};

TEST(CuiLaserTrackerTest, TwoPeopleWalkingPastEachOtherAreTwoTracks) {
  const Crossing c;
  std::mt19937 rng(7);
  const std::vector<LaserScan> scans = CastAll(c.scene, c.scanners, 6.0, &rng);
  CuiLaserTracker tracker(CuiLaserConfig{});
  for (const LaserScan& scan : scans) tracker.AddScan(scan);
  const std::vector<Track> tracks = tracker.Finish();
  ASSERT_EQ(tracks.size(), 2u);
  // From shortly after the 2 s of background learning (plus a 4-frame seed)
  // to the end, each walker is followed by one track, within 10 cm.
  std::map<int, int> id_of_walker;
  for (int k = 25; k <= 59; ++k) {
    const double t = k / 10.0;
    for (int w = 0; w < 2; ++w) {
      const Eigen::Vector2d truth = c.scene.walkers[w].Body(t);
      int nearest = -1;
      double best = 1e9;
      for (const Track& tr : tracks) {
        if (auto p = At(tr, t); p && (*p - truth).norm() < best) {
          best = (*p - truth).norm();
          nearest = tr.id;
        }
      }
      EXPECT_LT(best, 0.1) << "walker " << w << " at t = " << t;
      auto [it, fresh] = id_of_walker.try_emplace(w, nearest);
      EXPECT_EQ(it->second, nearest) << "identity switch of walker " << w << " at t = " << t;
    }
  }
  EXPECT_NE(id_of_walker[0], id_of_walker[1]);
}

TEST(CuiLaserTrackerTest, AWallAloneGivesNoTrackAndTheSameScansTheSameTracks) {
  Crossing c;
  c.scene.walkers.clear();
  std::mt19937 rng(3);
  CuiLaserTracker empty(CuiLaserConfig{});
  for (const LaserScan& scan : CastAll(c.scene, c.scanners, 4.0, &rng)) empty.AddScan(scan);
  EXPECT_TRUE(empty.Finish().empty());

  const Crossing d;
  std::mt19937 rng_a(11), rng_b(11);
  const std::vector<LaserScan> a = CastAll(d.scene, d.scanners, 4.0, &rng_a);
  const std::vector<LaserScan> b = CastAll(d.scene, d.scanners, 4.0, &rng_b);
  CuiLaserTracker ta(CuiLaserConfig{}), tb(CuiLaserConfig{});
  for (const LaserScan& s : a) ta.AddScan(s);
  for (const LaserScan& s : b) tb.AddScan(s);
  const std::vector<Track> x = ta.Finish(), y = tb.Finish();
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_EQ(x[i].samples.size(), y[i].samples.size());
    for (std::size_t j = 0; j < x[i].samples.size(); ++j) {
      EXPECT_EQ(x[i].samples[j].p_W, y[i].samples[j].p_W);
    }
  }
}

TEST(CuiLaserTrackerTest, GathersOneFrameEveryPeriodAndSkipsLongGaps) {
  Crossing c;
  CuiLaserTracker tracker(CuiLaserConfig{});
  std::mt19937 rng(1);
  std::vector<LaserScan> scans = CastAll(c.scene, c.scanners, 1.0, &rng);
  for (const LaserScan& s : scans) tracker.AddScan(s);
  // Scans end at 0.025 + n/30 (frames 1..30) and 0.036 + n/30 (frames 2..31):
  // frames 1..30 are processed once frame 31 has begun.
  EXPECT_EQ(tracker.frames_processed(), 30);
  LaserScan late = scans.back();
  late.t_start_s += 1000.0;
  late.t_end_s += 1000.0;
  tracker.AddScan(late);
  // Frame 31, then only as many empty frames as can still change anything.
  EXPECT_LT(tracker.frames_processed(), 30 + 1 + 4 + 16 + 2);
}

}  // namespace
}  // namespace footfall
