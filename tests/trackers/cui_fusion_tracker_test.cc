#include "trackers/cui/cui_fusion_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <random>
#include <vector>

#include "base/input_error.h"

#include "cui_image_util.h"
#include "cui_test_util.h"

namespace footfall {
namespace {

using testing::CastAll;
using testing::PaintedPerson;
using testing::PaintImage;
using testing::Rgb8;
using testing::Scanner;
using testing::Scene;
using testing::TestCamera;
using testing::Walker;

constexpr double kDurationS = 7.0;
constexpr double kFps = 15.0;
// The laser loses the walker's feet in this window (an occluder at the floor):
// its trajectory coasts for max_coast_s (0.5 s) and ends, and a new one is
// seeded after the window: two laser fragments of one person.
constexpr double kGapFromS = 3.0, kGapToS = 4.2;

// One person walking east along y = 3 at 1.2 m/s in front of a wall, one
// LD-A at (0, -1) looking north, 1 cm range noise; the test camera films it.
// From `change_s` on, the camera shows a differently dressed person in the
// same place (so the laser fragment after the gap is someone else to vision).
struct SceneRun {
  std::vector<Track> laser_only;
  std::vector<Track> fused;
  int relinks{0};
  Walker walker;
};

// With `hidden_until_s` after kGapFromS, the laser loses the walker until
// then instead of kGapToS, and the camera does not show them either (behind
// something that hides the whole body).
// With `one_foot_from_s` inside the gap, the laser sees the walker's foot 0
// again from then to the gap's end, but not foot 1: too little to seed a
// trajectory (a seed needs step candidates, pairs of feet); and the camera
// shows the walker ever farther along its line of sight than they are, up to
// kDepthErrorM at the gap's end, as vision's own error along it drifts
// (CuiFusionConfig::free_foot_gate_m).
constexpr double kDepthErrorM = 0.8;
SceneRun RunScene(double change_s, const CuiFusionConfig& fusion_config = {},
                  std::optional<double> hidden_until_s = std::nullopt,
                  std::optional<double> one_foot_from_s = std::nullopt) {
  const double gap_to_s = hidden_until_s.value_or(kGapToS);
  Scene scene;
  const Walker walker{.start_W = {-3.0, 3.0}, .velocity_W = {1.2, 0.0}, .step_s = 0.35};
  scene.walkers.push_back(walker);
  scene.walls.push_back({{-10, 7}, {10, 7}});
  scene.noise_sigma_m = 0.01;
  std::mt19937 rng(11);
  std::vector<LaserScan> scans =
      CastAll(scene, {Scanner{.id = 0, .p_W = {0.0, -1.0}, .yaw_deg = 90.0}}, kDurationS, &rng);
  for (LaserScan& scan : scans) {
    if (scan.t_end_s < kGapFromS || scan.t_end_s > gap_to_s) continue;
    const bool one_foot = one_foot_from_s && scan.t_end_s >= *one_foot_from_s;
    for (LaserReturn& r : scan.returns) {
      if (r.label.kind != HitKind::kPerson) continue;
      const double to_foot_0_m = (r.p_W.head<2>() - walker.Foot(0, r.t_s)).norm();
      if (!one_foot || to_foot_0_m > 0.1) r.has_return = false;
    }
  }
  const CameraCalibration camera = TestCamera();
  SceneRun run;
  CuiLaserTracker laser(CuiLaserConfig{});
  CuiFusionTracker fusion(CuiLaserConfig{}, fusion_config, camera);
  std::size_t next_scan = 0;
  for (int k = 0; k / kFps <= kDurationS; ++k) {
    const double t_s = k / kFps;
    for (; next_scan < scans.size() && scans[next_scan].t_end_s <= t_s; ++next_scan) {
      laser.AddScan(scans[next_scan]);
      fusion.AddScan(scans[next_scan]);
    }
    Eigen::Vector2d seen_W = walker.Body(t_s);
    if (one_foot_from_s && t_s >= *one_foot_from_s && t_s <= gap_to_s) {
      const double drift = (t_s - *one_foot_from_s) / (gap_to_s - *one_foot_from_s);
      seen_W += drift * kDepthErrorM * (seen_W - camera.position_W().head<2>()).normalized();
    }
    PaintedPerson p{.ground_W = seen_W};
    if (t_s >= change_s)
      p = {.ground_W = seen_W, .shirt = {30, 160, 40}, .trousers = {200, 200, 60}};
    const bool hidden = hidden_until_s && t_s >= kGapFromS && t_s <= *hidden_until_s;
    fusion.AddImage(
        PaintImage(camera, hidden ? std::vector<PaintedPerson>{} : std::vector{p}, t_s, k));
  }
  for (; next_scan < scans.size(); ++next_scan) {
    laser.AddScan(scans[next_scan]);
    fusion.AddScan(scans[next_scan]);
  }
  run.laser_only = laser.Finish();
  run.fused = fusion.Finish();
  run.walker = walker;
  run.relinks = fusion.relinks();
  return run;
}

TEST(CuiFusionTrackerTest, AppearanceJoinsTheLaserFragmentsOfOnePerson) {
  const SceneRun run = RunScene(/*change_s=*/1e9);
  // The baseline breaks at the gap.
  ASSERT_EQ(run.laser_only.size(), 2u);
  EXPECT_LT(run.laser_only[0].samples.back().t_s, kGapToS);
  EXPECT_GT(run.laser_only[1].samples.front().t_s, kGapToS);
  // The fusion keeps one object: vision carries it through the gap, and the
  // second laser fragment is matched to its appearance.
  ASSERT_EQ(run.fused.size(), 1u);
  EXPECT_EQ(run.relinks, 1);
  const Track& t = run.fused.front();
  EXPECT_LT(t.samples.front().t_s, 2.5);  // seeded after the 2 s of background learning
  EXPECT_GT(t.samples.back().t_s, kDurationS - 0.1);
  const Walker walker{.start_W = {-3.0, 3.0}, .velocity_W = {1.2, 0.0}, .step_s = 0.35};
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    // Active at every camera frame (no gap in its samples) ...
    if (i > 0) {
      EXPECT_NEAR(t.samples[i].t_s - t.samples[i - 1].t_s, 1 / kFps, 1e-6);
    }
    // ... and on the walker: a feet midpoint half a step off the body, plus
    // mean-shift's depth error while vision alone carries it (see
    // CuiMeanShiftTest): 0.35 m.
    EXPECT_LT((t.samples[i].p_W - walker.Body(t.samples[i].t_s)).norm(), 0.35)
        << "t = " << t.samples[i].t_s;
  }
}

// Both sensors lose the walker for 2.5 s: the object turns inactive and dies
// after inactive_timeout_s (1.5 s), long before the laser finds the walker
// again. Remembered for relink_memory_s, it is re-linked by appearance when the
// second laser fragment starts; the paper's fusion (no memory) gives two tracks.
TEST(CuiFusionTrackerTest, ADeadObjectIsRelinkedWithinTheMemory) {
  constexpr double kHiddenUntilS = 5.5;
  const SceneRun run = RunScene(/*change_s=*/1e9, CuiFusionConfig{}, kHiddenUntilS);
  ASSERT_EQ(run.laser_only.size(), 2u);
  ASSERT_EQ(run.fused.size(), 1u);
  EXPECT_EQ(run.relinks, 1);
  EXPECT_GT(run.fused.front().samples.back().t_s, kDurationS - 0.1);
  CuiFusionConfig paper;
  paper.relink_memory_s = 0;
  const SceneRun without = RunScene(/*change_s=*/1e9, paper, kHiddenUntilS);
  EXPECT_EQ(without.fused.size(), 2u);
  EXPECT_EQ(without.relinks, 0);
}

// Mean-shift lands a few centimetres to decimetres off the predicted feet (its
// depth error, CuiMeanShiftTest); with a neighbourhood smaller than that no
// result is an observation, and nothing carries the object through the laser
// gap: its track has a hole there (the default's is whole, test above).
TEST(CuiFusionTrackerTest, AMeanShiftResultBeyondTheNeighbourhoodIsNoObservation) {
  CuiFusionConfig config;
  config.vision_max_offset_m = 1e-4;
  const SceneRun run = RunScene(/*change_s=*/1e9, config);
  ASSERT_FALSE(run.fused.empty());
  int in_gap = 0;
  for (const Track& t : run.fused) {
    for (const TrackSample& s : t.samples) {
      // After the laser trajectory's coasting (max_coast_s, 0.5 s), before it is back.
      if (s.t_s > kGapFromS + 0.6 && s.t_s < kGapToS) ++in_gap;
    }
  }
  EXPECT_EQ(in_gap, 0);
}

// Mean distance from the walker over [from_s, to_s] of the one fused track.
double FusedErrorM(const SceneRun& run, double from_s, double to_s) {
  EXPECT_EQ(run.fused.size(), 1u);
  if (run.fused.empty()) return 0.0;
  double sum_m = 0.0;
  int n = 0;
  for (const TrackSample& s : run.fused.front().samples) {
    if (s.t_s < from_s || s.t_s > to_s) continue;
    sum_m += (s.p_W - run.walker.Body(s.t_s)).norm();
    ++n;
  }
  EXPECT_GE(n, 5);
  return sum_m / std::max(n, 1);
}

// The laser trajectory ends in the gap (0.5 s of coasting) and one foot comes
// back at 3.7 s, which no trajectory takes, while vision sees the walker
// drift away along its line of sight: with free_foot_gate_m the object that vision holds
// takes the foot as its laser observation and stays near the walker, without
// it (the paper's) it follows vision off.
TEST(CuiFusionTrackerTest, AnObjectHeldByVisionTakesAFootNoTrajectoryTook) {
  constexpr double kOneFootFromS = 3.7;
  const SceneRun with = RunScene(1e9, CuiFusionConfig{}, std::nullopt, kOneFootFromS);
  ASSERT_EQ(with.laser_only.size(), 2u);  // the foot alone started no trajectory
  CuiFusionConfig paper;
  paper.free_foot_gate_m = 0;
  const SceneRun without = RunScene(1e9, paper, std::nullopt, kOneFootFromS);
  const double with_m = FusedErrorM(with, kOneFootFromS + 0.2, kGapToS);
  const double without_m = FusedErrorM(without, kOneFootFromS + 0.2, kGapToS);
  EXPECT_GT(without_m, 0.25);
  // Measured 0.23 against 0.39 m: the foot is itself up to half a step off the body.
  EXPECT_LT(with_m, 0.7 * without_m) << "with " << with_m << " m, without " << without_m << " m";
}

TEST(CuiFusionTrackerTest, ADifferentlyDressedPersonIsNotJoined) {
  // The camera shows someone else from the start of the laser gap on.
  const SceneRun run = RunScene(/*change_s=*/kGapFromS);
  ASSERT_EQ(run.laser_only.size(), 2u);
  EXPECT_EQ(run.relinks, 0);
  ASSERT_EQ(run.fused.size(), 2u);
  // The first object lost both sensors at the gap; the second starts with
  // the second laser fragment.
  EXPECT_LT(run.fused[0].samples.back().t_s, kGapFromS + 0.1);
  EXPECT_GT(run.fused[1].samples.front().t_s, kGapToS);
}

// Situation II's neighbour rule (laser_conflict_neighbour_m). The camera shows
// walker A going east along y = 3 at 1.2 m/s; the laser sees A's feet so too
// until kErrFromS, then 0.4 m/s faster (the laser errs, as on the feet of
// someone else). Walker B, in other colours, walks at the laser's 1.6 m/s
// 1.5 m north of where the laser puts A; one LD-A west of both looks east
// (neither hides the other). Vision stays on A with P_M near 1, so the fused
// position stays near the camera's A and the laser result runs ahead of it:
// P_L < laser_conflict_confidence once it is more than 1.18 sigma (0.35 m)
// ahead, about 1 s after kErrFromS. Returns how many laser trajectories were
// unlinked for a conflict with `neighbour_m` as laser_conflict_neighbour_m.
// (B runs 1.5 m beside A rather than closer: at 0.45 m its feet fall within
// the laser's foot gate of A's and the laser no longer keeps two trajectories.)
int ConflictsWithNeighbourRule(double neighbour_m) {
  constexpr double kBesideM = 1.5;
  constexpr double kErrFromS = 3.5;
  const Walker seen{.start_W = {-3.0, 3.0}, .velocity_W = {1.2, 0.0}, .step_s = 0.35};
  // Where the laser sees A from kErrFromS on: at seen's place then, faster.
  const Walker erring{
      .start_W = {-3.0 - 0.4 * kErrFromS, 3.0}, .velocity_W = {1.6, 0.0}, .step_s = 0.35};
  Walker b = erring;
  b.start_W.y() += kBesideM;
  const Scanner scanner{.id = 0, .p_W = {-8.0, 3.0 + 0.5 * kBesideM}, .yaw_deg = 0.0};
  std::vector<LaserScan> scans;
  std::mt19937 rng(5);
  for (const bool before : {true, false}) {
    Scene scene;
    scene.walkers = {before ? seen : erring, b};
    scene.walls.push_back({{12, -5}, {12, 10}});
    scene.noise_sigma_m = 0.01;
    for (LaserScan& scan : CastAll(scene, {scanner}, kDurationS, &rng)) {
      if ((scan.t_end_s < kErrFromS) == before) scans.push_back(std::move(scan));
    }
  }
  const CameraCalibration camera = TestCamera();
  CuiFusionConfig config;
  config.laser_conflict_neighbour_m = neighbour_m;
  CuiFusionTracker fusion(CuiLaserConfig{}, config, camera);
  std::size_t next_scan = 0;
  for (int k = 0; k / kFps <= kDurationS; ++k) {
    const double t_s = k / kFps;
    for (; next_scan < scans.size() && scans[next_scan].t_end_s <= t_s; ++next_scan) {
      fusion.AddScan(scans[next_scan]);
    }
    fusion.AddImage(PaintImage(
        camera,
        {PaintedPerson{.ground_W = seen.Body(t_s)},
         PaintedPerson{
             .ground_W = b.Body(t_s), .shirt = {30, 160, 40}, .trousers = {200, 200, 60}}},
        t_s, k));
  }
  for (; next_scan < scans.size(); ++next_scan) fusion.AddScan(scans[next_scan]);
  const std::vector<Track> tracks = fusion.Finish();
  EXPECT_GE(tracks.size(), 2u);
  return fusion.conflicts();
}

TEST(CuiFusionTrackerTest, ALaserConflictUnlinksOnlyWithANeighbourWithinReach) {
  // The default 0.5 m (and 1 m): B, 1.5 m away, is no neighbour; the laser
  // trajectory stays with A's object although vision disagrees.
  EXPECT_EQ(ConflictsWithNeighbourRule(0.5), 0);
  EXPECT_EQ(ConflictsWithNeighbourRule(1.0), 0);
  // 2 m reaches B: the conflict unlinks the laser trajectory ...
  EXPECT_GE(ConflictsWithNeighbourRule(2.0), 1);
  // ... as does 0, no neighbour needed (the paper's unconditional rule).
  EXPECT_GE(ConflictsWithNeighbourRule(0.0), 1);
}

TEST(CuiFusionTrackerTest, RejectsImagesThatDoNotFitTheCalibration) {
  CuiFusionTracker fusion(CuiLaserConfig{}, CuiFusionConfig{}, TestCamera());
  CameraImage small{
      .camera = "cam", .frame = 0, .t_s = 0, .width_px = 320, .height_px = 240, .rgb = {}};
  small.rgb.resize(320 * 240 * 3);
  EXPECT_THROW(fusion.AddImage(small), InputError);
  fusion.AddImage(PaintImage(TestCamera(), {}, 1.0));
  EXPECT_THROW(fusion.AddImage(PaintImage(TestCamera(), {}, 1.0)), InputError);
}

}  // namespace
}  // namespace footfall
