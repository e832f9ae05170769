// The laser-only Cui tracker on simulated LD-A scans of a SUMO crowd, scored
// with CLEAR MOT against the exact ground truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>
#include <sstream>

#include "metrics/clear_mot.h"
#include "metrics/detections.h"
#include "metrics/eval_sequence.h"
#include "sensors/sim/laser_simulator.h"
#include "tests/sensors/sensor_test_util.h"
#include "trackers/cui/cui_laser_tracker.h"
#include "trackers/tracks.h"

namespace footfall {
namespace {

constexpr double kWarmupS = 20.0;   // people have entered the plaza (15 s to cross it)
constexpr double kSensorsS = 12.0;  // 2 s of background learning, then 10 s tracked
constexpr double kScoreFromS = kWarmupS + 2.5;
constexpr double kRateHz = 10.0;  // evaluation frames

// The test plaza ([0, 20]^2, tests/sim/plaza_fixture.h): people cross it
// west-east and south-north at 1.3 m/s, 6 per minute per flow (3-6 on the
// plaza at a time); a wall along its north edge. Three LD-A at 16 cm, at three
// corners looking inwards, noise and timing as the data sheet (LdaConfig
// defaults), unsynchronised.
struct Result {
  ClearMotResult mot;
  int persons{0};
  std::size_t tracks{0};
  double sim_s{0.0}, track_s{0.0};
};

Result RunPlaza(std::uint64_t seed) {
  SceneConfig scene;
  scene.walls.push_back({.name = "north", .from_m = {-5, 23}, .to_m = {25, 23}});
  std::vector<LaserSensor> sensors;
  const double corners[3][3] = {{-1, -1, 45}, {21, -1, 135}, {21, 21, 225}};
  for (int i = 0; i < 3; ++i) {
    LdaConfig lda;
    lda.phase_s = 0.011 * i;
    sensors.push_back({.name = "lda" + std::to_string(i),
                       .X_WS = PoseConfig{.position_m = {corners[i][0], corners[i][1], 0.16},
                                          .yaw_deg = corners[i][2]}
                                   .ToIsometry(),
                       .config = lda});
  }
  World world(testing::PlazaConfig(1.3, 6), seed, kWarmupS + kSensorsS + 1,
              testing::TestDir("cui_plaza" + std::to_string(seed)));
  for (int k = 0; k <= static_cast<int>(kWarmupS * 10); ++k) {
    world.AdvanceTo(k * 0.1);
    world.ForgetBefore(k * 0.1 - 0.5);
  }
  LaserSimulator lasers(scene, sensors, seed, {.num_threads = 2});
  CuiLaserTracker tracker(CuiLaserConfig{});
  std::ostringstream gt;
  gt << "frame,t_s,id,x_m,y_m\n";
  std::set<int> persons;
  Result r;
  const int steps = static_cast<int>(kSensorsS * kRateHz);
  for (int k = 1; k <= steps; ++k) {
    const double t0 = kWarmupS + (k - 1) / kRateHz, t1 = kWarmupS + k / kRateHz;
    world.AdvanceTo(t1);
    const auto a = std::chrono::steady_clock::now();
    LaserOutput out = lasers.Simulate(world, t0, t1);
    const auto b = std::chrono::steady_clock::now();
    // Each call returns sensor by sensor; the tracker wants them by time.
    std::stable_sort(out.scans.begin(), out.scans.end(),
                     [](const LaserScan& x, const LaserScan& y) { return x.t_end_s < y.t_end_s; });
    for (const LaserScan& s : out.scans) tracker.AddScan(s);
    const auto c = std::chrono::steady_clock::now();
    r.sim_s += std::chrono::duration<double>(b - a).count();
    r.track_s += std::chrono::duration<double>(c - b).count();
    const std::int64_t frame = static_cast<std::int64_t>(std::llround(t1 * kRateHz));
    if (t1 >= kScoreFromS) {
      for (const AgentState& p : world.StateAt(t1)) {
        if (p.cls != AgentClass::kPerson) continue;
        gt << frame << "," << t1 << "," << p.id << "," << p.p_W.x() << "," << p.p_W.y() << "\n";
        if (p.p_W.x() >= 0 && p.p_W.x() <= 20 && p.p_W.y() >= 0 && p.p_W.y() <= 20) {
          persons.insert(p.id);
        }
      }
    }
    world.ForgetBefore(t1 - 0.5);
  }
  const auto a = std::chrono::steady_clock::now();
  std::vector<Track> tracks = tracker.Finish();
  r.track_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
  r.tracks = tracks.size();
  r.persons = static_cast<int>(persons.size());
  // Tracks as tracks.csv has them, from the first scored frame on.
  for (Track& t : tracks) {
    std::erase_if(t.samples, [](const TrackSample& s) { return s.t_s < kScoreFromS - 0.1; });
  }
  std::erase_if(tracks, [](const Track& t) { return t.samples.empty(); });
  std::ostringstream csv;
  WriteTracksCsv(csv, tracks, kRateHz, kWarmupS + kSensorsS);
  const DetectionTable gt_table = ParseFootfallCsv(gt.str(), "gt", TableRole::kGroundTruth);
  const DetectionTable track_table = ParseFootfallCsv(csv.str(), "tracks", TableRole::kTracks);
  // Scored: persons on the plaza; those on the access edges outside it are
  // ignored (a track on them is neither a hit nor a false positive).
  std::vector<GtRole> roles;
  for (const Detection& d : gt_table.rows) {
    const bool inside = d.x_m >= 0 && d.x_m <= 20 && d.y_m >= 0 && d.y_m <= 20;
    roles.push_back(inside ? GtRole::kScored : GtRole::kIgnored);
  }
  const std::vector<Eigen::Vector2d> plaza{{-1, -1}, {21, -1}, {21, 21}, {-1, 21}};
  const MatchCriterion criterion;  // 0.5 m
  const std::vector<EvalSequence> seq =
      BuildEvalSequences(gt_table, track_table, {roles}, criterion, Convention::kClear, plaza);
  r.mot = ComputeClearMot(seq.front(), Convention::kClear, criterion);
  return r;
}

TEST(CuiScenarioTest, LaserOnlyTrackerFollowsASmallCrowdOnThePlaza) {
  for (std::uint64_t seed : {1u, 2u}) {
    const Result r = RunPlaza(seed);
    std::printf(
        "seed %llu: %d persons, %zu tracks; MOTA %.3f MOTP %.3f m, GT %lld, FN %lld, "
        "FP %lld, IDSW %lld, frag %lld; simulation %.1f s, tracker %.2f s for %.0f s\n",
        static_cast<unsigned long long>(seed), r.persons, r.tracks, r.mot.mota, r.mot.motp,
        static_cast<long long>(r.mot.num_gt), static_cast<long long>(r.mot.false_negatives),
        static_cast<long long>(r.mot.false_positives), static_cast<long long>(r.mot.id_switches),
        static_cast<long long>(r.mot.fragmentations), r.sim_s, r.track_s, kSensorsS);
    // Measured (docs/cui.md): seed 1 MOTA 0.987 (3 persons, 2 FP), seed 2 0.893
    // (6 persons; 44 FN, most of them two people seeded late, 2-3 s after the
    // background was learned), no identity switch. 0.75 leaves room for the
    // simulator's small changes (ray timing, gait) without letting a broken
    // association or seeding pass: those drop MOTA below 0.5.
    EXPECT_GE(r.persons, 3);
    EXPECT_GT(r.mot.mota, 0.75);
    EXPECT_LE(r.mot.id_switches, 2);
  }
}

}  // namespace
}  // namespace footfall
