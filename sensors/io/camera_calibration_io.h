#pragma once

#include <filesystem>
#include <string>

#include "sensors/stream/camera.h"

namespace footfall {

/// Camera calibrations in OpenCV's FileStorage YAML, the format that OpenCV's
/// calibration sample (samples/cpp/calibration.cpp) writes, so that one file
/// serves a simulated camera and a real video alike:
///
///   %YAML:1.0
///   ---
///   image_width: 640
///   image_height: 480
///   camera_matrix: !!opencv-matrix      # K, 3 x 3, doubles
///      rows: 3
///      cols: 3
///      dt: d
///      data: [ fx, 0., cx, 0., fy, cy, 0., 0., 1. ]
///   distortion_coefficients: !!opencv-matrix   # 1 x 5 (or 5 x 1): k1 k2 p1 p2 k3
///      ...
///   world_from_camera: !!opencv-matrix  # X_WC, 4 x 4, metres (footfall's key)
///      ...
///
/// `world_from_camera` is optional when reading (a lens-only calibration has no
/// pose); fewer than 5 distortion coefficients (4: k1 k2 p1 p2, as older files
/// have) leave the rest zero; more than 5 (OpenCV's rational and thin-prism
/// terms) are rejected, as footfall's model does not have them.

/// What a calibration file holds.
struct CameraCalibrationFile {
  CameraCalibration calibration;
  bool has_pose{false};  ///< The file had world_from_camera (else X_WC is identity).
};

/// Writes `calibration` to `file` atomically (nothing half-written).
/// @throws InputError when the file cannot be written.
void WriteCameraCalibration(const std::filesystem::path& file,
                            const CameraCalibration& calibration);
/// The file's text, as WriteCameraCalibration writes it.
std::string CameraCalibrationYaml(const CameraCalibration& calibration);

/// @throws InputError naming the file, the key, the value and what was expected:
/// a missing file, unreadable YAML, a missing or misshapen camera_matrix or
/// image size, non-positive focal lengths, a pose that is not rigid.
CameraCalibrationFile ReadCameraCalibration(const std::filesystem::path& file);

}  // namespace footfall
