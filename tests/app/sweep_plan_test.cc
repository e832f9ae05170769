#include "app/sweep_plan.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "app/sweep_dir.h"
#include "app/sweep_metrics.h"
#include "base/input_error.h"
#include "tests/temp_dir_test.h"

namespace footfall {
namespace {

namespace fs = std::filesystem;
using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

class SweepPlanTest : public TempDirTest {
 protected:
  // A sweep file in the temporary folder, its scenario given absolute.
  fs::path Sweep(const std::string& body) {
    const fs::path file = root_ / "sweep.yaml";
    std::ofstream(file) << "scenario: "
                        << fs::absolute("scenarios/ci_close_crossing/scenario.yaml").string()
                        << "\nset: [tracker.type=cui_laser]\n"
                        << body;
    return file;
  }
  std::string ErrorOf(const std::string& body) {
    try {
      LoadSweep(Sweep(body));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(SweepPlanTest, GridExpandsEveryCombinationWithSeedsFastest) {
  const SweepPlan plan = LoadSweep("tests/data/sweeps/crossing.yaml");
  ASSERT_EQ(plan.runs.size(), 81u);  // 3 x 3 x 3 values x 3 seeds
  EXPECT_THAT(plan.keys, ElementsAre("tracker.foot_gate_m", "tracker.max_coast_s",
                                     "sensors.0.range_noise_sigma_m"));
  EXPECT_EQ(plan.runs[0].name, "r0001");
  EXPECT_EQ(plan.runs[80].name, "r0081");
  EXPECT_THAT(plan.runs[0].values, ElementsAre("0.2", "0.25", "0.01"));
  EXPECT_EQ(plan.runs[1].seed, 2u);
  EXPECT_THAT(plan.runs[1].values, ElementsAre("0.2", "0.25", "0.01"));
  // The range with a count ends exactly at `to`; the one with a step has its
  // multiples without rounding noise.
  EXPECT_THAT(plan.runs[3].values, ElementsAre("0.2", "0.25", "0.03"));
  EXPECT_THAT(plan.runs[9].values, ElementsAre("0.2", "0.5", "0.01"));
  EXPECT_THAT(plan.runs[80].values, ElementsAre("0.4", "0.75", "0.05"));
  EXPECT_EQ(plan.runs[80].seed, 3u);
  // Streams are off unless the sweep keeps them.
  EXPECT_THAT(plan.set, ElementsAre("tracker.type=cui_laser", "sensors.0.record=false"));
  EXPECT_THAT(plan.Overrides(plan.runs[1]),
              ElementsAre("tracker.type=cui_laser", "sensors.0.record=false",
                          "tracker.foot_gate_m=0.2", "tracker.max_coast_s=0.25",
                          "sensors.0.range_noise_sigma_m=0.01", "seed=2"));
}

TEST_F(SweepPlanTest, ZipTakesTheIthValuesTogether) {
  const SweepPlan plan = LoadSweep(Sweep(
      "combine: zip\nparameters:\n"
      "  - {key: tracker.foot_gate_m, values: [0.2, 0.3]}\n"
      "  - {key: tracker.max_coast_s, range: {from: 0.5, to: 1, count: 2}}\n"));
  ASSERT_EQ(plan.runs.size(), 2u);  // the scenario's own seed only
  EXPECT_THAT(plan.runs[0].values, ElementsAre("0.2", "0.5"));
  EXPECT_THAT(plan.runs[1].values, ElementsAre("0.3", "1"));
  EXPECT_EQ(plan.runs[1].seed, 1u);
}

TEST_F(SweepPlanTest, ErrorsNameTheSweepFilesLineAndTheRun) {
  std::string e;
  try {
    LoadSweep("tests/data/sweeps/bad_value.yaml");
  } catch (const InputError& error) {
    e = error.what();
  }
  EXPECT_EQ(e, "tests/data/sweeps/bad_value.yaml:6:24: parameters.0.values.2: run r0003: "
               "--set tracker.foot_gate_m=-1: tracker.foot_gate_m: -1 is out of range; "
               "expected > 0");
  EXPECT_THAT(ErrorOf("parameters:\n  - {key: tracker.no_such_key, values: [1]}\n"),
              HasSubstr("sweep.yaml:4:41: parameters.0.values.0: run r0001: --set "
                        "tracker.no_such_key=1: tracker: unknown key 'no_such_key'"));
  EXPECT_THAT(ErrorOf("combine: zip\nparameters:\n  - {key: tracker.foot_gate_m, values: [1, 2]}\n"
                      "  - {key: tracker.max_coast_s, values: [1]}\n"),
              HasSubstr("sweep.yaml:6:41: parameters.1.values.0: combine: zip needs every "
                        "parameter to have 2 values (as many as tracker.foot_gate_m); "
                        "tracker.max_coast_s has 1"));
  EXPECT_THAT(ErrorOf("metrics: [mota, motaa]\n"),
              HasSubstr("sweep.yaml:3:17: metrics.1: 'motaa' is not a metric; expected one of: "));
  EXPECT_THAT(ErrorOf("seeds: [1, two]\n"),
              HasSubstr("sweep.yaml:3:12: seeds.1: 'two' is not a seed"));
  EXPECT_THAT(ErrorOf("parameters:\n  - {key: tracker.foot_gate_m, values: [1], "
                      "range: {from: 1, to: 2, count: 2}}\n"),
              HasSubstr("parameters.0: a parameter takes either values"));
  EXPECT_THAT(ErrorOf("parameters:\n  - {key: tracker.foot_gate_m, range: {from: 1, to: 2}}\n"),
              HasSubstr("a range takes either count (>= 1) or step (> 0)"));
  EXPECT_THAT(ErrorOf("parameters:\n  - {key: tracker.type, values: [none]}\n"),
              HasSubstr("has no tracker (tracker.type is none)"));
}

TEST_F(SweepPlanTest, PlanRoundTripsAndARestartMustMatchIt) {
  const SweepPlan plan = LoadSweep("tests/data/sweeps/crossing.yaml");
  const SweepDir dir(root_ / "out");
  PrepareSweepDir(plan, dir);
  EXPECT_EQ(ReadPlan(dir.plan()), plan);
  PrepareSweepDir(plan, dir);  // a restart of the same sweep

  SweepPlan changed = plan;
  changed.runs[4].values[1] = "0.3";
  try {
    PrepareSweepDir(changed, dir);
    FAIL() << "a changed sweep must not resume into the folder";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("holds another sweep (run r0005 had other values"));
  }
  EXPECT_EQ(dir.Unfinished(plan).size(), 81u);
}

TEST_F(SweepPlanTest, MetricNamesComeFromTheScoreReport) {
  const auto& names = KnownMetricNames();
  for (const char* n : {"mota", "motp", "id_switches", "fragmentations", "idf1", "hota", "det_a",
                        "observable.mota"}) {
    EXPECT_THAT(names, Contains(n));
  }
  EXPECT_THAT(names, ::testing::Not(Contains("alpha")));  // HOTA's curve is left out
}

}  // namespace
}  // namespace footfall
