#include "metrics/detections.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "base/input_error.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

DetectionTable Gt(const std::string& text) {
  return ParseFootfallCsv(text, "gt.csv", TableRole::kGroundTruth);
}

TEST(FootfallCsvTest, ReadsColumnsByNameAndSorts) {
  const DetectionTable t =
      Gt("frame,t_s,id,class,x_m,y_m,vx_mps,in_roi,returns_lda1,returns_hdl,pixels_cam0\n"
         "1,0.1,2,person,1.5,-2,0.3,1,4,5,100\n"
         "0,0,7,vehicle,3,4,0,0,0,0,0\n"
         "1,0.1,1,person,0,0,0,1,0,1,0\n");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_TRUE(t.has_world);
  EXPECT_FALSE(t.has_box);
  EXPECT_TRUE(t.has_t);
  // Sorted by (frame, id): (0, 7), (1, 1), (1, 2).
  EXPECT_EQ(t.rows[0].id, 7);
  EXPECT_EQ(t.rows[1].id, 1);
  EXPECT_EQ(t.rows[2].id, 2);
  EXPECT_EQ(t.rows[2].line, 2);
  EXPECT_DOUBLE_EQ(t.rows[2].x_m, 1.5);
  EXPECT_DOUBLE_EQ(t.rows[2].y_m, -2.0);
  EXPECT_DOUBLE_EQ(t.rows[2].t_s, 0.1);
  EXPECT_EQ(t.class_names[t.rows[0].class_id], "vehicle");
  EXPECT_EQ(t.rows[0].in_roi, 0);
  EXPECT_EQ(t.rows[2].returns, 9);  // 4 + 5
  EXPECT_EQ(t.rows[2].pixels, 100);
  EXPECT_THAT(t.returns_columns, ::testing::ElementsAre("returns_lda1", "returns_hdl"));
}

TEST(FootfallCsvTest, BoxesAndCrLf) {
  const DetectionTable t = ParseFootfallCsv(
      "frame,id,bb_left_px,bb_top_px,bb_width_px,bb_height_px\r\n0,3,10,20,30,40\r\n", "tracks.csv",
      TableRole::kTracks);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_TRUE(t.has_box);
  EXPECT_FALSE(t.has_world);
  EXPECT_DOUBLE_EQ(t.rows[0].box.height_px, 40.0);
}

TEST(FootfallCsvTest, Rejections) {
  EXPECT_THAT([] { Gt(""); }, ThrowsMessage<InputError>(HasSubstr("gt.csv: the file is empty")));
  EXPECT_THAT([] { Gt("frame,x_m,y_m\n0,1,2\n"); },
              ThrowsMessage<InputError>(HasSubstr("gt.csv:1: missing column 'id'")));
  EXPECT_THAT([] { Gt("frame,id,t_s\n0,1,0\n"); },
              ThrowsMessage<InputError>(HasSubstr("missing column 'x_m'; expected x_m and y_m")));
  EXPECT_THAT([] { Gt("frame,id,x_m\n0,1,0\n"); },
              ThrowsMessage<InputError>(HasSubstr("missing column 'y_m'")));
  EXPECT_THAT([] { Gt("frame,id,x_m,y_m,x_m\n0,1,0,0,0\n"); },
              ThrowsMessage<InputError>(HasSubstr("column 'x_m' appears twice")));
  EXPECT_THAT([] { Gt("frame,id,x_m,y_m\n0,1,0,0\n1,1,abc,0\n"); },
              ThrowsMessage<InputError>(HasSubstr(
                  "gt.csv:3: x_m: 'abc' is not a number; expected a finite number in metres")));
  EXPECT_THAT([] { Gt("frame,id,x_m,y_m\n0,1,nan,0\n"); },
              ThrowsMessage<InputError>(HasSubstr("gt.csv:2: x_m: 'nan' is not a finite number")));
  EXPECT_THAT([] { Gt("frame,id,x_m,y_m\n0,1,0,inf\n"); },
              ThrowsMessage<InputError>(HasSubstr("y_m: 'inf' is not a finite number")));
  EXPECT_THAT([] { Gt("frame,id,x_m,y_m\n0.5,1,0,0\n"); },
              ThrowsMessage<InputError>(HasSubstr("frame: '0.5' is not an integer")));
  EXPECT_THAT(
      [] { Gt("frame,id,x_m,y_m\n0,0,0,0\n"); },
      ThrowsMessage<InputError>(HasSubstr("id: 0 is out of range; expected an integer >= 1")));
  EXPECT_THAT([] { Gt("frame,id,x_m,y_m\n0,1,0\n"); },
              ThrowsMessage<InputError>(HasSubstr("gt.csv:2: 3 fields; expected 4")));
  EXPECT_THAT([] { Gt("frame,id,x_m,y_m\n3,5,0,0\n1,2,0,0\n3,5,1,1\n"); },
              ThrowsMessage<InputError>(HasSubstr(
                  "gt.csv:4: duplicate row for frame 3, id 5 (first at line 2); expected one row "
                  "per (frame, id)")));
  EXPECT_THAT([] { Gt("frame,id,x_m,y_m,in_roi\n0,1,0,0,2\n"); },
              ThrowsMessage<InputError>(HasSubstr("in_roi: '2' is not 0 or 1")));
  EXPECT_THAT([] { Gt("frame,id,x_m,y_m,returns_a\n0,1,0,0,-1\n"); },
              ThrowsMessage<InputError>(HasSubstr("returns_a: -1 is out of range")));
  EXPECT_THAT(
      [] {
        ParseFootfallCsv("frame,id,bb_left_px,bb_top_px,bb_width_px,bb_height_px\n0,1,0,0,-3,4\n",
                         "t.csv", TableRole::kTracks);
      },
      ThrowsMessage<InputError>(HasSubstr("bb_width_px: -3 is out of range")));
  EXPECT_THAT([] { ReadFootfallCsv("tests/data/metrics/no_such_file.csv", TableRole::kTracks); },
              ThrowsMessage<InputError>(HasSubstr("no_such_file.csv: cannot open for reading")));
}

