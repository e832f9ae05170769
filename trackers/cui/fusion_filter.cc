#include "trackers/cui/fusion_filter.h"

#include <algorithm>
#include <cmath>

#include <opencv2/video/tracking.hpp>

#include "base/check.h"

namespace footfall {

namespace {

double NoiseIntensity(double confidence) { return -std::log(confidence); }

}  // namespace

FusionFilter::FusionFilter(const Eigen::Vector2d& p_W, const Eigen::Vector2d& v_per_step,
                           const CuiFusionConfig& config)
    : config_(config), kf_(std::make_unique<cv::KalmanFilter>(4, 2, 0, CV_64F)) {
  const double delta_t = NoiseIntensity(config_.prediction_confidence);
  kf_->transitionMatrix = (cv::Mat_<double>(4, 4) << 1, 0, 1, 0,  //
                           0, 1, 0, 1,                            //
                           0, 0, 1, 0,                            //
                           0, 0, 0, 1);
  kf_->processNoiseCov = cv::Mat::eye(4, 4, CV_64F) * delta_t;
  kf_->statePost = (cv::Mat_<double>(4, 1) << p_W.x(), p_W.y(), v_per_step.x(), v_per_step.y());
  kf_->errorCovPost = cv::Mat::eye(4, 4, CV_64F) * delta_t;
  kf_->statePost.copyTo(kf_->statePre);
  kf_->errorCovPost.copyTo(kf_->errorCovPre);
}

FusionFilter::~FusionFilter() = default;
FusionFilter::FusionFilter(FusionFilter&&) noexcept = default;
FusionFilter& FusionFilter::operator=(FusionFilter&&) noexcept = default;

void FusionFilter::Predict() {
  kf_->predict();
  // Until a correction, the estimate is the prediction (OpenCV leaves the
  // posterior at the previous step's).
  kf_->statePre.copyTo(kf_->statePost);
  kf_->errorCovPre.copyTo(kf_->errorCovPost);
}

FusionConfidence FusionFilter::Correct(const std::optional<Eigen::Vector2d>& laser_W,
                                       const std::optional<Eigen::Vector2d>& vision_W,
                                       double vision_score, const Eigen::Matrix2d& vision_shape) {
  FusionConfidence c;
  const int n = (laser_W ? 1 : 0) + (vision_W ? 1 : 0);
  if (n > 0) {
    if (vision_W) FOOTFALL_CHECK(vision_score > 0 && vision_score <= 1);
    cv::Mat H = cv::Mat::zeros(2 * n, 4, CV_64F);
    cv::Mat R = cv::Mat::zeros(2 * n, 2 * n, CV_64F);
    cv::Mat z(2 * n, 1, CV_64F);
    int row = 0;
    const auto add = [&](const Eigen::Vector2d& p, const Eigen::Matrix2d& noise) {
      H.at<double>(row, 0) = H.at<double>(row + 1, 1) = 1.0;
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) R.at<double>(row + i, row + j) = noise(i, j);
      }
      z.at<double>(row) = p.x();
      z.at<double>(row + 1) = p.y();
      row += 2;
    };
    if (laser_W) {
      add(*laser_W, NoiseIntensity(config_.laser_confidence) * Eigen::Matrix2d::Identity());
    }
    // A perfect match (P_M = 1) is a noiseless observation, delta_V = 0; the
    // innovation covariance stays invertible through the prediction's.
    if (vision_W) add(*vision_W, NoiseIntensity(vision_score) * vision_shape);
    kf_->measurementMatrix = H;
    kf_->measurementNoiseCov = R;
    // correct() starts from statePre/errorCovPre, which Predict left as the
    // prior of this step.
    kf_->correct(z);
  } else {
    kf_->statePre.copyTo(kf_->statePost);
    kf_->errorCovPre.copyTo(kf_->errorCovPost);
  }
  const Eigen::Vector2d fused = position_W();
  if (laser_W) {
    const double s = config_.laser_confidence_sigma_m;
    c.laser = std::exp(-(*laser_W - fused).squaredNorm() / (2 * s * s));
  }
  if (vision_W) c.vision = vision_score;
  c.overall = c.laser + c.vision - c.laser * c.vision;
  return c;
}

Eigen::Vector2d FusionFilter::position_W() const {
  return {kf_->statePost.at<double>(0), kf_->statePost.at<double>(1)};
}

Eigen::Vector2d FusionFilter::velocity_per_step() const {
  return {kf_->statePost.at<double>(2), kf_->statePost.at<double>(3)};
}

Eigen::Matrix4d FusionFilter::covariance() const {
  Eigen::Matrix4d P;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) P(i, j) = kf_->errorCovPost.at<double>(i, j);
  }
  return P;
}

}  // namespace footfall
