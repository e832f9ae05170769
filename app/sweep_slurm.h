#pragma once

#include <string>
#include <vector>

#include "app/sweep_dir.h"

namespace footfall {

/// How `footfall sweep --slurm` submits: sbatch options, and how many runs each
/// array task takes.
struct SlurmOptions {
  std::string partition;  ///< sbatch --partition; empty: the cluster's default.
  std::string time;       ///< sbatch --time per array task, e.g. 01:00:00.
  std::string account;    ///< sbatch --account.
  std::string mem;        ///< sbatch --mem per array task, e.g. 4G.
  int cpus_per_task{1};
  int runs_per_task{1};  ///< Runs one array task does one after another.
  int max_parallel{0};   ///< Array tasks at once (sbatch --array=...%N); 0: no limit.
  std::vector<std::string> sbatch_args;  ///< Passed to sbatch as they are.
  bool wait{false};      ///< sbatch --wait: return when the job has ended.
};

/// The job-array script for the unfinished runs `batches` (one array task per
/// batch): every task runs `footfall sweep task DIR NAME...` with the program
/// at `footfall`, so the same resume rule holds as locally.
std::string SlurmScript(const SweepDir& dir, const std::vector<std::vector<std::string>>& batches,
                        const SlurmOptions& options, const std::string& footfall);

/// Writes DIR/slurm/submit-N.sbatch for the unfinished runs of `plan` and
/// submits it with sbatch. @return the job id, or "" when every run is done.
/// @throws InputError when sbatch is missing or refuses the job (with its
/// message).
std::string SubmitToSlurm(const SweepPlan& plan, const SweepDir& dir,
                          const SlurmOptions& options);

}  // namespace footfall
