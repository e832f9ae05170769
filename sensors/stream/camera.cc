#include "sensors/stream/camera.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace footfall {

Eigen::Matrix3d CameraIntrinsics::K() const {
  Eigen::Matrix3d K;
  K << fx_px, 0.0, cx_px, 0.0, fy_px, cy_px, 0.0, 0.0, 1.0;
  return K;
}

Eigen::Vector2d CameraDistortion::Distort(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

Eigen::Vector2d CameraDistortion::Undistort(const Eigen::Vector2d& xy_distorted) const {
  if (IsZero()) return xy_distorted;
  // Newton's method on Distort(x) = x_d with the analytic Jacobian, from x_d;
  // OpenCV's own undistortPoints uses a fixed-point iteration that stops after
  // 5 steps by default, which is not exact at strong distortion.
  Eigen::Vector2d x = xy_distorted;
  Eigen::Vector2d best = x;
  double best_error = (Distort(x) - xy_distorted).norm();
  for (int step = 0; step < 50 && best_error > 1e-14; ++step) {
    const double u = x.x(), v = x.y();
    const double r2 = u * u + v * v;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dradial_dr2 = k1 + r2 * (2.0 * k2 + 3.0 * r2 * k3);
    Eigen::Matrix2d J;
    J(0, 0) = radial + 2.0 * u * u * dradial_dr2 + 2.0 * p1 * v + 6.0 * p2 * u;
    J(0, 1) = 2.0 * u * v * dradial_dr2 + 2.0 * p1 * u + 2.0 * p2 * v;
    J(1, 0) = 2.0 * u * v * dradial_dr2 + 2.0 * p1 * u + 2.0 * p2 * v;
    J(1, 1) = radial + 2.0 * v * v * dradial_dr2 + 6.0 * p1 * v + 2.0 * p2 * u;
    const Eigen::Vector2d residual = Distort(x) - xy_distorted;
    x -= J.partialPivLu().solve(residual);
    const double error = (Distort(x) - xy_distorted).norm();
    if (!std::isfinite(error)) break;
    if (error < best_error) {
      best_error = error;
      best = x;
    }
  }
  return best;
}

std::optional<Eigen::Vector2d> CameraCalibration::ProjectCamera(const Eigen::Vector3d& p_C) const {
  if (!(p_C.z() > 0.0)) return std::nullopt;
  const Eigen::Vector2d d = distortion.Distort(p_C.head<2>() / p_C.z());
  return Eigen::Vector2d(intrinsics.fx_px * d.x() + intrinsics.cx_px,
                         intrinsics.fy_px * d.y() + intrinsics.cy_px);
}

std::optional<Eigen::Vector2d> CameraCalibration::Project(const Eigen::Vector3d& p_W) const {
  return ProjectCamera(X_WC.inverse() * p_W);
}

namespace {
Eigen::Vector2d Normalised(const CameraIntrinsics& k, const Eigen::Vector2d& uv) {
  return {(uv.x() - k.cx_px) / k.fx_px, (uv.y() - k.cy_px) / k.fy_px};
}
Eigen::Vector2d Pixel(const CameraIntrinsics& k, const Eigen::Vector2d& xy) {
  return {k.fx_px * xy.x() + k.cx_px, k.fy_px * xy.y() + k.cy_px};
}
}  // namespace

Eigen::Vector2d CameraCalibration::UndistortPixel(const Eigen::Vector2d& uv) const {
  return Pixel(intrinsics, distortion.Undistort(Normalised(intrinsics, uv)));
}

Eigen::Vector2d CameraCalibration::DistortPixel(const Eigen::Vector2d& uv_undistorted) const {
  return Pixel(intrinsics, distortion.Distort(Normalised(intrinsics, uv_undistorted)));
}

Eigen::Vector3d CameraCalibration::RayDirectionW(const Eigen::Vector2d& uv) const {
  const Eigen::Vector2d xy = distortion.Undistort(Normalised(intrinsics, uv));
  return (X_WC.linear() * Eigen::Vector3d(xy.x(), xy.y(), 1.0)).normalized();
}

Eigen::Isometry3d CameraFromSensorFrame() {
  Eigen::Matrix3d R_SC;
  // Columns: the camera's x (right), y (down), z (forward) in the sensor frame.
  R_SC.col(0) = -Eigen::Vector3d::UnitY();
  R_SC.col(1) = -Eigen::Vector3d::UnitZ();
  R_SC.col(2) = Eigen::Vector3d::UnitX();
  Eigen::Isometry3d X_SC = Eigen::Isometry3d::Identity();
  X_SC.linear() = R_SC;
  return X_SC;
}

namespace {
// Tsai's distortion from undistorted to distorted radius, both in mm on the
// sensor: the real root of kappa1 rd^3 + rd - ru = 0 nearest ru (Newton from
// ru; the cubic is monotonic for kappa1 >= 0 and, for kappa1 < 0, inside the
// radius where the model folds, which is all an image uses).
double TsaiDistortedRadius(double kappa1, double ru) {
  double rd = ru;
  for (int i = 0; i < 100; ++i) {
    const double f = kappa1 * rd * rd * rd + rd - ru;
    const double df = 3.0 * kappa1 * rd * rd + 1.0;
    const double step = f / df;
    rd -= step;
    if (std::abs(step) < 1e-15 * std::max(1.0, ru)) break;
  }
  return rd;
}
}  // namespace

std::optional<Eigen::Vector2d> TsaiProject(const TsaiParameters& t, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = t.R * p_W + t.T_m;
  if (!(p_C.z() > 0.0)) return std::nullopt;
  const double xu = t.f_mm * p_C.x() / p_C.z();
  const double yu = t.f_mm * p_C.y() / p_C.z();
  const double ru = std::hypot(xu, yu);
  const double scale = ru > 0.0 ? TsaiDistortedRadius(t.kappa1_per_mm2, ru) / ru : 1.0;
  return Eigen::Vector2d(t.sx * xu * scale / t.dx_mm + t.cx_px, yu * scale / t.dy_mm + t.cy_px);
}

CameraCalibration CalibrationFromTsai(const TsaiParameters& t, int width_px, int height_px) {
  CameraCalibration c;
  CameraIntrinsics& k = c.intrinsics;
  k.width_px = width_px;
  k.height_px = height_px;
  k.fx_px = t.f_mm * t.sx / t.dx_mm;
  k.fy_px = t.f_mm / t.dy_mm;
  k.cx_px = t.cx_px;
  k.cy_px = t.cy_px;
  Eigen::Isometry3d X_CW = Eigen::Isometry3d::Identity();
  X_CW.linear() = t.R;
  X_CW.translation() = t.T_m;
  c.X_WC = X_CW.inverse();
  if (t.kappa1_per_mm2 == 0.0) return c;

  // The undistorted normalised radius of the image corner farthest from the
  // principal point: the fit covers every pixel of the image.
  double ru_max_n = 0.0;
  for (const double u : {-0.5, width_px - 0.5}) {
    for (const double v : {-0.5, height_px - 0.5}) {
      const double rd_n = std::hypot((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px);
      const double rd_mm = t.f_mm * rd_n;
      ru_max_n = std::max(ru_max_n, rd_n * (1.0 + t.kappa1_per_mm2 * rd_mm * rd_mm));
    }
  }
  // Weighted linear least squares for rd/ru - 1 = k1 ru^2 + k2 ru^4 + k3 ru^6;
  // each row is weighted by ru so that the fit minimises the pixel error
  // (an error e in the factor moves a pixel by about fx * ru * e).
  constexpr int kSamples = 200;
  Eigen::MatrixXd A(kSamples, 3);
  Eigen::VectorXd b(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    const double ru_n = ru_max_n * (i + 1) / kSamples;
    const double ru_mm = t.f_mm * ru_n;
    const double factor = TsaiDistortedRadius(t.kappa1_per_mm2, ru_mm) / ru_mm;
    const double r2 = ru_n * ru_n;
    A.row(i) << ru_n * r2, ru_n * r2 * r2, ru_n * r2 * r2 * r2;
    b(i) = ru_n * (factor - 1.0);
  }
  const Eigen::Vector3d k123 = A.colPivHouseholderQr().solve(b);
  c.distortion.k1 = k123(0);
  c.distortion.k2 = k123(1);
  c.distortion.k3 = k123(2);
  return c;
}

}  // namespace footfall
