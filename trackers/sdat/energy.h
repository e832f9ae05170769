#pragma once

#include <vector>

#include <Eigen/Core>

#include "trackers/sdat/sdat_config.h"

namespace footfall {

/// A moving point in the space-time cube (x, y, t) of Sec. 3.2: the world
/// position of a return on the ground plane and its own firing time.
struct SpaceTimePoint {
  Eigen::Vector2d p_W{0.0, 0.0};
  double t_s{0.0};
};

/// One straight piece of a trajectory over one control window [t_c, t_c+1]
/// (Eq. 2 with two control points), and the points it explains.
struct Tracklet {
  int window{0};  ///< Control window index c: t_c = t_origin + c * window_s.
  double t_begin_s{0.0};
  double t_end_s{0.0};
  Eigen::Vector2d begin_W{0.0, 0.0};  ///< P(t_begin_s).
  Eigen::Vector2d end_W{0.0, 0.0};    ///< P(t_end_s).
  /// Delta E of Eq. 7 when the tracklet was extracted (negative).
  double delta_energy{0.0};
  /// Points within r_out at extraction, removed from the window's cloud; they
  /// stay with the tracklet until its window has been associated.
  std::vector<SpaceTimePoint> inliers;
  int num_inliers{0};  ///< inliers.size() at extraction (kept when they are dropped).
  int track_id{0};     ///< The output track it ended in; 0: none (dropped).

  /// Eq. 2: linear interpolation between the endpoints (extrapolates outside).
  Eigen::Vector2d At(double t_s) const;
  double speed_mps() const;
};

/// The energy of Eqs. 4-7 (Xiao et al. 2016, Sec. 3.2); a const model of the
/// config. Energies are in units of E_m.
///
///  E(x_i) = 0                                    d <= r_in
///         = E_m ((d - r_in) / (r_out - r_in))^2  r_in < d <= r_out       (Eq. 5)
///         = E_m                                  d > r_out
///
/// with d the 2D distance of x_i to the trajectory at t_i. Eq. 6 sums
/// E(x_i) - E_m (so points far from every trajectory add nothing), the density
/// term lambda_track (t_max - t_min) per trajectory, lambda_traj per
/// trajectory and lambda_rigid ||P_c-1 P_c - P_c P_c+1|| per inner control
/// point.
class SdatEnergy {
 public:
  explicit SdatEnergy(const SdatConfig& config) : config_(config) {}

  const SdatConfig& config() const { return config_; }
  /// Eq. 5.
  double PointEnergy(double distance_m) const;
  /// Sum over `points` of E(x_i) - E_m against the segment from begin_W at
  /// t_begin_s to end_W at t_end_s (Eq. 2, extrapolated outside).
  double DataTerm(const std::vector<SpaceTimePoint>& points, const Eigen::Vector2d& begin_W,
                  const Eigen::Vector2d& end_W, double t_begin_s, double t_end_s) const;
  /// lambda_track * duration_s: the density term of a trajectory's time span.
  double DensityTerm(double duration_s) const { return config_.lambda_track_per_s * duration_s; }
  /// lambda_rigid ||(b - a) - (c - b)||: the smoothness term at control point b.
  double SmoothnessTerm(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& c) const;
  /// The pedestrian motion model: false (infinite energy) above max_speed_mps.
  bool SpeedAllowed(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                    double duration_s) const;

 private:
  SdatConfig config_;
};

}  // namespace footfall
