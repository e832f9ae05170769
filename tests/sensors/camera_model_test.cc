#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "base/pose_config.h"
#include "sensors/stream/camera.h"

namespace footfall {
namespace {

CameraCalibration TestCamera(const CameraDistortion& d) {
  CameraCalibration c;
  c.intrinsics = {.width_px = 640,
                  .height_px = 480,
                  .fx_px = 350.0,
                  .fy_px = 352.0,
                  .cx_px = 322.3,
                  .cy_px = 236.8};
  c.distortion = d;
  c.X_WC = PoseConfig{.position_m = {1, -2, 3}, .roll_deg = 3, .pitch_deg = 35, .yaw_deg = 80}
               .ToIsometry() *
           CameraFromSensorFrame();
  return c;
}

// cv::projectPoints of p_W for camera c (rvec, tvec of camera from world).
cv::Point2d OpenCvProject(const CameraCalibration& c, const Eigen::Vector3d& p_W) {
  const Eigen::Isometry3d X_CW = c.X_WC.inverse();
  cv::Mat R(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R.at<double>(i, j) = X_CW.linear()(i, j);
  }
  cv::Mat rvec;
  cv::Rodrigues(R, rvec);
  const cv::Mat tvec = (cv::Mat_<double>(3, 1) << X_CW.translation().x(), X_CW.translation().y(),
                        X_CW.translation().z());
  const cv::Mat K = (cv::Mat_<double>(3, 3) << c.intrinsics.fx_px, 0, c.intrinsics.cx_px, 0,
                     c.intrinsics.fy_px, c.intrinsics.cy_px, 0, 0, 1);
  const CameraDistortion& d = c.distortion;
  const cv::Mat D = (cv::Mat_<double>(1, 5) << d.k1, d.k2, d.p1, d.p2, d.k3);
  std::vector<cv::Point3d> in{{p_W.x(), p_W.y(), p_W.z()}};
  std::vector<cv::Point2d> out;
  cv::projectPoints(in, rvec, tvec, K, D, out);
  return out[0];
}

TEST(CameraModelTest, ProjectionEqualsOpenCvProjectPoints) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (const CameraDistortion& d :
       {CameraDistortion{},
        CameraDistortion{.k1 = -0.3, .k2 = 0.09, .p1 = 0.002, .p2 = -0.001, .k3 = -0.01}}) {
    const CameraCalibration c = TestCamera(d);
    int checked = 0;
    for (int i = 0; i < 2000; ++i) {
      // Points in front of the camera, within about the field of view.
      const Eigen::Vector3d p_C(4 * uniform(rng), 3 * uniform(rng), 5 + 4 * uniform(rng));
      const Eigen::Vector3d p_W = c.X_WC * p_C;
      const auto uv = c.Project(p_W);
      ASSERT_TRUE(uv.has_value());
      const cv::Point2d cv_uv = OpenCvProject(c, p_W);
      // The same formula in double: far below the 0.5 px the issue asks for
      // (1e-6 px allows for Rodrigues' round trip of the rotation).
      EXPECT_NEAR(uv->x(), cv_uv.x, 1e-6);
      EXPECT_NEAR(uv->y(), cv_uv.y, 1e-6);
      ++checked;
    }
    EXPECT_EQ(checked, 2000);
  }
}

TEST(CameraModelTest, PointsBehindTheCameraDoNotProject) {
  const CameraCalibration c = TestCamera({});
  EXPECT_FALSE(c.ProjectCamera({0.1, 0.2, -1.0}).has_value());
  EXPECT_FALSE(c.ProjectCamera({0.1, 0.2, 0.0}).has_value());
  EXPECT_TRUE(c.ProjectCamera({0.1, 0.2, 1e-3}).has_value());
}

TEST(CameraModelTest, DistortionRoundTrips) {
  const CameraDistortion d{.k1 = -0.3, .k2 = 0.09, .p1 = 0.002, .p2 = -0.001, .k3 = -0.01};
  const CameraCalibration c = TestCamera(d);
  for (int v = 0; v < 480; v += 17) {
    for (int u = 0; u < 640; u += 19) {
      const Eigen::Vector2d uv(u, v);
      const Eigen::Vector2d back = c.DistortPixel(c.UndistortPixel(uv));
      // Newton converges to 1e-14 in normalised units: 1e-11 px.
      EXPECT_NEAR(back.x(), uv.x(), 1e-9);
      EXPECT_NEAR(back.y(), uv.y(), 1e-9);
    }
  }
}

TEST(CameraModelTest, UndistortAgreesWithOpenCvUndistortPoints) {
  const CameraDistortion d{.k1 = -0.3, .k2 = 0.09, .p1 = 0.002, .p2 = -0.001, .k3 = -0.01};
  const CameraCalibration c = TestCamera(d);
  const cv::Mat K = (cv::Mat_<double>(3, 3) << c.intrinsics.fx_px, 0, c.intrinsics.cx_px, 0,
                     c.intrinsics.fy_px, c.intrinsics.cy_px, 0, 0, 1);
  const cv::Mat D = (cv::Mat_<double>(1, 5) << d.k1, d.k2, d.p1, d.p2, d.k3);
  std::vector<cv::Point2d> in, out;
  for (int v = 0; v < 480; v += 40) {
    for (int u = 0; u < 640; u += 40) in.emplace_back(u, v);
  }
  // OpenCV's fixed-point iteration, run to convergence.
  cv::undistortPoints(
      in, out, K, D, cv::noArray(), K,
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-15));
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector2d ours = c.UndistortPixel({in[i].x, in[i].y});
    EXPECT_NEAR(ours.x(), out[i].x, 1e-6) << in[i];
    EXPECT_NEAR(ours.y(), out[i].y, 1e-6) << in[i];
  }
}

TEST(CameraModelTest, RayThroughAPixelProjectsBackToIt) {
  const CameraCalibration c =
      TestCamera({.k1 = -0.25, .k2 = 0.05, .p1 = 0.0, .p2 = 0.0, .k3 = 0.0});
  const Eigen::Vector2d uv(100.25, 400.5);
  const Eigen::Vector3d p_W = c.position_W() + 7.0 * c.RayDirectionW(uv);
  const auto back = c.Project(p_W);
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(back->x(), uv.x(), 1e-9);
  EXPECT_NEAR(back->y(), uv.y(), 1e-9);
}

TEST(CameraModelTest, SensorPoseConvention) {
  // yaw 90 looks north; pitch 35 tilts the optical axis 35 degrees down.
  const Eigen::Isometry3d X_WC =
      PoseConfig{.pitch_deg = 35, .yaw_deg = 90}.ToIsometry() * CameraFromSensorFrame();
  const Eigen::Vector3d axis_W = X_WC.linear().col(2);
  const double s = std::sin(35 * M_PI / 180), k = std::cos(35 * M_PI / 180);
  EXPECT_NEAR((axis_W - Eigen::Vector3d(0, k, -s)).norm(), 0.0, 1e-12);
  // Image right is east, image down points down-ish.
  EXPECT_NEAR((X_WC.linear().col(0) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_LT(X_WC.linear().col(1).z(), 0.0);
}

TEST(CameraModelTest, CameraImagePixelAccess) {
  CameraImage image{.camera = "c",
                    .frame = 0,
                    .t_s = 0,
                    .width_px = 4,
                    .height_px = 2,
                    .rgb = std::vector<std::uint8_t>(24, 0)};
  image.rgb[(1 * 4 + 2) * 3 + 1] = 9;
  EXPECT_EQ(image.pixel(2, 1)[1], 9);
}

}  // namespace
}  // namespace footfall
