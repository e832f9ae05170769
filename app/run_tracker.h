#pragma once

#include <filesystem>
#include <memory>
#include <set>
#include <string>

#include "app/scenario.h"
#include "sensors/sim/laser_simulator.h"
#include "sensors/stream/camera.h"

namespace footfall {

class SdatTracker;
class CuiLaserTracker;
class CuiFusionTracker;

/// The scenario's `tracker` during `footfall run`: fed the simulated streams of
/// its sensors as they complete, it writes tracks.csv (and SDAT's
/// tracklets.csv) at the end (docs/formats.md).
///
///   RunTracker tracker(scenario);
///   for each interval:  tracker.Feed(lasers.Step(world, t0, t1));
///                       tracker.FeedImage(camera_name, image);  // each rendered frame
///   tracker.Finish(scenario, staging_dir);
class RunTracker {
 public:
  explicit RunTracker(const Scenario& scenario);
  ~RunTracker();
  RunTracker(const RunTracker&) = delete;
  RunTracker& operator=(const RunTracker&) = delete;

  bool empty() const { return !sdat_ && !cui_ && !fusion_; }
  /// The scans and sweeps of its sensors among `out`.
  void Feed(const LaserOutput& out);
  /// A frame of camera `camera` (ignored unless the tracker reads that camera),
  /// in time order; its calibration is the scenario's.
  void FeedImage(const std::string& camera, const CameraImage& image);
  /// Writes tracks.csv at the evaluation rate over the scenario's duration.
  /// @return the number of tracks.
  int Finish(const Scenario& scenario, const std::filesystem::path& dir);

 private:
  std::set<std::string> inputs_;  // sensor names
  std::unique_ptr<SdatTracker> sdat_;
  std::unique_ptr<CuiLaserTracker> cui_;
  std::unique_ptr<CuiFusionTracker> fusion_;
};

}  // namespace footfall
