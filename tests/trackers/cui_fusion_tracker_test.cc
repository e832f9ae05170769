#include "trackers/cui/cui_fusion_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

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
};

SceneRun RunScene(double change_s, const CuiFusionConfig& fusion_config = {}) {
  Scene scene;
  const Walker walker{.start_W = {-3.0, 3.0}, .velocity_W = {1.2, 0.0}, .step_s = 0.35};
  scene.walkers.push_back(walker);
  scene.walls.push_back({{-10, 7}, {10, 7}});
  scene.noise_sigma_m = 0.01;
  std::mt19937 rng(11);
  std::vector<LaserScan> scans =
      CastAll(scene, {Scanner{.id = 0, .p_W = {0.0, -1.0}, .yaw_deg = 90.0}}, kDurationS, &rng);
  for (LaserScan& scan : scans) {
    if (scan.t_end_s < kGapFromS || scan.t_end_s > kGapToS) continue;
    for (LaserReturn& r : scan.returns) {
      if (r.label.kind == HitKind::kPerson) r.has_return = false;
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
    PaintedPerson p{.ground_W = walker.Body(t_s)};
    if (t_s >= change_s)
      p = {.ground_W = walker.Body(t_s), .shirt = {30, 160, 40}, .trousers = {200, 200, 60}};
    fusion.AddImage(PaintImage(camera, {p}, t_s, k));
  }
  for (; next_scan < scans.size(); ++next_scan) {
    laser.AddScan(scans[next_scan]);
    fusion.AddScan(scans[next_scan]);
  }
  run.laser_only = laser.Finish();
  run.fused = fusion.Finish();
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
