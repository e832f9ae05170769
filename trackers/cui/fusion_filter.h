#pragma once

#include <memory>
#include <optional>

#include <Eigen/Core>

#include "trackers/cui/cui_fusion_config.h"

namespace cv {
class KalmanFilter;
}

namespace footfall {

/// The outcome of one fusion step (Cui et al. 2005, Sec. V, "Result
/// Evaluation").
struct FusionConfidence {
  double laser{0.0};    ///< P_L = exp(-|X_L - X*|^2 / (2 sigma^2)); 0 without laser.
  double vision{0.0};   ///< P_V = P_M; 0 without vision.
  double overall{0.0};  ///< P* = P_L + P_V - P_L P_V.
};

/// The Bayesian fusion of Cui et al. (2005, Sec. V) for one object: a Kalman
/// filter with state X = (p, v) on the ground plane, constant velocity
///   X_t = Phi X_{t-1} + w,  Phi = [I I; 0 I],  w ~ N(0, delta_t I_4),
/// so the velocity is in metres per fusion step, as the paper's Phi has it;
/// observations of the laser tracking result X_L and the mean-shift result X_V,
///   Z = H X + n,  H = [I 0; I 0],  n ~ N(0, diag(delta_L I_2, delta_V I_2)),
/// either of which may be missing (then only its block of H is used); noise
/// intensities delta = -ln P of the confidences P_t = prediction_confidence,
/// P_L = laser_confidence and P_V = P_M (the paper's constant alpha cancels:
/// the gain depends only on the noises' ratios, the initial covariance
/// included, which is delta_t I_4). The vision block may take a shape S
/// instead of I_2, delta_V S (CuiFusionConfig::vision_noise_from_image).
///
/// cv::KalmanFilter starts with a zero measurement matrix and a zero posterior
/// covariance: both are set here, and the measurement matrix and noise before
/// every correction (their size follows the observations present).
class FusionFilter {
 public:
  /// @param v_per_step initial velocity, metres per fusion step.
  FusionFilter(const Eigen::Vector2d& p_W, const Eigen::Vector2d& v_per_step,
               const CuiFusionConfig& config);
  ~FusionFilter();
  FusionFilter(FusionFilter&&) noexcept;
  FusionFilter& operator=(FusionFilter&&) noexcept;

  /// One step of the dynamic model; the prior becomes the current estimate
  /// until Correct.
  void Predict();
  /// Fuses the observations present with the prediction of this step
  /// (neither: the estimate is the prediction) and evaluates the confidences
  /// after fusion. May be called again in the same step to fuse other
  /// observations instead: each call starts from the prediction.
  /// @pre vision_score in (0, 1] when vision_W is given; vision_shape
  /// symmetric positive definite.
  FusionConfidence Correct(const std::optional<Eigen::Vector2d>& laser_W,
                           const std::optional<Eigen::Vector2d>& vision_W, double vision_score,
                           const Eigen::Matrix2d& vision_shape = Eigen::Matrix2d::Identity());

  Eigen::Vector2d position_W() const;
  Eigen::Vector2d velocity_per_step() const;
  /// The covariance of the current estimate, rows/cols (px, py, vx, vy).
  Eigen::Matrix4d covariance() const;

 private:
  CuiFusionConfig config_;
  std::unique_ptr<cv::KalmanFilter> kf_;
};

}  // namespace footfall
