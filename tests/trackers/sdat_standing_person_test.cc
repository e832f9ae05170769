// A person who stands still, and a walker who stops for a few seconds and walks
// on: what SDAT does with them (docs/sdat.md, "People who stand still").
//
// The paper tracks moving objects: both detectors of Sec. 3.1 take the returns
// of a person who stands still for static scene (Nearest-point: the same
// surface is there again sz/sp to sz/sp + dt later; Max-Distance: nothing was
// ever seen behind them). So SDAT gives no track for a person standing still,
// and a walker who passes beside them is tracked as if they were not there;
// a walker who stops is lost while standing. After a pause of 0.7 s the
// semi-global pass bridges the gap (with gap_data_term: the walker's last and
// first steps, partly static to Nearest-point, leave moving points in it); after
// 3 s the walker comes back as a new identity: the gap is longer than
// max_gap_windows, and Eq. 6 would not bridge it anyway (its density term alone,
// lambda_track 60/s times the gap, outweighs the lambda_traj one link saves).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "tests/trackers/sdat_cylinder_scene.h"
#include "trackers/sdat/sdat_tracker.h"

namespace footfall {
namespace {

using Path = testing::CentrePath;

constexpr double kRadiusM = 0.2;  // half a tall adult's shoulder breadth (docs/bodies.md)
constexpr double kSpeedMps = 1.3;

struct SceneRun {
  std::vector<Track> tracks;
  std::vector<int> returns_on;  // per person id (index 0 unused)
  std::vector<int> moving_on;   // of them labelled moving
};

SceneRun TrackScene(const std::vector<Path>& persons, int num_sweeps, const SdatConfig& config) {
  SceneRun run;
  run.returns_on.assign(persons.size() + 1, 0);
  run.moving_on.assign(persons.size() + 1, 0);
  SdatTracker tracker(config, 1, [&](const LabelledSweep& l) {
    for (std::size_t i = 0; i < l.sweep.returns.size(); ++i) {
      const HitLabel& label = l.sweep.returns[i].label;
      if (label.kind != HitKind::kPerson) continue;
      ++run.returns_on[label.id];
      run.moving_on[label.id] += l.moving[i];
    }
  });
  // The scene of sdat_cylinder_scene.h, people of radius kRadiusM.
  for (const LaserSweep& s : testing::CylinderSweeps(persons, kRadiusM, num_sweeps)) {
    tracker.AddSweep(s);
  }
  run.tracks = tracker.Finish();
  for (const Track& t : run.tracks) {
    std::printf("track %d: %.1f-%.1f s, (%.2f, %.2f) to (%.2f, %.2f)\n", t.id,
                t.samples.front().t_s, t.samples.back().t_s, t.samples.front().p_W.x(),
                t.samples.front().p_W.y(), t.samples.back().p_W.x(), t.samples.back().p_W.y());
  }
  return run;
}

// Person S stands at (5, 0) for the whole 10 s, swaying 2 cm (a standing
// body is not rigid; the Nearest-point radius is 0.2 m). Walker W walks +y at
// 1.3 m/s along x = 4, from y = -6.5 at t = 0 to 6.5 at 10 s: 1 m from S's
// centre at t = 5 s, between S and the scanner, so that W hides S for about
// 0.3 s (W's 5.7 degrees at 1.3 m / 4 m) and S reappears behind W.
Eigen::Vector2d Standing(double t_s) {
  return {5.0 + 0.02 * std::sin(2 * M_PI * t_s / 2.3), 0.02 * std::cos(2 * M_PI * t_s / 3.1)};
}
Eigen::Vector2d Passing(double t_s) { return {4.0, -6.5 + kSpeedMps * t_s}; }

// S gives no track, and W one track over the whole run that stays on W: at
// every control point within 0.2 m of W's centre (the seen centre is 2 r / pi
// = 0.13 m towards the scanner, plus the fit's noise), never nearer to S.
// S is seen throughout (thousands of returns), so "no track" is not "not
// seen": under 1 % of S's returns are labelled moving (the returns just after
// W uncovers S still have neighbours from before it was hidden, 0.3 s <
// sz/sp). Fails if a standing person's points were taken for moving (with
// min_track_displacement_m 0, a track on S), or if W's track jumped onto S
// or broke where W hides S.
TEST(SdatStandingPersonTest, StandingPersonGivesNoTrackAndDoesNotDisturbAPasserBy) {
  SdatConfig config;
  config.num_threads = 1;
  const SceneRun run = TrackScene({Standing, Passing}, 100, config);
  std::printf("S: %d of %d returns moving; W: %d of %d\n", run.moving_on[1], run.returns_on[1],
              run.moving_on[2], run.returns_on[2]);
  EXPECT_GT(run.returns_on[1], 10000) << "S is in view all the time";
  EXPECT_LT(run.moving_on[1], 0.01 * run.returns_on[1]);
  ASSERT_EQ(run.tracks.size(), 1u) << "one track, W's";
  const Track& w = run.tracks[0];
  // The first window and the sweeps of Eq. 1 without a past take up to 1 s.
  EXPECT_LT(w.samples.front().t_s, 1.01);
  EXPECT_GT(w.samples.back().t_s, 9.0);
  for (const TrackSample& s : w.samples) {
    EXPECT_LT((s.p_W - Passing(s.t_s)).norm(), 0.2) << "at " << s.t_s << " s";
    EXPECT_GT((s.p_W - Standing(s.t_s)).norm(), 0.7) << "at " << s.t_s << " s";
  }
}

// The same scene, with the displacement filter off: still no track on S, as
// S's returns are static to Nearest-point; what keeps S out is detection, not
// the filter that removes fences (min_track_displacement_m).
TEST(SdatStandingPersonTest, NoTrackOnTheStandingPersonWithoutTheDisplacementFilter) {
  SdatConfig config;
  config.num_threads = 1;
  config.min_track_displacement_m = 0.0;
  const SceneRun run = TrackScene({Standing, Passing}, 100, config);
  for (const Track& t : run.tracks) {
    int near_s = 0;
    for (const TrackSample& s : t.samples) near_s += (s.p_W - Standing(s.t_s)).norm() < 0.5;
    EXPECT_EQ(near_s, 0) << "track " << t.id << " sits on S";
  }
}

// Walker G walks +x at 1.3 m/s along y = -4 from x = -6 at t = 0, stands
// still at x = -0.8 from t = 4 s for stop_s, then walks on.
constexpr double kStopBeginS = 4.0;
Path StopAndGo(double stop_s) {
  return [stop_s](double t_s) -> Eigen::Vector2d {
    const double walked_s = std::min(t_s, kStopBeginS) + std::max(0.0, t_s - kStopBeginS - stop_s);
    return {-6.0 + kSpeedMps * walked_s, -4.0};
  };
}

// A pause of 0.7 s: one track over the whole 10 s, on G at every control
// point (0.25 m: the seen centre's 0.13 m plus the fit's noise).
// Nearest-point loses G from about 3.5 to 5 s (the last and first steps are
// within 0.2 m of where G stands, so only part of their returns are moving:
// too few for a tracklet); the straight link across those 1.5 s costs
// lambda_track 90 and about 90 of smoothness (G covers 1.04 m in the 1.5 s,
// 0.69 m/s against 1.3), more than lambda_traj 150 saves, and the gap's
// unexplained moving points pay the rest. Measured: with gap_data_term off,
// two tracks (0-3.5 s, 5-10 s); a pause of 0.5 s is bridged either way, one
// of 1 s by neither (two tracks, 0-3.5 s and 5.5-10 s: the gap's points, at
// most lambda_track gap_data_bin_s a bin, do not pay for its 2 s).
TEST(SdatStandingPersonTest, WalkerWhoPausesForAMomentKeepsOneTrack) {
  SdatConfig config;
  config.num_threads = 1;
  const Path g = StopAndGo(0.7);
  const SceneRun run = TrackScene({g}, 100, config);
  ASSERT_EQ(run.tracks.size(), 1u);
  const Track& t = run.tracks[0];
  EXPECT_LT(t.samples.front().t_s, 1.01);
  EXPECT_GT(t.samples.back().t_s, 9.0);
  for (const TrackSample& s : t.samples) {
    EXPECT_LT((s.p_W - g(s.t_s)).norm(), 0.25) << "at " << s.t_s << " s";
  }
}

// A stop of 3 s: two tracks, each on G, the first up to where G stops, the
// second from where G walks on, and no track while G stands. Measured: 0-3.5
// s and 7.5-10 s; the 4 s gap between them is beyond max_gap_windows (2 s),
// and by Eq. 6 a link should not bridge it: it costs lambda_track 60 * 4 =
// 240 of density and 150 * 0.5 * 2 * 1.3 * 3 / 4 = 146 of smoothness (G
// covers 1.3 m in the 4 s), and saves lambda_traj 150. Fails if the tracker
// bridged the stop, or lost either walking part.
TEST(SdatStandingPersonTest, WalkerWhoStopsForThreeSecondsComesBackAsANewTrack) {
  SdatConfig config;
  config.num_threads = 1;
  constexpr double kStopEndS = kStopBeginS + 3.0;
  const Path g = StopAndGo(3.0);
  const SceneRun run = TrackScene({g}, 100, config);
  std::printf("G: %d of %d returns moving\n", run.moving_on[1], run.returns_on[1]);
  ASSERT_EQ(run.tracks.size(), 2u);
  const Track& before = run.tracks[0];
  const Track& after = run.tracks[1];
  // Seen moving until the stop (less the window that holds it) and from a
  // window after the restart (Eq. 1 needs sz/sp of walking before a return
  // is moving again).
  EXPECT_LT(before.samples.front().t_s, 1.01);
  EXPECT_GT(before.samples.back().t_s, kStopBeginS - 1.01);
  EXPECT_LE(before.samples.back().t_s, kStopBeginS + 0.5);
  EXPECT_GE(after.samples.front().t_s, kStopEndS - 0.5);
  EXPECT_LT(after.samples.front().t_s, kStopEndS + 1.01);
  EXPECT_GT(after.samples.back().t_s, 9.0);
  for (const Track* t : {&before, &after}) {
    for (const TrackSample& s : t->samples) {
      EXPECT_LT((s.p_W - g(s.t_s)).norm(), 0.25) << "track " << t->id << " at " << s.t_s;
    }
  }
}

}  // namespace
}  // namespace footfall
