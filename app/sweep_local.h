#pragma once

#include "app/sweep_dir.h"

namespace footfall {

struct LocalSweepOptions {
  int jobs{1};  ///< Runs at once, each in its own process.
};

/// What RunSweepLocally did.
struct SweepTally {
  int total{0};
  int done_before{0};  ///< Finished by an earlier attempt: skipped.
  int done{0};         ///< Finished now.
  int failed{0};
  bool interrupted{false};  ///< Stopped by SIGINT, SIGTERM or SIGHUP.
};

/// Runs the unfinished runs of `plan` into `dir`, `jobs` at a time, each as a
/// child process `footfall sweep task DIR NAME` logging to logs/NAME.log, with a
/// progress line on stderr (redrawn on a terminal, every 10 s in logs). A failed
/// run is recorded in failed/NAME.txt and the sweep goes on. On SIGINT, SIGTERM
/// or SIGHUP the running runs are stopped and nothing finished is lost: the
/// same command finishes the rest. Holds a lock on the folder so that two sweeps
/// never run in one folder at once.
/// @pre PrepareSweepDir(plan, dir) succeeded.
/// @throws InputError when the folder is locked by another sweep.
SweepTally RunSweepLocally(const SweepPlan& plan, const SweepDir& dir,
                           const LocalSweepOptions& options);

}  // namespace footfall
