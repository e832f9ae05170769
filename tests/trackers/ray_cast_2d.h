#pragma once

// The 2D ray casting of the trackers' test scenes (cui_test_util.h,
// sdat_synthetic_scene.h, sdat_cylinder_scene.h): distances along a ray
// o + s d (|d| = 1) in the ground plane to what it meets first, ahead of o.

#include <cmath>
#include <optional>

#include <Eigen/Core>

namespace footfall::testing {

/// Distance along the ray to the segment [a, b], if it meets it.
inline std::optional<double> RaySegment(const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                                        const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double den = d.x() * e.y() - d.y() * e.x();
  if (std::abs(den) < 1e-12) return std::nullopt;
  const Eigen::Vector2d w = a - o;
  const double s = (w.x() * e.y() - w.y() * e.x()) / den;
  const double u = (w.x() * d.y() - w.y() * d.x()) / den;
  if (s <= 0.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return s;
}

/// Distance along the ray to the circle of centre c and radius r, if it meets it
/// ahead of o (a ray from inside the circle meets nothing).
inline std::optional<double> RayCircle(const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                                       const Eigen::Vector2d& c, double r) {
  const Eigen::Vector2d w = c - o;
  const double along = w.dot(d);
  const double miss2 = w.squaredNorm() - along * along;
  if (miss2 > r * r) return std::nullopt;
  const double s = along - std::sqrt(r * r - miss2);
  if (s <= 0.0) return std::nullopt;
  return s;
}

}  // namespace footfall::testing
