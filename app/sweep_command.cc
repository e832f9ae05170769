#include "app/sweep_command.h"

#include <iostream>
#include <thread>

#include "app/sweep_local.h"
#include "app/sweep_results.h"
#include "app/sweep_slurm.h"
#include "app/sweep_summary.h"
#include "base/input_error.h"

namespace footfall {

namespace {

struct SweepArguments {
  std::string file;
  std::string out;
  int jobs{0};
  bool slurm{false};
  SlurmOptions slurm_options;
};

// Collects the results into results.csv; exit status 3 unless every run is done.
void CollectAndReport(const SweepPlan& plan, const SweepDir& dir) {
  const std::vector<SweepResult> results = CollectResults(plan, dir);
  WriteResultsCsv(plan, results, dir.results());
  std::cout << "footfall: " << DescribeResults(results) << "; table in "
            << dir.results().string() << "\n";
  int failed = 0;
  for (const SweepResult& r : results) {
    if (r.status == "failed") {
      std::cout << "footfall: run " << r.run->name << " failed: " << r.error << "\n";
      ++failed;
    }
  }
  if (failed > 0) {
    std::cout << "footfall: the failures are in " << (dir.root() / "failed").string()
              << "/, what the runs printed in " << (dir.root() / "logs").string()
              << "/; the same command retries them\n";
  }
  for (const SweepResult& r : results) {
    if (r.status != "done") throw CLI::RuntimeError(3);
  }
  std::cout << "footfall: means, intervals and plots: footfall sweep summary "
            << dir.root().string() << "\n";
}

void AddRunOptions(CLI::App* sweep, const std::shared_ptr<SweepArguments>& args) {
  sweep->add_option("FILE", args->file, "Sweep YAML file (docs/sweeps.md)");
  sweep->add_option("--out", args->out,
                    "Sweep folder: plan.json, runs/, results.csv (a killed sweep resumes "
                    "from it)");
  sweep->add_option("-j,--jobs", args->jobs, "Runs at once, each in its own process "
                    "(default: the number of cores)")
      ->check(CLI::PositiveNumber);
  sweep->add_flag("--slurm", args->slurm,
                  "Submit the unfinished runs as a Slurm job array instead of running them "
                  "here; then 'footfall sweep collect DIR'");
  SlurmOptions& s = args->slurm_options;
  sweep->add_option("--partition", s.partition, "Slurm partition");
  sweep->add_option("--time", s.time, "Slurm time limit per array task, e.g. 02:00:00");
  sweep->add_option("--account", s.account, "Slurm account");
  sweep->add_option("--mem", s.mem, "Slurm memory per array task, e.g. 4G");
  sweep->add_option("--cpus-per-task", s.cpus_per_task, "Slurm CPUs per array task")
      ->check(CLI::PositiveNumber);
  sweep->add_option("--runs-per-task", s.runs_per_task,
                    "Runs per array task, done one after another (default 1)")
      ->check(CLI::PositiveNumber);
  sweep->add_option("--max-parallel", s.max_parallel, "Array tasks running at once (%N)")
      ->check(CLI::PositiveNumber);
  sweep->add_option("--sbatch-arg", s.sbatch_args, "Any other sbatch option, passed as it is "
                    "(repeatable), e.g. --sbatch-arg=--qos=short");
  sweep->add_flag("--wait", s.wait, "With --slurm: wait for the job to end, then collect");
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArguments>();
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Run a scenario over a grid of parameter values and seeds (docs/sweeps.md):\n"
      "  footfall sweep FILE --out DIR [-j N]    every run, N at a time, here\n"
      "  footfall sweep FILE --out DIR --slurm   as a Slurm job array\n"
      "  footfall sweep check FILE               validate every expanded run\n"
      "  footfall sweep collect DIR              gather results.csv\n"
      "  footfall sweep summary DIR              means, 95% intervals and plots\n"
      "A killed sweep started again skips the finished runs.");
  sweep->require_subcommand(0, 1);
  AddRunOptions(sweep, args);
  sweep->callback([sweep, args] {
    if (!sweep->get_subcommands().empty()) return;
    if (args->file.empty() || args->out.empty()) {
      throw CLI::ValidationError("footfall sweep FILE --out DIR: both are needed");
    }
    const SweepPlan plan = LoadSweep(args->file);
    const SweepDir dir(args->out);
    PrepareSweepDir(plan, dir);
    if (args->slurm) {
      std::string job;
      {
        const SweepLock lock(dir);  // not while a local sweep runs these runs
        job = SubmitToSlurm(plan, dir, args->slurm_options);
      }
      if (job.empty()) {
        std::cout << "footfall: every run is done already\n";
      } else {
        std::cout << "footfall: submitted Slurm job " << job << " for "
                  << dir.Unfinished(plan).size() << " runs; logs in "
                  << (dir.root() / "logs").string() << "/\n";
      }
      if (!job.empty() && !args->slurm_options.wait) {
        std::cout << "footfall: when it has ended: footfall sweep collect " << dir.root().string()
                  << "\n";
        return;
      }
      CollectAndReport(plan, dir);
      return;
    }
    LocalSweepOptions options;
    options.jobs = args->jobs > 0 ? args->jobs
                                  : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const SweepTally tally = RunSweepLocally(plan, dir, options);
    if (tally.interrupted) {
      std::cout << "footfall: sweep interrupted with " << tally.done_before + tally.done << " of "
                << tally.total << " runs done; the same command finishes the rest\n";
      throw CLI::RuntimeError(130);
    }
    CollectAndReport(plan, dir);
  });

