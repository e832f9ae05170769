#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <vector>

#include "sensors/stream/laser_return.h"
#include "trackers/sdat/energy.h"
#include "trackers/sdat/labelled_sweep.h"
#include "trackers/sdat/ransac.h"
#include "trackers/sdat/sdat_config.h"
#include "trackers/sdat/trajectory.h"
#include "trackers/tracks.h"

namespace footfall {

class NearestPointDetector;
class MaxDistanceDetector;

/// Wall time spent per stage, and what went through it.
struct SdatStats {
  std::int64_t sweeps{0};
  std::int64_t returns{0};        ///< Returns with has_return.
  std::int64_t moving_points{0};  ///< Labelled moving, within max_range_m.
  std::int64_t windows{0};
  std::int64_t tracklets{0};
  double detection_s{0.0};
  double ransac_s{0.0};
  double association_s{0.0};
};

/// SDAT, simultaneous detection and tracking of pedestrians (Xiao, Vallet,
/// Schindler and Paparoditis, ISPRS Annals 2016), fed one laser sweep at a
/// time:
///
///  1. moving-point detection (Sec. 3.1; NearestPointDetector or
///     MaxDistanceDetector, config.detector), using p_W and t_s of every
///     return with has_return within max_range_m;
///  2. the moving points in (x, y, t), cut into control windows
///     [t_c, t_c+1] of window_s from the first sweep's start;
///  3. per window, as soon as it is complete, RANSAC tracklets
///     (ExtractTracklets, Sec. 3.3.1);
///  4. association with the previous window's tracklets by a maximum-weight
///     clique (Sec. 3.3.2), endpoints merged (MergedEndpoint), then the
///     semi-global pass linking trajectories across up to max_gap_windows
///     empty windows (counting the gap's unexplained moving points with
///     gap_data_term; both selections weigh a link from a trajectory of
///     positive energy by what it gains over dropping it, count_ending_energy);
///  5. at the end, trajectories whose energy (Eq. 6) is not negative, that
///     are shorter than min_track_duration_s or that moved less than
///     min_track_displacement_m are dropped.
///
/// Memory stays bounded: a window's points are dropped once it has been
/// associated, so the tracker holds the detector's sweeps (about two Eq. 1
/// windows) and two control windows of points, the unexplained points of the
/// last max_gap_windows + 1 windows, plus up to num_threads complete
/// windows waiting for RANSAC; what grows is the output
/// (control points and tracklets, two points per window each).
/// Deterministic: the RANSAC of window c draws from DeriveRng(seed,
/// "sdat/ransac/c"), so the same sweeps and seed give the same tracks.
/// Parallel (config.num_threads, 0: every core): detection labels the returns
/// of a sweep in parallel; complete windows are extracted by RANSAC in
/// parallel, in batches of one per thread; association stays sequential, in
/// window order. Tracks and tracklets are identical whatever the thread count.
/// Stage times in stats() are wall time.
///
///   SdatTracker tracker(config, DeriveSeed...(scenario.seed));  // any uint64
///   for (const LaserSweep& s : sweeps) tracker.AddSweep(s);
///   std::vector<Track> tracks = tracker.Finish();
///   WriteTracksCsv(out, tracks, 10.0, duration_s);
class SdatTracker {
 public:
  /// Called with every sweep once the detector has labelled it (for
  /// moving-point output and point-level scoring); optional.
  using LabelledSweepObserver = std::function<void(const LabelledSweep&)>;

  /// @pre config valid (as SdatConfig::Serialize checks).
  SdatTracker(const SdatConfig& config, std::uint64_t seed,
              LabelledSweepObserver observer = nullptr);
  ~SdatTracker();
  SdatTracker(const SdatTracker&) = delete;
  SdatTracker& operator=(const SdatTracker&) = delete;

  /// @pre sweeps of one static sensor, in time order; not after Finish().
  void AddSweep(const LaserSweep& sweep);
  /// Processes what is left and returns the tracks, ids 1.. in order of
  /// start time; their samples are the control points. Call once.
  std::vector<Track> Finish();

  /// Every tracklet found, in window order, with the track it ended in
  /// (complete after Finish()).
  const std::vector<Tracklet>& tracklets() const { return tracklets_; }
  const SdatStats& stats() const { return stats_; }
  /// The threads detection and RANSAC use: config.num_threads, or every core for 0.
  int num_threads() const;

 private:
  void OnLabelled(const LabelledSweep& labelled);
  void CompleteWindow(int c);
  void ProcessComplete();
  void Associate(int c, std::vector<Tracklet> found, std::vector<SpaceTimePoint> unexplained);
  void LinkAcrossGaps(int c);
  void RetireBefore(int window);
  void ReleaseInliers(int tracklet);

  SdatConfig config_;
  SdatEnergy energy_;
  std::uint64_t seed_;
  LabelledSweepObserver observer_;
  struct Arena;                    // TBB's task_arena, kept out of this header
  std::unique_ptr<Arena> arena_;   // num_threads for detection and RANSAC
  std::unique_ptr<NearestPointDetector> nearest_point_;
  std::unique_ptr<MaxDistanceDetector> max_distance_;
  bool started_{false};
  double t_origin_s_{0.0};
  double scan_period_s_{0.0};
  int next_window_{0};                                 // first window not complete
  std::map<int, std::vector<SpaceTimePoint>> points_;  // by window, not yet complete
  std::vector<ControlWindow> complete_;                // complete, not yet extracted
  std::vector<Tracklet> tracklets_;                    // the log
  std::vector<int> previous_;                          // tracklets of the last processed window
  std::map<int, SdatTrajectory> open_;                     // by first tracklet index
  std::map<int, int> trajectory_of_;                   // tracklet index -> key in open_
  std::vector<SdatTrajectory> closed_;
  // By window: the moving points no tracklet took, kept for the semi-global
  // pass (gap_data_term) while a gap can still span their window.
  std::map<int, std::vector<SpaceTimePoint>> unexplained_;
  SdatStats stats_;
};

/// Writes the tracklets for plotting: header `window,t_begin_s,x_begin_m,
/// y_begin_m,t_end_s,x_end_m,y_end_m,num_inliers,delta_energy,track_id`, one
/// row per tracklet (track_id 0: not part of an output track); endpoints
/// after merging.
void WriteTrackletsCsv(std::ostream& out, const std::vector<Tracklet>& tracklets);

}  // namespace footfall
