#pragma once

#include <deque>
#include <vector>

#include "trackers/sdat/labelled_sweep.h"
#include "trackers/sdat/sdat_config.h"

namespace footfall {

/// Max-Distance moving-point detection (Xiao et al. 2016, Sec. 3.1): the static
/// scene is the furthest range each laser has seen in each azimuth bin, the map
/// D_max (lasers x bins); a return more than range_margin_m in front of its
/// bin's D_max is on a moving object. A laser beam does not pass through the
/// static scene, so anything nearer than the furthest reachable point must have
/// been in the way for a while. Penetrable objects (fences, foliage) have
/// returns behind them and come out moving: the method's known weakness
/// (Table 1: high recall, low precision). Bins use the encoder azimuth of each
/// return and its laser id, which for a static sensor fix the beam.
///
/// Streaming: the map is the maximum over every sweep added so far; a sweep is
/// handed back once the map has seen lookahead_s after it. Memory: the map
/// (lasers x 360 / azimuth_bin_deg floats) and lookahead_s of sweeps.
class MaxDistanceDetector {
 public:
  /// Returns further than max_range_m from the sensor are not labelled moving
  /// (they still enter the map).
  MaxDistanceDetector(const MaxDistanceConfig& config, double max_range_m);

  /// @pre sweeps of one static sensor in time order.
  std::vector<LabelledSweep> Add(LaserSweep sweep);
  std::vector<LabelledSweep> Flush();

  /// The map's furthest range for a laser and azimuth; 0 where nothing was seen.
  double max_range_m(int laser, double azimuth_deg) const;

 private:
  int Bin(double azimuth_deg) const;
  LabelledSweep Label(LaserSweep sweep) const;

  MaxDistanceConfig config_;
  double max_range_m_;
  int num_bins_;
  std::vector<std::vector<float>> map_m_;  // [laser][bin]
  std::deque<LaserSweep> pending_;
};

}  // namespace footfall
