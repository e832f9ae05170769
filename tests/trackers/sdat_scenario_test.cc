// SDAT end to end on a simulated scene: SUMO crowd -> HDL-64E (Embree) -> SDAT ->
// CLEAR MOT against exact ground truth, and the point-level Table 1 of both
// detectors against the exact return labels.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "sdat_plaza_scene.h"

#include "metrics/detections.h"
#include "metrics/point_labels.h"
#include "metrics/score.h"
#include "trackers/sdat/detection_labels.h"
#include "trackers/sdat/max_distance.h"
#include "trackers/sdat/sdat_tracker.h"
#include "trackers/tracks.h"

namespace footfall {
namespace {

constexpr double kFromS = 14.0;     // people have walked in by then
constexpr double kDurationS = 10.0;

// The plaza of sdat_plaza_scene.h, simulated once for both tests.
const testing::SimulatedPlaza& Simulate() {
  static const testing::SimulatedPlaza simulated = testing::SimulatePlaza(kFromS, kDurationS);
  return simulated;
}

// MOTA of SDAT's tracks against ground truth (CLEAR convention, 0.5 m, all
// persons present: the tracker has to find people it barely sees, too).
//
// Threshold: measured 0.80 (docs/sdat.md). Where the rest goes: every track
// starts at the end of its first 0.5 s window and the first sweeps only have
// future neighbours, so each person costs about 0.5-1 s of misses at the
// start of the run and after each occlusion; the estimated centre is that of
// the near side the scanner sees, 0.1-0.15 m short of the body's centre. The
// bound 0.6 leaves room for SUMO and Embree changes, and still fails when
// identities swap or a track is lost for seconds.
TEST(SdatScenarioTest, TracksAPlazaCrowdWithMotaAboveThreshold) {
  const testing::SimulatedPlaza& sim = Simulate();
  ASSERT_GT(sim.sweeps.size(), 90u);
  SdatTracker tracker(SdatConfig{}, 1);
  const auto start = std::chrono::steady_clock::now();
  for (const LaserSweep& s : sim.sweeps) tracker.AddSweep(s);
  const std::vector<Track> tracks = tracker.Finish();
  const double track_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream csv;
  WriteTracksCsv(csv, tracks, 10.0, kFromS + kDurationS);
  const DetectionTable gt = ParseFootfallCsv(sim.gt_csv, "gt.csv", TableRole::kGroundTruth);
  const DetectionTable tr = ParseFootfallCsv(csv.str(), "tracks.csv", TableRole::kTracks);
  const ScoreReport report = Score(gt, tr, ScoreConfig{});
  const ClearMotResult& m = report.all.clear;
  const SdatStats& st = tracker.stats();
  std::printf("simulated %zu sweeps in %.1f s; SDAT %.2f s (detection %.2f, RANSAC %.2f, "
              "association %.3f) for %.0f s of data\n",
              sim.sweeps.size(), sim.simulate_s, track_s, st.detection_s, st.ransac_s,
              st.association_s, kDurationS);
  std::printf("%zu tracks, %lld tracklets; gt ids %lld rows %lld: MOTA %.3f MOTP %.3f m, "
              "FN %lld FP %lld IDSW %lld\n",
              tracks.size(), static_cast<long long>(st.tracklets),
              static_cast<long long>(m.num_gt_ids), static_cast<long long>(m.num_gt), m.mota,
              m.motp, static_cast<long long>(m.false_negatives),
              static_cast<long long>(m.false_positives), static_cast<long long>(m.id_switches));
  EXPECT_GE(m.num_gt_ids, 3);
  EXPECT_GT(m.mota, 0.6);
  EXPECT_LT(m.motp, 0.2);
}

// Table 1 of the paper, on the same simulated sweeps: Max-Distance finds
// (nearly) every moving return, Nearest-point fewer (a foot in stance stands
// still for a third of a second, and a leg passes where the other was); both
// precisions are measured and printed, with no penetrable objects in this
// scene Max-Distance's precision stays high.
TEST(SdatScenarioTest, PointLevelDetectionOfBothMethods) {
  const testing::SimulatedPlaza& sim = Simulate();
  for (const std::string detector : {"nearest_point", "max_distance"}) {
    SdatConfig config;
    config.detector = detector;
    std::vector<PointLabel> labels;
    SdatTracker tracker(config, 1, [&](const LabelledSweep& l) { AppendPointLabels(l, &labels); });
    for (const LaserSweep& s : sim.sweeps) tracker.AddSweep(s);
    tracker.Finish();
    const PointLabelResult r = ScorePointLabels(labels);
    std::printf("%s: R %.3f P %.3f F1 %.3f (%lld returns, %lld moving)\n", detector.c_str(),
                r.recall, r.precision, r.f1, static_cast<long long>(r.num_points),
                static_cast<long long>(r.true_moving + r.missed_moving));
    EXPECT_GT(r.recall, detector == "max_distance" ? 0.8 : 0.4);
    EXPECT_GT(r.precision, 0.5);
  }
}

}  // namespace
}  // namespace footfall
