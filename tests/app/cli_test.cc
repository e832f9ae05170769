// The footfall program as a user runs it: exit codes and messages on stderr.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "tests/run_footfall.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using Result = FootfallResult;

TEST(CliTest, HelpExplainsEachSubcommand) {
  const Result r = RunFootfall("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("run"));
  EXPECT_THAT(r.output, HasSubstr("scenario"));
}

TEST(CliTest, MistypedKeyIsLocatedWithSuggestion) {
  const Result r = RunFootfall("scenario check tests/data/scenarios/mistyped_key.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("mistyped_key.yaml:3:1: unknown key 'durations_s'; did you mean 'duration_s'?"));
}

TEST(CliTest, NegativeDurationNamesValueAndRange) {
  const Result r = RunFootfall("scenario check tests/data/scenarios/negative_duration.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("negative_duration.yaml:3:13: duration_s: -5 is out of range; expected in (0, 86400]"));
}

TEST(CliTest, MissingFileNamesIt) {
  Result r = RunFootfall("scenario check tests/data/scenarios/missing_mesh.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("missing_mesh.yaml:5:14: scene.meshes.0.file: file 'no_such_mesh.ply' does not exist"));
  r = RunFootfall("run tests/data/scenarios/no_such_scenario.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("no_such_scenario.yaml: no such file"));
}

TEST(CliTest, RunRejectsBadOverridesBeforeWritingAnything) {
  const Result r = RunFootfall("run tests/data/scenarios/negative_duration.yaml --set duration_s=abc --out /tmp/footfall_cli_never");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("--set duration_s=abc: duration_s: 'abc' is not a number"));
  EXPECT_FALSE(std::system("test -e /tmp/footfall_cli_never") == 0);
}

TEST(CliTest, SensorKeysFollowTheirType) {
  // An HDL-64E key on an LD-A entry is unknown there.
  Result r = RunFootfall(
      "scenario check scenarios/ci_close_crossing/scenario.yaml --set sensors.0.rotation_rate_hz=10");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("unknown key 'rotation_rate_hz'"));
  r = RunFootfall("scenario check scenarios/ci_close_crossing/scenario.yaml --set sensors.0.rate_hz=0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("rate_hz: 0 is out of range"));
}

TEST(CliTest, TrackerNeedsSensorsOfItsInputType) {
  Result r = RunFootfall(
      "scenario check scenarios/ci_close_crossing/scenario.yaml --set 'tracker={type: sdat}'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("a sdat tracker needs a sensor of type hdl64e"));
  r = RunFootfall("scenario check scenarios/ci_close_crossing/scenario.yaml "
                  "--set 'tracker={type: cui_laser, sensors: floor_scaner}'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("tracker.sensors names 'floor_scaner', which is not a sensor"));
  r = RunFootfall("scenario check scenarios/ci_close_crossing/scenario.yaml "
                  "--set 'tracker={type: cui_laser}'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(CliTest, BenchSimTimesEachStageAfterTheWarmUp) {
  Result r = RunFootfall("bench sim scenarios/ci_crowd/scenario.yaml --warmup-s 5 --set duration_s=8");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("3 s timed after 5 s of warm-up, SUMO step 0.1 s"));
  for (const char* stage :
       {"crowd (libsumo) alone", "crowd + trajectories, gait", "crowd + gait + every mesh"}) {
    EXPECT_THAT(r.output, HasSubstr(stage));
  }
  EXPECT_THAT(r.output, HasSubstr("person-s/CPU-s"));
  r = RunFootfall("bench sim scenarios/ci_crowd/scenario.yaml --warmup-s 8 --set duration_s=8");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output,
              HasSubstr("--warmup-s 8: expected less than the scenario's duration_s, 8"));
}

}  // namespace
}  // namespace footfall
