#pragma once

#include <vector>

#include <Eigen/Core>

namespace footfall {

/// A foot candidate: the centre of a cluster of moving points (Cui et al. 2005,
/// Sec. III: "clustering the moving points of the integrated range frame that
/// has a radius less than a normal foot (e.g. 15cm). The centre points of which
/// are treated as foot candidates").
struct FootCandidate {
  Eigen::Vector2d p_W{0.0, 0.0};  ///< Cluster centre (mean of its points), world frame.
  int num_points{0};
};

/// Clusters `points_W` (the moving points of one frame, all scanners) into
/// clusters of radius `radius_m` and returns the centres of those with at
/// least `min_points` points, in the order their first points appear when the
/// points are sorted by (x, y), so that the answer does not depend on the order
/// the scanners delivered them in.
///
/// Each cluster grows from the first unclustered point: its centre moves to the
/// mean of the unclustered points within `radius_m` until it settles (at most a
/// few rounds); those points form the cluster. This bounds a cluster's radius,
/// which single-linkage (connected components) would not: two feet 10 cm apart
/// stay two candidates when their points are more than a radius from each
/// other's centres. Written here rather than with nanoflann because a frame has
/// a few hundred moving points at most, where the all-pairs scan is as fast as
/// building a tree.
/// @pre radius_m > 0, min_points >= 1.
std::vector<FootCandidate> ClusterFeet(std::vector<Eigen::Vector2d> points_W, double radius_m,
                                       int min_points);

}  // namespace footfall
