#pragma once

#include <filesystem>

#include "sensors/stream/mount_trajectory.h"

namespace footfall {

/// Writes the waypoints of a moving mount as CSV (docs/formats.md,
/// `trajectory_NAME.csv`), one row per waypoint:
///
///   t_s, x_m, y_m, z_m, roll_deg, pitch_deg, yaw_deg
///
/// the pose X_WS at t_s as in scenario files (z-y'-x'' angles), numbers in the
/// shortest form that reads back exactly. A capture holds points in the sensor
/// frame only (as a real one does); this file places them in the world, with
/// MountTrajectory's interpolation (position linear, orientation by slerp,
/// held at the ends). Appears whole or not at all (AtomicFile).
/// @pre !trajectory.empty(). @throws InputError if the file cannot be written.
void WriteMountTrajectoryCsv(const MountTrajectory& trajectory, const std::filesystem::path& file);

}  // namespace footfall
