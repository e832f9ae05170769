#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "base/pose_config.h"
#include "sensors/stream/camera.h"

namespace footfall {
namespace {

// A Tsai calibration like the paper's camera: 4.5 mm lens, 640 x 480 with
// 12.9 um effective pixels (a 98 degree diagonal pinhole), looking north and
// 35 degrees down from 4 m.
TsaiParameters PaperLikeTsai(double kappa1_per_mm2) {
  TsaiParameters t;
  t.f_mm = 4.5;
  t.kappa1_per_mm2 = kappa1_per_mm2;
  t.cx_px = 317.2;
  t.cy_px = 243.9;
  t.sx = 1.013;
  t.dx_mm = 0.0129;
  t.dy_mm = 0.0129;
  const Eigen::Isometry3d X_WC =
      PoseConfig{.position_m = {3, -6, 4}, .pitch_deg = 35, .yaw_deg = 90}.ToIsometry() *
      CameraFromSensorFrame();
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  t.R = X_CW.linear();
  t.T_m = X_CW.translation();
  return t;
}

// The largest pixel distance between Tsai's exact model and the imported
// OpenCV model over points that Tsai's model puts inside the image.
double MaxImportError(const TsaiParameters& t) {
  const CameraCalibration c = CalibrationFromTsai(t, 640, 480);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 639.5), v(-0.5, 479.5);
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {
    // A point on the ray through a random distorted pixel (by the imported
    // model), then both models project it.
    const Eigen::Vector2d uv(u(rng), v(rng));
    const Eigen::Vector3d p_W = c.position_W() + 6.0 * c.RayDirectionW(uv);
    const auto tsai = TsaiProject(t, p_W);
    const auto ours = c.Project(p_W);
    if (!tsai || !ours) return INFINITY;
    worst = std::max(worst, (*tsai - *ours).norm());
  }
  return worst;
}

TEST(CameraTsaiTest, WithoutDistortionTheImportIsExact) {
  const TsaiParameters t = PaperLikeTsai(0.0);
  const CameraCalibration c = CalibrationFromTsai(t, 640, 480);
  EXPECT_NEAR(c.intrinsics.fx_px, 4.5 * 1.013 / 0.0129, 1e-9);
  EXPECT_NEAR(c.intrinsics.fy_px, 4.5 / 0.0129, 1e-9);
  EXPECT_TRUE(c.distortion.IsZero());
  EXPECT_LT(MaxImportError(t), 1e-9);
}

TEST(CameraTsaiTest, RadialDistortionIsFittedWithinAFractionOfAPixel) {
  // kappa1 of wide-angle lenses calibrated with Tsai's method: 1e-3 to 1e-2
  // per mm^2 (the image corner at 5.2 mm moves by 3% to 27%). Bounds: the
  // measured worst errors (0.0001, 0.026, 0.0014 and 0.27 px) with margin; a
  // 3-term polynomial cannot follow the 27% inverse model exactly.
  const std::vector<std::pair<double, double>> cases = {
      {1e-3, 0.005}, {5e-3, 0.05}, {-2e-3, 0.01}, {1e-2, 0.4}};
  for (const auto& [kappa1, bound_px] : cases) {
    const double error_px = MaxImportError(PaperLikeTsai(kappa1));
    std::printf("kappa1 %g per mm^2: worst import error %.4f px\n", kappa1, error_px);
    EXPECT_LT(error_px, bound_px) << "kappa1 " << kappa1;
  }
}

TEST(CameraTsaiTest, SmallDistortionFitTendsToTheSeriesInversion) {
  const TsaiParameters t = PaperLikeTsai(1e-4);
  const CameraCalibration c = CalibrationFromTsai(t, 640, 480);
  const double f2 = t.f_mm * t.f_mm;
  EXPECT_NEAR(c.distortion.k1, -t.kappa1_per_mm2 * f2, 1e-4 * t.kappa1_per_mm2 * f2);
  EXPECT_NEAR(c.distortion.k2, 3 * std::pow(t.kappa1_per_mm2 * f2, 2),
              0.05 * 3 * std::pow(t.kappa1_per_mm2 * f2, 2));
  EXPECT_EQ(c.distortion.p1, 0.0);
  EXPECT_EQ(c.distortion.p2, 0.0);
}

TEST(CameraTsaiTest, PoseIsCameraFromWorldInverted) {
  const TsaiParameters t = PaperLikeTsai(0.0);
  const CameraCalibration c = CalibrationFromTsai(t, 640, 480);
  EXPECT_NEAR((c.position_W() - Eigen::Vector3d(3, -6, 4)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace footfall
