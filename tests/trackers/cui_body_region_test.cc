#include "trackers/cui/body_region.h"

#include <cmath>

#include <gtest/gtest.h>

#include "cui_image_util.h"

namespace footfall {
namespace {

TEST(CuiBodyRegionTest, UsableInsideTheImageOnly) {
  const CameraCalibration camera = testing::TestCamera();
  const CuiFusionConfig config;
  const auto e = UsableBodyRegion(camera, {0.0, 3.0}, config);
  ASSERT_TRUE(e.has_value());
  // Straight ahead at 9 m horizontal distance: h about f 1.7 / 9.5 = 62 px.
  EXPECT_NEAR(e->x_px, camera.intrinsics.cx_px, 1e-6);
  EXPECT_GT(e->h_px, 55.0);
  EXPECT_LT(e->h_px, 70.0);
  // The ground point back from the ellipse centre is the feet.
  const auto back = GroundFromBodyRegion(camera, {e->x_px, e->y_px}, config);
  ASSERT_TRUE(back.has_value());
  EXPECT_LT((*back - Eigen::Vector2d(0.0, 3.0)).norm(), 1e-6);
  // Half out of the image (the view's edge is at about x = 8.3 m here), far
  // away (60 m: under 40 px tall) and behind the camera: not usable.
  EXPECT_FALSE(UsableBodyRegion(camera, {8.3, 3.0}, config));
  EXPECT_FALSE(UsableBodyRegion(camera, {0.0, 60.0}, config));
  EXPECT_FALSE(UsableBodyRegion(camera, {0.0, -8.0}, config));
  // 18 m away the body is about 33 px tall: under the default 40 px minimum,
  // usable with a 24 px one.
  const auto far = ComputeBodyEllipse(camera, {0.0, 12.0}, 1.70, 0.50);
  ASSERT_TRUE(far.has_value());
  EXPECT_NEAR(far->h_px, 33.0, 2.0);
  EXPECT_FALSE(UsableBodyRegion(camera, {0.0, 12.0}, config));
  CuiFusionConfig low = config;
  low.min_ellipse_height_px = 24.0;
  EXPECT_TRUE(UsableBodyRegion(camera, {0.0, 12.0}, low));
}

// A level camera h above the region centres' plane: x = (u - cx) d / f and
// d = h f / (v - cy), so per pixel d/f across and d^2 / (h f) along the line
// of sight (central differences of one pixel: within 1 %).
TEST(CuiBodyRegionTest, GroundPerPixelIsTheImagesResolutionOnTheGround) {
  CameraCalibration camera = testing::TestCamera();
  camera.X_WC = PoseConfig{.position_m = {0, 0, 3}, .yaw_deg = 90}.ToIsometry() *
                CameraFromSensorFrame();
  const CuiFusionConfig config;
  const double f = camera.intrinsics.fx_px, h = 3.0 - 0.5 * config.body_height_m;
  for (const double d : {4.0, 8.0, 12.0}) {
    const auto e = ComputeBodyEllipse(camera, {0.0, d}, config.body_height_m, config.body_width_m);
    ASSERT_TRUE(e.has_value());
    const auto j = GroundPerPixel(camera, {e->x_px, e->y_px}, config);
    ASSERT_TRUE(j.has_value());
    EXPECT_NEAR((*j)(0, 0), d / f, 0.01 * d / f) << d;
    EXPECT_NEAR(std::abs((*j)(1, 1)), d * d / (h * f), 0.01 * d * d / (h * f)) << d;
    EXPECT_NEAR((*j)(1, 0), 0.0, 1e-9);
    EXPECT_NEAR((*j)(0, 1), 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace footfall
