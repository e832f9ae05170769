#include "trackers/cui/body_region.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace footfall {

std::optional<BodyEllipse> UsableBodyRegion(const CameraCalibration& camera,
                                            const Eigen::Vector2d& ground_W,
                                            const CuiFusionConfig& config) {
  const std::optional<BodyEllipse> e =
      ComputeBodyEllipse(camera, ground_W, config.body_height_m, config.body_width_m);
  if (!e || e->h_px < config.min_ellipse_height_px) return std::nullopt;
  // Half extents of the rotated ellipse's bounding box.
  const double th = e->theta_deg * std::numbers::pi / 180.0;
  const double a = 0.5 * e->w_px, b = 0.5 * e->h_px;
  const double hx = std::hypot(a * std::cos(th), b * std::sin(th));
  const double hy = std::hypot(a * std::sin(th), b * std::cos(th));
  // The image covers [-0.5, size - 0.5] in OpenCV pixel coordinates.
  const double w = camera.intrinsics.width_px, h = camera.intrinsics.height_px;
  const double ix = std::max(0.0, std::min(e->x_px + hx, w - 0.5) - std::max(e->x_px - hx, -0.5));
  const double iy = std::max(0.0, std::min(e->y_px + hy, h - 0.5) - std::max(e->y_px - hy, -0.5));
  if (ix * iy < config.min_ellipse_in_image * (2 * hx) * (2 * hy)) return std::nullopt;
  return e;
}

std::optional<Eigen::Vector2d> GroundFromBodyRegion(const CameraCalibration& camera,
                                                    const Eigen::Vector2d& centre_px,
                                                    const CuiFusionConfig& config) {
  return GroundFromEllipseCentre(camera, centre_px, config.body_height_m);
}

std::optional<Eigen::Matrix2d> GroundPerPixel(const CameraCalibration& camera,
                                              const Eigen::Vector2d& centre_px,
                                              const CuiFusionConfig& config) {
  Eigen::Matrix2d j;
  for (int axis = 0; axis < 2; ++axis) {
    const Eigen::Vector2d step = Eigen::Vector2d::Unit(axis);
    const auto ahead = GroundFromBodyRegion(camera, centre_px + step, config);
    const auto behind = GroundFromBodyRegion(camera, centre_px - step, config);
    if (!ahead || !behind) return std::nullopt;
    j.col(axis) = 0.5 * (*ahead - *behind);
  }
  return j;
}

}  // namespace footfall
