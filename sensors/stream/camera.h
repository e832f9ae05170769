#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace footfall {

/// A calibrated camera as the stream types see it (Eigen only, no OpenCV): the
/// pinhole intrinsics and the distortion of OpenCV's camera model
/// (docs.opencv.org, "Camera Calibration and 3D Reconstruction", calib3d) and
/// the camera's pose in the world. docs/camera.md has the conventions.
///
/// Frames. Camera frame C as OpenCV's: origin at the centre of projection,
/// x right, y down (image rows), z forward along the optical axis. X_WC is the
/// camera in the world (world from camera).
///
/// Pixels. OpenCV's convention: pixel (u, v) = (column, row) has its centre at
/// integer coordinates, so the image covers [-0.5, width - 0.5] x
/// [-0.5, height - 0.5], and (0, 0) is the centre of the top-left pixel.

/// Pinhole intrinsics, pixels.
struct CameraIntrinsics {
  int width_px{640};
  int height_px{480};
  double fx_px{347.7};
  double fy_px{347.7};
  double cx_px{319.5};  ///< Principal point, OpenCV pixel coordinates.
  double cy_px{239.5};

  /// The 3x3 camera matrix K.
  Eigen::Matrix3d K() const;
};

/// OpenCV's distortion coefficients in its order (k1, k2, p1, p2, k3): radial
/// k1..k3, tangential (decentring) p1, p2. All zero is a pinhole.
struct CameraDistortion {
  double k1{0.0};
  double k2{0.0};
  double p1{0.0};
  double p2{0.0};
  double k3{0.0};

  bool IsZero() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
  /// Normalised undistorted image coordinates (X/Z, Y/Z) to distorted ones,
  /// exactly OpenCV's formula:
  ///   r^2 = x^2 + y^2, radial = 1 + k1 r^2 + k2 r^4 + k3 r^6,
  ///   x' = x radial + 2 p1 x y + p2 (r^2 + 2 x^2),
  ///   y' = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y.
  Eigen::Vector2d Distort(const Eigen::Vector2d& xy) const;
  /// The inverse of Distort by Newton's method (converged to 1e-14, or the
  /// best of 50 steps where the model folds over, far outside any image).
  Eigen::Vector2d Undistort(const Eigen::Vector2d& xy_distorted) const;
};

/// Intrinsics, distortion and pose of one camera.
struct CameraCalibration {
  CameraIntrinsics intrinsics;
  CameraDistortion distortion;
  Eigen::Isometry3d X_WC{Eigen::Isometry3d::Identity()};

  /// The pixel where world point `p_W` appears, exactly as cv::projectPoints
  /// computes it (with rvec, tvec of X_CW and this K and distortion); nullopt
  /// when the point is not in front of the camera (z_C <= 0). The pixel may lie
  /// outside the image.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_W) const;
  /// Same for a point in the camera frame.
  std::optional<Eigen::Vector2d> ProjectCamera(const Eigen::Vector3d& p_C) const;
  /// The pixel an ideal pinhole camera with the same K would show for what
  /// appears at distorted pixel `uv`: removes the lens distortion.
  Eigen::Vector2d UndistortPixel(const Eigen::Vector2d& uv) const;
  /// The inverse of UndistortPixel.
  Eigen::Vector2d DistortPixel(const Eigen::Vector2d& uv_undistorted) const;
  /// Unit direction, world frame, of the ray through distorted pixel `uv`.
  Eigen::Vector3d RayDirectionW(const Eigen::Vector2d& uv) const;
  Eigen::Vector3d position_W() const { return X_WC.translation(); }
};

/// The camera frame C in the frame S of a sensor pose (x forward, y left, z
/// up, as every footfall sensor and base/pose_config.h): the optical axis z_C
/// is +x_S, image right x_C is -y_S, image down y_C is -z_S. So a camera with
/// yaw_deg 90 looks north, and pitch_deg 35 tilts it 35 degrees down.
Eigen::Isometry3d CameraFromSensorFrame();

/// One image of a camera: 8-bit RGB, rows top to bottom, 3 bytes per pixel
/// (R, G, B), no padding. What trackers read, simulated or from a real video.
struct CameraImage {
  std::string camera;  ///< The sensor's name.
  std::int64_t frame{0};
  double t_s{0.0};  ///< Time the image shows (docs/camera.md: end of exposure).
  int width_px{0};
  int height_px{0};
  std::vector<std::uint8_t> rgb;  ///< width_px * height_px * 3 bytes.

  const std::uint8_t* pixel(int u, int v) const {
    return rgb.data() + (static_cast<std::size_t>(v) * width_px + u) * 3;
  }
};

/// Parameters of Tsai's camera model (R. Y. Tsai, "A versatile camera
/// calibration technique for high-accuracy 3D machine vision metrology using
/// off-the-shelf TV cameras and lenses", IEEE J. Robotics and Automation
/// RA-3(4), 1987), which Cui et al. (2005, Sec. IV.A) calibrated their camera
/// with, as R. Willson's reference implementation names them:
///
///   p_C = R p_W + T                         (camera frame as OpenCV's)
///   Xu = f x_C / z_C,   Yu = f y_C / z_C     (undistorted sensor plane, mm)
///   Xu = Xd (1 + kappa1 r^2),  Yu = Yd (1 + kappa1 r^2),  r^2 = Xd^2 + Yd^2
///   u  = sx Xd / dx + Cx,  v = Yd / dy + Cy  (frame buffer pixels)
///
/// dx here is the effective horizontal pixel pitch of the frame buffer (Tsai's
/// dx' = dx Ncx / Nfx). Note that Tsai's kappa1 maps distorted to undistorted
/// positions, the opposite direction of OpenCV's coefficients.
struct TsaiParameters {
  double f_mm{4.5};
  double kappa1_per_mm2{0.0};
  double cx_px{319.5};
  double cy_px{239.5};
  double sx{1.0};  ///< Horizontal scale factor (uncertainty of the frame grabber's clock).
  double dx_mm{0.0129};
  double dy_mm{0.0129};
  Eigen::Matrix3d R{Eigen::Matrix3d::Identity()};  ///< Rotation, camera from world.
  Eigen::Vector3d T_m{0.0, 0.0, 0.0};              ///< Translation, camera from world, metres.
};

/// The OpenCV model closest to Tsai's for an image of width x height pixels:
/// fx = f sx / dx, fy = f / dy, principal point (Cx, Cy), X_WC from R, T.
/// Tsai's one-term inverse radial model has no finite OpenCV equivalent;
/// k1, k2, k3 are fitted by linear least squares to the exact forward
/// distortion rd(ru) (the root of kappa1 rd^3 + rd - ru = 0, normalised
/// units) on 200 radii from 0 to the image corner farthest from the principal
/// point, each radius weighted by itself so that the pixel error is what is
/// minimised. For small distortion the fit tends to the series inversion
/// k1 = -kappa1 f^2, k2 = 3 kappa1^2 f^4, k3 = -12 kappa1^3 f^6 (f in mm).
/// p1 = p2 = 0. CameraTsaiTest measures the pixel error.
/// @pre f_mm, sx, dx_mm, dy_mm > 0; R a rotation; width, height >= 1.
CameraCalibration CalibrationFromTsai(const TsaiParameters& tsai, int width_px, int height_px);

/// The pixel where Tsai's model puts `p_W` (the exact model, for tests and
/// for checking an import); nullopt behind the camera.
std::optional<Eigen::Vector2d> TsaiProject(const TsaiParameters& tsai, const Eigen::Vector3d& p_W);

}  // namespace footfall
