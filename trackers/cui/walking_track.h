#pragma once

#include <memory>
#include <optional>

#include <Eigen/Core>

#include "trackers/cui/cui_laser_config.h"
#include "trackers/cui/seed_finder.h"
#include "trackers/tracks.h"

namespace cv {
class KalmanFilter;
}

namespace footfall {

/// One person's trajectory, extended frame by frame with a Kalman filter and a
/// walking model (Cui et al. 2005, Sec. III: "extending the trajectories ...
/// using Kalman filter with a well-defined walking model").
///
/// The paper defers its walking model to Zhao and Shibasaki (2004), whose
/// pedestrian alternates a stance foot, which stands still on the ground, and a
/// swing foot, which moves forward; the body moves at the mean of the two feet's
/// velocities. Here, as in the paper's Sec. V, the filter's state is the body
/// (the midpoint of the feet) with a constant velocity, x = (p_W, v_W); the
/// walking model predicts the feet from it: the stance foot stays where it was
/// seen, the swing foot moves 2 v dt (so that their midpoint moves v dt). Which
/// foot swings is re-decided every frame: the one that moved more since the
/// last frame (with one foot seen: the seen one if it moved more than the body
/// did, else the other). While no foot is seen (coasting), both predicted feet move with
/// the body, since the walking phase is then unknown.
///
/// Measurement: the midpoint of the two feet associated in this frame (1-sigma
/// kf_two_feet_sigma_m); with one foot seen, the midpoint of it and the other
/// foot's prediction (kf_one_foot_sigma_m), that prediction held within
/// max_step_m of the seen foot. When the other foot's prediction lies within
/// foot_gate_m of the seen candidate, the candidate stands for both feet (they
/// are together and were clustered into one candidate).
///
/// cv::KalmanFilter starts with a zero measurement matrix and a zero posterior
/// covariance; both are set at construction, the measurement noise before
/// every correction.
class WalkingTrack {
 public:
  /// Starts the trajectory from a seed: position the newest midpoint, velocity
  /// the chain's mean velocity; the seed's midpoints become its first samples.
  WalkingTrack(int id, const Seed& seed, const CuiLaserConfig& config);
  ~WalkingTrack();
  WalkingTrack(WalkingTrack&&) noexcept;
  WalkingTrack& operator=(WalkingTrack&&) noexcept;

  /// Advances the filter to `t_s` (the next frame) and predicts both feet.
  void Predict(double t_s);
  /// The predicted feet after Predict().
  const Eigen::Vector2d& predicted_foot_W(int i) const { return predicted_feet_W_[i]; }
  /// Corrects with the feet associated in this frame (either may be absent);
  /// with neither, the track coasts on its prediction.
  void Update(const std::optional<Eigen::Vector2d>& foot0_W,
              const std::optional<Eigen::Vector2d>& foot1_W);

  int id() const { return id_; }
  /// Body position (feet midpoint) of the current estimate.
  Eigen::Vector2d position_W() const;
  Eigen::Vector2d velocity_W() const;
  /// Time of the last frame with at least one associated foot.
  double last_seen_s() const { return last_seen_s_; }
  const Eigen::Vector2d& foot_W(int i) const { return feet_W_[i]; }
  int swing() const { return swing_; }
  /// The samples so far: one per frame with at least one associated foot.
  Track TakeTrack() { return std::move(track_); }

 private:
  CuiLaserConfig config_;
  int id_{0};
  std::unique_ptr<cv::KalmanFilter> kf_;
  double t_s_{0.0};
  double dt_s_{0.0};  ///< of the last Predict
  double last_seen_s_{0.0};
  bool coasting_{false};
  Eigen::Vector2d feet_W_[2];
  Eigen::Vector2d predicted_feet_W_[2];
  int swing_{0};
  Track track_;
};

}  // namespace footfall
