#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "sensors/stream/body_ellipse.h"
#include "render/camera_config.h"
#include "sensors/stream/camera.h"
#include "sensors/stream/laser_return.h"
#include "sim/scene.h"
#include "sim/world.h"

namespace footfall {

/// What a camera frame shows of one person present in the world.
struct PersonInImage {
  int id{0};
  /// Pixels of the instance image showing this person (0: not visible,
  /// hidden or out of the image).
  int pixels{0};
  /// Bounding box of those pixels (OpenCV pixel coordinates: a box over
  /// columns i0..i1 is left i0 - 0.5, width i1 - i0 + 1); valid when pixels > 0.
  double bb_left_px{0.0};
  double bb_top_px{0.0};
  double bb_width_px{0.0};
  double bb_height_px{0.0};
  /// Cui's body ellipse from the ground point; nullopt behind the camera.
  std::optional<BodyEllipse> ellipse;
};

/// One rendered frame with its exact image ground truth.
struct CameraFrame {
  CameraImage image;
  /// Per pixel (rows top to bottom), EncodeInstance of what the pixel shows
  /// (render/scene_mesh.h; 0 the sky), at the frame's instant t_s.
  std::vector<std::uint32_t> instance;
  /// Per pixel, z in the camera frame (metres along the optical axis) of what
  /// it shows; +infinity for the sky.
  std::vector<float> depth_m;
  /// Every person present at t_s, by id.
  std::vector<PersonInImage> persons;

  HitLabel label(int u, int v) const;
};

/// A camera that renders the World (docs/camera.md): the static scene and the
/// posed bodies with OSMesa at an undistorted canvas with the camera's K (wider
/// than the image when distortion pulls the image border outwards), then
///   1. motion blur: the mean of motion_blur_subframes renders at times
///      t_k = t_s - exposure_s (N - 1 - k) / (N - 1), clamped at 0 (the frame's
///      time is the end of its exposure);
///   2. distortion: cv::remap of the canvas at every output pixel's undistorted
///      position (CameraCalibration::UndistortPixel), bilinear for colour,
///      nearest for instance and depth;
///   3. gain, then Gaussian noise of noise_sigma from the stream
///      DeriveRng(master_seed, "sensor/NAME/noise"), then 8-bit rounding and
///      clipping.
/// Instance and depth images are rendered once, at t_s, without blur or noise.
///
/// Deterministic: the same scene, world, config and seed give byte-identical
/// frames (llvmpipe rasterises the same triangles to the same pixels).
///
/// Run state (the noise stream) lives here, so Render is not const. Owns an
/// OSMesa context (Rasterizer); not copyable.
class CameraRenderer {
 public:
  /// @throws InputError when a scene mesh file cannot be read.
  CameraRenderer(const SceneConfig& scene, const CameraConfig& config,
                 const CameraCalibration& calibration, std::string name, std::uint64_t master_seed);
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  /// Renders frame `frame` at `t_s`.
  /// @pre `world` can answer for [max(0, t_s - exposure_s), t_s] when motion
  /// blur is on, else for t_s.
  CameraFrame Render(const World& world, std::int64_t frame, double t_s);
  /// Same, into `out`, reusing its buffers (the fast way for a video).
  void Render(const World& world, std::int64_t frame, double t_s, CameraFrame* out);

  const CameraCalibration& calibration() const { return calibration_; }
  const CameraConfig& config() const { return config_; }
  const std::string& name() const { return name_; }
  /// Triangles of the static scene.
  int num_static_triangles() const;

 private:
  struct Impl;
  CameraConfig config_;
  CameraCalibration calibration_;
  std::string name_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace footfall
