#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/sweep_plan.h"

namespace footfall {

/// A sweep's output folder (docs/sweeps.md):
///   plan.json            the expanded runs, fixed when the sweep began
///   runs/NAME/           a finished run, as footfall run writes it; a run's
///                        folder appears whole when it has finished, so its
///                        presence is what "done" means
///   failed/NAME.txt      why the last attempt at run NAME failed
///   logs/NAME.log        what the run printed
///   results.csv, summary.csv, plots/   collected results
class SweepDir {
 public:
  explicit SweepDir(std::filesystem::path root);

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path plan() const { return root_ / "plan.json"; }
  std::filesystem::path run(const std::string& name) const { return root_ / "runs" / name; }
  std::filesystem::path failure(const std::string& name) const {
    return root_ / "failed" / (name + ".txt");
  }
  std::filesystem::path log(const std::string& name) const {
    return root_ / "logs" / (name + ".log");
  }
  std::filesystem::path results() const { return root_ / "results.csv"; }

  bool Done(const std::string& name) const;
  /// The runs of `plan` not done yet, in plan order.
  std::vector<const SweepRun*> Unfinished(const SweepPlan& plan) const;
  /// Removes what an interrupted attempt at run `name` left behind (its staging
  /// folder). @pre no process is running it.
  void ClearLeftovers(const std::string& name) const;

 private:
  std::filesystem::path root_;
};

/// An exclusive lock on DIR/.lock while a sweep runs or submits in the folder,
/// released by the kernel however the process ends: two sweeps never run the
/// same runs at once.
class SweepLock {
 public:
  /// @throws InputError when another sweep holds it.
  explicit SweepLock(const SweepDir& dir);
  ~SweepLock();
  SweepLock(const SweepLock&) = delete;
  SweepLock& operator=(const SweepLock&) = delete;

 private:
  int fd_;
};

/// Makes the folder and writes plan.json, or, when the folder holds a sweep
/// already, checks that `plan` is the plan it began with (a restart).
/// @throws InputError when the folder holds another sweep's plan, naming the
/// first difference.
void PrepareSweepDir(const SweepPlan& plan, const SweepDir& dir);

/// Runs `run` of `plan` in this process into its folder, unless it is done.
/// A failure is written to failed/NAME.txt (and printed), not thrown.
/// @return whether the run is done.
bool RunSweepTask(const SweepPlan& plan, const SweepDir& dir, const SweepRun& run);

}  // namespace footfall
