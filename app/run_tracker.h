#pragma once

#include <filesystem>
#include <memory>
#include <set>
#include <string>

#include "app/scenario.h"
#include "sensors/sim/laser_simulator.h"

namespace footfall {

class SdatTracker;
class CuiLaserTracker;

/// The scenario's `tracker` during `footfall run`: fed the simulated streams of
/// its sensors as they complete, it writes tracks.csv (and SDAT's
/// tracklets.csv) at the end (docs/formats.md).
///
///   RunTracker tracker(scenario);
///   for each interval:  tracker.Feed(lasers.Step(world, t0, t1));
///   tracker.Finish(scenario, staging_dir);
class RunTracker {
 public:
  explicit RunTracker(const Scenario& scenario);
  ~RunTracker();
  RunTracker(const RunTracker&) = delete;
  RunTracker& operator=(const RunTracker&) = delete;

  bool empty() const { return !sdat_ && !cui_; }
  /// The scans and sweeps of its sensors among `out`.
  void Feed(const LaserOutput& out);
  /// Writes tracks.csv at the evaluation rate over the scenario's duration.
  /// @return the number of tracks.
  int Finish(const Scenario& scenario, const std::filesystem::path& dir);

 private:
  std::set<std::string> inputs_;  // sensor names
  std::unique_ptr<SdatTracker> sdat_;
  std::unique_ptr<CuiLaserTracker> cui_;
};

}  // namespace footfall
