#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace footfall {

/// What a laser beam hit in the world: the ground-truth label of one return.
/// A simulator fills it from the scene; a reader of a real capture leaves it
/// kUnknown (unless a label side file is read with it).
enum class HitKind : std::uint8_t {
  kNothing = 0,  ///< The beam met no surface within the sensor's reach.
  kStatic = 1,   ///< A static scene element; id is its static element id (ground = 1).
  kPerson = 2,   ///< A person; id is the person's id (as in gt.csv).
  kVehicle = 3,  ///< A vehicle; id is the vehicle's id (as in gt.csv).
  kUnknown = 4,  ///< A real capture: no ground truth.
};

/// "nothing", "static", "person", "vehicle" or "unknown", as written in files.
const char* HitKindName(HitKind kind);

struct HitLabel {
  HitKind kind{HitKind::kNothing};
  int id{0};  ///< Static element id or agent id; 0 with kNothing and kUnknown.
  bool operator==(const HitLabel&) const = default;
};

/// One firing of one beam and what the sensor made of it.
///
/// Frames: S is the sensor frame (x forward, y left, z up; origin at the
/// sensor's reference point, see each sensor), W the world frame. The label is
/// ground truth: what the beam actually hit, even when the sensor reported no
/// return for it (too weak, too close, a dropout). `has_return` is what the
/// sensor reported; p_S, p_W and range_m are meaningful only when it is true.
struct LaserReturn {
  double t_s{0.0};  ///< Exact firing time of this beam, scenario clock.
  int beam{0};      ///< LD-A: beam index in the scan; Velodyne: laser (ring) id.
  /// The azimuth the sensor reports for this firing, degrees in [0, 360) or,
  /// for the LD-A, in [-135, 135]. LD-A: the mirror angle, counter-clockwise
  /// from +x_S. Velodyne: the head's encoder rotation, clockwise from +x_S seen
  /// from above (as in the packets), before the laser's rotational correction.
  double azimuth_deg{0.0};
  double range_m{0.0};  ///< Measured distance along the beam from the beam's own origin.
  std::uint8_t intensity{0};  ///< 0..255, the device's scale.
  bool has_return{false};
  Eigen::Vector3d p_S{0.0, 0.0, 0.0};  ///< Measured point, sensor frame.
  Eigen::Vector3d p_W{0.0, 0.0, 0.0};  ///< Measured point, world frame.
  HitLabel label;
};

/// One LD-A scan: one revolution of the mirror, `returns` in beam order (one
/// entry per beam, also for beams without a return). The beams cover
/// [angle_min_deg, angle_min_deg + (n - 1) * angle_increment_deg].
struct LaserScan {
  int sensor_id{0};
  std::string sensor_name;
  std::int64_t index{0};      ///< Scan number since the start, 0-based.
  double t_start_s{0.0};      ///< Firing time of beam 0.
  double t_end_s{0.0};        ///< Firing time of the last beam.
  /// Sensor pose at beam 0's firing (t_start_s). A sensor on a moving mount
  /// (MountTrajectory) moves during the scan: each return's p_W was placed with
  /// the pose at its own firing time, which this one is only for the first.
  Eigen::Isometry3d X_WS{Eigen::Isometry3d::Identity()};
  double angle_min_deg{0.0};
  double angle_increment_deg{0.0};
  std::vector<LaserReturn> returns;
};

/// One Velodyne sweep: one revolution of the head (encoder azimuth from 0 up to
/// 360 degrees), `returns` in firing order, one entry per firing with or
/// without a return, so that t_s never decreases: column after column, and
/// within a column the lasers as they fire (HDL-64E: upper laser i together
/// with lower laser i + 32, for i = 0..31, i.e. 0, 32, 1, 33, ...; HDL-32E:
/// 0..31). A column is one firing of every laser at one encoder rotation; the
/// laser id of each return is its `beam`.
struct LaserSweep {
  int sensor_id{0};
  std::string sensor_name;
  std::int64_t index{0};  ///< Revolution number since the start, 0-based.
  double t_start_s{0.0};  ///< Firing time of the first column's first laser.
  double t_end_s{0.0};    ///< Firing time of the last firing.
  /// Sensor pose at the first firing (t_start_s); as LaserScan::X_WS, a moving
  /// mount's returns each have p_W from the pose at their own time.
  Eigen::Isometry3d X_WS{Eigen::Isometry3d::Identity()};
  int num_lasers{0};
  std::vector<LaserReturn> returns;

  int num_columns() const {
    return num_lasers == 0 ? 0 : static_cast<int>(returns.size()) / num_lasers;
  }
};

}  // namespace footfall
