#include "trackers/cui/walking_track.h"

#include <opencv2/video/tracking.hpp>

#include "base/check.h"

namespace footfall {

WalkingTrack::WalkingTrack(int id, const Seed& seed, const CuiLaserConfig& config)
    : config_(config), id_(id), kf_(std::make_unique<cv::KalmanFilter>(4, 2, 0, CV_64F)) {
  FOOTFALL_CHECK(seed.mid_W.size() >= 2 && seed.t_s.size() == seed.mid_W.size());
  const double span_s = seed.t_s.back() - seed.t_s.front();
  const Eigen::Vector2d v = (seed.mid_W.back() - seed.mid_W.front()) / span_s;
  const Eigen::Vector2d& p = seed.mid_W.back();
  kf_->statePost = (cv::Mat_<double>(4, 1) << p.x(), p.y(), v.x(), v.y());
  const double sp2 = config_.kf_two_feet_sigma_m * config_.kf_two_feet_sigma_m;
  const double sv2 = config_.kf_initial_velocity_sigma_mps * config_.kf_initial_velocity_sigma_mps;
  kf_->errorCovPost = cv::Mat::diag((cv::Mat_<double>(4, 1) << sp2, sp2, sv2, sv2));
  kf_->measurementMatrix = (cv::Mat_<double>(2, 4) << 1, 0, 0, 0, 0, 1, 0, 0);
  t_s_ = last_seen_s_ = seed.t_s.back();
  feet_W_[0] = predicted_feet_W_[0] = seed.feet_W[0];
  feet_W_[1] = predicted_feet_W_[1] = seed.feet_W[1];
  swing_ = seed.swing;
  track_.id = id;
  for (std::size_t i = 0; i < seed.t_s.size(); ++i) {
    track_.samples.push_back({.t_s = seed.t_s[i], .p_W = seed.mid_W[i]});
  }
}

WalkingTrack::~WalkingTrack() = default;
WalkingTrack::WalkingTrack(WalkingTrack&&) noexcept = default;
WalkingTrack& WalkingTrack::operator=(WalkingTrack&&) noexcept = default;

Eigen::Vector2d WalkingTrack::position_W() const {
  return {kf_->statePost.at<double>(0), kf_->statePost.at<double>(1)};
}

Eigen::Vector2d WalkingTrack::velocity_W() const {
  return {kf_->statePost.at<double>(2), kf_->statePost.at<double>(3)};
}

void WalkingTrack::Predict(double t_s) {
  const double dt = t_s - t_s_;
  FOOTFALL_CHECK(dt > 0);
  t_s_ = t_s;
  dt_s_ = dt;
  kf_->transitionMatrix = (cv::Mat_<double>(4, 4) << 1, 0, dt, 0,  //
                           0, 1, 0, dt,                            //
                           0, 0, 1, 0,                             //
                           0, 0, 0, 1);
  // Piecewise-constant white acceleration, per axis [dt^4/4 dt^3/2; dt^3/2 dt^2].
  const double q = config_.kf_accel_sigma_mps2 * config_.kf_accel_sigma_mps2;
  const double a = q * dt * dt * dt * dt / 4, b = q * dt * dt * dt / 2, c = q * dt * dt;
  kf_->processNoiseCov = (cv::Mat_<double>(4, 4) << a, 0, b, 0,  //
                          0, a, 0, b,                            //
                          b, 0, c, 0,                            //
                          0, b, 0, c);
  kf_->predict();
  const Eigen::Vector2d v(kf_->statePre.at<double>(2), kf_->statePre.at<double>(3));
  if (coasting_) {
    predicted_feet_W_[0] = feet_W_[0] + v * dt;
    predicted_feet_W_[1] = feet_W_[1] + v * dt;
  } else {
    predicted_feet_W_[swing_] = feet_W_[swing_] + 2.0 * v * dt;
    predicted_feet_W_[1 - swing_] = feet_W_[1 - swing_];
  }
}

void WalkingTrack::Update(const std::optional<Eigen::Vector2d>& foot0_W,
                          const std::optional<Eigen::Vector2d>& foot1_W) {
  std::optional<Eigen::Vector2d> seen[2] = {foot0_W, foot1_W};
  // One foot seen: the other is where the walking model predicts it, within a
  // step of the seen one (without that bound an unseen foot's prediction
  // drifts away, and the midpoint with it). A prediction within the gate of
  // the seen candidate is taken to be in it: the feet are together and were
  // clustered into one candidate, which holds legs up to two foot radii apart.
  // (Measured on the simulated plaza crowd, tests/trackers/cui_scenario_test.cc:
  // MOTA 0.99 and 0.89 on its two seeds with the gate here, 0.77 and 0.87 with
  // one foot radius.)
  for (int i = 0; i < 2; ++i) {
    if (!seen[i] || seen[1 - i]) continue;
    Eigen::Vector2d& other = predicted_feet_W_[1 - i];
    const Eigen::Vector2d apart = other - *seen[i];
    if (apart.norm() < config_.foot_gate_m) {
      seen[1 - i] = seen[i];
    } else if (apart.norm() > config_.max_step_m) {
      other = *seen[i] + apart.normalized() * config_.max_step_m;
    }
  }
  if (!seen[0] && !seen[1]) {
    coasting_ = true;
    feet_W_[0] = predicted_feet_W_[0];
    feet_W_[1] = predicted_feet_W_[1];
    return;
  }
  const double sigma_m =
      seen[0] && seen[1] ? config_.kf_two_feet_sigma_m : config_.kf_one_foot_sigma_m;
  Eigen::Vector2d feet[2];
  for (int i = 0; i < 2; ++i) feet[i] = seen[i] ? *seen[i] : predicted_feet_W_[i];
  const Eigen::Vector2d z = 0.5 * (feet[0] + feet[1]);
  kf_->measurementNoiseCov = cv::Mat::eye(2, 2, CV_64F) * (sigma_m * sigma_m);
  kf_->correct((cv::Mat_<double>(2, 1) << z.x(), z.y()));
  // The foot that moved more since the last frame is the one swinging now. With
  // one foot seen, the other's motion is only the model's guess: the seen foot
  // swings when it moved more than the body did (the swing foot moves twice as
  // fast as the body, the stance foot not at all).
  if (!coasting_) {
    const double moved0_m = (feet[0] - feet_W_[0]).norm();
    const double moved1_m = (feet[1] - feet_W_[1]).norm();
    if (seen[0] && seen[1]) {
      swing_ = moved1_m > moved0_m ? 1 : 0;
    } else {
      const int i = seen[0] ? 0 : 1;
      const double body_m = velocity_W().norm() * dt_s_;
      swing_ = (i == 0 ? moved0_m : moved1_m) > body_m ? i : 1 - i;
    }
  }
  feet_W_[0] = feet[0];
  feet_W_[1] = feet[1];
  coasting_ = false;
  last_seen_s_ = t_s_;
  track_.samples.push_back({.t_s = t_s_, .p_W = position_W()});
}

}  // namespace footfall
