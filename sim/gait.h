#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "base/archive.h"
#include "sim/body_shape.h"
#include "sim/sliding_vector.h"
#include "sim/trajectory.h"

namespace footfall {

enum class Side : std::uint8_t { kLeft = 0, kRight = 1 };

/// The walking model's parameters: the `gait:` key of a scenario. Each value the
/// literature leaves open is a parameter; the defaults and their sources:
///
/// - Step length and cadence follow speed through the walk ratio W = step length /
///   cadence, which stays nearly constant over a wide range of speeds for a given
///   person (Sekiya & Nagasaki 1998, "Reproducibility of the walking patterns of
///   normal young adults: test-retest reliability of the walk ratio", Gait &
///   Posture 7:225-227: about 0.0065 m per step/min in young adults; Bogen et al.
///   2018, Gait & Posture 61:479-482, found 0.0060 in adults of 70-81). From
///   v = L c / 60 it follows that
///       cadence c = sqrt(60 v / W) steps/min,   step length L = sqrt(60 v W) m,
///   e.g. 110 steps/min and 0.71 m at 1.3 m/s. W scales with body height (taller
///   people take longer steps at the same speed).
/// - Below about 1 m/s real walk ratios grow (Murakami & Otaka 2017, J. Phys. Ther.
///   Sci. 29:722); footfall keeps W constant down to `min_cadence_steps_per_min`
///   and then lets the step shorten at that cadence, so that every swing finishes
///   in bounded time.
/// - Stance takes 60% of the gait cycle and swing 40%, with two double-support
///   periods of 10% (Perry & Burnfield, "Gait Analysis", 2nd ed. 2010, ch. 2).
/// - The body passes over the planted ankle during mid-stance, which Perry places at
///   10-30% of the cycle (ending with the body over the forefoot); footfall puts a
///   foot where the body centre will be `pelvis_over_ankle_cycle` = 20% of a
///   cycle after that foot lands.
/// - Step width (lateral distance between the ankles) is 0.12 leg lengths, the
///   metabolic optimum that Donelan, Kram & Kuo (2001, Proc. R. Soc. B
///   268:1985-1992) found close to the preferred width; it is widened where needed
///   so that two legs of the body's leg radius pass with `min_leg_gap_m` between
///   them.
/// - Arm swing: each arm swings against the leg of its side; Perry gives a total
///   arc of about 30 degrees for the arm against about 40 for the thigh, hence the
///   ratio 0.75.
struct GaitConfig {
  /// Walk ratio W of a person `walk_ratio_height_m` tall, metres per (step/min).
  double walk_ratio_m_per_spm{0.0065};
  double walk_ratio_height_m{1.70};
  /// Lowest cadence; sets the longest step period 60 / this and so the lookahead.
  double min_cadence_steps_per_min{60.0};
  /// Fraction of the gait cycle a foot is on the ground. @pre in (0.5, 0.8].
  double stance_fraction{0.60};
  /// A foot lands where the body centre will be this fraction of a gait cycle later.
  double pelvis_over_ankle_cycle{0.20};
  /// Step width in leg lengths (hip joint height).
  double step_width_leg_lengths{0.12};
  /// Least gap between the lower legs as they pass each other (chosen).
  double min_leg_gap_m{0.01};
  /// Peak rise of the ankle at mid-swing (chosen: the foot is modelled flat, so this
  /// is more than the 1.3 cm minimum toe clearance Winter measured, "Foot
  /// trajectory in human gait", Phys. Ther. 72:45-53, 1992).
  double swing_lift_m{0.04};
  /// A foot whose target is closer than this does not step (chosen); a person
  /// who stops therefore ends with both feet planted.
  double min_step_m{0.08};
  /// Below this speed the velocity no longer sets the heading alone (it blends into
  /// the direction of the feet), and a person starts standing (chosen).
  double heading_min_speed_mps{0.1};
  /// How often a standing person checks whether to step off (chosen; a reaction
  /// time scale).
  double standing_poll_s{0.1};
  /// Arm swing arc over leg swing arc (Perry: about 30 / 40 degrees).
  double arm_swing_ratio{0.75};
  /// Constant elbow flexion while walking (chosen).
  double elbow_flexion_deg{20.0};

