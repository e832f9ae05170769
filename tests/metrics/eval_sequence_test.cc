#include "metrics/eval_sequence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "metrics/score.h"
#include "tests/metrics/metrics_test_util.h"

namespace footfall {
namespace {

using testing_util::WorldConfig;
using testing_util::WorldGt;
using testing_util::WorldTracks;

TEST(BoxIouTest, Values) {
  const ImageBox a{0, 0, 10, 10};
  EXPECT_DOUBLE_EQ(BoxIou(a, a), 1.0);
  // Intersection 100, union 100 + 200 - 100 = 200.
  EXPECT_DOUBLE_EQ(BoxIou(a, {0, 0, 10, 20}), 0.5);
  // Intersection 5 x 10 = 50, union 100 + 100 - 50 = 150.
  EXPECT_DOUBLE_EQ(BoxIou(a, {5, 0, 10, 10}), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(BoxIou(a, {10, 0, 10, 10}), 0.0);  // touching edges
  EXPECT_DOUBLE_EQ(BoxIou(a, {20, 20, 5, 5}), 0.0);
  EXPECT_DOUBLE_EQ(BoxIou(a, {2, 2, 0, 5}), 0.0);  // empty box
}

TEST(BuildEvalSequencesTest, GridFindsTheSamePairsAsBruteForce) {
  // 60 objects and 60 tracks in a 6 m square (3600 candidate pairs, so the grid
  // path is used); every pair within max(threshold, HOTA zero distance) = 0.7 m
  // must be found, with its distance.
  const unsigned seed = 4242;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::string gt, tracks;
  std::vector<std::pair<double, double>> g(60), t(60);
  for (int k = 0; k < 60; ++k) {
    g[k] = {coordinate(rng), coordinate(rng)};
    t[k] = {coordinate(rng), coordinate(rng)};
    gt += "0," + std::to_string(k + 1) + "," + std::to_string(g[k].first) + "," +
          std::to_string(g[k].second) + "\n";
    tracks += "0," + std::to_string(k + 1) + "," + std::to_string(t[k].first) + "," +
              std::to_string(t[k].second) + "\n";
  }
  const DetectionTable gt_table = WorldGt(gt);
  const DetectionTable track_table = WorldTracks(tracks);
  MatchCriterion criterion;
  criterion.threshold_m = 0.5;
  criterion.hota_zero_distance_m = 0.7;
  const std::vector<GtRole> roles(gt_table.rows.size(), GtRole::kScored);
  const EvalSequence s =
      BuildEvalSequences(gt_table, track_table, {roles}, criterion, Convention::kClear, {})[0];
  std::size_t expected = 0;
  for (const Detection& a : gt_table.rows) {
    for (const Detection& b : track_table.rows) {
      const double d =
          std::sqrt((a.x_m - b.x_m) * (a.x_m - b.x_m) + (a.y_m - b.y_m) * (a.y_m - b.y_m));
      if (d <= 0.7) ++expected;
    }
  }
  ASSERT_GT(expected, 10u);  // the test means something
  EXPECT_EQ(s.pairs.size(), expected);
  for (const NearPair& p : s.pairs) {
    const Detection& a = gt_table.rows[p.gt];
    const Detection& b = track_table.rows[p.track];
    EXPECT_DOUBLE_EQ(p.value, std::hypot(a.x_m - b.x_m, a.y_m - b.y_m));
    EXPECT_LE(p.value, 0.7);
  }
}

TEST(BuildEvalSequencesTest, IgnoredClassRemovesItsTrack) {
  // Person 1 at x = 0 with track a; vehicle 2 at x = 5 with track b; track c
  // alone at (20, 20).
  const DetectionTable gt =
      ParseFootfallCsv("frame,id,class,x_m,y_m\n0,1,person,0,0\n0,2,vehicle,5,0\n", "gt.csv",
                       TableRole::kGroundTruth);
  const DetectionTable tracks = WorldTracks("0,1,0,0\n0,2,5,0\n0,3,20,20\n");
  ScoreConfig config = WorldConfig(Convention::kClear);
  // Vehicles neither scored nor ignored: b is a false positive, as is c.
  ClearMotResult r = Score(gt, tracks, config).all.clear;
  EXPECT_EQ(r.matches, 1);
  EXPECT_EQ(r.false_positives, 2);
  // Vehicles ignored: b matched the ignored vehicle and is removed; only c is FP.
  config.ignore_classes = {"vehicle"};
  const ScoreReport report = Score(gt, tracks, config, true);
  EXPECT_EQ(report.all.clear.false_positives, 1);
  EXPECT_EQ(report.all.clear.num_tracks, 2);
  ASSERT_FALSE(report.all.events.empty());
  EXPECT_EQ(report.all.events.back().type, EventType::kIgnored);
  EXPECT_EQ(report.all.events.back().gt_id, 2);
  // Both classes scored: 2 matches, 1 FP.
  config.ignore_classes.clear();
  config.classes = {"person", "vehicle"};
  r = Score(gt, tracks, config).all.clear;
  EXPECT_EQ(r.matches, 2);
  EXPECT_EQ(r.false_positives, 1);
}

TEST(BuildEvalSequencesTest, RoiPolygon) {
  // ROI: the square [0, 10] x [0, 10]. Object 1 inside (5, 5) with track a;
  // object 2 outside (15, 5) with track b; track c outside alone (30, 30); track d
  // inside alone (2, 8).
  const DetectionTable gt = WorldGt("0,1,5,5\n0,2,15,5\n");
  const DetectionTable tracks = WorldTracks("0,1,5,5\n0,2,15,5\n0,3,30,30\n0,4,2,8\n");
  ScoreConfig config = WorldConfig(Convention::kClear);
  config.roi = RoiSource::kPolygon;
  config.roi_polygon = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  // Object 2 is ignored and b with it; c is outside and matched nothing: removed;
  // d is inside: FP. TP = 1, FP = 1, FN = 0.
  for (Convention c : {Convention::kClear, Convention::kMotChallenge}) {
    config.convention = c;
    const ClearMotResult r = Score(gt, tracks, config).all.clear;
    EXPECT_EQ(r.num_gt, 1);
    EXPECT_EQ(r.matches, 1);
    EXPECT_EQ(r.false_positives, 1);
    EXPECT_EQ(r.false_negatives, 0);
  }
}

TEST(BuildEvalSequencesTest, RoiPolygonInPixelsForBoxes) {
  // Matching boxes, the polygon is in pixels and tested at a box's bottom
  // centre: region x in [0, 200], y in [300, 500]. Object 1's box (50, 200, 40,
  // 120) stands at (70, 320): inside; object 2's (400, 250, 40, 120) at (420,
  // 370): outside, ignored with its track. Track 3 stands at (20 + 10, 90 + 60)
  // = (30, 150): outside and unmatched, removed. TP = 1, FP = 0, FN = 0.
  const DetectionTable gt = ParseMotChallenge(
      "1,1,50,200,40,120,1,1,1\n1,2,400,250,40,120,1,1,1\n", "gt.txt", TableRole::kGroundTruth);
  const DetectionTable tracks = ParseMotChallenge(
      "1,1,50,200,40,120,1\n1,2,400,250,40,120,1\n1,3,20,90,20,60,1\n", "res.txt",
      TableRole::kTracks);
  ScoreConfig config;
  config.roi = RoiSource::kPolygon;
  config.roi_polygon = {{0, 300}, {200, 300}, {200, 500}, {0, 500}};
  const ClearMotResult r = Score(gt, tracks, config).all.clear;
  EXPECT_EQ(r.num_gt, 1);
  EXPECT_EQ(r.matches, 1);
  EXPECT_EQ(r.false_positives, 0);
  EXPECT_EQ(r.false_negatives, 0);
}

TEST(BuildEvalSequencesTest, MotChallengeVisibilityMakesTheObservableSet) {
  // Object 1 fully hidden (visibility 0) in frame 2, 0.3 visible in frame 3;
  // object 2 visible throughout. Tracks follow both in every frame. "all" scores
  // 6 rows; "observable" ignores object 1 in frame 2 (0 is not above 0) and its
  // track there: 5 rows, 5 matches, no FP. Above 0.5, frame 3's 0.3 goes too: 4.
  const DetectionTable gt = ParseMotChallenge(
      "1,1,0,0,10,10,1,1,1\n1,2,50,0,10,10,1,1,1\n"
      "2,1,0,0,10,10,1,1,0\n2,2,50,0,10,10,1,1,0.9\n"
      "3,1,0,0,10,10,1,1,0.3\n3,2,50,0,10,10,1,1,1\n",
      "gt.txt", TableRole::kGroundTruth);
  const DetectionTable tracks = ParseMotChallenge(
      "1,1,0,0,10,10,1\n1,2,50,0,10,10,1\n2,1,0,0,10,10,1\n2,2,50,0,10,10,1\n"
      "3,1,0,0,10,10,1\n3,2,50,0,10,10,1\n",
      "res.txt", TableRole::kTracks);
  ScoreConfig config;
  ScoreReport report = Score(gt, tracks, config);
  EXPECT_EQ(report.all.clear.num_gt, 6);
  ASSERT_TRUE(report.observable.has_value());
  EXPECT_EQ(report.observable->clear.num_gt, 5);
  EXPECT_EQ(report.observable->clear.matches, 5);
  EXPECT_EQ(report.observable->clear.false_positives, 0);
  config.visibility_above = 0.5;
  EXPECT_EQ(Score(gt, tracks, config).observable->clear.num_gt, 4);
}

TEST(BuildEvalSequencesTest, RoiColumnAndObservable) {
  // Two objects; object 2 is outside the ROI in frame 0 (in_roi 0) and has no
  // laser return in frame 1. Tracks follow both objects in both frames.
  const DetectionTable gt = ParseFootfallCsv(
      "frame,id,x_m,y_m,in_roi,returns_lda1,returns_lda2\n"
      "0,1,0,0,1,3,0\n0,2,5,0,0,2,2\n"
      "1,1,0,0,1,0,1\n1,2,5,0,1,0,0\n",
      "gt.csv", TableRole::kGroundTruth);
  const DetectionTable tracks = WorldTracks("0,1,0,0\n0,2,5,0\n1,1,0,0\n1,2,5,0\n");
  ScoreConfig config = WorldConfig(Convention::kClear);
  // No ROI: "all" scores 4 rows, 4 matches; "observable" ignores object 2 in
  // frame 1 (0 + 0 returns) and drops its track there: 3 rows, 3 matches, no FP.
  ScoreReport report = Score(gt, tracks, config);
  EXPECT_EQ(report.all.clear.num_gt, 4);
  ASSERT_TRUE(report.observable.has_value());
  EXPECT_EQ(report.observable->clear.num_gt, 3);
  EXPECT_EQ(report.observable->clear.matches, 3);
  EXPECT_EQ(report.observable->clear.false_positives, 0);
  // Object 1 in frame 1 has 0 + 1 = 1 return: observable at the default 1;
  // with --min-returns 2 it is ignored too: 2 rows.
  config.min_returns = 2;
  EXPECT_EQ(Score(gt, tracks, config).observable->clear.num_gt, 2);
  config.min_returns = 1;
  // ROI from the column: object 2 in frame 0 is ignored in both sets.
  config.roi = RoiSource::kGtColumn;
  report = Score(gt, tracks, config);
  EXPECT_EQ(report.all.clear.num_gt, 3);
  EXPECT_EQ(report.all.clear.false_positives, 0);
  EXPECT_EQ(report.observable->clear.num_gt, 2);
}

TEST(BuildEvalSequencesTest, NoVisibilityColumnsNoObservableSet) {
  const ScoreReport report =
      Score(WorldGt("0,1,0,0\n"), WorldTracks("0,1,0,0\n"), WorldConfig(Convention::kClear));
  EXPECT_FALSE(report.observable.has_value());
  EXPECT_NE(report.observable_note.find("visibility"), std::string::npos);
}

}  // namespace
}  // namespace footfall
