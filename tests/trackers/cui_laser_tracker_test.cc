#include "trackers/cui/cui_laser_tracker.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "base/input_error.h"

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

// The crossing inside a room with two desks, whose walls the two scanners
// both see, so that their backgrounds can place them (register_scanners).
Crossing InARoom() {
  Crossing c;
  c.scene.walls.clear();
  testing::AddBox(&c.scene, -8.0, -3.0, 8.0, 9.0);
  testing::AddBox(&c.scene, -6.0, 4.5, -5.0, 5.5);
  testing::AddBox(&c.scene, 3.0, 7.0, 5.0, 7.8);
  return c;
}

// Scanner `id`'s scans as if its pose had been measured `error` off (world
// from world): the points where that pose puts the sensor-frame returns.
void Misplace(std::vector<LaserScan>* scans, int id, const Eigen::Isometry3d& error) {
  for (LaserScan& scan : *scans) {
    if (scan.sensor_id != id) continue;
    scan.X_WS = error * scan.X_WS;
    for (LaserReturn& r : scan.returns) r.p_W = scan.X_WS * r.p_S;
  }
}

// The largest distance from a walker to its nearest track over 2.5-5.9 s.
double WorstTrackError(const Scene& scene, const std::vector<Track>& tracks) {
  double worst = 0.0;
  for (int k = 25; k <= 59; ++k) {
    for (const Walker& w : scene.walkers) {
      double best = 1e9;
      for (const Track& tr : tracks) {
        if (auto p = At(tr, k / 10.0)) best = std::min(best, (*p - w.Body(k / 10.0)).norm());
      }
      worst = std::max(worst, best);
    }
  }
  return worst;
}

TEST(CuiLaserTrackerTest, RegisterScannersPlacesAMismeasuredScannerByTheBackgrounds) {
  const Crossing c = InARoom();
  std::mt19937 rng(7);
  std::vector<LaserScan> scans = CastAll(c.scene, c.scanners, 6.0, &rng);
  // 30 cm and 3 degrees off about the scanner's own position.
  const Eigen::Vector3d at(c.scanners[1].p_W.x(), c.scanners[1].p_W.y(), 0.0);
  const Eigen::Isometry3d error = Eigen::Translation3d(0.3, 0.1, 0.0) * Eigen::Translation3d(at) *
                                  Eigen::AngleAxisd(3.0 * std::numbers::pi / 180.0,
                                                    Eigen::Vector3d::UnitZ()) *
                                  Eigen::Translation3d(-at);
  Misplace(&scans, 1, error);

  CuiLaserTracker as_given{CuiLaserConfig{}};
  for (const LaserScan& scan : scans) as_given.AddScan(scan);
  EXPECT_TRUE(as_given.placed_scanners().empty());
  // One scanner's feet 30 cm beside the other's: no track keeps within 10 cm.
  EXPECT_GT(WorstTrackError(c.scene, as_given.Finish()), 0.1);

  CuiLaserConfig config;
  config.register_scanners = true;
  CuiLaserTracker placed(config);
  for (const LaserScan& scan : scans) placed.AddScan(scan);
  const std::vector<ScannerPlacement::Placed>& p = placed.placed_scanners();
  ASSERT_EQ(p.size(), 2u);
  EXPECT_TRUE(p[0].reference);
  EXPECT_EQ(p[0].sensor_id, 0);
  EXPECT_FALSE(p[1].reference);
  EXPECT_LT((p[1].X_WS.translation() - c.scanners[1].p_W).norm(), 0.005);
  const double yaw_deg = YawRad(p[1].X_WS) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(yaw_deg, c.scanners[1].yaw_deg, 0.05);
  EXPECT_GT((p[1].given_X_WS.translation() - c.scanners[1].p_W).norm(), 0.3);
  EXPECT_LT(WorstTrackError(c.scene, placed.Finish()), 0.1);
}

TEST(CuiLaserTrackerTest, RegisterScannersRejectsAMovingScannerAndTooLittleOverlap) {
  const Crossing c = InARoom();
  CuiLaserConfig config;
  config.register_scanners = true;
  std::vector<LaserScan> scans = CastAll(c.scene, c.scanners, 3.0);
  scans[40].X_WS.translation().x() += 0.01;
  CuiLaserTracker moving(config);
  try {
    for (const LaserScan& scan : scans) moving.AddScan(scan);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("scanner 's" +
                                               std::to_string(scans[40].sensor_id) +
                                               "' (id " + std::to_string(scans[40].sensor_id) +
                                               "), scan " + std::to_string(scans[40].index)));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("stand still"));
  }

  // The second scanner's pose 20 m off, far beyond the search: its room lies
  // where the first scanner's has no walls.
  scans = CastAll(c.scene, c.scanners, 3.0);
  Misplace(&scans, 1, Eigen::Isometry3d(Eigen::Translation3d(20.0, 20.0, 0.0)));
  CuiLaserTracker far(config);
  try {
    for (const LaserScan& scan : scans) far.AddScan(scan);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("register_scanners: scanner 's1' (id 1), given "
                                               "at (20.50, 26.00) m, yaw -90.0 deg, best match"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("its background matches the other scanners' on "
                                               "0.0 % of its points; expected at least "
                                               "registration_min_overlap 5.0 %"));
  }
}

}  // namespace
}  // namespace footfall
