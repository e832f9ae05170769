#pragma once

#include <vector>

#include <Eigen/Core>

namespace footfall {

/// A trajectory being assembled from tracklets: its control points (Eq. 2) at
/// window boundaries, t_s increasing, and its share of the energy of Eq. 6.
struct SdatTrajectory {
  std::vector<double> t_s;
  std::vector<Eigen::Vector2d> p_W;
  std::vector<int> tracklets;  ///< Indices of its tracklets in the tracker's log, in order.
  int first_window{0};
  int last_window{0};
  /// Its terms of Eq. 6: the data and density terms of its tracklets (their dE),
  /// lambda_traj, the smoothness terms at its inner control points, and the
  /// density term of the gaps it spans. Negative: it lowers the energy.
  double energy{0.0};

  double duration_s() const { return t_s.back() - t_s.front(); }
};

}  // namespace footfall
