#include "sensors/io/camera_calibration_io.h"

#include <cmath>
#include <opencv2/core.hpp>

#include "base/atomic_file.h"
#include "base/input_error.h"

namespace footfall {

std::string CameraCalibrationYaml(const CameraCalibration& c) {
  cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  const CameraIntrinsics& k = c.intrinsics;
  const CameraDistortion& d = c.distortion;
  fs << "image_width" << k.width_px;
  fs << "image_height" << k.height_px;
  fs << "camera_matrix"
     << (cv::Mat_<double>(3, 3) << k.fx_px, 0.0, k.cx_px, 0.0, k.fy_px, k.cy_px, 0.0, 0.0, 1.0);
  fs << "distortion_coefficients" << (cv::Mat_<double>(1, 5) << d.k1, d.k2, d.p1, d.p2, d.k3);
  cv::Mat_<double> X(4, 4);
  const Eigen::Matrix4d m = c.X_WC.matrix();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) X(i, j) = m(i, j);
  }
  fs << "world_from_camera" << X;
  return fs.releaseAndGetString();
}

void WriteCameraCalibration(const std::filesystem::path& file, const CameraCalibration& c) {
  AtomicFile out(file);
  out.stream() << CameraCalibrationYaml(c);
  out.Commit();
}

namespace {

[[noreturn]] void Fail(const std::filesystem::path& file, const std::string& key,
                       const std::string& message) {
  throw InputError(file.string() + ": " + key + ": " + message);
}

cv::Mat ReadMatrix(const cv::FileStorage& fs, const std::filesystem::path& file,
                   const std::string& key, bool required) {
  const cv::FileNode node = fs[key];
  if (node.empty()) {
    if (required) Fail(file, key, "missing; expected an !!opencv-matrix");
    return {};
  }
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception& e) {
    Fail(file, key, std::string("cannot be read (") + e.what() + "); expected an !!opencv-matrix");
  }
  if (m.empty()) Fail(file, key, "is not a matrix; expected an !!opencv-matrix");
  m.convertTo(m, CV_64F);
  for (int i = 0; i < m.rows; ++i) {
    for (int j = 0; j < m.cols; ++j) {
      if (!std::isfinite(m.at<double>(i, j))) Fail(file, key, "has a non-finite entry");
    }
  }
  return m;
}

int ReadSize(const cv::FileStorage& fs, const std::filesystem::path& file, const std::string& key) {
  const cv::FileNode node = fs[key];
  if (node.empty() || !node.isInt()) Fail(file, key, "missing or not an integer; expected >= 1");
  const int value = static_cast<int>(node);
  if (value < 1) Fail(file, key, std::to_string(value) + " is out of range; expected >= 1");
  return value;
}

}  // namespace

CameraCalibrationFile ReadCameraCalibration(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file.string() +
                     ": no such file; expected an OpenCV FileStorage YAML "
                     "camera calibration");
  }
  cv::FileStorage fs;
  try {
    fs.open(file.string(), cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& e) {
    throw InputError(file.string() + ": not valid FileStorage YAML (" + e.what() +
                     "); expected a camera calibration starting with %YAML:1.0");
  }
  if (!fs.isOpened()) {
    throw InputError(file.string() +
                     ": cannot be opened as FileStorage YAML; expected a "
                     "camera calibration starting with %YAML:1.0");
  }
  CameraCalibrationFile out;
  CameraIntrinsics& k = out.calibration.intrinsics;
  k.width_px = ReadSize(fs, file, "image_width");
  k.height_px = ReadSize(fs, file, "image_height");
  const cv::Mat K = ReadMatrix(fs, file, "camera_matrix", true);
  if (K.rows != 3 || K.cols != 3) Fail(file, "camera_matrix", "is not 3 x 3");
  k.fx_px = K.at<double>(0, 0);
  k.fy_px = K.at<double>(1, 1);
  k.cx_px = K.at<double>(0, 2);
  k.cy_px = K.at<double>(1, 2);
  if (!(k.fx_px > 0.0) || !(k.fy_px > 0.0)) {
    Fail(file, "camera_matrix", "focal lengths fx, fy must be > 0");
  }
  if (K.at<double>(0, 1) != 0.0 || K.at<double>(1, 0) != 0.0 || K.at<double>(2, 0) != 0.0 ||
      K.at<double>(2, 1) != 0.0 || K.at<double>(2, 2) != 1.0) {
    Fail(file, "camera_matrix", "expected [fx 0 cx; 0 fy cy; 0 0 1] (no skew)");
  }
  const cv::Mat D = ReadMatrix(fs, file, "distortion_coefficients", false);
  if (!D.empty()) {
    if (D.rows != 1 && D.cols != 1) Fail(file, "distortion_coefficients", "is not a vector");
    const int n = static_cast<int>(D.total());
    if (n != 4 && n != 5) {
      Fail(file, "distortion_coefficients",
           std::to_string(n) + " coefficients; expected 4 or 5 (k1 k2 p1 p2 [k3])");
    }
    const double* d = D.ptr<double>();
    CameraDistortion& dist = out.calibration.distortion;
    dist.k1 = d[0];
    dist.k2 = d[1];
    dist.p1 = d[2];
    dist.p2 = d[3];
    if (n == 5) dist.k3 = d[4];
  }
  const cv::Mat X = ReadMatrix(fs, file, "world_from_camera", false);
  if (!X.empty()) {
    if (X.rows != 4 || X.cols != 4) Fail(file, "world_from_camera", "is not 4 x 4");
    Eigen::Matrix4d m;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) m(i, j) = X.at<double>(i, j);
    }
    const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0.0 ||
        m.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
      Fail(file, "world_from_camera",
           "is not a rigid transform; expected [R t; 0 0 0 1] "
           "with R a rotation");
    }
    out.calibration.X_WC.matrix() = m;
    out.has_pose = true;
  }
  return out;
}

}  // namespace footfall
