#include "app/run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "base/input_error.h"
#include "sensors/io/scan_log.h"
#include "tests/temp_dir_test.h"

namespace footfall {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string Read(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

class RunTest : public TempDirTest {
 protected:
  RunSummary RunInto(const Scenario& s, const std::string& name) {
    RunOptions options;
    options.out_dir = root_ / name;
    return RunScenario(s, options);
  }
};

TEST_F(RunTest, SameScenarioAndSeedGiveByteIdenticalOutputs) {
  const Scenario s = LoadScenario("tests/data/scenarios/plaza_small.yaml");
  const RunSummary a = RunInto(s, "a");
  RunInto(s, "b");
  // 30 s at 10 Hz: frames 0..300.
  EXPECT_EQ(a.frames, 301u);
  EXPECT_GT(a.persons, 5);
  for (const char* file : {"gt.csv", "scenario.yaml", "run.json", "crowd.rou.xml"}) {
    EXPECT_EQ(Read(root_ / "a" / file), Read(root_ / "b" / file)) << file;
  }
  // gt.csv has a header and one row per person per frame present.
  const std::string gt = Read(root_ / "a" / "gt.csv");
  EXPECT_EQ(static_cast<std::size_t>(std::count(gt.begin(), gt.end(), '\n')), a.gt_rows + 1);
}

// Two people crossing in front of an LD-A at the floor (scenarios/ci_close_crossing):
// the scan log reads back, and gt.csv counts each person's returns.
TEST_F(RunTest, LaserSensorsWriteTheirStreamsAndTheVisibilityColumns) {
  Scenario s = LoadScenario("scenarios/ci_close_crossing/scenario.yaml", {"duration_s=6"});
  const RunSummary summary = RunInto(s, "a");
  // 30 Hz for 6 s: scans ending by t = 6 s (the first starts at t = 0).
  EXPECT_EQ(summary.laser_frames, 180);
  const std::vector<LaserScan> scans = ReadScanLog(root_ / "a" / "lda_floor_scanner.csv");
  ASSERT_EQ(scans.size(), 180u);
  std::map<int, int> person_returns;
  for (const LaserReturn& r : scans.back().returns) {
    if (r.has_return && r.label.kind == HitKind::kPerson) ++person_returns[r.label.id];
  }
  // Both persons, as in the last frame of gt.csv (the last scan ends before t = 6).
  EXPECT_EQ(person_returns.size(), 2u);
  const std::string gt = Read(root_ / "a" / "gt.csv");
  EXPECT_THAT(gt.substr(0, gt.find('\n')), ::testing::EndsWith(",in_roi,returns_floor_scanner"));
  std::istringstream rows(gt);
  std::string row;
  int last_frame_rows = 0;
  while (std::getline(rows, row)) {
    if (row.rfind("60,", 0) != 0) continue;
    const int id = std::stoi(row.substr(row.find(',', row.find(',') + 1) + 1));
    const int returns = std::stoi(row.substr(row.rfind(',') + 1));
    EXPECT_EQ(returns, person_returns[id]) << row;
    ++last_frame_rows;
  }
  EXPECT_EQ(last_frame_rows, 2);
}

// The same LD-A backing away south at 1 m/s (a moving mount): its scan log's
// pose columns follow the mount (each scan's pose at its first beam) and the
// run folder holds the trajectory beside it.
TEST_F(RunTest, AMovingSensorWritesItsTrajectoryBesideItsStream) {
  Scenario s = LoadScenario("scenarios/ci_close_crossing/scenario.yaml", {"duration_s=2"});
  const auto waypoint = [](double t_s, double y_m) {
    return MountWaypointConfig{.t_s = t_s,
                               .pose = {.position_m = {0, y_m, 0.16}, .yaw_deg = 90}};
  };
  s.sensors[0].pose = {};
  s.sensors[0].trajectory = {waypoint(0, -5), waypoint(10, -15)};
  RunInto(s, "a");
  // (The yaw comes back from the rotation matrix within rounding.)
  const std::string trajectory = Read(root_ / "a" / "trajectory_floor_scanner.csv");
  EXPECT_THAT(trajectory, ::testing::StartsWith("t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg\n"
                                                "0,0,-5,0.16,0,-0,"));
  EXPECT_THAT(trajectory, HasSubstr("\n10,0,-15,0.16,0,-0,"));
  EXPECT_EQ(std::count(trajectory.begin(), trajectory.end(), '\n'), 3);
  const std::vector<LaserScan> scans = ReadScanLog(root_ / "a" / "lda_floor_scanner.csv");
  ASSERT_EQ(scans.size(), 60u);
  for (const LaserScan& scan : scans) {
    EXPECT_NEAR(scan.X_WS.translation().y(), -5.0 - scan.t_start_s, 1e-9) << scan.index;
  }
  // The written scenario runs again: a trajectory and no pose.
  EXPECT_THAT(Read(root_ / "a" / "scenario.yaml"), HasSubstr("trajectory"));
  EXPECT_NO_THROW(LoadScenario(root_ / "a" / "scenario.yaml"));
}

TEST_F(RunTest, UnrecordedSensorsOnlyCount) {
  Scenario s = LoadScenario("scenarios/ci_close_crossing/scenario.yaml",
                            {"duration_s=2", "sensors.0.record=false"});
  RunInto(s, "a");
  EXPECT_FALSE(fs::exists(root_ / "a" / "lda_floor_scanner.csv"));
  EXPECT_THAT(Read(root_ / "a" / "gt.csv"), HasSubstr("returns_floor_scanner"));
}

// The whole chain on the CI crossing: LD-A -> laser-only tracker of Cui et al. ->
// score, and a camera beside the scanner counting visible pixels.
TEST_F(RunTest, TrackerAndCameraRunWithTheSensors) {
  Scenario s = LoadScenario(
      "scenarios/ci_close_crossing/scenario.yaml",
      {"duration_s=12", "tracker={type: cui_laser}",
       "sensors=[{name: floor_scanner, type: lda, pose: {position_m: [0, -5, 0.16], yaw_deg: 90}},"
       " {name: cam, type: camera, pose: {position_m: [0, -8, 2.5], yaw_deg: 90, pitch_deg: 10}}]"});
  const RunSummary summary = RunInto(s, "a");
  EXPECT_GE(summary.tracks, 2);
  for (const char* file : {"tracks.csv", "metrics.json", "camera_cam.mp4", "camera_cam.csv"}) {
    EXPECT_TRUE(fs::exists(root_ / "a" / file)) << file;
  }
  EXPECT_THAT(Read(root_ / "a" / "metrics.json"), HasSubstr("\"mota\""));
  const std::string gt = Read(root_ / "a" / "gt.csv");
  EXPECT_THAT(gt.substr(0, gt.find('\n')), ::testing::EndsWith(",returns_floor_scanner,pixels_cam"));
  // Both walkers are in the camera's view in the middle of the run.
  std::istringstream rows(gt);
  std::string row;
  int seen = 0;
  while (std::getline(rows, row)) {
    if (row.rfind("60,", 0) == 0 && std::stoi(row.substr(row.rfind(',') + 1)) > 100) ++seen;
  }
  EXPECT_EQ(seen, 2);
}

// The Cui tracker placing exhibition_hall's two scanners by their backgrounds
// within the run: the west one where the scenario puts it, (1.0, 4.7) m and 30
// degrees, within the 2.5 cm and 0.05 degrees their shared far walls allow
// (docs/cui.md); without register_scanners there is no such file.
TEST_F(RunTest, RegisterScannersWritesThePosesFound) {
  Scenario s = LoadScenario("scenarios/exhibition_hall/scenario.yaml",
                            {"duration_s=3", "tracker.register_scanners=true"});
  RunInto(s, "placed");
  const YAML::Node placed = YAML::LoadFile((root_ / "placed" / "placed_scanners.yaml").string());
  ASSERT_EQ(placed["placed_scanners"].size(), 2u);
  EXPECT_EQ(placed["placed_scanners"][0]["sensor"].as<std::string>(), "south");
  EXPECT_TRUE(placed["placed_scanners"][0]["reference"].as<bool>());
  const YAML::Node west = placed["placed_scanners"][1];
  EXPECT_EQ(west["sensor"].as<std::string>(), "west");
  EXPECT_NEAR(west["found"][0].as<double>(), 1.0, 0.03);
  EXPECT_NEAR(west["found"][1].as<double>(), 4.7, 0.03);
  EXPECT_NEAR(west["found"][2].as<double>(), 30.0, 0.06);

  s = LoadScenario("scenarios/exhibition_hall/scenario.yaml", {"duration_s=3"});
  RunInto(s, "given");
  EXPECT_FALSE(fs::exists(root_ / "given" / "placed_scanners.yaml"));
}

TEST_F(RunTest, ScoresWithoutGroundTruthInTheRegionAreUndefined) {
  // A region of interest away from the walkers: MOTA divides by zero objects.
  Scenario s = LoadScenario(
      "scenarios/ci_close_crossing/scenario.yaml",
      {"duration_s=4", "tracker={type: cui_laser}", "roi=[[50, 50], [51, 50], [51, 51]]",
       "sensors=[{name: floor_scanner, type: lda, pose: {position_m: [0, -5, 0.16], yaw_deg: 90}}]"});
  const RunSummary summary = RunInto(s, "a");
  EXPECT_THAT(summary.score, HasSubstr("MOTA undefined, MOTP undefined"));
  EXPECT_THAT(Read(root_ / "a" / "metrics.json"), HasSubstr("\"mota\": null"));
}

TEST_F(RunTest, ResolvedScenarioRepeatsTheRun) {
  RunInto(LoadScenario("tests/data/scenarios/plaza_small.yaml"), "first");
  RunInto(LoadScenario(root_ / "first" / "scenario.yaml"), "again");
  EXPECT_EQ(Read(root_ / "first" / "gt.csv"), Read(root_ / "again" / "gt.csv"));
  EXPECT_EQ(Read(root_ / "first" / "scenario.yaml"), Read(root_ / "again" / "scenario.yaml"));
}

TEST_F(RunTest, GroundTruthCoversTheWholeDurationAtTheEvaluationRate) {
  const Scenario s = LoadScenario("tests/data/scenarios/plaza_small.yaml", {"evaluation.rate_hz=4"});
  RunInto(s, "r");
  std::istringstream gt(Read(root_ / "r" / "gt.csv"));
  std::string line;
  std::getline(gt, line);
  int last_frame = -1;
  double last_t = -1.0;
  while (std::getline(gt, line)) {
    const int frame = std::stoi(line.substr(0, line.find(',')));
    const double t = std::stod(line.substr(line.find(',') + 1));
    EXPECT_GE(frame, last_frame);  // sorted by frame
    EXPECT_DOUBLE_EQ(t, frame / 4.0);
    last_frame = frame;
    last_t = t;
  }
  // People still walk at the end (30 s of two 30/min flows): the last frame is
  // at the duration.
  EXPECT_EQ(last_frame, 120);
  EXPECT_DOUBLE_EQ(last_t, 30.0);
}

TEST_F(RunTest, FailedRunLeavesNoOutput) {
  Scenario s = LoadScenario("tests/data/scenarios/plaza_small.yaml");
  s.crowd.gates[0].edges = "no_such_edge";  // SUMO-side problem, found while starting
  EXPECT_THROW(RunInto(s, "failed"), InputError);
  EXPECT_FALSE(fs::exists(root_ / "failed"));
  EXPECT_TRUE(fs::is_empty(root_));
}

}  // namespace
}  // namespace footfall
