#pragma once

#include "base/archive.h"

namespace footfall {

/// Parameters of the vision subsystem (Sec. IV) and the Bayesian fusion
/// (Sec. V) of Cui, Zha, Zhao and Shibasaki, "Tracking multiple people using
/// laser and vision", IROS 2005. The laser subsystem keeps its own
/// CuiLaserConfig; in a scenario both sets of keys sit side by side under
/// `tracker:` (docs/cui.md). Values the paper gives are marked "paper"; the
/// others it leaves open and are footfall's choices, each with its reason.
struct CuiFusionConfig {
  // --- Body region (Sec. IV.A) ----------------------------------------------------
  /// Paper: "a human is with average height (e.g. 170cm) and width (e.g. 50cm),
  /// and always stands vertically upward on the ground"; the body ellipse
  /// follows from the feet position (sensors/stream/body_ellipse.h). @pre > 0
  double body_height_m{1.70};
  double body_width_m{0.50};  ///< @pre > 0
  /// A body ellipse is used (for an appearance model or a mean-shift step)
  /// only when at least this fraction of its bounding box lies inside the
  /// image. Chosen: 0.8; a body cut by the image border gives a histogram of
  /// what is left of it, and mean-shift then slides inwards. @pre in (0, 1]
  double min_ellipse_in_image{0.8};
  /// ... and when its height is at least this many pixels. Chosen: 40 px (12
  /// px wide). Smaller bodies are a handful of pixels, mostly floor: on
  /// exhibition_hall a 24 px region gave a one-bin model of the floor, which
  /// then matched the empty floor with P_M = 1 and ran off as a ghost; 40 px
  /// raised the fusion's MOTA there from 0.57 to 0.63 (docs/cui.md). @pre >= 2
  double min_ellipse_height_px{40.0};

  // --- Appearance and matching (Sec. IV.B) -------------------------------------------
  /// Bits per RGB channel of the colour histogram. Paper: "4-bit quantization
  /// of the RGB values. This gives us N = 2^(4x3) = 4096 bins". Fewer bits
  /// are footfall's option for small, compressed body regions (docs/cui.md,
  /// exhibition_hall): a few hundred pixels spread over 4096 bins give a
  /// sparse histogram whose Bhattacharyya distance to the same person a frame
  /// later is large. @pre in [1, 4]
  int colour_bits{4};
  /// Paper: P_M = exp(-lambda D^2) with D the Bhattacharyya distance, "we
  /// assign it with 10". @pre > 0
  double matching_lambda{10.0};
  /// Paper: a matching result is accepted when P_M exceeds a threshold; its
  /// Situation II quotes "threshold 0.7": a visual result this confident may
  /// overrule the laser (laser_conflict_confidence). @pre in (0, 1)
  double match_min_score{0.7};
  /// The P_M at which a laser trajectory re-links to an object whose
  /// trajectory broke (the paper's matching of a new trajectory with "objects
  /// whose trajectories have broken", whose threshold it does not give).
  /// Chosen: 0.4, measured on exhibition_hall's rendered frames (docs/cui.md):
  /// a person's own model scores a median 0.59 where they stand (75 % of
  /// frames at 0.4 or more, 28 % at 0.7), the best of the other persons'
  /// models there a median 0.10 (6 % at 0.4 or more; of those within 2 m,
  /// 8 %). @pre in (0, 1)
  double relink_min_score{0.4};
  /// Mean-shift iterations (Comaniciu et al. 2003) stop after this many or
  /// when the ellipse centre moves less than mean_shift_epsilon_px. Chosen: 20
  /// and 0.5 px, Comaniciu's own figures (they report 4-5 iterations on
  /// average). @pre >= 1
  int mean_shift_max_iterations{20};
  double mean_shift_epsilon_px{0.5};  ///< @pre > 0
  /// A mean-shift tracking result is a visual observation only when it lies
  /// within this distance (on the ground) of the object's predicted position;
  /// farther, it is no observation this step. The paper: mean-shift "searches
  /// the optimal solution in the local neighbourhood of the candidate
  /// position"; the size of that neighbourhood is footfall's choice, measured on
  /// exhibition_hall (docs/cui.md): mean-shift from the prediction otherwise
  /// ends on a neighbour or the floor 1-2 m away (10% of the results) and pulls
  /// the fused position off the person. @pre > 0
  double vision_max_offset_m{0.5};
  /// Feet for an object that vision holds without a laser trajectory
  /// (footfall's, not the paper's, whose fusion reads only the laser's
  /// trajectories; 0: the paper's). The laser subsystem loses a person it
  /// still sees in part (one foot, a few returns: too little to extend or seed
  /// a trajectory), and vision alone then places the person well across the
  /// line of sight but poorly along it (on exhibition_hall, 118 of the 127
  /// frames in which the fused track strayed 0.6 m or more from a person were
  /// off along the camera's line of sight, docs/cui.md). So an object with a
  /// mean-shift result and no laser trajectory takes the mean of the one or
  /// two foot candidates nearest its prediction, within this distance, that no
  /// laser trajectory took, as its laser observation. Chosen: 0.5 m, a
  /// step's reach from the body centre (max_step_m). Measured on
  /// exhibition_hall, 600 s, with vision_noise_from_image: fragmentations 185
  /// -> 181, MOTA 42.0 -> 43.1 % (in the camera's view 59 -> 53, 81.0 ->
  /// 85.2 %). @pre >= 0
  double free_foot_gate_m{0.5};