  void Serialize(Archive& a) {
    a.Visit("walk_ratio_m_per_spm", &walk_ratio_m_per_spm, Between(0.003, 0.012));
    a.Visit("walk_ratio_height_m", &walk_ratio_height_m, Between(1.0, 2.5));
    a.Visit("min_cadence_steps_per_min", &min_cadence_steps_per_min, Between(30.0, 120.0));
    a.Visit("stance_fraction", &stance_fraction,
            Range{.min = 0.5, .max = 0.8, .min_exclusive = true});
    a.Visit("pelvis_over_ankle_cycle", &pelvis_over_ankle_cycle, Between(0.0, 0.3));
    a.Visit("step_width_leg_lengths", &step_width_leg_lengths, Between(0.0, 0.45));
    a.Visit("min_leg_gap_m", &min_leg_gap_m, Between(0.0, 0.1));
    a.Visit("swing_lift_m", &swing_lift_m, Between(0.0, 0.2));
    a.Visit("min_step_m", &min_step_m, Between(0.01, 0.3));
    a.Visit("heading_min_speed_mps", &heading_min_speed_mps, Between(0.01, 0.5));
    a.Visit("standing_poll_s", &standing_poll_s, Between(0.02, 0.5));
    a.Visit("arm_swing_ratio", &arm_swing_ratio, Between(0.0, 1.5));
    a.Visit("elbow_flexion_deg", &elbow_flexion_deg, Between(0.0, 120.0));
  }
};

/// One foot at one instant.
struct FootState {
  /// Ankle joint, world frame; z is the body's ankle height in stance.
  Eigen::Vector3d p_W{0.0, 0.0, 0.0};
  /// Direction the foot points, radians counter-clockwise from +x.
  double heading_rad{0.0};
  /// On the ground and not moving (its velocity is exactly zero).
  bool stance{true};
  /// Fraction of the swing done, in (0, 1) while swinging (time since lift-off
  /// over swing duration); 0 in stance.
  double swing_progress{0.0};
};

/// The walking state of one person at one instant.
struct GaitPose {
  double t_s{0.0};
  Eigen::Vector2d p_W{0.0, 0.0};  ///< Body centre on the ground (the trajectory).
  Eigen::Vector2d v_W{0.0, 0.0};  ///< Its velocity.
  /// Facing direction, radians counter-clockwise from +x, in (-pi, pi]: the
  /// direction of v_W when faster than heading_min_speed_mps, blending into the
  /// mean direction of the feet below it (so it is kept while standing).
  double heading_rad{0.0};
  std::array<FootState, 2> feet;  ///< Indexed by Side.
  /// Gait cycle phase in [0, 1): 0 at a left heel strike, 0.5 at a right one,
  /// advancing uniformly between landings; held while standing.
  double phase{0.0};
  /// Arm angles for the mesh: shoulder flexion (forward positive) per Side, and
  /// the elbow flexion of both arms.
  std::array<double, 2> shoulder_flexion_rad{0.0, 0.0};
  double elbow_flexion_rad{0.0};
};

/// The walking gait of one person, driven by the person's trajectory, which it
/// owns: append each SUMO sample here, then ask for the pose at any time.
///
/// Model. The body centre follows the trajectory. The feet take discrete steps:
/// a step lifts one foot, swings it along a minimum-jerk horizontal profile
/// (Flash & Hogan 1985: zero velocity and acceleration at lift-off and landing)
/// with a smooth lift of `swing_lift_m` at mid-swing, and plants it where the body
/// centre will be a little later (see GaitConfig), half a step width to its side.
/// A planted foot does not move at all. Feet alternate; each step lifts off after
/// the previous landing, so there is always double support and never a flight
/// phase. The step period follows the speed through the walk ratio: the larger of
/// the speed at the step's start and the mean speed over the step that speed
/// would give, so that a person speeding up mid-step does not take a giant step. A foot whose next
/// target is within `min_step_m` stays: a person who stops finishes the step under way, brings the
/// other foot alongside if it is behind, and then stands with both feet still. A standing person
/// checks every `standing_poll_s` whether a foot's target (beside where the body will be when that
/// foot would land, one swing later) has moved away, and steps off then: so the first step starts a
/// little before the body moves, as in real gait initiation, and is shorter than the ones that
/// follow.
///
/// Query range and lookahead. Every decision (whether and where the next foot
/// lands) uses only the final part of the trajectory, and the pose at t uses
/// only decisions taken before t, so the pose at any t <= valid_until_s() never
/// changes when later samples arrive and does not depend on the query pattern.
/// Placing a foot needs the body's path up to lookahead_s() beyond the time up to
/// which the pose is final:
///
///     trajectory().valid_until_s() >= t + lookahead_s()  implies  valid_until_s() >= t.
///
/// lookahead_s() = (60 / min_cadence_steps_per_min) * (1 + 2 * pelvis_over_ankle_cycle),
/// the longest step period plus the placement lead (1.4 s with the defaults). The
/// trajectory itself lags its newest sample by one sample, so a World must have
/// SUMO samples up to t + lookahead_s() + one SUMO step before asking for the pose
/// at t. After End() the pose is final up to the last sample: the last steps are
/// planned as if the person kept their final velocity.
///
///   Gait gait(GaitConfig{}, body, /*initial_heading_rad=*/0.0);
///   for (int k = 0; k <= 40; ++k) gait.Append(0.1 * k, {1.3 * 0.1 * k, 0.0});
///   GaitPose pose = gait.PoseAt(2.0);  // valid_until_s() >= 3.9 - 1.4
///
/// Memory: ForgetBefore drops steps and samples no later query needs.
/// Deterministic: the same samples give the same poses bit for bit. Not
/// thread-safe for writing; PoseAt may run concurrently.
class Gait {
 public:
  /// @param initial_heading_rad the person's facing direction at the first sample
  ///   (SUMO's angle), used while the first sample's speed is below
  ///   heading_min_speed_mps.
  /// @param first_foot the foot that lands at the first sample when the person
  ///   enters walking (the other one is half a step behind).
  /// @pre `config` was read through its Serialize (or is the default).
  Gait(const GaitConfig& config, const BodyShape& body, double initial_heading_rad,
       Side first_foot = Side::kLeft);

