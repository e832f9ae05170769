#include "metrics/score.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "base/input_error.h"
#include "tests/metrics/metrics_test_util.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testing_util::WorldGt;
using testing_util::WorldTracks;

TEST(ScoreConfigTest, DefaultsAreValid) {
  const ScoreConfig c;
  EXPECT_NO_THROW(c.ValidateOrThrow());
  EXPECT_EQ(c.convention, Convention::kClear);
  EXPECT_DOUBLE_EQ(c.threshold_m, 0.5);
  EXPECT_DOUBLE_EQ(c.iou_threshold, 0.5);
}

TEST(ScoreConfigTest, Rejections) {
  EXPECT_THAT([] { ScoreConfig{.threshold_m = 0}.ValidateOrThrow(); },
              ThrowsMessage<InputError>(
                  HasSubstr("--threshold: 0 is out of range; expected a distance in metres > 0")));
  EXPECT_THAT([] { ScoreConfig{.iou_threshold = 1.5}.ValidateOrThrow(); },
              ThrowsMessage<InputError>(HasSubstr("--iou-threshold: 1.5 is out of range")));
  EXPECT_THAT([] { ScoreConfig{.hota_zero_distance_m = -1.0}.ValidateOrThrow(); },
              ThrowsMessage<InputError>(HasSubstr("--hota-zero-distance: -1 is out of range")));
  EXPECT_THAT([] { ScoreConfig{.min_returns = 0}.ValidateOrThrow(); },
              ThrowsMessage<InputError>(HasSubstr("--min-returns: 0 is out of range")));
  const ScoreConfig two_vertices{.roi = RoiSource::kPolygon, .roi_polygon = {{0, 0}, {1, 1}}};
  EXPECT_THAT(
      [&] { two_vertices.ValidateOrThrow(); },
      ThrowsMessage<InputError>(HasSubstr("--roi: 2 vertices; expected a polygon of at least 3")));
  const ScoreConfig flat{.roi = RoiSource::kPolygon, .roi_polygon = {{0, 0}, {1, 1}, {2, 2}}};
  EXPECT_THAT([&] { flat.ValidateOrThrow(); }, ThrowsMessage<InputError>(HasSubstr("zero area")));
  EXPECT_THAT([] { ScoreConfig{.ignore_classes = {"person"}}.ValidateOrThrow(); },
              ThrowsMessage<InputError>(HasSubstr("'person' is also in --classes")));
  EXPECT_THAT([] { ScoreConfig{.mot_benchmark = "MOT18"}.ValidateOrThrow(); },
              ThrowsMessage<InputError>(HasSubstr("--mot-benchmark: 'MOT18' is not known")));
}

TEST(ScoreTest, MissingPositionsOrColumns) {
  const DetectionTable boxes =
      ParseFootfallCsv("frame,id,bb_left_px,bb_top_px,bb_width_px,bb_height_px\n0,1,0,0,1,1\n",
                       "tracks.csv", TableRole::kTracks);
  EXPECT_THAT([&] { Score(WorldGt("0,1,0,0\n"), boxes, ScoreConfig{}); },
              ThrowsMessage<InputError>(HasSubstr("tracks.csv: no world positions")));
  EXPECT_THAT([&] { Score(WorldGt("0,1,0,0\n"), boxes, ScoreConfig{.space = MatchSpace::kBox}); },
              ThrowsMessage<InputError>(HasSubstr("gt.csv: no image boxes")));
  EXPECT_THAT(
      [] {
        Score(WorldGt("0,1,0,0\n"), WorldTracks(""), ScoreConfig{.roi = RoiSource::kGtColumn});
      },
      ThrowsMessage<InputError>(HasSubstr("gt.csv: no in_roi column; expected it for --roi gt")));
}

// One frame: a box pair with IoU 0.5 (0,0,10,10 against 0,0,10,20), and one with
// IoU 1. Frame 2: the first pair only.
const char* kBoxGt =
    "frame,id,bb_left_px,bb_top_px,bb_width_px,bb_height_px\n"
    "1,1,0,0,10,10\n1,2,100,0,10,10\n2,1,0,0,10,10\n";
const char* kBoxTracks =
    "frame,id,bb_left_px,bb_top_px,bb_width_px,bb_height_px\n"
    "1,1,0,0,10,20\n1,2,100,0,10,10\n2,1,0,0,10,20\n";

