#include "app/run_command.h"

#include <iostream>

#include "app/progress.h"
#include "app/render_command.h"
#include "app/run.h"
#include "app/scenario.h"
#include "base/number_text.h"

namespace footfall {

namespace {
struct RunArguments {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::vector<std::string> overrides;
  bool render{false};
};
}  // namespace

void AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* run = app.add_subcommand(
      "run",
      "Run a scenario end to end: crowd, sensors, trackers and scores as the scenario names\n"
      "them. Writes scenario.yaml (resolved), gt.csv, run.json and timing.json into the\n"
      "output folder, which appears whole when the run has finished (docs/formats.md).\n"
      "Shows progress on a terminal; quiet in logs and CI.");
  run->add_option("SCENARIO", args->scenario, "Scenario YAML file")->required();
  run->add_option("--out", args->out, "Output folder (default: results/NAME)");
  run->add_option("--seed", args->seed, "Master seed, replacing the scenario's 'seed'");
  run->add_option("--duration", args->duration_s,
                  "Simulated seconds, replacing the scenario's 'duration_s'")
      ->check(CLI::PositiveNumber);
  run->add_option("--set", args->overrides,
                  "Override any scenario key: KEY.PATH=VALUE, list items by index "
                  "(e.g. --set crowd.step_s=0.05 --set sensors.0.pose.yaw_deg=90); repeatable");
  run->add_flag("--render", args->render,
                "Then draw the run's pictures and videos into OUT/render, as footfall render does");
  run->callback([args] {
    std::vector<std::string> overrides = args->overrides;
    if (args->seed) overrides.push_back("seed=" + std::to_string(*args->seed));
    if (args->duration_s) overrides.push_back("duration_s=" + ShortestText(*args->duration_s));
    const Scenario scenario = LoadScenario(args->scenario, overrides);
    RunOptions options;
    options.out_dir = args->out.empty() ? std::filesystem::path("results") / scenario.name
                                        : std::filesystem::path(args->out);
    const RunSummary summary = RunScenario(scenario, options);
    std::cout << summary.Describe();
    if (args->render) {
      RenderOptions render;
      render.run_dir = summary.out_dir;
      for (const auto& file : RenderRun(render)) {
        std::cout << "footfall: drew " << file.string() << "\n";
      }
    }
  });
}

}  // namespace footfall
