// The paper's central claim, measured end to end through `footfall run`: on
// the CI scenes of Cui et al.'s Situations I and II (scenarios/ci_occlusion,
// scenarios/ci_close_crossing) with a camera added, the laser-only tracker
// against the laser + vision fusion, both scored by metrics.json.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>

#include "app/run.h"
#include "app/scenario.h"
#include "base/input_error.h"

namespace footfall {
namespace {

namespace fs = std::filesystem;

struct Figures {
  double mota{0.0}, idf1{0.0};
  int id_switches{0}, fragmentations{0}, tracks{0};
};

// Runs `scenario_file` with `sensors` and `tracker` replaced and reads the
// scores of metrics.json (CLEAR MOT at 0.5 m inside the region of interest).
Figures RunAndScore(const std::string& scenario_file, const std::string& sensors,
                    const std::string& tracker) {
  const Scenario s = LoadScenario(scenario_file, {"sensors=" + sensors, "tracker.type=" + tracker});
  const fs::path dir = fs::temp_directory_path() /
                       ("footfall_cui_fusion_" + std::to_string(::getpid()) + "_" + tracker);
  fs::remove_all(dir);
  const RunSummary summary = RunScenario(s, {.out_dir = dir});
  const nlohmann::json all =
      nlohmann::json::parse(std::ifstream(dir / "metrics.json"))["scores"]["all"];
  fs::remove_all(dir);
  return {.mota = all["clear_mot"]["mota"].get<double>(),
          .idf1 = all["identity"]["idf1"].get<double>(),
          .id_switches = all["clear_mot"]["id_switches"].get<int>(),
          .fragmentations = all["clear_mot"]["fragmentations"].get<int>(),
          .tracks = summary.tracks};
}

void Print(const char* scene, const char* tracker, const Figures& f) {
  std::printf("%s, %s: %d tracks, MOTA %.3f, ID switches %d, fragmentations %d, IDF1 %.3f\n", scene,
              tracker, f.tracks, f.mota, f.id_switches, f.fragmentations, f.idf1);
}

struct Scene {
  const char* name;
  const char* file;
  const char* sensors;  // the scene's LD-A plus a camera behind it, raised and tilted down
};

const Scene kScenes[] = {
    {"occlusion", "scenarios/ci_occlusion/scenario.yaml",
     "[{name: floor_scanner, type: lda, pose: {position_m: [0, 0, 0.16], yaw_deg: 90}, record: "
     "false},"
     " {name: cam, type: camera, pose: {position_m: [0, -6, 5], yaw_deg: 90, pitch_deg: 30}}]"},
    {"close crossing", "scenarios/ci_close_crossing/scenario.yaml",
     "[{name: floor_scanner, type: lda, pose: {position_m: [0, -5, 0.16], yaw_deg: 90}, record: "
     "false},"
     " {name: cam, type: camera, pose: {position_m: [0, -12, 5], yaw_deg: 90, pitch_deg: 25}}]"},
};

TEST(CuiFusionScenarioTest, FusionLinksTheFragmentsOfTheLaserOnlyTracker) {
  int laser_fragments = 0, fused_fragments = 0;
  for (const Scene& scene : kScenes) {
    const Figures laser = RunAndScore(scene.file, scene.sensors, "cui_laser");
    const Figures fused = RunAndScore(scene.file, scene.sensors, "cui_fusion");
    Print(scene.name, "laser only", laser);
    Print(scene.name, "fusion", fused);
    // Measured (docs/cui.md, seed 1): occlusion laser-only MOTA 0.924, 0
    // switches, 4 fragmentations, IDF1 0.961; fusion 0.934, 0, 2, 0.966.
    // Close crossing: laser-only 0.651, 0, 3, 0.792; fusion 0.606, 0, 2,
    // 0.766 (vision's depth error costs matches at 0.5 m). The claim checked:
    // fusion never switches or breaks more, and breaks less overall.
    EXPECT_LE(fused.id_switches, laser.id_switches) << scene.name;
    EXPECT_LE(fused.fragmentations, laser.fragmentations) << scene.name;
    // Both still track the two people (a broken fusion drops far below).
    EXPECT_GT(fused.mota, 0.5) << scene.name;
    EXPECT_GT(fused.idf1, 0.7) << scene.name;
    laser_fragments += laser.fragmentations;
    fused_fragments += fused.fragmentations;
  }
  EXPECT_LT(fused_fragments, laser_fragments);
}

// The vision-only variant on the same scenes: mean-shift alone loses people
// (P_M under the 0.7 acceptance while one walks behind the other, look-alike
// floor), so the laser announces them again as new objects, which re-linking
// (relink_min_score, relink_memory_s) joins to the lost ones only in part.
// Measured (seed 1): occlusion 8 tracks, MOTA 0.434, 6 switches, 9
// fragmentations, IDF1 0.318; close crossing 5 tracks, 0.478, 2, 3, 0.567
// (fusion: 2 tracks, 0 switches, 3 and 3 fragmentations). Fusion does better
// than either sensor alone: fewer tracks and switches and a higher IDF1 on
// each scene, fewer fragmentations over both.
TEST(CuiFusionScenarioTest, VisionAloneBreaksWhereTheFusionHolds) {
  int vision_fragments = 0, fused_fragments = 0;
  for (const Scene& scene : kScenes) {
    const Figures vision = RunAndScore(scene.file, scene.sensors, "cui_vision");
    const Figures fused = RunAndScore(scene.file, scene.sensors, "cui_fusion");
    Print(scene.name, "vision only", vision);
    EXPECT_GT(vision.tracks, fused.tracks) << scene.name;
    EXPECT_GT(vision.id_switches, fused.id_switches) << scene.name;
    EXPECT_LT(vision.idf1, fused.idf1) << scene.name;
    vision_fragments += vision.fragmentations;
    fused_fragments += fused.fragmentations;
  }
  EXPECT_GT(vision_fragments, fused_fragments);
}

TEST(CuiFusionScenarioTest, ReadsTheLdasAndExactlyOneCamera) {
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  const std::string hall = "scenarios/exhibition_hall/scenario.yaml";
  // Unnamed: every LD-A and the first camera.
  const Scenario s = LoadScenario(hall, {"tracker.type=cui_fusion"});
  std::string inputs;
  for (int i : TrackerInputs(s)) inputs += s.sensors[i].name + " ";
  EXPECT_EQ(inputs, "booth south west ");
  EXPECT_THAT(
      [] {
        LoadScenario("scenarios/ci_close_crossing/scenario.yaml", {"tracker.type=cui_fusion"});
      },
      ThrowsMessage<InputError>(HasSubstr("needs a sensor of type camera")));
  EXPECT_THAT(
      [&] {
        LoadScenario(hall, {"tracker.type=cui_fusion", "tracker.sensors=booth"});
      },
      ThrowsMessage<InputError>(HasSubstr("needs a sensor of type lda")));
  // Its keys are range-checked like the laser subsystem's.
  EXPECT_THAT(
      [&] {
        LoadScenario(hall, {"tracker.type=cui_fusion", "tracker.accept_confidence=1"});
      },
      ThrowsMessage<InputError>(HasSubstr("accept_confidence")));
}

}  // namespace
}  // namespace footfall
