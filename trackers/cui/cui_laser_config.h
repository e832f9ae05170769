#pragma once

#include "base/archive.h"

namespace footfall {

/// Parameters of the laser subsystem of Cui, Zha, Zhao and Shibasaki, "Tracking
/// multiple people using laser and vision", IROS 2005, Section III (the laser-only
/// baseline of the paper). Values the paper gives are marked "paper"; the others
/// it leaves open and are footfall's choices, each with its reason (docs/cui.md
/// has the full table). Lengths in metres, times in seconds, on the ground plane.
struct CuiLaserConfig {
  // --- Background model and subtraction (one model per scanner) ---------------
  /// How long each scanner's ranges are accumulated, per beam, before its
  /// background is fixed; scans in that period are learned from, not tracked.
  /// The background range of a beam is the median of its ranges over the
  /// period, "no return" counting as infinitely far (so a beam that saw nothing
  /// in most scans has no background and every return on it is moving).
  /// Chosen: 2 s = 60 LD-A scans, enough for the median to ignore people who
  /// cross a beam (a walker blocks one beam for well under a second).
  /// @pre > 0
  double background_learning_s{2.0};
  /// A return is moving when it lies at least this much in front of its beam's
  /// background range. Chosen: 0.2 m, about 7 sigma of the LD-A's 3 cm range
  /// error, and small enough that a foot 20 cm in front of a wall is seen.
  /// @pre > 0
  double background_margin_m{0.2};
  /// Moving returns farther than this from their scanner are ignored. Chosen:
  /// 30 m; beyond it the LD-A's 0.25 degree beams lie more than 13 cm apart and
  /// a foot gives at most one point. @pre > 0
  double max_range_m{30.0};
  /// Each moving point moves this far along its beam, away from its scanner,
  /// before clustering: a scanner sees the near side of a leg, and the mean of
  /// beams spread evenly across a leg of radius r lies pi r / 4 in front of its
  /// axis (4.7 cm for r = 6 cm). The paper takes the cluster centres as they
  /// are (0). @pre >= 0
  double leg_depth_offset_m{0.0};

  // --- Placing the scanners by their backgrounds ----------------------------------
  /// Paper: "Relative transformations between the local coordinate system of
  /// neighboring laser scanners are calculated by pair-wisely matching their
  /// background models". When set, the first scanner in the data keeps its
  /// pose and every other scanner's pose, from its scans' X_WS as a starting
  /// guess, is refined once its background is learned by matching that
  /// background against those of the scanners already placed
  /// (ScannerPlacement, scan_registration.h); its moving points then take the
  /// refined pose. Off by default: a simulation's poses are exact. Needs
  /// scanners that stand still.
  bool register_scanners{false};
  /// How far the given poses may be off: the matching starts from a grid of
  /// poses within this offset and yaw of each (SearchScanPose), as a pose
  /// measured on site by tape may be. Chosen: 0.5 m and 5 degrees.
  /// @pre >= 0
  double registration_search_offset_m{0.5};
  double registration_search_yaw_deg{5.0};  ///< @pre in [0, 45]
  /// The matching's first correspondence distance, halved down to
  /// registration_final_distance_m. Chosen: 1 m; where the scanners share
  /// only far walls (exhibition_hall) larger ones let a start slide onto the
  /// other scanner's look-alike corner. @pre > registration_final_distance_m
  double registration_max_distance_m{1.0};
  /// Chosen: 0.1 m, a few times the points' spacing on near walls and the
  /// backgrounds' range noise. @pre > 0
  double registration_final_distance_m{0.1};
  /// A registration is accepted only when at least this share of the scanner's
  /// background points on lines matches the others' (else an InputError names
  /// the scanner). Chosen: 0.05; exhibition_hall's two scanners share 10 % of
  /// what they see (each mostly sees its own side of the booth). @pre in (0, 1]
  double registration_min_overlap{0.05};
  // --- Integration of all scanners into frames -----------------------------------
  /// The server's iteration rate: frame k gathers the moving points of every
  /// scan that ended in ((k-1)/rate, k/rate]. Chosen: 30 Hz, the LD-A's rate
  /// (paper: "Frequency of LD-A is 30Hz"); set it to the scanners' rate for other
  /// devices (`footfall track-cui` does so from the data). @pre in (0, 1000]
  double frame_rate_hz{30.0};

