#include "app/track_command_cui.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <numbers>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "app/run.h"
#include "app/scenario.h"
#include "base/input_error.h"
#include "metrics/score.h"
#include "sensors/io/scan_log.h"
#include "tests/real_data.h"
#include "tests/sensors/ros_bag_test_writer.h"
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

// One LD-A scan log per scanner in `dir`, as `footfall run` writes them, of
// `duration_s` of the scene; their paths.
std::vector<std::string> WriteScanLogs(const testing::Scene& scene,
                                       const std::vector<testing::Scanner>& scanners,
                                       double duration_s, const std::filesystem::path& dir) {
  std::vector<std::string> files;
  for (const testing::Scanner& s : scanners) {
    const std::filesystem::path file = dir / ("lda" + std::to_string(s.id) + ".csv");
    ScanLogWriter log(file);
    for (const LaserScan& scan : testing::CastAll(scene, {s}, duration_s)) log.Write(scan);
    log.Commit();
    files.push_back(file.string());
  }
  return files;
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
  o.scan_logs = WriteScanLogs(scene, scanners, 4.0, dir);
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

// One person walking through a room with two desks, seen by two scanners
// whose backgrounds share the room's walls.
struct RoomWithTwoScanners {
  testing::Scene scene;
  std::vector<testing::Scanner> scanners{
      {.id = 0, .p_W = {0, -1}, .yaw_deg = 90},
      {.id = 1, .p_W = {0.5, 6}, .yaw_deg = -90, .phase_s = 0.01}};
  RoomWithTwoScanners() {
    scene.walkers.push_back({.start_W = {-4.0, 2.0}, .velocity_W = {1.3, 0.0}});
    testing::AddBox(&scene, -8, -3, 8, 9);
    testing::AddBox(&scene, -6, 4.5, -5, 5.5);
    testing::AddBox(&scene, 3, 7, 5, 7.8);
  }
};

// Scan logs of two scanners in a room, the second's pose then given 30 cm and
// 2 degrees off (--scanner-pose): register_scanners finds it again by the
// backgrounds, and cui_run.yaml says where.
TEST(TrackCuiCommandTest, ScannerPoseReplacesARecordedPoseAndRegistrationRefinesIt) {
  const RoomWithTwoScanners room;
  const std::filesystem::path dir = TempDir("placed");
  TrackCuiOptions o;
  o.scan_logs = WriteScanLogs(room.scene, room.scanners, 3.0, dir);
  o.out = (dir / "out").string();
  o.scanner_poses = {"s1=0.8,6.1,0.16,-88"};
  o.overrides = {"register_scanners=true"};
  EXPECT_EQ(RunTrackCui(o), 1);
  const std::string run = Slurp(dir / "out" / "cui_run.yaml");
  EXPECT_THAT(run, HasSubstr("  - {sensor: s0, id: 0, given: [0, -1, 90], found: [0, -1, 90], "
                             "reference: true}\n"));
  EXPECT_THAT(run, HasSubstr("  - {sensor: s1, id: 1, given: [0.8, 6.1, -88], found: ["));
  const YAML::Node placed = YAML::Load(run)["placed_scanners"][1];
  EXPECT_NEAR(placed["found"][0].as<double>(), 0.5, 0.005);
  EXPECT_NEAR(placed["found"][1].as<double>(), 6.0, 0.005);
  EXPECT_NEAR(placed["found"][2].as<double>(), -90.0, 0.05);

  o.scanner_poses = {"west=1,2,3"};
  EXPECT_THAT([&] { RunTrackCui(o); },
              ThrowsMessage<InputError>(HasSubstr(
                  "--scanner-pose: no scanner 'west' in the input; its scanners: s0, s1")));
  o.scanner_poses = {"s1=1,2,x"};
  EXPECT_THAT([&] { RunTrackCui(o); },
              ThrowsMessage<InputError>(HasSubstr("--scanner-pose s1: 'x' in '1,2,x'")));
  o.scanner_poses = {"1,2,3"};
  EXPECT_THAT([&] { RunTrackCui(o); },
              ThrowsMessage<InputError>(HasSubstr("expected NAME=X,Y,Z[,YAW_DEG]")));
  std::filesystem::remove_all(dir);
}

// The same room's two scanners recorded as two topics of one ROS bag, in their
// own frames (a bag carries no poses): --scanner-pose places the first, a
// rough pose the second, and register_scanners finds the second's.
TEST(TrackCuiCommandTest, TwoScannersInOneBagArePlacedByTheirBackgrounds) {
  const RoomWithTwoScanners room;
  std::vector<testing::BagLaserScan> messages;
  for (const LaserScan& scan : testing::CastAll(room.scene, room.scanners, 3.0)) {
    testing::BagLaserScan& m = messages.emplace_back();
    m.topic = "/" + scan.sensor_name + "/scan";
    m.frame_id = scan.sensor_name;
    m.stamp_s = 1700000000.0 + scan.t_start_s;
    m.angle_min_rad = scan.angle_min_deg * std::numbers::pi / 180.0;
    m.angle_increment_rad = scan.angle_increment_deg * std::numbers::pi / 180.0;
    m.time_increment_s = (scan.t_end_s - scan.t_start_s) / (scan.returns.size() - 1);
    m.range_min_m = 0.05;
    m.range_max_m = 70.0;
    for (const LaserReturn& r : scan.returns) {
      m.ranges_m.push_back(r.has_return ? static_cast<float>(r.range_m) : 0.0f);
    }
  }
  const std::filesystem::path dir = TempDir("bag2");
  const std::filesystem::path bag = dir / "two_scanners.bag";
  testing::WriteLaserScanBag(bag.string(), messages);
  TrackCuiOptions o{.bag = bag.string(),
                    .topics = {"/s0/scan", "/s1/scan"},
                    .scanner_poses = {"s0=0,-1,0.16,90", "s1=0.8,6.1,0.16,-88"},
                    .overrides = {"register_scanners=true"},
                    .out = (dir / "out").string()};
  EXPECT_EQ(RunTrackCui(o), 1);
  const YAML::Node placed = YAML::LoadFile((dir / "out" / "cui_run.yaml").string());
  const YAML::Node second = placed["placed_scanners"][1];
  EXPECT_EQ(second["sensor"].as<std::string>(), "s1");
  EXPECT_NEAR(second["found"][0].as<double>(), 0.5, 0.005);
  EXPECT_NEAR(second["found"][1].as<double>(), 6.0, 0.005);
  EXPECT_NEAR(second["found"][2].as<double>(), -90.0, 0.05);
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
  TrackCuiOptions o{.bag = bag.string(), .topics = {"right_scan"}, .out = (dir / "out").string()};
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