  // --- Fusion (Sec. V) ---------------------------------------------------------------
  /// Paper: the noise intensity of a source of confidence P is delta = -ln P
  /// (times a constant that cancels); the prediction and the laser result get
  /// the constant confidence 0.8, the vision result P_V = P_M. @pre in (0, 1)
  double prediction_confidence{0.8};
  double laser_confidence{0.8};  ///< @pre in (0, 1)
  /// The shape of the vision result's noise on the ground. The paper's is
  /// delta_V I, the same in every direction (false). But a camera measures the
  /// bearing of a body well and its distance poorly: at 14 m from the hall's
  /// camera (3.5 m up, f = 348 px) one pixel of the body region's centre is
  /// 4 cm across the line of sight and 16 cm along it. True (chosen): delta_V
  /// J J^T / l, J the ground point's derivative by the region centre's pixel
  /// (GroundPerPixel), l the smallest eigenvalue of J J^T, so that the noise
  /// is the paper's across the line of sight and grows along it as the image
  /// loses depth. Measured on exhibition_hall, 600 s (docs/cui.md): with the
  /// paper's, 118 of the 127 frames in which the fused track strayed 0.6 m or
  /// more from a person in the camera's view were off along the line of
  /// sight; with this, the fusion's fragmentations fell from 204 to 185. The
  /// vision-only variant (cui_vision) keeps the paper's noise whatever this says.
  bool vision_noise_from_image{true};
  /// Paper: after fusion, the laser result's confidence is
  /// P_L = exp(-|X_L - X*|^2 / (2 sigma^2)); sigma is not given. Chosen: 0.3 m,
  /// the spread between a laser feet midpoint and a vision body centre of one
  /// person (the laser sees the feet, one step apart; mean-shift the torso).
  /// @pre > 0
  double laser_confidence_sigma_m{0.3};
  /// Paper: the result is accepted when P* = P_L + P_V - P_L P_V exceeds 0.7;
  /// otherwise the object turns inactive. @pre in (0, 1)
  double accept_confidence{0.7};
  /// Paper: an object inactive for longer than 1.5 s is dead. @pre > 0
  double inactive_timeout_s{1.5};
  /// Correcting laser errors (paper, Situation II: when laser and vision
  /// conflict and vision is confident, "we will trust visual tracking result
  /// more"): when after fusion P_L falls below this while P_V >= match_min_score,
  /// the laser trajectory is unlinked from the object, whose state is then
  /// corrected by vision alone, and the laser trajectory is matched again like
  /// a new one. Chosen: 0.5, i.e. the laser result lies more than 1.18 sigma
  /// (35 cm) from the fused position. @pre in (0, 1)
  double laser_conflict_confidence{0.5};
  /// ... and only when another live laser trajectory lies within this
  /// distance of the object's (the paper's Situation II: the laser errs where
  /// "two trajectories are too close", feet of two people that the laser
  /// cannot tell apart). 0: no neighbour needed. Chosen: 0.5 m, a step
  /// (max_step_m); measured on exhibition_hall, a confident mean-shift result
  /// far from a lone laser trajectory is mostly mean-shift on someone else
  /// (docs/cui.md). @pre >= 0
  double laser_conflict_neighbour_m{0.5};
  /// A new (or unlinked) laser trajectory is matched only against objects
  /// without a laser trajectory whose current estimate lies within this
  /// distance of it (the paper matches by appearance alone; without a bound
  /// two people in alike clothes at opposite ends of the hall would be
  /// joined). Chosen: 1.5 m, an inactive object's constant-velocity drift over
  /// its 1.5 s of life at a stroll. @pre > 0
  double relink_gate_m{1.5};
  /// A mean-shift match is accepted only when it converges within this
  /// distance (on the ground) of the laser trajectory it is matched for.
  /// Chosen: 0.5 m; farther, mean-shift has slid onto someone else. @pre > 0
  double relink_max_offset_m{0.5};
  /// Re-linking beyond death (footfall's, not the paper's: there a dead object
  /// is gone). An object that dies with an appearance model stays matchable
  /// for this long after its last accepted sample; a laser trajectory within
  /// relink_gate_m + relink_speed_mps x (time since that sample) of it that
  /// matches its model joins it, and its track goes on under its id. 0: the
  /// paper's. Chosen: 8 s, measured on exhibition_hall (docs/cui.md): of the
  /// laser's 40 ID switches in the first 200 s, 33 are a new trajectory a
  /// median 1.7 s after the person's last one ended (18 of them 1.5 s or more,
  /// when the object has died; over 600 s the median is 3.3 s). There, 4 s
  /// re-links no more fragments than 0 s, 8 s three more (2 fewer switches,
  /// 3 fewer fragmentations); 15 s the same as 8 s. @pre >= 0
  double relink_memory_s{8.0};
  /// ... the speed at which the gate of a dead object grows. Chosen: 1.0 m/s,
  /// the hall's mean walking speed. @pre >= 0
  double relink_speed_mps{1.0};

  void Serialize(Archive& a);
};

}  // namespace footfall
