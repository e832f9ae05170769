#include "app/sweep_slurm.h"

#include <sstream>

#include "app/child_process.h"
#include "base/atomic_file.h"
#include "base/input_error.h"

namespace footfall {

namespace {

// Single-quoted for bash: safe whatever the path holds.
std::string Quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string SlurmScript(const SweepDir& dir, const std::vector<std::vector<std::string>>& batches,
                        const SlurmOptions& options, const std::string& footfall) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by footfall sweep --slurm: one array task per batch of the sweep's\n"
    << "# unfinished runs. Each task runs `footfall sweep task`, which skips runs that\n"
    << "# are done and publishes each run's folder whole, as a local sweep does.\n"
    << "#SBATCH --job-name=footfall-sweep\n"
    << "#SBATCH --array=0-" << batches.size() - 1;
  if (options.max_parallel > 0) s << "%" << options.max_parallel;
  s << "\n#SBATCH --cpus-per-task=" << options.cpus_per_task << "\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  if (!options.time.empty()) s << "#SBATCH --time=" << options.time << "\n";
  if (!options.account.empty()) s << "#SBATCH --account=" << options.account << "\n";
  if (!options.mem.empty()) s << "#SBATCH --mem=" << options.mem << "\n";
  s << "set -euo pipefail\n"
    << "batches=(\n";
  for (const auto& batch : batches) {
    std::string names;
    for (const std::string& n : batch) names += (names.empty() ? "" : " ") + n;
    s << "  " << Quoted(names) << "\n";
  }
  s << ")\n"
    << "# The run names are plain words (r0001 ...): split on purpose.\n"
    << "exec " << Quoted(footfall) << " sweep task " << Quoted(dir.root().string())
    << " ${batches[$SLURM_ARRAY_TASK_ID]}\n";
  return s.str();
}

std::string SubmitToSlurm(const SweepPlan& plan, const SweepDir& dir,
                          const SlurmOptions& options) {
  std::vector<std::vector<std::string>> batches;
  for (const SweepRun* run : dir.Unfinished(plan)) {
    if (batches.empty() || static_cast<int>(batches.back().size()) >= options.runs_per_task) {
      batches.emplace_back();
    }
    batches.back().push_back(run->name);
  }
  if (batches.empty()) return "";
  std::filesystem::create_directories(dir.root() / "slurm");
  int n = 1;
  while (std::filesystem::exists(dir.root() / "slurm" / ("submit-" + std::to_string(n) + ".sbatch"))) {
    ++n;
  }
  const std::filesystem::path script =
      dir.root() / "slurm" / ("submit-" + std::to_string(n) + ".sbatch");
  {
    AtomicFile out(script);
    out.stream() << SlurmScript(dir, batches, options, SelfExecutable().string());
    out.Commit();
  }
  // The log path goes on the command line: a #SBATCH line cannot quote spaces.
  std::vector<std::string> argv{"sbatch", "--parsable",
                                "--output=" + (dir.root() / "logs" / "slurm-%A_%a.log").string()};
  if (options.wait) argv.push_back("--wait");
  argv.insert(argv.end(), options.sbatch_args.begin(), options.sbatch_args.end());
  argv.push_back(script.string());
  std::string out;
  const int status = RunCaptured(argv, &out);
  // sbatch --parsable prints "JOBID" or "JOBID;CLUSTER".
  const std::string job = out.substr(0, out.find_first_of(";\n"));
  if (status == 127) {
    throw InputError("sbatch: cannot be started; expected Slurm's sbatch on PATH (on a cluster's "
                     "login node), or run the sweep locally without --slurm");
  }
  if (job.empty()) {
    throw InputError("sbatch refused " + script.string() + " (exit status " +
                     std::to_string(status) + "; its message is above)");
  }
  return job;
}

}  // namespace footfall
