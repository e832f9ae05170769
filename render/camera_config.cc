#include "render/camera_config.h"

#include <cmath>
#include <numbers>

#include "sensors/io/camera_calibration_io.h"

namespace footfall {

void CameraConfig::Serialize(Archive& a) {
  a.Visit("width_px", &width_px, Between(16, 8192));
  a.Visit("height_px", &height_px, Between(16, 8192));
  a.Visit("diagonal_fov_deg", &diagonal_fov_deg,
          Range{.min = 1, .max = 170, .min_exclusive = true, .max_exclusive = true});
  a.Visit("fps", &fps, AboveUpTo(0, 240));
  a.Visit("k1", &distortion.k1, Between(-10, 10));
  a.Visit("k2", &distortion.k2, Between(-10, 10));
  a.Visit("p1", &distortion.p1, Between(-10, 10));
  a.Visit("p2", &distortion.p2, Between(-10, 10));
  a.Visit("k3", &distortion.k3, Between(-10, 10));
  // An absent calibration is not written: an empty path would not read back.
  if (a.reading() || !calibration.empty()) a.VisitPath("calibration", &calibration);
  a.Visit("exposure_s", &exposure_s, Between(0, 1));
  a.Visit("gain", &gain, AboveUpTo(0, 16));
  a.Visit("noise_sigma", &noise_sigma, Between(0, 64));
  a.Visit("motion_blur_subframes", &motion_blur_subframes, Between(1, 64));
  a.Visit("ellipse_height_m", &ellipse_height_m, Positive());
  a.Visit("ellipse_width_m", &ellipse_width_m, Positive());
  a.Require(motion_blur_subframes == 1 || exposure_s > 0.0,
            "motion_blur_subframes > 1 needs exposure_s > 0");
}

double FocalLengthFromDiagonalFov(int width_px, int height_px, double diagonal_fov_deg) {
  const double half_diagonal_px = 0.5 * std::hypot(width_px, height_px);
  return half_diagonal_px / std::tan(0.5 * diagonal_fov_deg * std::numbers::pi / 180.0);
}

CameraCalibration MakeCameraCalibration(const CameraConfig& config, const Eigen::Isometry3d& X_WS) {
  CameraCalibration c;
  if (!config.calibration.empty()) {
    c = ReadCameraCalibration(config.calibration).calibration;
  } else {
    CameraIntrinsics& k = c.intrinsics;
    k.width_px = config.width_px;
    k.height_px = config.height_px;
    k.fx_px = k.fy_px =
        FocalLengthFromDiagonalFov(config.width_px, config.height_px, config.diagonal_fov_deg);
    // The optical axis through the image centre (OpenCV pixel centres).
    k.cx_px = 0.5 * config.width_px - 0.5;
    k.cy_px = 0.5 * config.height_px - 0.5;
    c.distortion = config.distortion;
  }
  c.X_WC = X_WS * CameraFromSensorFrame();
  return c;
}

}  // namespace footfall
