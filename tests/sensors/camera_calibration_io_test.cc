#include "sensors/io/camera_calibration_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>

#include "base/input_error.h"
#include "base/pose_config.h"

namespace footfall {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::filesystem::path TempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("footfall_camera_io_" + std::to_string(::getpid()) + "_" + name);
}

void WriteText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

CameraCalibration Example() {
  CameraCalibration c;
  c.intrinsics = {.width_px = 752,
                  .height_px = 480,
                  .fx_px = 401.123456789012,
                  .fy_px = 399.5,
                  .cx_px = 375.25,
                  .cy_px = 240.125};
  c.distortion = {.k1 = -0.2871234567, .k2 = 0.07, .p1 = 1e-4, .p2 = -2e-4, .k3 = -0.0123};
  c.X_WC =
      PoseConfig{.position_m = {1.5, -2.25, 3.75}, .roll_deg = 2, .pitch_deg = 33, .yaw_deg = 71}
          .ToIsometry();
  return c;
}

TEST(CameraCalibrationIoTest, FileStorageRoundTripIsExact) {
  const auto path = TempFile("roundtrip.yaml");
  const CameraCalibration c = Example();
  WriteCameraCalibration(path, c);
  const CameraCalibrationFile back = ReadCameraCalibration(path);
  EXPECT_TRUE(back.has_pose);
  const CameraCalibration& b = back.calibration;
  EXPECT_EQ(b.intrinsics.width_px, 752);
  EXPECT_EQ(b.intrinsics.height_px, 480);
  // FileStorage writes doubles with 16 significant digits.
  EXPECT_NEAR(b.intrinsics.fx_px, c.intrinsics.fx_px, 1e-12);
  EXPECT_DOUBLE_EQ(b.intrinsics.cy_px, c.intrinsics.cy_px);
  EXPECT_NEAR(b.distortion.k1, c.distortion.k1, 1e-15);
  EXPECT_NEAR(b.distortion.k3, c.distortion.k3, 1e-15);
  EXPECT_NEAR((b.X_WC.matrix() - c.X_WC.matrix()).norm(), 0.0, 1e-14);
  std::filesystem::remove(path);
}

TEST(CameraCalibrationIoTest, OpenCvReadsWhatWeWrite) {
  const auto path = TempFile("opencv.yaml");
  WriteCameraCalibration(path, Example());
  cv::FileStorage fs(path.string(), cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  cv::Mat K, D;
  fs["camera_matrix"] >> K;
  fs["distortion_coefficients"] >> D;
  EXPECT_EQ(static_cast<int>(fs["image_width"]), 752);
  EXPECT_DOUBLE_EQ(K.at<double>(1, 2), 240.125);
  EXPECT_EQ(D.total(), 5u);
  std::filesystem::remove(path);
}

TEST(CameraCalibrationIoTest, ReadsALensOnlyFileWithFourCoefficients) {
  const auto path = TempFile("lens.yaml");
  WriteText(path, R"(%YAML:1.0
---
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 4
   cols: 1
   dt: d
   data: [ -0.1, 0.01, 0.001, 0.002 ]
)");
  const CameraCalibrationFile f = ReadCameraCalibration(path);
  EXPECT_FALSE(f.has_pose);
  EXPECT_EQ(f.calibration.intrinsics.fx_px, 500.0);
  EXPECT_EQ(f.calibration.distortion.p2, 0.002);
  EXPECT_EQ(f.calibration.distortion.k3, 0.0);
  std::filesystem::remove(path);
}

TEST(CameraCalibrationIoTest, RejectsBadFiles) {
  const auto missing = TempFile("missing.yaml");
  EXPECT_THAT([&] { ReadCameraCalibration(missing); },
              ThrowsMessage<InputError>(HasSubstr("no such file")));
  const auto path = TempFile("bad.yaml");
  WriteText(path, "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n");
  EXPECT_THAT([&] { ReadCameraCalibration(path); },
              ThrowsMessage<InputError>(HasSubstr("camera_matrix: missing")));
  WriteText(path, "%YAML:1.0\n---\nimage_width: 0\nimage_height: 480\n");
  EXPECT_THAT([&] { ReadCameraCalibration(path); },
              ThrowsMessage<InputError>(HasSubstr("image_width: 0 is out of range")));
  WriteText(path, R"(%YAML:1.0
---
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 8
   dt: d
   data: [ 0., 0., 0., 0., 0., 0., 0., 0. ]
)");
  EXPECT_THAT([&] { ReadCameraCalibration(path); },
              ThrowsMessage<InputError>(HasSubstr("8 coefficients; expected 4 or 5")));
  WriteText(path, "not: [yaml");
  EXPECT_THAT([&] { ReadCameraCalibration(path); },
              ThrowsMessage<InputError>(HasSubstr(path.string())));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace footfall
