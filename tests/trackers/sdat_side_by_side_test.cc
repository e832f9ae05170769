// Two people walking side by side, 0.7 m between their centres (the pairs of
// scenarios/polyterrasse, `groups` in docs/crowds.md), keep two identities.

#include <cstdio>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "tests/trackers/sdat_cylinder_scene.h"
#include "trackers/sdat/sdat_tracker.h"

namespace footfall {
namespace {

// The scene of sdat_cylinder_scene.h with two people of radius 0.2 m (half the
// shoulder breadth of a tall adult, docs/bodies.md), centres 0.7 m apart across
// their heading: x = 1.0 and 1.7, both walking +y at 1.3 m/s from y = 2 at
// t = 0, so the scanner sees them side by side, 0.3 m of air between them,
// from 2.2 m away to 15 m.
struct SideBySideScene {
  static constexpr double kSpacingM = 0.7;
  static constexpr double kRadiusM = 0.2;
  static constexpr double kSpeedMps = 1.3;

  static Eigen::Vector2d Person(int id, double t_s) {
    return {1.0 + (id - 1) * kSpacingM, 2.0 + kSpeedMps * t_s};
  }

  static std::vector<LaserSweep> Sweeps(int n) {
    return testing::CylinderSweeps({[](double t_s) { return Person(1, t_s); },
                                    [](double t_s) { return Person(2, t_s); }},
                                   kRadiusM, n);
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
