#include "sensors/stream/body_ellipse.h"

#include <gtest/gtest.h>

#include <cmath>

#include "base/pose_config.h"

namespace footfall {
namespace {

CameraCalibration Camera(double pitch_deg, double z_m) {
  // The default intrinsics (640 x 480, f = 347.7 px) at a sensor pose.
  CameraCalibration c;
  c.X_WC = PoseConfig{.position_m = {0, 0, z_m}, .pitch_deg = pitch_deg}.ToIsometry() *
           CameraFromSensorFrame();
  return c;
}

TEST(BodyEllipseTest, UprightPersonInFrontOfALevelCamera) {
  // Camera at mid-body height looking horizontally at a person 10 m ahead:
  // the ellipse is upright, centred on the principal point, h = f * 1.7 / 10,
  // w = f * 0.5 / 10.
  const CameraCalibration c = Camera(0.0, 0.85);
  const auto e = ComputeBodyEllipse(c, {10, 0}, 1.70, 0.50);
  ASSERT_TRUE(e.has_value());
  const double f = c.intrinsics.fx_px;
  EXPECT_NEAR(e->x_px, c.intrinsics.cx_px, 1e-9);
  EXPECT_NEAR(e->y_px, c.intrinsics.cy_px, 1e-9);
  EXPECT_NEAR(e->h_px, f * 0.17, 1e-9);
  EXPECT_NEAR(e->w_px, f * 0.05, 1e-9);
  EXPECT_NEAR(e->theta_deg, 0.0, 1e-9);
}

TEST(BodyEllipseTest, PersonsLeanTowardsTheImageBorderUnderATiltedCamera) {
  // A camera tilted down sees verticals converge below the image: a person on
  // the right of the view has a ellipse rotated (theta != 0), one on the left
  // the opposite way.
  const CameraCalibration c = Camera(35.0, 5.0);
  const auto right = ComputeBodyEllipse(c, {8, -4}, 1.70, 0.50);
  const auto left = ComputeBodyEllipse(c, {8, 4}, 1.70, 0.50);
  ASSERT_TRUE(right && left);
  EXPECT_GT(std::abs(right->theta_deg), 1.0);
  EXPECT_NEAR(right->theta_deg, -left->theta_deg, 1e-9);
}

TEST(BodyEllipseTest, BehindTheCameraGivesNone) {
  EXPECT_FALSE(ComputeBodyEllipse(Camera(0.0, 1.0), {-5, 0}, 1.70, 0.50).has_value());
}

TEST(BodyEllipseTest, GroundFromTheCentreInvertsTheEllipse) {
  const CameraCalibration c = Camera(35.0, 5.0);
  const auto e = ComputeBodyEllipse(c, {7.5, 2.25}, 1.70, 0.50);
  ASSERT_TRUE(e.has_value());
  const auto g = GroundFromEllipseCentre(c, {e->x_px, e->y_px}, 1.70);
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->x(), 7.5, 1e-9);
  EXPECT_NEAR(g->y(), 2.25, 1e-9);
}

}  // namespace
}  // namespace footfall
