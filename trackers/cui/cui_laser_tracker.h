#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "base/assignment.h"
#include "sensors/stream/laser_return.h"
#include "trackers/cui/background_model.h"
#include "trackers/cui/cui_laser_config.h"
#include "trackers/cui/scanner_placement.h"
#include "trackers/cui/seed_finder.h"
#include "trackers/cui/walking_track.h"
#include "trackers/tracks.h"

namespace footfall {

/// One live trajectory of the laser subsystem at the end of a frame: what the
/// fusion (CuiFusionTracker) reads as the "laser tracking result" X_L.
struct LaserTrajectoryState {
  int id{0};                              ///< The trajectory's Track id.
  Eigen::Vector2d p_W{0.0, 0.0};          ///< Filtered feet midpoint.
  Eigen::Vector2d v_W{0.0, 0.0};          ///< Its velocity, m/s.
  double last_seen_s{0.0};                ///< Last frame with an associated foot.
};

/// The live trajectories after frame `t_s`, in order of id, and the foot
/// candidates of the frame that none of them took.
struct LaserFrame {
  double t_s{0.0};
  std::vector<LaserTrajectoryState> live;
  std::vector<Eigen::Vector2d> free_feet_W;
};

/// The laser-only people tracker of Cui, Zha, Zhao and Shibasaki (IROS 2005,
/// Sec. III; the baseline that their laser + vision fusion improves on), fed
/// scan by scan:
///
///   CuiLaserTracker tracker(config);
///   for (const LaserScan& scan : scans_of_all_scanners_in_time_order) tracker.AddScan(scan);
///   std::vector<Track> tracks = tracker.Finish();  // body = midpoint of the feet
///
/// Per scan: its scanner's background model (ScannerBackground; one per
/// sensor_id, learned from the scanner's first background_learning_s) keeps
/// the moving returns, whose world-frame points p_W (the scan's own pose
/// X_WS, already applied; with register_scanners, corrected to the pose
/// ScannerPlacement found) go into the current frame.
/// Per frame (the server's iteration, frame_rate_hz; frame k gathers the scans
/// that ended in ((k-1)/rate, k/rate] and is processed once a scan ends after
/// it): the frame's moving points are clustered into foot candidates
/// (ClusterFeet); every live trajectory predicts its two feet (WalkingTrack);
/// predicted feet and foot candidates within foot_gate_m are matched by an
/// exact assignment (base/assignment: most matches, then least total
/// distance); matched feet correct their trajectories; the foot candidates no
/// trajectory took go to the SeedFinder, whose seeds start new trajectories. A
/// trajectory with no foot for longer than max_coast_s ends.
///
/// Input order: scans sorted by t_end_s (several scanners interleaved); a scan
/// that ends in a frame already processed joins the current frame. A gap in
/// the data ends every trajectory, as it would in the paper's server.
///
/// Memory: bounded by the scanners' learning buffers, the live trajectories
/// and seed_frames frames of foot candidates; the output tracks grow with
/// their samples. Deterministic: the same scans give the same tracks.
class CuiLaserTracker {
 public:
  /// Called after every processed frame (including the empty frames of a
  /// gap), in frame order; may be empty.
  using FrameListener = std::function<void(const LaserFrame&)>;

  explicit CuiLaserTracker(const CuiLaserConfig& config, FrameListener on_frame = {});
  CuiLaserTracker(const CuiLaserTracker&) = delete;
  CuiLaserTracker& operator=(const CuiLaserTracker&) = delete;

  /// @throws InputError when a scanner's number of beams changes, or (with
  /// register_scanners) a scanner moves or cannot be placed.
  void AddScan(const LaserScan& scan);
  /// Processes the last frame, ends every trajectory and returns all tracks,
  /// sorted by id (ids 1, 2, ... in order of birth). Call once.
  std::vector<Track> Finish();

  /// The scanners placed by their backgrounds (register_scanners; else none).
  const std::vector<ScannerPlacement::Placed>& placed_scanners() const {
    return placement_.placed();
  }
  /// Frames processed so far (for tests and diagnostics).
  std::int64_t frames_processed() const { return frames_processed_; }

 private:
  void ProcessFrame(std::int64_t k, std::vector<Eigen::Vector2d> points_W);

  CuiLaserConfig config_;
  FrameListener on_frame_;
  std::map<int, ScannerBackground> backgrounds_;  ///< by sensor_id
  ScannerPlacement placement_;
  SeedFinder seeds_;
  MatchingWorkspace matching_;
  std::vector<WalkingTrack> live_;
  std::vector<Track> finished_;
  int next_id_{1};
  bool started_{false};
  std::int64_t frame_{0};  ///< the frame being gathered
  std::vector<Eigen::Vector2d> points_W_;
  std::int64_t frames_processed_{0};
};

}  // namespace footfall
