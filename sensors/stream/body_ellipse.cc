#include "sensors/stream/body_ellipse.h"

#include <cmath>
#include <numbers>

namespace footfall {

std::optional<BodyEllipse> ComputeBodyEllipse(const CameraCalibration& camera,
                                              const Eigen::Vector2d& ground_W, double height_m,
                                              double width_m) {
  const Eigen::Vector3d g(ground_W.x(), ground_W.y(), 0.0);
  const Eigen::Vector3d middle = g + Eigen::Vector3d(0, 0, 0.5 * height_m);
  Eigen::Vector2d sight = ground_W - camera.position_W().head<2>();
  // A camera straight above: any horizontal direction is across the sight.
  if (sight.norm() < 1e-9) sight = Eigen::Vector2d::UnitX();
  const Eigen::Vector2d across = Eigen::Vector2d(-sight.y(), sight.x()).normalized();
  const Eigen::Vector3d half_w = 0.5 * width_m * Eigen::Vector3d(across.x(), across.y(), 0.0);
  const auto foot = camera.Project(g);
  const auto head = camera.Project(g + Eigen::Vector3d(0, 0, height_m));
  const auto centre = camera.Project(middle);
  const auto left = camera.Project(middle - half_w);
  const auto right = camera.Project(middle + half_w);
  if (!foot || !head || !centre || !left || !right) return std::nullopt;
  BodyEllipse e;
  e.x_px = centre->x();
  e.y_px = centre->y();
  const Eigen::Vector2d down = *foot - *head;
  e.h_px = down.norm();
  e.w_px = (*right - *left).norm();
  double theta = std::atan2(down.y(), down.x()) * 180.0 / std::numbers::pi - 90.0;
  while (theta <= -90.0) theta += 180.0;
  while (theta > 90.0) theta -= 180.0;
  e.theta_deg = theta;
  return e;
}

std::optional<Eigen::Vector2d> GroundFromEllipseCentre(const CameraCalibration& camera,
                                                       const Eigen::Vector2d& centre_px,
                                                       double height_m) {
  const Eigen::Vector3d o = camera.position_W();
  const Eigen::Vector3d d = camera.RayDirectionW(centre_px);
  const double z = 0.5 * height_m;
  if (std::abs(d.z()) < 1e-12) return std::nullopt;
  const double s = (z - o.z()) / d.z();
  if (!(s > 0.0)) return std::nullopt;
  return Eigen::Vector2d((o + s * d).head<2>());
}

}  // namespace footfall
