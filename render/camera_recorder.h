#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "render/camera_config.h"
#include "render/camera_renderer.h"
#include "sim/scene.h"
#include "sim/world.h"

namespace footfall {

/// What `footfall run` does with one camera (docs/formats.md, "Camera
/// outputs"): renders each frame, writes
///   - `camera_NAME.mp4` (or with video_codec "ffv1" the lossless
///     `camera_NAME.avi`, CameraVideoFile): the camera's images, with the
///     ground-truth body ellipses drawn in each person's colour unless
///     video_ellipses is off;
///   - `camera_NAME.csv`: per frame, one row per person present: visible
///     pixels, their bounding box and the body ellipse;
///   - `camera_NAME.yaml`: the calibration (OpenCV FileStorage, with pose);
///   - with write_ground_truth_images, `camera_NAME_gt/`: each frame's
///     instance and depth images (render/ground_truth_images.h);
/// and answers how many pixels each person had in the latest frame (the
/// `pixels_NAME` column of gt.csv). Nothing appears until Finish(): a recorder
/// destroyed without it (an exception) leaves no file behind.
///
///   // SensorSpec spec (type camera) with CameraConfig spec.camera:
///   CameraRecorder camera(scenario.scene, spec.camera,
///                         MakeCameraCalibration(spec.camera, spec.pose.ToIsometry()).X_WC,
///                         spec.name, scenario.seed, out_dir);
///   for (std::int64_t k = 0; camera.FrameTime(k) <= scenario.duration_s; ++k) {
///     world.AdvanceTo(camera.FrameTime(k));   // with the rest of the run's sensors
///     camera.Frame(world, camera.FrameTime(k));
///     int pixels = camera.Pixels(person_id);  // 0 when not visible
///   }
///   camera.Finish();
///
/// Frame k is at FrameTime(k) = k / fps; Frame must be called for k = 0, 1, 2,
/// ... in order. With motion blur, the world must still answer for
/// [t - exposure_s, t] (do not ForgetBefore past it). Not copyable.
class CameraRecorder {
 public:
  /// @param X_WC the camera's pose (OpenCV axes), usually
  ///   MakeCameraCalibration(config, sensor_pose.ToIsometry()).X_WC.
  /// @param out_dir an existing folder.
  /// @throws InputError when the calibration or a scene mesh cannot be read or
  /// the outputs cannot be opened.
  CameraRecorder(const SceneConfig& scene, const CameraConfig& config,
                 const Eigen::Isometry3d& X_WC, const std::string& name, std::uint64_t master_seed,
                 const std::filesystem::path& out_dir);
  ~CameraRecorder();
  CameraRecorder(const CameraRecorder&) = delete;
  CameraRecorder& operator=(const CameraRecorder&) = delete;

  /// k / fps.
  double FrameTime(std::int64_t k) const;
  /// Renders and records the next frame. @pre t_s == FrameTime(frames()).
  void Frame(const World& world, double t_s);
  /// Visible pixels of person `id` in the latest frame; 0 when absent or hidden.
  int Pixels(int id) const;
  /// The latest frame (image and ground truth). @pre frames() > 0.
  const CameraFrame& latest() const;
  std::int64_t frames() const { return frames_; }
  /// Closes the video and commits all files. @throws InputError.
  void Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::int64_t frames_{0};
};

/// The name of camera `name`'s video as CameraRecorder writes it for
/// `config`: camera_NAME.mp4, or camera_NAME.avi with video_codec "ffv1".
std::string CameraVideoFile(const std::string& name, const CameraConfig& config);

/// The CSV header of camera_NAME.csv (documented in docs/formats.md).
extern const char* const kCameraCsvHeader;

}  // namespace footfall