TEST(FootfallCsvTest, TrackIdsMayBeZero) {
  const DetectionTable t =
      ParseFootfallCsv("frame,id,x_m,y_m\n0,0,1,1\n", "tracks.csv", TableRole::kTracks);
  EXPECT_EQ(t.rows[0].id, 0);
}

TEST(MotChallengeTest, GroundTruthAndResults) {
  // MOT16+ ground truth: frame, id, left, top, width, height, conf, class, visibility.
  const DetectionTable gt = ParseMotChallenge(
      "2,1,100,200,50,120,1,1,0.8\n1,1,95,200,50,120,1,1,1\n1,2,300,210,40,100,0,7,0.5\n", "gt.txt",
      TableRole::kGroundTruth);
  ASSERT_EQ(gt.rows.size(), 3u);
  EXPECT_TRUE(gt.has_class);
  EXPECT_FALSE(gt.has_world);
  EXPECT_EQ(gt.rows[0].frame, 1);
  EXPECT_EQ(gt.rows[1].class_id, 7);
  EXPECT_DOUBLE_EQ(gt.rows[1].confidence, 0.0);
  EXPECT_DOUBLE_EQ(gt.rows[2].box.left_px, 100.0);
  EXPECT_TRUE(gt.has_visibility_ratio);
  EXPECT_DOUBLE_EQ(gt.rows[1].visibility, 0.5);
  EXPECT_DOUBLE_EQ(gt.rows[2].visibility, 0.8);
  // Results with spaces and integer-valued floats; 10 fields carry x, y.
  const DetectionTable res = ParseMotChallenge("1, 4.0, 10, 20, 30, 40, 0.9, 1.5, 2.5, -1\n",
                                               "res.txt", TableRole::kTracks);
  EXPECT_EQ(res.rows[0].id, 4);
  EXPECT_TRUE(res.has_world);
  EXPECT_DOUBLE_EQ(res.rows[0].y_m, 2.5);
  // White space separated.
  EXPECT_EQ(ParseMotChallenge("1 4 10 20 30 40\n", "res.txt", TableRole::kTracks).rows.size(), 1u);
}

TEST(MotChallengeTest, Rejections) {
  EXPECT_THAT([] { ParseMotChallenge("1,1,0,0,10,10,1,1,1.2\n", "gt.txt", TableRole::kGroundTruth); },
              ThrowsMessage<InputError>(HasSubstr(
                  "gt.txt:1: visibility (field 9): 1.2 is out of range; expected a ratio in [0, 1]")));
  EXPECT_THAT([] { ParseMotChallenge("1,1,0,0,10\n", "res.txt", TableRole::kTracks); },
              ThrowsMessage<InputError>(HasSubstr("res.txt:1: 5 fields; expected at least 6")));
  EXPECT_THAT([] { ParseMotChallenge("1,1,0,0,10,10\n", "gt.txt", TableRole::kGroundTruth); },
              ThrowsMessage<InputError>(HasSubstr("expected at least 7")));
  EXPECT_THAT(
      [] { ParseMotChallenge("1,1,0,0,10,10,1\n1,2,0,0,10,10\n", "res.txt", TableRole::kTracks); },
      ThrowsMessage<InputError>(HasSubstr("res.txt:2: 6 fields; expected 7 as on line 1")));
  EXPECT_THAT([] { ParseMotChallenge("1,1.5,0,0,10,10\n", "res.txt", TableRole::kTracks); },
              ThrowsMessage<InputError>(HasSubstr("id (field 2): '1.5' is not an integer")));
  EXPECT_THAT([] { ParseMotChallenge("1,1,0,x,10,10\n", "res.txt", TableRole::kTracks); },
              ThrowsMessage<InputError>(HasSubstr("bb_top (field 4): 'x' is not a number")));
  EXPECT_THAT(
      [] { ParseMotChallenge("1,1,0,0,10,10\n1,1,5,5,10,10\n", "r.txt", TableRole::kTracks); },
      ThrowsMessage<InputError>(HasSubstr("r.txt:2: duplicate row for frame 1, id 1")));
}

TEST(DetectFormatTest, HeaderOrNumbers) {
  EXPECT_EQ(DetectFormat("frame,id,x_m,y_m\n"), FileFormat::kFootfallCsv);
  EXPECT_EQ(DetectFormat("\n1,2,3,4,5,6\n"), FileFormat::kMotChallenge);
  EXPECT_EQ(DetectFormat("1 2 3 4 5 6\n"), FileFormat::kMotChallenge);
}

}  // namespace
}  // namespace footfall