  // --- Foot and step candidates -------------------------------------------------
  /// Paper: moving points are clustered within "a radius less than a normal
  /// foot (e.g. 15cm)"; the cluster centres are the foot candidates. @pre > 0
  double foot_radius_m{0.15};
  /// Clusters with fewer moving points are dropped as noise. Chosen: 2; one
  /// lone point is what range noise at a background edge gives, and a foot at
  /// 20 m still gives two LD-A points (8.7 cm apart). @pre >= 1
  int min_points_per_foot{2};
  /// Paper: two foot candidates closer than "a normal step size (e.g.50cm)"
  /// pair up into a step candidate. @pre > 0
  double max_step_m{0.5};

  // --- Seeds of new trajectories ------------------------------------------------
  /// Paper: a seed spans "a certain number (N>3) of previous frames". Chosen: 4,
  /// the smallest N the paper allows (0.13 s at 30 Hz). @pre >= 4
  int seed_frames{4};
  /// Paper's first condition: successive step candidates "overlap at the
  /// position of at least one-foot candidate". Chosen: two foot candidates
  /// overlap when they are closer than 0.1 m (a stance foot stands still; this
  /// is 3 sigma of the difference of two noisy cluster centres). @pre > 0
  double seed_overlap_m{0.1};
  /// Paper's second condition: the motion vector of the non-overlapping feet
  /// "changes smoothly along the frame sequence". Chosen: the swing foot's
  /// displacement may change by at most this speed times the frame period
  /// between successive frames (a swing foot accelerates at up to 20 m/s^2,
  /// and 4 m/s covers that plus the centre noise at 30 Hz). @pre > 0
  double seed_max_motion_change_mps{4.0};
  /// A seed's feet midpoint must move on average at least this fast, and at
  /// most seed_max_speed_mps (chosen: 0.2 m/s keeps leftovers of the background
  /// out, 3 m/s is a fast walk). @pre >= 0
  double seed_min_speed_mps{0.2};
  double seed_max_speed_mps{3.0};  ///< @pre > seed_min_speed_mps

  // --- Trajectory extension: Kalman filter and walking model -------------------------
  /// Body state (midpoint of the feet, its velocity), constant velocity with
  /// white acceleration noise of this 1-sigma (chosen: 2 m/s^2; the feet
  /// midpoint surges and stalls with every step). @pre > 0
  double kf_accel_sigma_mps2{2.0};
  /// 1-sigma of a two-feet midpoint measurement (chosen: 5 cm, cluster centre
  /// noise plus where on the ankle the beams land). @pre > 0
  double kf_two_feet_sigma_m{0.05};
  /// 1-sigma of a midpoint built from one seen foot and the other foot's
  /// walking-model prediction (chosen: 15 cm, a quarter step). @pre > 0
  double kf_one_foot_sigma_m{0.15};
  /// 1-sigma of a new trajectory's velocity (chosen: 0.5 m/s; a seed's velocity
  /// is the slope of only N frames of midpoints). @pre > 0
  double kf_initial_velocity_sigma_mps{0.5};
  /// Gate: a foot candidate may extend a trajectory only when it lies within
  /// this distance of one of the trajectory's predicted feet (chosen: 0.3 m, a
  /// swing foot's travel in 0.1 s plus noise). @pre > 0
  double foot_gate_m{0.3};
  /// A trajectory without any associated foot for longer than this ends
  /// (chosen: 0.5 s, about one step: longer coasting on a constant-velocity
  /// guess swaps identities more often than it bridges occlusions; the paper's
  /// laser-only module simply breaks, 964 trajectories for 167 people). @pre > 0
  double max_coast_s{0.5};

  void Serialize(Archive& a);

  double frame_period_s() const { return 1.0 / frame_rate_hz; }
};

}  // namespace footfall
