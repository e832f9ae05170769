#include "app/sweep_local.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "app/child_process.h"
#include "base/atomic_file.h"
#include "base/input_error.h"

namespace footfall {

namespace {

using Clock = std::chrono::steady_clock;

// Blocks the signals the sweep waits for, for its lifetime, so that it can
// wait for them (sigtimedwait) instead of handling them asynchronously.
class BlockedSignals {
 public:
  BlockedSignals() {
    sigemptyset(&set_);
    for (int s : {SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigaddset(&set_, s);
    ::sigprocmask(SIG_BLOCK, &set_, &old_);
  }
  ~BlockedSignals() { ::sigprocmask(SIG_SETMASK, &old_, nullptr); }
  BlockedSignals(const BlockedSignals&) = delete;
  BlockedSignals& operator=(const BlockedSignals&) = delete;
  const sigset_t& set() const { return set_; }

 private:
  sigset_t set_;
  sigset_t old_;
};

std::string Minutes(double s) {
  if (s < 90) return std::to_string(static_cast<int>(std::ceil(s))) + " s";
  return std::to_string(static_cast<int>(std::round(s / 60))) + " min";
}

// The last lines of a run's log, for a failure record when the run could not
// write its own (it crashed or was killed).
std::string Tail(const std::filesystem::path& log, std::size_t lines) {
  std::ifstream in(log);
  std::deque<std::string> last;
  for (std::string line; std::getline(in, line);) {
    last.push_back(line);
    if (last.size() > lines) last.pop_front();
  }
  std::string out;
  for (const std::string& l : last) out += l + "\n";
  return out;
}

class ProgressLine {
 public:
  ProgressLine(int total, int done_before)
      : total_(total), done_before_(done_before),
        terminal_(::isatty(STDERR_FILENO) && std::getenv("CI") == nullptr),
        start_(Clock::now()), last_(start_) {}

  void Update(const SweepTally& t, int running, bool force) {
    const Clock::time_point now = Clock::now();
    const double since_last = std::chrono::duration<double>(now - last_).count();
    if (!force && since_last < (terminal_ ? 0.5 : 10.0)) return;
    last_ = now;
    const int finished = t.done + t.failed;
    const int left = total_ - done_before_ - finished;
    std::ostringstream line;
    line << "footfall: sweep " << done_before_ + t.done << "/" << total_ << " done, " << t.failed
         << " failed, " << running << " running";
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (finished > 0 && left > 0) {
      // At the pace of the runs finished so far, with the same number at once.
      line << ", about " << Minutes(elapsed / finished * left) << " left";
    }
    if (terminal_) {
      std::cerr << "\r" << line.str() << "\x1b[K" << std::flush;
    } else {
      std::cerr << line.str() << "\n";
    }
  }
  void End() {
    if (terminal_) std::cerr << "\n";
  }

 private:
  int total_;
  int done_before_;
  bool terminal_;
  Clock::time_point start_;
  Clock::time_point last_;
};

}  // namespace

SweepTally RunSweepLocally(const SweepPlan& plan, const SweepDir& dir,
                           const LocalSweepOptions& options) {
  const SweepLock lock(dir);
  std::deque<const SweepRun*> pending;
  for (const SweepRun* r : dir.Unfinished(plan)) pending.push_back(r);
  SweepTally tally;
  tally.total = static_cast<int>(plan.runs.size());
  tally.done_before = tally.total - static_cast<int>(pending.size());
  const int jobs = std::max(1, options.jobs);
  std::cerr << "footfall: sweep of " << tally.total << " runs into " << dir.root().string()
            << ": " << tally.done_before << " done already, " << pending.size()
            << " to run, " << jobs << " at a time\n";

  const std::string self = SelfExecutable().string();
  BlockedSignals signals;
  std::map<pid_t, const SweepRun*> running;
  ProgressLine progress(tally.total, tally.done_before);
  while (!pending.empty() || !running.empty()) {
    while (!tally.interrupted && !pending.empty() && static_cast<int>(running.size()) < jobs) {
      const SweepRun* run = pending.front();
      pending.pop_front();
      dir.ClearLeftovers(run->name);
      running[StartLogged({self, "sweep", "task", dir.root().string(), run->name},
                          dir.log(run->name))] = run;
    }
    progress.Update(tally, static_cast<int>(running.size()), false);
    const timespec timeout{1, 0};
    siginfo_t info;
    const int signal = ::sigtimedwait(&signals.set(), &info, &timeout);
    if ((signal == SIGINT || signal == SIGTERM || signal == SIGHUP) && !tally.interrupted) {
      tally.interrupted = true;
      pending.clear();
      for (const auto& [pid, run] : running) ::kill(pid, SIGTERM);
    }
    int status = 0;
    for (pid_t pid; (pid = ::waitpid(-1, &status, WNOHANG)) > 0;) {
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const SweepRun* run = it->second;
      running.erase(it);
      // A run stopped by one of the signals that stop a sweep (a Ctrl-C reaches
      // the whole process group) was interrupted, not failed: it stays pending.
      const bool stopped = WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT ||
                                                   WTERMSIG(status) == SIGTERM ||
                                                   WTERMSIG(status) == SIGHUP);
      if (dir.Done(run->name)) {
        ++tally.done;
      } else if (!tally.interrupted && !stopped) {
        ++tally.failed;
        // The task records its own errors; a crash or a kill leaves that to us.
        if (!std::filesystem::exists(dir.failure(run->name))) {
          AtomicFile out(dir.failure(run->name));
          out.stream() << "the run " << DescribeExit(status) << "; the end of "
                       << dir.log(run->name).string() << ":\n"
                       << Tail(dir.log(run->name), 20);
          out.Commit();
        }
      }
    }
  }
  progress.Update(tally, 0, true);
  progress.End();
  for (const SweepRun& r : plan.runs) {
    if (!dir.Done(r.name)) dir.ClearLeftovers(r.name);
  }
  return tally;
}

}  // namespace footfall