  auto check_file = std::make_shared<std::string>();
  CLI::App* check = sweep->add_subcommand(
      "check", "Validate a sweep file and every run it expands to, before anything runs");
  check->add_option("FILE", *check_file, "Sweep YAML file")->required();
  check->callback([check_file] {
    const SweepPlan plan = LoadSweep(*check_file);
    std::cout << *check_file << ": ok: " << plan.runs.size() << " runs of "
              << plan.scenario.string() << ", varying";
    for (const std::string& k : plan.keys) std::cout << " " << k;
    if (plan.keys.empty()) std::cout << " only the seed";
    std::cout << "; collecting";
    for (const std::string& m : plan.metrics) std::cout << " " << m;
    std::cout << "\n";
  });

  auto collect_dir = std::make_shared<std::string>();
  CLI::App* collect = sweep->add_subcommand(
      "collect", "Gather a sweep folder's runs into results.csv (after a Slurm job, say)");
  collect->add_option("DIR", *collect_dir, "Sweep folder")->required();
  collect->callback([collect_dir] {
    const SweepDir dir(*collect_dir);
    CollectAndReport(ReadPlan(dir.plan()), dir);
  });

  auto summary_dir = std::make_shared<std::string>();
  CLI::App* summary = sweep->add_subcommand(
      "summary",
      "Mean and 95% interval over seeds per parameter setting (printed and in summary.csv),\n"
      "and plots of each metric against each parameter (plots/METRIC_vs_KEY.png)");
  summary->add_option("DIR", *summary_dir, "Sweep folder")->required();
  summary->callback([summary_dir] {
    const SweepDir dir(*summary_dir);
    const SweepPlan plan = ReadPlan(dir.plan());
    const std::vector<SweepResult> results = CollectResults(plan, dir);
    WriteResultsCsv(plan, results, dir.results());
    const std::vector<SettingSummary> settings = Summarize(plan, results);
    std::cout << FormatSummary(plan, settings);
    WriteSummaryCsv(plan, settings, dir.root() / "summary.csv");
    std::cout << "footfall: " << DescribeResults(results) << "; "
              << (dir.root() / "summary.csv").string() << "\n";
    for (const auto& file : WriteSummaryPlots(plan, settings, dir.root() / "plots")) {
      std::cout << "footfall: drew " << file.string() << "\n";
    }
  });

  auto task_dir = std::make_shared<std::string>();
  auto task_runs = std::make_shared<std::vector<std::string>>();
  CLI::App* task = sweep->add_subcommand(
      "task", "Run the named runs of a sweep folder in this process (what a sweep starts)");
  task->group("");  // internal: local sweeps and Slurm array tasks call it
  task->add_option("DIR", *task_dir, "Sweep folder")->required();
  task->add_option("RUNS", *task_runs, "Run names (r0001 ...)")->required();
  task->callback([task_dir, task_runs] {
    const SweepDir dir(*task_dir);
    const SweepPlan plan = ReadPlan(dir.plan());
    bool ok = true;
    for (const std::string& name : *task_runs) {
      const SweepRun* run = plan.Find(name);
      if (run == nullptr) {
        throw InputError(dir.plan().string() + ": has no run '" + name + "'; expected one of " +
                         plan.runs.front().name + " to " + plan.runs.back().name);
      }
      ok = RunSweepTask(plan, dir, *run) && ok;
    }
    if (!ok) throw CLI::RuntimeError(3);
  });
}

}  // namespace footfall
