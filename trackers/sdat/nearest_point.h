#pragma once

#include <deque>
#include <memory>
#include <vector>

#include "trackers/sdat/labelled_sweep.h"
#include "trackers/sdat/sdat_config.h"

namespace footfall {

/// Nearest-point moving-point detection (Xiao et al. 2016, Sec. 3.1, Eq. 1; see
/// NearestPointConfig). A return at time t is static when at least
/// static_min_neighbours returns of other sweeps lie within neighbour_radius_m
/// of it (3D, world frame) with firing times T in the window of Eq. 1,
/// sz/sp < |T - t| < sz/sp + dt, before and after t (static_min_each_side of
/// them in each half, where the capture has seen it and something could
/// have been seen there); else it is moving.
/// Each sweep gets a k-d tree (nanoflann) of its returns.
///
/// Streaming: Add() keeps the sweeps the window needs and hands back each
/// sweep as soon as every sweep up to sz/sp + dt after it has arrived (so
/// 0.83 s late at the paper's values); Flush() labels the rest with the
/// neighbours there are. Memory: the sweeps of about two windows.
/// The returns of a sweep are labelled in parallel, in the TBB arena of the
/// caller (SdatTracker bounds it to SdatConfig::num_threads), while the k-d
/// tree of the sweep just added is built; each label is a function of the
/// sweeps alone, so the thread count does not change it.
class NearestPointDetector {
 public:
  /// Returns further than max_range_m from the sensor are not considered
  /// (labelled static, never neighbours).
  NearestPointDetector(const NearestPointConfig& config, double max_range_m);
  ~NearestPointDetector();
  NearestPointDetector(const NearestPointDetector&) = delete;
  NearestPointDetector& operator=(const NearestPointDetector&) = delete;

  /// @pre sweeps of one sensor in time order.
  std::vector<LabelledSweep> Add(LaserSweep sweep);
  std::vector<LabelledSweep> Flush();

 private:
  struct Indexed;
  LabelledSweep Label(std::size_t k) const;
  std::vector<LabelledSweep> LabelComplete(bool all);
  void Retire();

  NearestPointConfig config_;
  double max_range_m_;
  std::deque<std::unique_ptr<Indexed>> sweeps_;
  std::size_t next_{0};  // first sweep of sweeps_ not yet labelled
};

}  // namespace footfall
