#pragma once

#include <random>
#include <vector>

#include "trackers/sdat/energy.h"

namespace footfall {

/// The moving points of one control window and where its seeds may come from.
struct ControlWindow {
  int index{0};             ///< c
  double t_begin_s{0.0};    ///< t_c
  double t_end_s{0.0};      ///< t_c+1
  /// delta t of Sec. 3.3.1: the time of one 360-degree sweep. Seeds x_a come
  /// from the first sweep of the window, [t_c, t_c + scan_period_s), seeds x_b
  /// from the last, [t_c+1 - scan_period_s, t_c+1).
  double scan_period_s{0.1};
  std::vector<SpaceTimePoint> points;  ///< t_s in [t_begin_s, t_end_s)
};

/// RANSAC tracklet detection (Sec. 3.3.1): repeatedly draw ransac_samples seed
/// pairs (x_a from the window's first sweep; x_b from its last, among the
/// points a pedestrian at max_speed_mps can reach from x_a, found with a grid
/// of r_out cells: the spatial index that makes this fast), extrapolate the
/// segment through them to t_c and t_c+1, and score it with Eq. 7,
///
///   dE = sum_i (E(x_i) - E_m) + lambda_track * window_s,
///
/// over the points left. The best segment is refined by least squares on its
/// inliers (kept when that lowers dE), added when dE < 0, and its inliers
/// (d < r_out) are removed; extraction stops when the best dE is not negative.
/// Then, with ransac_swap_ends, close pairs of the tracklets found may exchange
/// their far ends where that lowers Eq. 6 (docs/sdat.md, step 3).
/// Deterministic for a given `rng` state. When `unexplained` is given, it
/// receives the window's points that no tracklet took, in their input order.
std::vector<Tracklet> ExtractTracklets(const ControlWindow& window, const SdatEnergy& energy,
                                       std::mt19937_64& rng,
                                       std::vector<SpaceTimePoint>* unexplained = nullptr);

}  // namespace footfall