TEST(ScoreTest, BoxMotpDiffersByConvention) {
  const DetectionTable gt = ParseFootfallCsv(kBoxGt, "gt.csv", TableRole::kGroundTruth);
  const DetectionTable tracks = ParseFootfallCsv(kBoxTracks, "tracks.csv", TableRole::kTracks);
  // Every pair matches (IoU 0.5 is at the threshold, inclusive): TP = 3.
  // clear MOTP = mean(1 - IoU) = (0.5 + 0 + 0.5)/3 = 1/3;
  // motchallenge MOTP = mean IoU = (0.5 + 1 + 0.5)/3 = 2/3.
  const ClearMotResult clear = Score(gt, tracks, ScoreConfig{.space = MatchSpace::kBox}).all.clear;
  EXPECT_EQ(clear.matches, 3);
  EXPECT_DOUBLE_EQ(clear.motp, 1.0 / 3.0);
  const ClearMotResult mc =
      Score(gt, tracks,
            ScoreConfig{.convention = Convention::kMotChallenge, .space = MatchSpace::kBox})
          .all.clear;
  EXPECT_EQ(mc.matches, 3);
  EXPECT_DOUBLE_EQ(mc.motp, 2.0 / 3.0);
  // IoU threshold 0.6: the 0.5 pairs no longer match: TP = 1, FN = FP = 2.
  const ClearMotResult strict =
      Score(gt, tracks, ScoreConfig{.space = MatchSpace::kBox, .iou_threshold = 0.6}).all.clear;
  EXPECT_EQ(strict.matches, 1);
  EXPECT_EQ(strict.false_negatives, 2);
}

// MOT17 ground truth for one frame: a pedestrian (class 1, conf 1), a static
// person (class 7, a distractor, conf 0) and a car (class 3, conf 0); a
// hypothesis on each, and a fourth on nothing.
const char* kMotGt =
    "1,1,0,0,10,10,1,1,1\n"
    "1,2,100,0,10,10,0,7,1\n"
    "1,3,200,0,10,10,0,3,1\n";
const char* kMotResults =
    "1,11,0,0,10,10,1,-1,-1,-1\n"
    "1,12,100,0,10,10,1,-1,-1,-1\n"
    "1,13,200,0,10,10,1,-1,-1,-1\n"
    "1,14,400,0,10,10,1,-1,-1,-1\n";

TEST(ScoreTest, MotChallengeDistractors) {
  const DetectionTable gt = ParseMotChallenge(kMotGt, "gt.txt", TableRole::kGroundTruth);
  const DetectionTable res = ParseMotChallenge(kMotResults, "res.txt", TableRole::kTracks);
  // motchallenge (TrackEval MOT17): hypothesis 12 matches the static person and is
  // removed; the car is not a distractor, so 13 stays and is a false positive, as
  // is 14. GT keeps only the pedestrian: TP = 1, FP = 2, FN = 0.
  ScoreReport r = Score(gt, res, ScoreConfig{.convention = Convention::kMotChallenge});
  EXPECT_EQ(r.criterion.space, MatchSpace::kBox);  // default for MOTChallenge text
  EXPECT_EQ(r.all.clear.num_gt, 1);
  EXPECT_EQ(r.all.clear.matches, 1);
  EXPECT_EQ(r.all.clear.false_positives, 2);
  EXPECT_EQ(r.all.clear.num_tracks, 3);
  // clear (py-motmetrics reads ground truth with min_confidence 1): the static
  // person and the car are gone; 12, 13 and 14 are false positives.
  r = Score(gt, res, ScoreConfig{});
  EXPECT_EQ(r.all.clear.matches, 1);
  EXPECT_EQ(r.all.clear.false_positives, 3);
  // MOT15 rules: no classes; conf 0 rows are left out (12, 13 FP too).
  r = Score(gt, res,
            ScoreConfig{.convention = Convention::kMotChallenge, .mot_benchmark = "MOT15"});
  EXPECT_EQ(r.all.clear.false_positives, 3);
  // MOT20 also treats class 6 (non_mot_vehicle) as a distractor; not present here.
  r = Score(gt, res,
            ScoreConfig{.convention = Convention::kMotChallenge, .mot_benchmark = "MOT20"});
  EXPECT_EQ(r.all.clear.false_positives, 2);
}

TEST(ScoreTest, MotChallengeClassChecks) {
  const DetectionTable bad =
      ParseMotChallenge("1,1,0,0,10,10,1,14,1\n", "gt.txt", TableRole::kGroundTruth);
  const DetectionTable res = ParseMotChallenge(kMotResults, "res.txt", TableRole::kTracks);
  EXPECT_THAT([&] { Score(bad, res, ScoreConfig{.convention = Convention::kMotChallenge}); },
              ThrowsMessage<InputError>(HasSubstr(
                  "gt.txt:1: class (field 8): 14 is not a MOTChallenge class; expected 1 to 13")));
  const DetectionTable no_class =
      ParseMotChallenge("1,1,0,0,10,10,1\n", "gt.txt", TableRole::kGroundTruth);
  EXPECT_THAT([&] { Score(no_class, res, ScoreConfig{.convention = Convention::kMotChallenge}); },
              ThrowsMessage<InputError>(HasSubstr("MOT17 rules need the class field")));
}

TEST(ScoreTest, HotaZeroDistanceDefaultsToThreshold) {
  const ScoreReport r =
      Score(WorldGt("0,1,0,0\n"), WorldTracks("0,1,0,0\n"), ScoreConfig{.threshold_m = 0.8});
  EXPECT_DOUBLE_EQ(r.criterion.hota_zero_distance_m, 0.8);
  EXPECT_DOUBLE_EQ(*r.config.hota_zero_distance_m, 0.8);
}

}  // namespace
}  // namespace footfall