  /// Appends a trajectory sample (see Trajectory::Append) and plans every step
  /// that has become final.
  void Append(double t_s, const Eigen::Vector2d& p_W);
  /// The person left the simulation (see Trajectory::End).
  void End();

  /// Earliest time PoseAt accepts: the first sample, or the last ForgetBefore.
  /// @pre at least one sample.
  double begin_s() const;
  /// Latest time PoseAt accepts; its answers up to here are final. Minus infinity
  /// before the first steps are planned.
  double valid_until_s() const;
  /// Trajectory beyond a query time that the planner needs (see the class comment).
  double lookahead_s() const { return lookahead_s_; }

  /// @pre begin_s() <= t_s <= valid_until_s().
  GaitPose PoseAt(double t_s) const;

  /// Drops what no query at t >= t_s needs. @pre t_s <= valid_until_s().
  void ForgetBefore(double t_s);

  const Trajectory& trajectory() const { return path_; }

  /// The model's relations for this body, for tests and reports.
  double walk_ratio_m_per_spm() const { return walk_ratio_; }
  double CadenceStepsPerMin(double speed_mps) const;
  /// Distance the body travels per step at constant `speed_mps`.
  double StepLengthM(double speed_mps) const;
  /// Lateral distance of each ankle from the body centre's path.
  double half_step_width_m() const { return half_width_m_; }

 private:
  // One foot movement, or (the first record) the initial placement of both feet.
  struct Step {
    Side foot;          // the foot that moves
    double lift_off_s;  // swing is the open interval (lift_off_s, land_s)
    double land_s;
    double phase_start_s;  // the phase ramps from phase_from to phase_at_land
    double phase_from;     //   over (phase_start_s, land_s]; unwrapped cycles
    double phase_at_land;
    Eigen::Vector2d from_W;  // moving foot, before and after
    Eigen::Vector2d to_W;
    double from_yaw_rad;
    double to_yaw_rad;
    Eigen::Vector2d other_W;  // the other foot, planted throughout
    double other_yaw_rad;
  };
  struct Placement {
    Eigen::Vector2d p_W;
    double yaw_rad;
  };

  double StepPeriodS(double speed_mps) const;
  // The period of a step starting at t_s: from the larger of the speed then and
  // the mean speed over the step the speed then would give. False when that
  // needs trajectory that is not final yet.
  bool StepPeriodFrom(double t_s, double* period_s) const;
  // Trajectory for planning: the path where final, the final velocity continued
  // after End().
  bool PathFinalAt(double t_s) const;
  Eigen::Vector2d PathPosition(double t_s) const;
  Eigen::Vector2d PathVelocity(double t_s) const;
  // Heading direction from velocity v, blending into `rest_yaw_rad` when slow.
  double BlendedHeading(const Eigen::Vector2d& v_W, double rest_yaw_rad) const;
  // The direction whose angle BlendedHeading gives, not normalised; `rest_W` is
  // the unit vector of the rest yaw.
  Eigen::Vector2d BlendedDirection(const Eigen::Vector2d& v_W, const Eigen::Vector2d& rest_W) const;
  Placement Target(Side foot, double t_s, double rest_yaw_rad) const;
  bool TryInitialize();
  void Plan();
  // One planner decision; false when it needs trajectory that is not final yet.
  bool DecideWalking();
  bool DecideStanding();
  void PushStep(Side foot, double lift_off_s, double land_s, double phase_start_s,
                const Placement& target);
  double decided_until_s() const;

  GaitConfig config_;
  double walk_ratio_;  // W for this body
  double half_width_m_;
  double ankle_height_m_;
  double leg_vertical_m_;  // hip joint above ankle, standing
  double lookahead_s_;
  double initial_heading_rad_;
  Side first_foot_;

  Trajectory path_;
  SlidingVector<Step> steps_;
  bool initialized_{false};
  bool walking_{false};
  // Standing: polls are at poll_origin_s_ + k * standing_poll_s.
  double poll_origin_s_{0.0};
  std::int64_t poll_index_{0};
  double forgotten_before_s_;
};

}  // namespace footfall
