#include "render/camera_config.h"

#include <cmath>
#include <numbers>

#include "sensors/io/camera_calibration_io.h"

namespace footfall {

void TsaiConfig::Serialize(Archive& a) {
  a.Visit("f_mm", &f_mm, Positive());
  a.Visit("kappa1_per_mm2", &kappa1_per_mm2, Between(-0.1, 0.1));
  a.Visit("cx_px", &cx_px);
  a.Visit("cy_px", &cy_px);
  a.Visit("sx", &sx, Positive());
  a.Visit("dpx_mm", &dpx_mm, Positive());
  a.Visit("dpy_mm", &dpy_mm, Positive());
  a.Visit("rx_rad", &rx_rad);
  a.Visit("ry_rad", &ry_rad);
  a.Visit("rz_rad", &rz_rad);
  a.Visit("tx_mm", &tx_mm);
  a.Visit("ty_mm", &ty_mm);
  a.Visit("tz_mm", &tz_mm);
}

TsaiParameters TsaiConfig::ToParameters() const {
  TsaiParameters t;
  t.f_mm = f_mm;
  t.kappa1_per_mm2 = kappa1_per_mm2;
  t.cx_px = cx_px;
  t.cy_px = cy_px;
  t.sx = sx;
  t.dx_mm = dpx_mm;
  t.dy_mm = dpy_mm;
  // Willson's r1..r9 from Rx, Ry, Rz: R = Rz Ry Rx.
  t.R = (Eigen::AngleAxisd(rz_rad, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(ry_rad, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rx_rad, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
  t.T_m = Eigen::Vector3d(tx_mm, ty_mm, tz_mm) / 1000.0;
  return t;
}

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
  if (a.reading() ? a.Has("tsai") : tsai.has_value()) {
    if (a.reading()) tsai.emplace();
    a.Visit("tsai", &*tsai);
  }
  a.Require(!(tsai && !calibration.empty()),
            "a camera takes either a calibration file or a tsai block, not both");
  a.Visit("exposure_s", &exposure_s, Between(0, 1));
  a.Visit("gain", &gain, AboveUpTo(0, 16));
  a.Visit("noise_sigma", &noise_sigma, Between(0, 64));
  a.Visit("motion_blur_subframes", &motion_blur_subframes, Between(1, 64));
  a.Visit("ellipse_height_m", &ellipse_height_m, Positive());
  a.Visit("ellipse_width_m", &ellipse_width_m, Positive());
  a.Visit("write_ground_truth_images", &write_ground_truth_images);
  a.VisitChoice("video_codec", &video_codec, {"h264", "ffv1"});
  a.Visit("video_ellipses", &video_ellipses);
  a.Require(motion_blur_subframes == 1 || exposure_s > 0.0,
            "motion_blur_subframes > 1 needs exposure_s > 0");
}

double FocalLengthFromDiagonalFov(int width_px, int height_px, double diagonal_fov_deg) {
  const double half_diagonal_px = 0.5 * std::hypot(width_px, height_px);
  return half_diagonal_px / std::tan(0.5 * diagonal_fov_deg * std::numbers::pi / 180.0);
}

CameraCalibration MakeCameraCalibration(const CameraConfig& config, const Eigen::Isometry3d& X_WS) {
  if (config.tsai) {
    return CalibrationFromTsai(config.tsai->ToParameters(), config.width_px, config.height_px);
  }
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
