#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace footfall {

/// Points on the ground plane with the normals of the surfaces they lie on: a
/// scanner's background, ready to be matched against.
struct SurfacePoints {
  std::vector<Eigen::Vector2d> p;
  std::vector<Eigen::Vector2d> n;  ///< Unit, or zero where no line fits.

  /// Appends `points` (one scan's, in beam order), each with the normal of the
  /// line fitted (total least squares) to it and its neighbours in beam order
  /// (up to kNormalNeighbours on each side) that lie within `radius_m` of it.
  /// The normal is zero where fewer than 3 points are there or they do not lie
  /// on a line (a corner, a thin object): such points are never matched to.
  void AddScan(std::span<const Eigen::Vector2d> points, double radius_m);
  static constexpr int kNormalNeighbours = 3;
};

struct ScanRegistrationOptions {
  /// The correspondence distance of the first iterations, halved stage by
  /// stage down to final_distance_m: about the largest displacement of a
  /// scan point from its surface that one start recovers from (a yaw error
  /// moves far points most: 1 degree is 0.5 m at 30 m).
  double max_distance_m{1.0};
  double final_distance_m{0.1};
  /// Radius of the normals' line fits (SurfacePoints::AddScan). Chosen: 0.5
  /// m, so that a wall 30 m away, where an LD-A's beams fall 13 cm apart, still
  /// gets its normals; corners and gaps within it fail the line test.
  double normal_radius_m{0.5};
  int max_iterations{200};
};

struct ScanRegistration {
  Eigen::Isometry2d X_WS{Eigen::Isometry2d::Identity()};  ///< The estimated pose.
  /// Root mean square of the final matches' point-to-line distances.
  double rms_m{0.0};
  /// Share of the scan's points on lines (those with a normal) matched at
  /// final_distance_m: the overlap.
  double matched_fraction{0.0};
  /// How well the matches pin the pose down in its worst direction: the
  /// smallest eigenvalue of the matches' normal matrix per match, with the
  /// rotation scaled by the points' spread, so 0 for one straight wall (free
  /// along it) and up to 0.5 for surfaces in every direction.
  double weakest_constraint{0.0};
  int iterations{0};
  /// The last stage's update fell below 0.1 mm and 30 urad within max_iterations.
  bool converged{false};
};

/// The pose X_WS (world from sensor, on the ground plane) of a scanner whose
/// background points are `scan_S` (sensor frame), found by matching them
/// against `reference_W` (other scanners' backgrounds, world frame) from
/// `initial_X_WS`: point-to-line ICP (Chen and Medioni 1992; in 2D Censi 2008,
/// "An ICP variant using a point-to-line metric"). Each iteration matches every
/// scan point to its nearest reference point within the stage's distance whose
/// normal agrees with the scan point's own within 45 degrees (two scanners see
/// different faces of a box near its corners) and solves the linearised least
/// squares of the point-to-line distances for a rotation about the matches'
/// centroid and a translation. A stage ends when the update falls below 0.1
/// mm and 30 urad.
///
/// This is how Cui et al. 2005 (Sec. III) place their scanners: "Relative
/// transformations between the local coordinate system of neighboring laser
/// scanners are calculated by pair-wisely matching their background models"
/// (their [14], Zhao and Shibasaki 2001). The caller judges the result by
/// matched_fraction and weakest_constraint.
ScanRegistration RegisterScan(const SurfacePoints& reference_W,
                              std::span<const Eigen::Vector2d> scan_S,
                              const Eigen::Isometry2d& initial_X_WS,
                              const ScanRegistrationOptions& options = {});

/// The heading of a pose on the ground plane: radians counter-clockwise from +x.
double YawRad(const Eigen::Isometry2d& X);

/// Where SearchScanPose starts RegisterScan: on a grid of poses around the
/// given one, within these bounds.
struct PoseSearch {
  double max_offset_m{0.5};
  double max_yaw_deg{5.0};
  /// The grid's steps: finer than the matching's basin where the scanners
  /// share only far walls (exhibition_hall: of starts 0.3 m off, 7 in 8
  /// converge to the truth from 2 degrees off, 4 in 8 from 3, none from 4).
  static constexpr double kOffsetStepM = 0.25;
  static constexpr double kYawStepDeg = 1.0;
};

/// RegisterScan from every pose of the search's grid around `initial_X_WS`
/// (turned about the scanner's position by multiples of kYawStepDeg within
/// max_yaw_deg, moved by multiples of kOffsetStepM within max_offset_m in x and
/// y): of the results that converged to a pose within max_offset_m +
/// max_distance_m and max_yaw_deg + kYawStepDeg of the given one, the one that
/// matches the most points (then the smallest rms_m). Where the shared
/// surfaces are few and far, one start finds the truth only from close by,
/// and a start farther off may settle where far walls match in part: the
/// search keeps the pose that explains the most. Without such a result, the
/// registration from `initial_X_WS` alone (for the caller's checks to reject).
ScanRegistration SearchScanPose(const SurfacePoints& reference_W,
                                std::span<const Eigen::Vector2d> scan_S,
                                const Eigen::Isometry2d& initial_X_WS, const PoseSearch& search,
                                const ScanRegistrationOptions& options = {});

}  // namespace footfall
