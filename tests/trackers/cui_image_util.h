#pragma once

// Hand-painted camera images for the Cui vision tests: each person is the body
// ellipse of their feet position (sensors/stream/body_ellipse.h), shirt colour
// above its centre and trouser colour below, over a plain floor, so that the
// appearance and the mean-shift answers can be worked out by hand.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "base/pose_config.h"
#include "sensors/stream/body_ellipse.h"
#include "sensors/stream/camera.h"

namespace footfall::testing {

using Rgb8 = std::array<std::uint8_t, 3>;

struct PaintedPerson {
  Eigen::Vector2d ground_W{0.0, 0.0};
  Rgb8 shirt{200, 30, 30};
  Rgb8 trousers{30, 30, 120};
};

/// A 640 x 480 camera (f = 347.7 px) 3 m up at (0, -6), looking north,
/// tilted 15 degrees down: a person at y = 3 stands about 9.5 m away, about
/// 60 px tall.
inline CameraCalibration TestCamera() {
  CameraCalibration c;
  c.X_WC = PoseConfig{.position_m = {0, -6, 3}, .pitch_deg = 15, .yaw_deg = 90}.ToIsometry() *
           CameraFromSensorFrame();
  return c;
}

/// Paints `persons` (1.7 m tall, 0.5 m wide; the farthest first, so nearer
/// ones hide them) over a grey floor.
inline CameraImage PaintImage(const CameraCalibration& camera, std::vector<PaintedPerson> persons,
                              double t_s, std::int64_t frame = 0) {
  CameraImage image{.camera = "test",
                    .frame = frame,
                    .t_s = t_s,
                    .width_px = camera.intrinsics.width_px,
                    .height_px = camera.intrinsics.height_px,
                    .rgb = {}};
  image.rgb.assign(static_cast<std::size_t>(image.width_px) * image.height_px * 3, 128);
  const Eigen::Vector2d eye = camera.position_W().head<2>();
  std::sort(persons.begin(), persons.end(), [&](const PaintedPerson& a, const PaintedPerson& b) {
    return (a.ground_W - eye).norm() > (b.ground_W - eye).norm();
  });
  for (const PaintedPerson& p : persons) {
    const auto e = ComputeBodyEllipse(camera, p.ground_W, 1.70, 0.50);
    if (!e) continue;
    const double th = e->theta_deg * std::numbers::pi / 180.0;
    const Eigen::Vector2d w_axis(std::cos(th), std::sin(th)), h_axis(-std::sin(th), std::cos(th));
    for (int v = 0; v < image.height_px; ++v) {
      for (int u = 0; u < image.width_px; ++u) {
        const Eigen::Vector2d d(u - e->x_px, v - e->y_px);
        const double a = d.dot(w_axis) / (0.5 * e->w_px), b = d.dot(h_axis) / (0.5 * e->h_px);
        if (a * a + b * b > 1) continue;
        const Rgb8& c = b < 0 ? p.shirt : p.trousers;  // the h axis points down
        std::uint8_t* px =
            image.rgb.data() + (static_cast<std::size_t>(v) * image.width_px + u) * 3;
        px[0] = c[0];
        px[1] = c[1];
        px[2] = c[2];
      }
    }
  }
  return image;
}

}  // namespace footfall::testing
