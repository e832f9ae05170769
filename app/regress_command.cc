#include "app/regress_command.h"

#include <algorithm>
#include <iostream>

#include "app/regression.h"
#include "app/run.h"
#include "app/scenario.h"
#include "app/sweep_metrics.h"
#include "app/sweep_plan.h"
#include "base/atomic_file.h"
#include "base/input_error.h"

namespace footfall {

namespace {

struct RegressArguments {
  std::string expected{"scenarios/regression/expected.yaml"};
  std::string out{"results/regress"};
  std::vector<std::string> only;
  std::vector<std::string> overrides;
  bool update{false};
};

bool Selected(const RegressionCase& c, const std::vector<std::string>& only) {
  return only.empty() || std::find(only.begin(), only.end(), c.scenario) != only.end() ||
         std::find(only.begin(), only.end(), c.Name()) != only.end();
}

// Runs one case as `footfall run` would, without writing sensor streams.
RegressionCase Measure(const RegressionCase& c, const std::filesystem::path& folder,
                       const RegressArguments& args) {
  const std::filesystem::path file = folder / c.scenario / "scenario.yaml";
  std::vector<std::string> overrides{"tracker.type=" + c.tracker};
  const std::vector<std::string> streams_off = StreamsOff(LoadScenario(file, overrides));
  overrides.insert(overrides.end(), streams_off.begin(), streams_off.end());
  overrides.insert(overrides.end(), args.overrides.begin(), args.overrides.end());
  RunOptions options;
  options.out_dir = std::filesystem::path(args.out) / (c.scenario + "-" + c.tracker);
  const RunSummary summary = RunScenario(LoadScenario(file, overrides), options);
  const auto values = ReadRunMetrics(summary.out_dir / "metrics.json",
                                     {"mota", "id_switches", "idf1"});
  RegressionCase measured = c;
  measured.mota = values[0].value_or(0.0);
  measured.id_switches = values[1].value_or(0.0);
  measured.idf1 = values[2].value_or(0.0);
  return measured;
}

}  // namespace

void AddRegressCommand(CLI::App& app) {
  auto args = std::make_shared<RegressArguments>();
  CLI::App* regress = app.add_subcommand(
      "regress",
      "Run the fixed regression scenarios with their trackers and compare MOTA, ID switches\n"
      "and IDF1 with the committed expectations; exits 3 with a table of what got worse.\n"
      "--update rewrites the expectations when a change is meant to move them.");
  regress->add_option("--expected", args->expected,
                      "Expectations file; its cases' scenarios are folders beside it")
      ->capture_default_str();
  regress->add_option("--out", args->out, "Folder for the cases' runs")->capture_default_str();
  regress->add_option("--only", args->only,
                      "Run only this case (SCENARIO or SCENARIO/TRACKER); repeatable");
  regress->add_option("--set", args->overrides,
                      "Override a scenario key in every case run, KEY.PATH=VALUE (repeatable): "
                      "try a change before committing it");
  regress->add_flag("--update", args->update,
                    "Write the measured values into the expectations file");
  regress->callback([args] {
    const std::filesystem::path expected_file = args->expected;
    RegressionFile file = ReadYamlFile<RegressionFile>(expected_file);
    const std::filesystem::path folder = expected_file.parent_path();
    std::vector<RegressionOutcome> outcomes;
    for (RegressionCase& c : file.cases) {
      if (!Selected(c, args->only)) continue;
      std::cerr << "footfall: regress " << c.Name() << "\n";
      const RegressionCase measured = Measure(c, folder, *args);
      outcomes.push_back(Compare(c, measured, file.tolerance));
      if (args->update) c = measured;
    }
    if (outcomes.empty()) {
      throw InputError("--only: no case of " + expected_file.string() +
                       " is selected; expected SCENARIO or SCENARIO/TRACKER of one of its cases");
    }
    std::cout << FormatRegressionTable(outcomes, file.tolerance);
    if (args->update) {
      AtomicFile out(expected_file);
      out.stream() << RegressionFileText(file, LeadingComments(expected_file));
      out.Commit();
      std::cout << "footfall: wrote the measured values into " << expected_file.string()
                << "; review the diff and commit it\n";
      return;
    }
    int worse = 0, better = 0;
    for (const RegressionOutcome& o : outcomes) {
      worse += static_cast<int>(o.worse.size());
      better += static_cast<int>(o.better.size());
    }
    if (better > 0) {
      std::cout << "footfall: " << better << " metric(s) got better beyond the tolerance; "
                << "footfall regress --update records them\n";
    }
    if (worse > 0) {
      std::cout << "footfall: " << worse << " metric(s) got WORSE than "
                << expected_file.string() << " allows\n";
      throw CLI::RuntimeError(3);
    }
    std::cout << "footfall: " << outcomes.size() << " case(s) as expected\n";
  });
}

}  // namespace footfall
