// Two people walking side by side, 0.7 m between their centres (the pairs of
// scenarios/polyterrasse, `groups` in docs/crowds.md), keep two identities.

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "tests/trackers/ray_cast_2d.h"
#include "trackers/sdat/sdat_tracker.h"

namespace footfall {
namespace {

using testing::RayCircle;
using testing::RaySegment;

// A scanner at the origin spins at 10 Hz with 5 horizontal lasers at z = 0.3,
// 0.6, ..., 1.5 m and 1800 columns (0.2 degrees) per sweep, column j of sweep
// k firing at k / 10 + j / 18000 s. The two people are cylinders of radius
// 0.2 m (half the shoulder breadth of a tall adult, docs/bodies.md), centres
// 0.7 m apart across their heading: x = 1.0 and 1.7, both walking +y at
// 1.3 m/s from y = 2 at t = 0, so the scanner sees them side by side, 0.3 m
// of air between them, from 2.2 m away to 15 m. The walls of a 60 m square
// room give the static scene. Range noise: uniform +-1 cm from a fixed seed.
struct SideBySideScene {
  static constexpr double kSpacingM = 0.7;
  static constexpr double kRadiusM = 0.2;
  static constexpr double kSpeedMps = 1.3;

  static Eigen::Vector2d Person(int id, double t_s) {
    return {1.0 + (id - 1) * kSpacingM, 2.0 + kSpeedMps * t_s};
  }

  static std::vector<LaserSweep> Sweeps(int n) {
    constexpr int kColumns = 1800, kLasers = 5;
    std::mt19937_64 noise(7);
    std::uniform_real_distribution<double> range_noise(-0.01, 0.01);
    const double h = 30.0;
    const Eigen::Vector2d room[4] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
    std::vector<LaserSweep> sweeps;
    for (int k = 0; k < n; ++k) {
      LaserSweep sweep;
      sweep.index = k;
      sweep.num_lasers = kLasers;
      sweep.t_start_s = 0.1 * k;
      sweep.t_end_s = sweep.t_start_s + (kColumns - 1) * 0.1 / kColumns;
      for (int j = 0; j < kColumns; ++j) {
        const double t_s = sweep.t_start_s + j * 0.1 / kColumns;
        const double azimuth_deg = j * 360.0 / kColumns;
        const Eigen::Vector2d o(0.0, 0.0);
        const Eigen::Vector2d d(std::cos(azimuth_deg * M_PI / 180),
                                std::sin(azimuth_deg * M_PI / 180));
        double range_m = std::numeric_limits<double>::infinity();
        HitLabel label;
        for (int w = 0; w < 4; ++w) {
          const auto s = RaySegment(o, d, room[w], room[(w + 1) % 4]);
          if (s && *s < range_m) {
            range_m = *s;
            label = {HitKind::kStatic, 1};
          }
        }
        for (int id = 1; id <= 2; ++id) {
          const auto s = RayCircle(o, d, Person(id, t_s), kRadiusM);
          if (s && *s < range_m) {
            range_m = *s;
            label = {HitKind::kPerson, id};
          }
        }
        for (int l = 0; l < kLasers; ++l) {
          LaserReturn r;
          r.t_s = t_s;
          r.beam = l;
          r.azimuth_deg = azimuth_deg;
          r.label = label;
          r.has_return = true;
          r.range_m = range_m + range_noise(noise);
          r.p_W = {r.range_m * d.x(), r.range_m * d.y(), 0.3 + 0.3 * l};
          r.p_S = r.p_W;
          sweep.returns.push_back(r);
        }
      }
      sweeps.push_back(std::move(sweep));
    }
    return sweeps;
  }
};

// The person nearer to p.
int NearestPerson(const Eigen::Vector2d& p, double t_s) {
  return (p - SideBySideScene::Person(1, t_s)).norm() < (p - SideBySideScene::Person(2, t_s)).norm()
             ? 1
             : 2;
}

// 10 s side by side: exactly two tracks, each on one person over at least 8 s
// (the first window and the sweeps of Eq. 1 without a past take up to 1 s at
// the start) and on the same person at every control point: no identity
// switch. Each track stays within 0.2 m of its person's centre (the seen
// centre is 2 r / pi = 0.13 m towards the scanner; 0.2 m also leaves room for
// the fit's noise, and is far below the 0.35 m at which a track would be
// between the two).
TEST(SdatSideBySideTest, PairWalkingSideBySideKeepsTwoIdentities) {
  SdatConfig config;
  config.num_threads = 1;
  SdatTracker tracker(config, 1);
  for (const LaserSweep& s : SideBySideScene::Sweeps(100)) tracker.AddSweep(s);
  const std::vector<Track> tracks = tracker.Finish();
  for (const Track& t : tracks) {
    std::printf("track %d: %.1f-%.1f s, %zu control points\n", t.id, t.samples.front().t_s,
                t.samples.back().t_s, t.samples.size());
  }
  ASSERT_EQ(tracks.size(), 2u);
  std::set<int> persons;
  for (const Track& t : tracks) {
    EXPECT_GT(t.samples.back().t_s - t.samples.front().t_s, 8.0) << "track " << t.id;
    const int person = NearestPerson(t.samples.front().p_W, t.samples.front().t_s);
    persons.insert(person);
    for (const TrackSample& s : t.samples) {
      EXPECT_EQ(NearestPerson(s.p_W, s.t_s), person) << "track " << t.id << " at " << s.t_s << " s";
      EXPECT_LT((s.p_W - SideBySideScene::Person(person, s.t_s)).norm(), 0.2)
          << "track " << t.id << " at " << s.t_s << " s";
    }
  }
  EXPECT_EQ(persons.size(), 2u) << "one track per person";
}

}  // namespace
}  // namespace footfall
