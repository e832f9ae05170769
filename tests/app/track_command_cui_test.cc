#include "app/track_command_cui.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "app/run.h"
#include "app/scenario.h"
#include "base/input_error.h"
#include "metrics/score.h"
#include "sensors/io/scan_log.h"
#include "tests/real_data.h"
#include "tests/trackers/cui_test_util.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("footfall_track_cui_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string Slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Two LD-A scan logs (one per scanner, as `footfall run` writes them) of one
// person walking east past a wall; the command finds the one track.
TEST(TrackCuiCommandTest, TracksFromScanLogsOfTwoScanners) {
  using testing::Scanner;
  testing::Scene scene;
  scene.walkers.push_back({.start_W = {-4.0, 2.0}, .velocity_W = {1.3, 0.0}});
  scene.walls.push_back({{6, -2}, {6, 7}});
  const std::vector<Scanner> scanners{{.id = 0, .p_W = {0, -1}, .yaw_deg = 90},
                                      {.id = 1, .p_W = {0.5, 6}, .yaw_deg = -90, .phase_s = 0.01}};
  const std::filesystem::path dir = TempDir("logs");
  TrackCuiOptions o;
  for (const Scanner& s : scanners) {
    const std::filesystem::path file = dir / ("lda" + std::to_string(s.id) + ".csv");
    ScanLogWriter log(file);
    for (const LaserScan& scan : testing::CastAll(scene, {s}, 4.0)) log.Write(scan);
    log.Commit();
    o.scan_logs.push_back(file.string());
  }
  o.out = (dir / "out").string();
  EXPECT_EQ(RunTrackCui(o), 1);
  EXPECT_THAT(Slurp(dir / "out" / "tracks.csv"),
              StartsWith("frame,t_s,id,x_m,y_m,vx_mps,vy_mps\n"));
  // The data's rate (30 Hz) unless the configuration says otherwise.
  EXPECT_THAT(Slurp(dir / "out" / "cui.yaml"), HasSubstr("frame_rate_hz: 30\n"));
  o.overrides = {"frame_rate_hz=15"};
  EXPECT_EQ(RunTrackCui(o), 1);
  EXPECT_THAT(Slurp(dir / "out" / "cui.yaml"), HasSubstr("frame_rate_hz: 15\n"));
  std::filesystem::remove_all(dir);
}

// The fusion on what a run recorded (the LD-A's scan log, the camera's MP4 and
// its calibration), as on real data, against the same fusion inside the run:
// the video's compression changes the colours a little, not the tracking.
TEST(TrackCuiCommandTest, FusionOnARunsRecordedScansAndVideo) {
  const std::filesystem::path dir = TempDir("video");
  Scenario scenario = LoadScenario("scenarios/regression/occlusion/scenario.yaml",
                                   {"duration_s=16", "sensors.0.record=true"});
  RunOptions run;
  run.out_dir = dir / "run";
  RunScenario(scenario, run);
  TrackCuiOptions o;
  o.scan_logs = {(dir / "run" / "lda_floor_scanner.csv").string()};
  o.video = (dir / "run" / "camera_cam.mp4").string();
  o.camera_calibration = (dir / "run" / "camera_cam.yaml").string();
  o.rate_hz = scenario.evaluation.rate_hz;  // tracks.csv frames as gt.csv's
  o.out = (dir / "recorded").string();
  RunTrackCui(o);
  const DetectionTable gt = ReadDetections(dir / "run" / "gt.csv", TableRole::kGroundTruth);
  ScoreConfig config;
  config.roi = RoiSource::kGtColumn;
  const auto score = [&](const std::filesystem::path& tracks) {
    return Score(gt, ReadDetections(tracks, TableRole::kTracks), config).all;
  };
  const ScoreSet live = score(dir / "run" / "tracks.csv");
  const ScoreSet recorded = score(dir / "recorded" / "tracks.csv");
  EXPECT_NEAR(recorded.clear.mota, live.clear.mota, 0.05);
  EXPECT_NEAR(recorded.identity.idf1, live.identity.idf1, 0.05);
  EXPECT_EQ(recorded.clear.id_switches, live.clear.id_switches);
  EXPECT_THAT(Slurp(dir / "recorded" / "cui.yaml"), HasSubstr("match_min_score: 0.7\n"));
  // The time spent, with the counts it is for: the camera's 15 Hz frames at k / 15 s
  // for k = 0 .. 240 (16 s, both ends), 30 Hz scans of one scanner.
  const std::string run_yaml = Slurp(dir / "recorded" / "cui_run.yaml");
  EXPECT_THAT(run_yaml, HasSubstr("scans: 480\nvideo_frames: 241\n"));
  for (const char* key : {"duration_s: ", "read_scans_s: ", "track_s: ", "realtime_factor: "}) {
    EXPECT_THAT(run_yaml, HasSubstr(key));
  }

  o.camera_calibration.clear();
  EXPECT_THAT([&] { RunTrackCui(o); },
              ThrowsMessage<InputError>(HasSubstr("--video and --camera-calibration go together")));
  std::filesystem::remove_all(dir);
}

TEST(TrackCuiCommandTest, RunsOnARealBag) {
  const std::filesystem::path bag = RealData("leg_tracker_2d_laser/positive_1.bag");
  FOOTFALL_REQUIRE_REAL_DATA(bag);
  const std::filesystem::path dir = TempDir("bag");
  TrackCuiOptions o{.bag = bag.string(), .topic = "right_scan", .out = (dir / "out").string()};
  EXPECT_GE(RunTrackCui(o), 1);
  EXPECT_THAT(Slurp(dir / "out" / "cui.yaml"), HasSubstr("frame_rate_hz: 7.5\n"));
  std::filesystem::remove_all(dir);
}

TEST(TrackCuiCommandTest, BadInputIsAnInputError) {
  EXPECT_THAT([] { RunTrackCui({.out = "x"}); },
              ThrowsMessage<InputError>(HasSubstr("either --bag FILE or --scan-log FILE")));
  EXPECT_THAT([] { RunTrackCui({.bag = "a.bag", .scan_logs = {"b.csv"}, .out = "x"}); },
              ThrowsMessage<InputError>(HasSubstr("not both")));
  EXPECT_THAT([] { RunTrackCui({.bag = "a.bag", .vision_only = true, .out = "x"}); },
              ThrowsMessage<InputError>(HasSubstr("--vision-only needs --video")));
  EXPECT_THAT([] { RunTrackCui({.bag = "no/such.bag", .out = "x"}); },
              ThrowsMessage<InputError>(HasSubstr("no/such.bag: no such file")));
  const std::filesystem::path bag = RealData("leg_tracker_2d_laser/positive_1.bag");
  FOOTFALL_REQUIRE_REAL_DATA(bag);
  EXPECT_THAT(
      [&] { RunTrackCui({.bag = bag.string(), .overrides = {"max_step_m=-1"}, .out = "x"}); },
      ThrowsMessage<InputError>(HasSubstr("max_step_m: -1 is out of range")));
}

}  // namespace
}  // namespace footfall
