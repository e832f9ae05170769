#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

#include "render/run_pictures.h"
#include "sensors/stream/mount_trajectory.h"

namespace footfall {

/// Appends the returns of a run's HDL-64E capture (`hdl_NAME.pcap` with its
/// `.labels` and `.yaml`, docs/formats.md) to `out` as the pictures draw them,
/// read through ReadVelodynePcap one sweep at a time, keeping
///   - returns between kHdlMinHeightM and kHdlMaxHeightM above the ground
///     (world z): the ground is about half of an HDL-64E's returns and in a
///     top view paints rings over everything, and what is above head height
///     (crowns, facades, ceilings) covers the people below it; the band keeps
///     legs, bodies, vehicles and the walls at the height where people walk;
///   - every kHdlColumnStride-th column of each sweep: 0.35 degrees apart at
///     10 Hz, 6 cm at 10 m, which a 2 x 2 pixel dot of an 800 px top view of
///     a few tens of metres does not resolve, at half the memory (a kept point
///     is 32 bytes; a 5-minute capture at 10 Hz keeps about 30 million).
/// Labels are kUnknown when `labels_file` is empty.
/// @param X_WS the sensor's pose in the scenario, or
/// @param trajectory its moving mount's (then X_WS is unused).
/// @throws InputError naming the file for an unreadable capture or calibration.
void AppendHdlPoints(const std::filesystem::path& pcap_file,
                     const std::filesystem::path& labels_file,
                     const std::filesystem::path& calibration_yaml, const Eigen::Isometry3d& X_WS,
                     const MountTrajectory& trajectory, std::vector<LaserPoint>* out);

inline constexpr double kHdlMinHeightM = 0.25;
inline constexpr double kHdlMaxHeightM = 2.0;
inline constexpr int kHdlColumnStride = 2;

}  // namespace footfall
