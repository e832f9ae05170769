#include "app/sweep_dir.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <iostream>

#include "app/run.h"
#include "app/scenario.h"
#include "base/atomic_file.h"
#include "base/input_error.h"

namespace footfall {

namespace fs = std::filesystem;

namespace {

// The first way `found` differs from `wanted`, for the restart error.
std::string FirstDifference(const SweepPlan& wanted, const SweepPlan& found) {
  if (wanted.scenario != found.scenario) {
    return "the base scenario was " + found.scenario.string() + ", now " + wanted.scenario.string();
  }
  if (wanted.scenario_digest != found.scenario_digest) return "the base scenario file changed";
  if (wanted.set != found.set) return "its fixed settings (set:) changed";
  if (wanted.keys != found.keys) return "its varied keys changed";
  if (wanted.metrics != found.metrics) return "its metrics changed";
  if (wanted.runs.size() != found.runs.size()) {
    return "it had " + std::to_string(found.runs.size()) + " runs, now " +
           std::to_string(wanted.runs.size());
  }
  for (std::size_t i = 0; i < wanted.runs.size(); ++i) {
    if (!(wanted.runs[i].seed == found.runs[i].seed &&
          wanted.runs[i].values == found.runs[i].values)) {
      return "run " + found.runs[i].name + " had other values or another seed";
    }
  }
  return "the plans differ";
}

}  // namespace

SweepDir::SweepDir(fs::path root) : root_(fs::absolute(std::move(root)).lexically_normal()) {}

bool SweepDir::Done(const std::string& name) const { return fs::is_directory(run(name)); }

std::vector<const SweepRun*> SweepDir::Unfinished(const SweepPlan& plan) const {
  std::vector<const SweepRun*> out;
  for (const SweepRun& r : plan.runs) {
    if (!Done(r.name)) out.push_back(&r);
  }
  return out;
}

void SweepDir::ClearLeftovers(const std::string& name) const {
  std::error_code error;
  // OutputDir's staging folder ".NAME.partial-PID", which a killed run cannot
  // remove itself.
  const std::string prefix = "." + name + ".partial-";
  for (const fs::directory_entry& e : fs::directory_iterator(root_ / "runs", error)) {
    if (e.path().filename().string().starts_with(prefix)) fs::remove_all(e.path(), error);
  }
}

SweepLock::SweepLock(const SweepDir& dir)
    : fd_(::open((dir.root() / ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
  if (fd_ < 0 || ::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (fd_ >= 0) ::close(fd_);
    throw InputError(dir.root().string() +
                     ": another footfall sweep is running in this folder; expected one sweep "
                     "per folder at a time");
  }
}

SweepLock::~SweepLock() { ::close(fd_); }

void PrepareSweepDir(const SweepPlan& plan, const SweepDir& dir) {
  std::error_code error;
  for (const char* sub : {"runs", "failed", "logs"}) {
    fs::create_directories(dir.root() / sub, error);
    if (error) {
      throw InputError((dir.root() / sub).string() + ": cannot be created (" + error.message() +
                       "); expected a writable folder for --out");
    }
  }
  if (fs::exists(dir.plan())) {
    const SweepPlan found = ReadPlan(dir.plan());
    if (!(found == plan)) {
      throw InputError(dir.root().string() + ": holds another sweep (" +
                       FirstDifference(plan, found) +
                       "); expected the sweep it began with, to resume it. Use a new --out "
                       "folder for a changed sweep");
    }
    return;
  }
  AtomicFile out(dir.plan());
  out.stream() << PlanJson(plan);
  out.Commit();
}

bool RunSweepTask(const SweepPlan& plan, const SweepDir& dir, const SweepRun& run) {
  if (dir.Done(run.name)) {
    std::cout << "footfall: run " << run.name << " is done already\n";
    return true;
  }
  dir.ClearLeftovers(run.name);
  std::error_code ignored;
  fs::remove(dir.failure(run.name), ignored);
  try {
    if (FileDigest(plan.scenario) != plan.scenario_digest) {
      throw InputError(plan.scenario.string() +
                       ": changed since the sweep began; expected the same base scenario for "
                       "every run (restore it, or start the changed sweep in a new --out folder)");
    }
    const Scenario scenario = LoadScenario(plan.scenario, plan.Overrides(run));
    RunOptions options;
    options.out_dir = dir.run(run.name);
    std::cout << RunScenario(scenario, options).Describe();
    return true;
  } catch (const std::exception& e) {
    AtomicFile out(dir.failure(run.name));
    out.stream() << e.what() << "\n";
    out.Commit();
    std::cerr << "footfall: run " << run.name << " failed: " << e.what() << "\n";
    return false;
  }
}

}  // namespace footfall
