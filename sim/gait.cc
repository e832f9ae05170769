#include "sim/gait.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "base/check.h"

namespace footfall {
namespace {

constexpr double kPi = std::numbers::pi;

int Index(Side side) { return static_cast<int>(side); }
Side Other(Side side) { return side == Side::kLeft ? Side::kRight : Side::kLeft; }
// Left of the direction of travel is +1.
double Sign(Side side) { return side == Side::kLeft ? 1.0 : -1.0; }

Eigen::Vector2d Direction(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }
Eigen::Vector2d LeftOf(double yaw_rad) { return {-std::sin(yaw_rad), std::cos(yaw_rad)}; }
// The unit vector along v; +x for the zero vector, as the angle atan2(0, 0) = 0 gives.
Eigen::Vector2d UnitOrX(const Eigen::Vector2d& v) {
  const double n = v.norm();
  return n > 0.0 ? Eigen::Vector2d(v / n) : Eigen::Vector2d::UnitX();
}

// Into (-pi, pi].
double Wrap(double angle_rad) {
  double a = std::remainder(angle_rad, 2 * kPi);
  if (a <= -kPi) a += 2 * kPi;
  return a;
}

// Minimum-jerk profile (Flash & Hogan 1985) from 0 to 1: zero velocity and
// acceleration at both ends, so a foot leaves and reaches the ground gently and its
// position is twice continuously differentiable.
double MinimumJerk(double tau) {
  const double t3 = tau * tau * tau;
  return t3 * (10.0 + tau * (-15.0 + 6.0 * tau));
}

// Vertical swing profile: 1 at mid-swing, 0 with zero slope at both ends.
double LiftProfile(double tau) {
  const double a = tau * (1.0 - tau);
  return 16.0 * a * a;
}

}  // namespace

Gait::Gait(const GaitConfig& config, const BodyShape& body, double initial_heading_rad,
           Side first_foot)
    : config_(config),
      walk_ratio_(config.walk_ratio_m_per_spm * body.height_m / config.walk_ratio_height_m),
      half_width_m_(std::max(0.5 * config.step_width_leg_lengths * body.hip_height_m(),
                             body.leg_radius_m + 0.5 * config.min_leg_gap_m)),
      ankle_height_m_(body.ankle_height_m),
      leg_vertical_m_(body.hip_height_m() - body.ankle_height_m),
      initial_heading_rad_(initial_heading_rad),
      first_foot_(first_foot),
      forgotten_before_s_(-std::numeric_limits<double>::infinity()) {
  // The longest step period sets how far ahead a decision can need the path:
  // walking decides the next landing at the previous one, one period plus the
  // placement lead ahead. Everything else needs less: the mean speed that sets a
  // period looks at most one longest period ahead, and a standing start only up
  // to its landing, one swing ahead.
  const double longest_period_s = 60.0 / config_.min_cadence_steps_per_min;
  lookahead_s_ = longest_period_s * (1.0 + 2.0 * config_.pelvis_over_ankle_cycle);
}

double Gait::CadenceStepsPerMin(double speed_mps) const {
  return std::max(config_.min_cadence_steps_per_min, std::sqrt(60.0 * speed_mps / walk_ratio_));
}

double Gait::StepLengthM(double speed_mps) const {
  return speed_mps * 60.0 / CadenceStepsPerMin(speed_mps);
}

double Gait::StepPeriodS(double speed_mps) const { return 60.0 / CadenceStepsPerMin(speed_mps); }

bool Gait::StepPeriodFrom(double t_s, double* period_s) const {
  // The speed at the step's start alone would let a person who speeds up during
  // a long, slow step cover a metre and more in it (SUMO's pedestrians move in
  // bursts in crowds); the mean speed over the tentative step shortens it.
  const double now_mps = PathVelocity(t_s).norm();
  const double tentative_s = StepPeriodS(now_mps);
  if (!PathFinalAt(t_s + tentative_s)) return false;
  const double mean_mps =
      (PathPosition(t_s + tentative_s) - PathPosition(t_s)).norm() / tentative_s;
  *period_s = StepPeriodS(std::max(now_mps, mean_mps));
  return true;
}

bool Gait::PathFinalAt(double t_s) const { return path_.ended() || t_s <= path_.valid_until_s(); }

Eigen::Vector2d Gait::PathPosition(double t_s) const {
  const double until = path_.valid_until_s();
  if (t_s <= until) return path_.PositionAt(t_s);
  return path_.PositionAt(until) + path_.VelocityAt(until) * (t_s - until);
}

Eigen::Vector2d Gait::PathVelocity(double t_s) const {
  return path_.VelocityAt(std::min(t_s, path_.valid_until_s()));
}

Eigen::Vector2d Gait::BlendedDirection(const Eigen::Vector2d& v_W,
                                       const Eigen::Vector2d& rest_W) const {
  // Adding the rest direction with a weight that reaches zero at
  // heading_min_speed_mps keeps the heading continuous through stops and starts.
  const double slack = std::max(0.0, config_.heading_min_speed_mps - v_W.norm());
  return v_W + slack * rest_W;
}

double Gait::BlendedHeading(const Eigen::Vector2d& v_W, double rest_yaw_rad) const {
  const Eigen::Vector2d d = BlendedDirection(v_W, Direction(rest_yaw_rad));
  return Wrap(std::atan2(d.y(), d.x()));
}

Gait::Placement Gait::Target(Side foot, double t_s, double rest_yaw_rad) const {
  const double yaw = BlendedHeading(PathVelocity(t_s), rest_yaw_rad);
  return {PathPosition(t_s) + Sign(foot) * half_width_m_ * LeftOf(yaw), yaw};
}

void Gait::Append(double t_s, const Eigen::Vector2d& p_W) {
  path_.Append(t_s, p_W);
  Plan();
}

void Gait::End() {
  path_.End();
  Plan();
}

double Gait::decided_until_s() const {
  if (walking_) return steps_.back().land_s;
  return poll_origin_s_ + static_cast<double>(poll_index_) * config_.standing_poll_s;
}

double Gait::begin_s() const { return initialized_ ? forgotten_before_s_ : path_.begin_s(); }

double Gait::valid_until_s() const {
  if (!initialized_) return -std::numeric_limits<double>::infinity();
  return std::min(decided_until_s(), path_.valid_until_s());
}

bool Gait::TryInitialize() {
  if (path_.num_samples() == 0) return false;
  const double t0 = path_.begin_s();
  if (!PathFinalAt(t0)) return false;
  const Eigen::Vector2d v0 = PathVelocity(t0);
  const double yaw0 = BlendedHeading(v0, initial_heading_rad_);
  const Side a = first_foot_;
  const Side b = Other(a);
  Step init{};
  init.foot = a;
  init.lift_off_s = t0;
  init.land_s = t0;
  init.phase_start_s = t0;
  init.phase_from = init.phase_at_land = a == Side::kLeft ? 0.0 : 0.5;
  if (v0.norm() >= config_.heading_min_speed_mps) {
    // Enter mid-stride, as if the person had walked at v0 before: foot a lands
    // now, foot b landed one step earlier half a step behind.
    const double period = StepPeriodS(v0.norm());
    const double lead = 2.0 * config_.pelvis_over_ankle_cycle * period;
    if (!PathFinalAt(t0 + lead)) return false;
    const Placement pa = Target(a, t0 + lead, yaw0);
    init.from_W = init.to_W = pa.p_W;
    init.from_yaw_rad = init.to_yaw_rad = pa.yaw_rad;
    init.other_W = PathPosition(t0) + v0 * (lead - period) + Sign(b) * half_width_m_ * LeftOf(yaw0);
    init.other_yaw_rad = yaw0;
    walking_ = true;
  } else {
    const Eigen::Vector2d p0 = PathPosition(t0);
    init.from_W = init.to_W = p0 + Sign(a) * half_width_m_ * LeftOf(yaw0);
    init.from_yaw_rad = init.to_yaw_rad = yaw0;
    init.other_W = p0 + Sign(b) * half_width_m_ * LeftOf(yaw0);
    init.other_yaw_rad = yaw0;
    walking_ = false;
    poll_origin_s_ = t0;
    poll_index_ = 0;
  }
  steps_.push_back(init);
  initialized_ = true;
  forgotten_before_s_ = t0;
  return true;
}

void Gait::PushStep(Side foot, double lift_off_s, double land_s, double phase_start_s,
                    const Placement& target) {
  const Step& last = steps_.back();
  const bool same_foot = foot == last.foot;
  Step s{};
  s.foot = foot;
  s.lift_off_s = lift_off_s;
  s.land_s = land_s;
  s.phase_start_s = phase_start_s;
  s.phase_from = last.phase_at_land;
  // Left landings at whole cycles, right ones at half cycles.
  s.phase_at_land = last.phase_at_land + (same_foot ? 1.0 : 0.5);
  s.from_W = same_foot ? last.to_W : last.other_W;
  s.from_yaw_rad = same_foot ? last.to_yaw_rad : last.other_yaw_rad;
  s.other_W = same_foot ? last.other_W : last.to_W;
  s.other_yaw_rad = same_foot ? last.other_yaw_rad : last.to_yaw_rad;
  s.to_W = target.p_W;
  s.to_yaw_rad = target.yaw_rad;
  steps_.push_back(s);
}

bool Gait::DecideWalking() {
  const Step& last = steps_.back();
  const double h = last.land_s;
  double period = 0.0;
  if (!StepPeriodFrom(h, &period)) return false;
  const double land = h + period;
  const double lift_off = land - 2.0 * (1.0 - config_.stance_fraction) * period;
  const double placed_at = land + 2.0 * config_.pelvis_over_ankle_cycle * period;
  if (!PathFinalAt(placed_at)) return false;
  const Side foot = Other(last.foot);
  const Placement target = Target(foot, placed_at, last.other_yaw_rad);
  if ((target.p_W - last.other_W).norm() < config_.min_step_m) {
    // The body has (nearly) stopped: stand, and look again after a poll interval.
    walking_ = false;
    poll_origin_s_ = lift_off;
    poll_index_ = 1;
    return true;
  }
  PushStep(foot, lift_off, land, h, target);
  return true;
}

bool Gait::DecideStanding() {
  const double d = decided_until_s();
  double period = 0.0;
  if (!StepPeriodFrom(d, &period)) return false;
  // A first step lands beside where the body will be at landing (no lead): it is
  // shorter than a walking step, and it starts no earlier than the body's motion
  // makes it needed, one swing ahead.
  const double land = d + 2.0 * (1.0 - config_.stance_fraction) * period;
  if (!PathFinalAt(land)) return false;
  const Step& last = steps_.back();
  // The foot that did not step last goes first, so that feet keep alternating.
  for (Side foot : {Other(last.foot), last.foot}) {
    const bool moved_last = foot == last.foot;
    const Eigen::Vector2d& at = moved_last ? last.to_W : last.other_W;
    const double yaw = moved_last ? last.to_yaw_rad : last.other_yaw_rad;
    const Placement target = Target(foot, land, yaw);
    if ((target.p_W - at).norm() >= config_.min_step_m) {
      PushStep(foot, d, land, d, target);
      walking_ = true;
      return true;
    }
  }
  ++poll_index_;
  return true;
}

void Gait::Plan() {
  if (!initialized_ && !TryInitialize()) return;
  // After End() the path is extrapolated, so stop once the last sample is covered.
  while (!(path_.ended() && decided_until_s() >= path_.last_sample_s())) {
    if (!(walking_ ? DecideWalking() : DecideStanding())) return;
  }
}

GaitPose Gait::PoseAt(double t_s) const {
  FOOTFALL_CHECK(initialized_ && t_s >= begin_s() && t_s <= valid_until_s());
  GaitPose pose;
  pose.t_s = t_s;
  pose.p_W = path_.PositionAt(t_s);
  pose.v_W = path_.VelocityAt(t_s);

  // The step under way or the last one done: the last to lift off before t_s (or
  // the initial placement).
  auto lifted = std::partition_point(steps_.begin(), steps_.end(),
                                     [t_s](const Step& step) { return step.lift_off_s < t_s; });
  const Step& s = lifted == steps_.begin() ? steps_.front() : *std::prev(lifted);
  FootState& moving = pose.feet[Index(s.foot)];
  FootState& other = pose.feet[Index(Other(s.foot))];
  other.p_W = {s.other_W.x(), s.other_W.y(), ankle_height_m_};
  other.heading_rad = s.other_yaw_rad;
  other.stance = true;
  if (t_s > s.lift_off_s && t_s < s.land_s) {
    const double tau = (t_s - s.lift_off_s) / (s.land_s - s.lift_off_s);
    const double m = MinimumJerk(tau);
    const Eigen::Vector2d xy = s.from_W + m * (s.to_W - s.from_W);
    moving.p_W = {xy.x(), xy.y(), ankle_height_m_ + config_.swing_lift_m * LiftProfile(tau)};
    moving.heading_rad = Wrap(s.from_yaw_rad + m * Wrap(s.to_yaw_rad - s.from_yaw_rad));
    moving.stance = false;
    moving.swing_progress = tau;
  } else {
    moving.p_W = {s.to_W.x(), s.to_W.y(), ankle_height_m_};
    moving.heading_rad = s.to_yaw_rad;
    moving.stance = true;
  }

  // Phase: the first landing at or after t_s ramps the phase up to its value.
  auto next = std::partition_point(steps_.begin(), steps_.end(),
                                   [t_s](const Step& step) { return step.land_s < t_s; });
  double phase = steps_.back().phase_at_land;
  if (next != steps_.end()) {
    phase = t_s > next->phase_start_s
                ? next->phase_from + (next->phase_at_land - next->phase_from) *
                                         (t_s - next->phase_start_s) /
                                         (next->land_s - next->phase_start_s)
                : next->phase_from;
  }
  pose.phase = phase - std::floor(phase);

  // The feet's mean direction as a unit vector, and the heading's, without the
  // angles in between: this runs for every person at every query.
  const Eigen::Vector2d feet_direction =
      UnitOrX(Direction(pose.feet[0].heading_rad) + Direction(pose.feet[1].heading_rad));
  const Eigen::Vector2d forward = UnitOrX(BlendedDirection(pose.v_W, feet_direction));
  pose.heading_rad = Wrap(std::atan2(forward.y(), forward.x()));

  // Arms swing against the legs: each shoulder follows half the difference of the
  // two legs' fore-aft angles (ankle against hip), scaled by arm_swing_ratio.
  // With a_i = ahead_i / L both angles lie in (-pi/2, pi/2), so their difference
  // is atan2(L (a_r - a_l), L^2 + a_l a_r), one arctangent for two.
  std::array<double, 2> ahead_m{};
  for (int i = 0; i < 2; ++i) ahead_m[i] = (pose.feet[i].p_W.head<2>() - pose.p_W).dot(forward);
  const double l = leg_vertical_m_;
  const double right_minus_left = std::atan2(
      l * (ahead_m[Index(Side::kRight)] - ahead_m[Index(Side::kLeft)]),
      l * l + ahead_m[0] * ahead_m[1]);
  pose.shoulder_flexion_rad[Index(Side::kLeft)] =
      config_.arm_swing_ratio * 0.5 * right_minus_left;
  pose.shoulder_flexion_rad[Index(Side::kRight)] =
      -pose.shoulder_flexion_rad[Index(Side::kLeft)];
  pose.elbow_flexion_rad = config_.elbow_flexion_deg * kPi / 180.0;
  return pose;
}

void Gait::ForgetBefore(double t_s) {
  if (!initialized_) return;
  FOOTFALL_CHECK(t_s <= valid_until_s());
  while (steps_.size() > 1 && steps_[1].lift_off_s < t_s) steps_.pop_front();
  path_.ForgetBefore(t_s);
  forgotten_before_s_ = std::max(forgotten_before_s_, t_s);
}

}  // namespace footfall
