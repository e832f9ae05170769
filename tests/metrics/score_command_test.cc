// End-to-end tests of `footfall score`, run through the real program
// ($FOOTFALL_BIN, set by ctest) from the source tree.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/run_footfall.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;

std::filesystem::path TempDir() {
  auto dir = std::filesystem::temp_directory_path() /
             ("footfall_score_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(ScoreCommandTest, PrintsTableAndWritesJsonAndEvents) {
  const auto dir = TempDir();
  const FootfallResult run = RunFootfall(
      "score tests/data/metrics/gt_small.csv "
      "tests/data/metrics/tracks_small.csv --json " +
      (dir / "m.json").string() + " --events " + (dir / "e.csv").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // Derivation: tests/metrics/report_test.cc (MOTA 0.5 all, 0.6 observable).
  EXPECT_THAT(run.output, HasSubstr("50.00 %"));
  EXPECT_THAT(run.output, HasSubstr("60.00 %"));
  std::ifstream json_file(dir / "m.json");
  const nlohmann::json j = nlohmann::json::parse(json_file);
  EXPECT_DOUBLE_EQ(j["scores"]["all"]["clear_mot"]["mota"].get<double>(), 0.5);
  std::ifstream events(dir / "e.csv");
  std::string header;
  std::getline(events, header);
  EXPECT_EQ(header, "set,frame,t_s,event,gt_id,track_id,previous_track_id,distance_m");
  // No temporary file is left beside the outputs.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 2);
  std::filesystem::remove_all(dir);
}

TEST(ScoreCommandTest, OptionsChangeTheScores) {
  // Threshold 0.05 m: only the two 0 m pairs match (frame 1: 1-7; frame 2: 2-9),
  // TP 2 of 6; 2-9 is a switch? No: object 2 has no earlier match at 0.05 m, so
  // IDSW 0. FN 4, FP 3: MOTA = 1 - 7/6 = -1/6 = -16.67 %.
  const FootfallResult run = RunFootfall(
      "score tests/data/metrics/gt_small.csv "
      "tests/data/metrics/tracks_small.csv --threshold 0.05");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("-16.67 %"));
  const FootfallResult mc = RunFootfall(
      "score tests/data/metrics/gt_mot17.txt tests/data/metrics/res_mot17.txt "
      "--convention motchallenge");
  ASSERT_EQ(mc.exit_code, 0) << mc.output;
  // Frame 1: 11 on the pedestrian (IoU 1), 12 on the static person: removed.
  // Frame 2: 11 box (2,0,10,12) against (2,0,10,10): IoU 100/120. TP 2, MOTA 1,
  // MOTP = (1 + 100/120)/2 = 0.9167 (IoU).
  EXPECT_THAT(mc.output, HasSubstr("100.00 %"));
  EXPECT_THAT(mc.output, HasSubstr("0.9167 (IoU)"));
  EXPECT_THAT(mc.output, HasSubstr("motchallenge"));
}

TEST(ScoreCommandTest, PointLabels) {
  // 1 TP, 1 FN, 1 FP, 1 TN: R = P = F1 = 1/2.
  const FootfallResult run = RunFootfall(
      "score tests/data/metrics/gt_small.csv "
      "tests/data/metrics/tracks_small.csv --points "
      "tests/data/metrics/points_small.csv");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("moving points (4 returns)"));
  EXPECT_THAT(run.output, HasSubstr("50.00 %"));
}

TEST(ScoreCommandTest, BadInputExitsTwoWithLocatedMessage) {
  FootfallResult run =
      RunFootfall("score tests/data/metrics/gt_small.csv tests/data/metrics/tracks_bad_value.csv");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("footfall: error: tests/data/metrics/tracks_bad_value.csv:3: "
                                 "x_m: 'abc' is not a number; expected a finite number in metres"));
  run = RunFootfall(
      "score tests/data/metrics/gt_small.csv tests/data/metrics/tracks_small.csv "
      "--threshold -1");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("--threshold: -1 is out of range"));
  run = RunFootfall(
      "score tests/data/metrics/gt_small.csv tests/data/metrics/tracks_small.csv "
      "--convention trackeval");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("--convention: 'trackeval' is not known"));
  run = RunFootfall("score tests/data/metrics/gt_small.csv tests/data/metrics/res_mot17.txt");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("expected both files in one format"));
  run = RunFootfall("score tests/data/metrics/gt_small.csv tests/data/metrics/missing.csv");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("missing.csv: cannot open for reading"));
  // A failed run writes no JSON.
  const auto dir = TempDir();
  run = RunFootfall(
      "score tests/data/metrics/gt_small.csv tests/data/metrics/tracks_bad_value.csv "
      "--json " +
      (dir / "m.json").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "m.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace footfall
