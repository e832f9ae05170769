#include "render/camera_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "base/input_error.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A Tsai calibration as R. Willson's code writes it: a camera turned 90
// degrees about its optical axis (Rz), 5 m in front of the world origin.
const char* const kTsaiCamera = R"(
width_px: 640
height_px: 480
tsai:
  f_mm: 4.5
  kappa1_per_mm2: KAPPA
  cx_px: 317.2
  cy_px: 243.9
  sx: 1.013
  dpx_mm: 0.0129
  dpy_mm: 0.0129
  rx_rad: 0
  ry_rad: 0
  rz_rad: 1.5707963267948966
  tx_mm: 100
  ty_mm: -200
  tz_mm: 5000
)";

CameraConfig TsaiCamera(const std::string& kappa1) {
  std::string text = kTsaiCamera;
  text.replace(text.find("KAPPA"), 5, kappa1);
  return ReadYamlText<CameraConfig>(text);
}

// By hand, for p_W = (0.3, 0.6, 0) m: R = Rz(90 deg) takes it to (-0.6, 0.3,
// 0) m, plus T = (0.1, -0.2, 5) m: p_C = (-0.5, 0.1, 5) m. Then
// Xu = 4.5 * -0.5 / 5 = -0.45 mm, Yu = 4.5 * 0.1 / 5 = 0.09 mm, and without
// distortion u = 1.013 * -0.45 / 0.0129 + 317.2 = 281.86279,
// v = 0.09 / 0.0129 + 243.9 = 250.87674.
TEST(CameraConfigTsaiTest, ProjectsAKnownPointAsComputedByHand) {
  const CameraCalibration c = MakeCameraCalibration(TsaiCamera("0"), Eigen::Isometry3d::Identity());
  const auto uv = c.Project({0.3, 0.6, 0.0});
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), 281.86279, 1e-5);
  EXPECT_NEAR(uv->y(), 250.87674, 1e-5);
  EXPECT_NEAR(c.intrinsics.fx_px, 4.5 * 1.013 / 0.0129, 1e-9);
  EXPECT_TRUE(c.distortion.IsZero());
  // The camera is where -R^T T puts it: R^T T = (-0.2, -0.1, 5) m.
  EXPECT_NEAR((c.position_W() - Eigen::Vector3d(0.2, 0.1, -5.0)).norm(), 0.0, 1e-12);
}

// With kappa1 = 1e-3 / mm^2 the undistorted radius ru = |(-0.45, 0.09)| =
// 0.458912 mm becomes the root of 1e-3 rd^3 + rd = ru, rd = 0.458815 mm (by
// Newton), a factor 0.99978953: u = 317.2 - 35.33721 * 0.99978953 = 281.87023,
// v = 243.9 + 6.97674 * 0.99978953 = 250.87528. The OpenCV fit of Tsai's
// model is good to 0.0001 px at this kappa1 (CameraTsaiTest); 0.001 px bound.
TEST(CameraConfigTsaiTest, DistortedProjectionMatchesTsaisModelByHand) {
  const CameraCalibration c =
      MakeCameraCalibration(TsaiCamera("0.001"), Eigen::Isometry3d::Identity());
  const auto uv = c.Project({0.3, 0.6, 0.0});
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), 281.87023, 1e-3);
  EXPECT_NEAR(uv->y(), 250.87528, 1e-3);
  EXPECT_LT(c.distortion.k1, 0.0);  // Tsai's kappa1 > 0 is barrel: OpenCV's k1 < 0
}

TEST(CameraConfigTsaiTest, RotationIsWillsonsRpy) {
  TsaiConfig t;
  t.rx_rad = 0.3;
  t.ry_rad = -0.2;
  t.rz_rad = 1.1;
  // Willson's apply_RPY_transform, term by term.
  const double sa = std::sin(0.3), ca = std::cos(0.3), sb = std::sin(-0.2), cb = std::cos(-0.2),
               sg = std::sin(1.1), cg = std::cos(1.1);
  Eigen::Matrix3d r;
  r << cb * cg, cg * sa * sb - ca * sg, sa * sg + ca * cg * sb,  //
      cb * sg, sa * sb * sg + ca * cg, ca * sb * sg - cg * sa,   //
      -sb, cb * sa, ca * cb;
  EXPECT_LT((t.ToParameters().R - r).norm(), 1e-15);
}

TEST(CameraConfigTsaiTest, RejectsBadValuesAndConflicts) {
  EXPECT_THAT([] { ReadYamlText<CameraConfig>("tsai: {f_mm: 0}\n"); },
              ThrowsMessage<InputError>(HasSubstr("f_mm")));
  EXPECT_THAT([] { ReadYamlText<CameraConfig>("tsai: {kappa1: 0.001}\n"); },
              ThrowsMessage<InputError>(HasSubstr("kappa1")));
  EXPECT_THAT(
      [] {
        ReadYamlText<CameraConfig>("calibration: tests/render/camera_config_test.cc\ntsai: {}\n");
      },
      ThrowsMessage<InputError>(HasSubstr("either a calibration file or a tsai block")));
}

TEST(CameraConfigTsaiTest, WrittenAndReadBack) {
  const CameraConfig c = TsaiCamera("0.002");
  const CameraConfig back = ReadYamlText<CameraConfig>(WriteYaml(c));
  ASSERT_TRUE(back.tsai.has_value());
  EXPECT_EQ(back.tsai->kappa1_per_mm2, 0.002);
  EXPECT_EQ(back.tsai->tz_mm, 5000.0);
  EXPECT_FALSE(ReadYamlText<CameraConfig>(WriteYaml(CameraConfig{})).tsai.has_value());
}

}  // namespace
}  // namespace footfall
