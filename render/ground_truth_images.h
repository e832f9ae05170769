#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "render/camera_renderer.h"

namespace footfall {

/// Writes a camera's per-frame image ground truth as lossless PNGs in the
/// folder `camera_NAME_gt/` (docs/formats.md, "Image ground truth files"), two
/// files per frame k (the `frame` of camera_NAME.csv):
///   - `instance_KKKKKK.png`: 8-bit RGB, each pixel's 24-bit instance code
///     (EncodeInstance, render/scene_mesh.h: kind << 21 | id; kind 0 sky, 1
///     static element, 2 person, 3 vehicle; ids as in gt.csv and the laser
///     labels) as its R, G, B bytes, high byte in R. Three bytes rather than
///     one 16-bit channel because the code needs 24 bits: 16 would cap the
///     ids beside the kind, and a long run numbers more persons.
///   - `depth_KKKKKK.png`: 16-bit grey, z in the camera frame (along the
///     optical axis) in millimetres, rounded (DepthMillimetres).
/// The folder is written under a hidden temporary name beside it and renamed
/// into place by Commit(); destroyed without Commit() it is removed, so the
/// folder appears whole or not at all (as every output of a run).
///
///   GroundTruthImageWriter images(out_dir, "cam0");
///   images.Write(frame);  // per rendered CameraFrame
///   images.Commit();
///
/// Not copyable.
class GroundTruthImageWriter {
 public:
  /// @param out_dir an existing folder.
  /// @throws InputError when the temporary folder cannot be created.
  GroundTruthImageWriter(const std::filesystem::path& out_dir, const std::string& camera_name);
  ~GroundTruthImageWriter();
  GroundTruthImageWriter(const GroundTruthImageWriter&) = delete;
  GroundTruthImageWriter& operator=(const GroundTruthImageWriter&) = delete;

  /// Writes the two PNGs of frame.image.frame. @throws InputError when they
  /// cannot be written.
  void Write(const CameraFrame& frame);
  /// Moves the folder into place, replacing an older one. @throws InputError.
  void Commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_{false};
};

/// A depth as depth_KKKKKK.png holds it: millimetres, rounded; 0 for the sky
/// (+infinity); 65535 for 65.535 m and farther (the ground towards the
/// horizon); at least 1 for any surface.
std::uint16_t DepthMillimetres(float depth_m);

}  // namespace footfall
