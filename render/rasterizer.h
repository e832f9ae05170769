#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "render/scene_mesh.h"
#include "sensors/stream/camera.h"

namespace footfall {

/// An OSMesa (Mesa's software OpenGL, llvmpipe) off-screen rasterizer for one
/// pinhole camera: draws a static RenderMesh (uploaded once) and a dynamic one
/// (uploaded per frame) from vertex buffer objects, in one of two passes: the
/// shaded colours or the flat instance codes.
///
/// Projection. The OpenGL projection is built from the intrinsics so that
/// rasterisation samples exactly the pinhole of cv::projectPoints without
/// distortion: OpenGL samples pixel column i at window x = i + 0.5, OpenCV's
/// pixel i is centred at u = i, so x_window = fx X/Z + cx + 0.5 (and the same
/// for rows, with OpenGL's row j read as image row j: no flip is needed because
/// the projection maps image down to window up and OSMesa's buffer starts with
/// window row 0). Near and far planes at 0.05 m and 1000 m; the 24-bit depth
/// buffer then resolves 1 mm at 30 m.
///
/// No anti-aliasing, no blending, no dithering, flat shading: every pixel shows
/// exactly one triangle's colour, which the instance pass relies on.
///
/// One OSMesa context per object; every call makes it current on the calling
/// thread. Not copyable, not thread-safe.
class Rasterizer {
 public:
  /// @param canvas the pinhole to render (its width and height are the image's).
  explicit Rasterizer(const CameraIntrinsics& canvas);
  ~Rasterizer();
  Rasterizer(const Rasterizer&) = delete;
  Rasterizer& operator=(const Rasterizer&) = delete;

  enum class Pass { kColour, kInstance };

  void SetStatic(const RenderMesh& mesh);
  void SetDynamic(const RenderMesh& mesh);
  /// Renders static and dynamic meshes as seen by a camera at X_WC (OpenCV
  /// axes). `rgb` gets width * height * 3 bytes, rows top to bottom; the sky
  /// is `background` (colour pass) or 0 (instance pass). `depth_m`, when not
  /// null, gets z_C per pixel (+infinity where nothing was drawn).
  void Draw(const Eigen::Isometry3d& X_WC, Pass pass, const std::array<std::uint8_t, 3>& background,
            std::vector<std::uint8_t>* rgb, std::vector<float>* depth_m);

  const CameraIntrinsics& canvas() const { return canvas_; }

 private:
  struct Impl;
  CameraIntrinsics canvas_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace footfall
