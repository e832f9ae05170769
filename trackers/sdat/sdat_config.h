#pragma once

#include <string>

#include "base/archive.h"

namespace footfall {

/// Nearest-point moving-point detection (Xiao et al. 2016, Sec. 3.1, Eq. 1): a
/// return at time t is static when the scene, scanned again a little later or
/// earlier, still has surface within `neighbour_radius_m` of it. Only sweeps in
/// the temporal window
///
///     sz / sp < |T - t| < sz / sp + dt                                  (Eq. 1)
///
/// are compared: a walking pedestrian (size sz, speed sp) has left its own
/// volume after sz / sp, and the space is still assumed empty until dt later.
struct NearestPointConfig {
  /// sz: planimetric diameter of a pedestrian (paper: 0.5 m). @pre > 0
  double pedestrian_size_m{0.5};
  /// sp (paper: 1.5 m/s, "average speed"; chosen 0.75 m/s). sz / sp is how
  /// long a pedestrian takes to leave their own volume, so sp is in effect the
  /// slowest walker whose returns are moving: one walking at v has moved
  /// v sz / sp when the window opens, and within neighbour_radius_m (0.2 m) of
  /// their own surface their returns are static, so below about 0.4 sp (0.6
  /// m/s at the paper's value). People slowed by a crowd walk 0.5-0.9 m/s:
  /// with 1.5 m/s Nearest-point lost them for seconds (polyterrasse, 3 of 12
  /// identity switches a minute); with 0.75 m/s the window is 0.67-1.17 s and
  /// the detector 0.35 s later. docs/sdat.md has the measurements. @pre > 0
  double pedestrian_speed_mps{0.75};
  /// dt of Eq. 1: minimal time gap between two objects occupying the same space
  /// (paper: "e.g. 0.5 s"). @pre > 0
  double min_gap_s{0.5};
  /// Radius of the neighbour search, 3D (chosen: the paper says "a proper
  /// distance threshold"; 0.2 m covers range noise and the azimuth spacing of
  /// consecutive sweeps out to about 30 m, and is well below the 0.5 m a
  /// pedestrian moves in sz / sp). @pre > 0
  double neighbour_radius_m{0.2};
  /// A return with at least this many neighbours in the window is static
  /// (chosen: 2, so that one stray return, e.g. another person passing the same
  /// spot, does not make a moving point static). @pre >= 1
  int static_min_neighbours{2};
  /// Of those, how many each half of the window, before and after the return,
  /// must hold at least (our addition; 0: the paper's two halves together).
  /// Static surface is there both earlier and later; a walker who follows
  /// another along the same path about sz / sp behind (a queue, a pair
  /// catching up with another pair) finds the leader's returns where they
  /// stand, but only in the half before, and with the halves together the
  /// follower's returns were static and the follower lost for seconds. A half
  /// asks no more than the sweeps in it that could have seen the return (its
  /// laser met its depth there, or nothing, rather than something in front:
  /// a person passing between the scanner and a wall leaves the wall no
  /// neighbour), and none where the capture has not seen it whole (its first
  /// and last sz / sp + dt). @pre 0 <= value <= static_min_neighbours
  int static_min_each_side{1};

  double window_begin_s() const { return pedestrian_size_m / pedestrian_speed_mps; }
  double window_end_s() const { return window_begin_s() + min_gap_s; }
  void Serialize(Archive& a);
};

/// Max-Distance moving-point detection (Sec. 3.1): per laser and azimuth bin the
/// furthest range seen is the static scene (the map D_max); a return clearly in
/// front of it is on a moving object.
struct MaxDistanceConfig {
  /// Width of an azimuth bin of D_max (chosen: 0.25 degrees, about the
  /// paper's 0.23-degree horizontal resolution, so that a bin holds about one
  /// firing per sweep). @pre in (0, 10]
  double azimuth_bin_deg{0.25};
  /// A return is moving when its range is below D_max minus this margin
  /// (chosen: covers 2 cm range noise and the range change of an oblique
  /// surface across one bin). @pre >= 0
  double range_margin_m{0.3};
  /// D_max is the maximum over every sweep seen so far plus this much
  /// look-ahead (the paper takes it "over a certain period"; a streaming
  /// tracker cannot wait for the end, so a sweep is labelled once the map has
  /// seen this much of its future). @pre >= 0
  double lookahead_s{2.0};

  void Serialize(Archive& a);
};

/// Every parameter of SDAT (Xiao, Vallet, Schindler and Paparoditis,
/// "Simultaneous detection and tracking of pedestrian from panoramic laser
/// scanning data", ISPRS Annals 2016; seeds/xiao2016_sdat_panoramic_laser).
/// docs/sdat.md gives each one's source: the paper's value or our choice and
/// why. Energies are in units of E_m (one outlier point), as in Eq. 6.
struct SdatConfig {
  /// Which Sec. 3.1 detector feeds the tracker: "nearest_point" (the paper's
  /// evaluation, Sec. 4.2) or "max_distance".
  std::string detector{"nearest_point"};
  NearestPointConfig nearest_point;
  MaxDistanceConfig max_distance;
  /// Returns further than this from the sensor are dropped before detection
  /// (Sec. 5: far points are sparse and "can be discarded"; "better within
  /// 20 m"; chosen 30 m). @pre > 0
  double max_range_m{30.0};

  /// dt: length of a control window [t_c, t_c+1] (paper: "e.g. 0.5 s"). @pre in [0.1, 5]
  double window_s{0.5};
  /// r_in of Eq. 5: a point this close to the trajectory costs nothing
  /// (chosen 0.1 m: range noise and the depth of the near-side arc the scanner
  /// sees around its centroid; points further out, towards the body's edges,
  /// pay a little, which is what centres the line on one person). @pre > 0
  double r_in_m{0.1};
  /// r_out of Eq. 5: beyond it a point is an outlier (chosen 0.35 m: half the
  /// 0.7 m between the centres of two people walking side by side, so that a
  /// point is an inlier of at most the nearer of them. With r_out well above
  /// half the spacing, a line between the two explains both bodies' points,
  /// more than a line through either, and RANSAC takes a pair for one person
  /// or zigzags between them: measured on polyterrasse, r_out 0.5 m gave 117
  /// identity switches a minute, 0.35 m 14. It still holds a torso's half
  /// breadth, up to 0.22 m, and arms in swing). @pre > r_in_m
  double r_out_m{0.35};
  /// E_m of Eq. 5: energy of an outlier point; 1 fixes the unit of the others. @pre > 0
  double max_point_energy{1.0};
  /// lambda_track of Eq. 4 (1/s, per E_m): the minimum inlier rate to track an
  /// object (chosen 60/s, i.e. 30 inliers in a 0.5 s window: far below the
  /// hundreds of returns per second of a person within 20 m of an HDL-64E or
  /// HDL-32E, above the sparse false detections on fences and foliage). It is
  /// also the cost per second of a gap that a semi-global link bridges. @pre >= 0
  double lambda_track_per_s{60.0};
  /// lambda_traj of Eq. 4: cost of one more trajectory (chosen 150). It is what
  /// a link saves, so it sets how long a gap is worth bridging (150 / 60 = 2.5
  /// s less the smoothness cost) and how many inliers a trajectory needs to be
  /// kept at all ("discard trajectories associated with few points"). @pre >= 0
  double lambda_traj{150.0};
  /// lambda_rigid of Eq. 4 (per metre of ||P_c-1 P_c - P_c P_c+1||): cost of
  /// a change of velocity between windows (chosen 150/m: a 1 m kink, as when
  /// two crossing people swap, cancels lambda_traj; a walker's 5-10 cm cost
  /// 8-15). @pre >= 0
  double lambda_rigid_per_m{150.0};
  /// A tracklet faster than this has infinite energy: the pedestrian motion
  /// model (our addition; the paper only bounds the link distance). It is what
  /// keeps a car from being explained as one pedestrian-sized disc moving with
  /// it. @pre > 0
  double max_speed_mps{3.0};
  /// Random seed pairs tried per RANSAC extraction (chosen 200). @pre >= 1
  int ransac_samples{200};
  /// Most tracklets extracted per window (chosen 100, far above the people
  /// within 30 m of one scanner in the paper's scenes). A bound on the work of
  /// a window flooded with false detections (Max-Distance on a capture whose
  /// map is not yet complete): each extraction scores ransac_samples segments
  /// against the points near them. @pre >= 1
  int ransac_max_tracklets{100};
  /// Least-squares refits of the best tracklet on its inliers (d <= r_out_m) before it
  /// is accepted, kept unless they raise the energy by more than 5% (our
  /// addition: seed points lie on the body's surface, and Eq. 5 is flat within
  /// r_in, so the refit is what moves the line to the centre of the body's
  /// points). @pre >= 0
  int refine_iterations{3};
  /// After the greedy extraction, pairs of a window's tracklets that come
  /// within 2 r_out of each other exchange their far ends when that lowers
  /// Eq. 6 over the points the two explain (our addition, a better optimiser
  /// of the paper's energy, not a change of it). Two people walking side by
  /// side 0.5 m apart: the diagonal from one at t_c to the other at t_c+1
  /// explains more points than a line through either (both bodies lie within
  /// r_out of it mid-window), so the greedy extraction takes it first and
  /// then the other diagonal, an X; the two parallel lines explain more
  /// together. false: the paper's greedy extraction alone.
  bool ransac_swap_ends{true};
  /// Where the endpoints x_b and x_k of two linked tracklets meet (Sec. 3.3.2):
  /// "least_energy" (default, our choice), "inlier_weighted" or "midpoint",
  /// the paper's (x_b + x_k) / 2. "inlier_weighted" is (n_b x_b + n_k x_k) /
  /// (n_b + n_k), n the tracklets' inlier counts: the end of a least-squares
  /// line through n points has a variance in 1/n, so the weighted mean is the
  /// better estimate of the shared control point (first round, polyterrasse's
  /// first minute: 14 identity switches with the midpoint, 12 weighted; seed 2:
  /// 19 and 15). "least_energy" tries that point and kMergeSamples points
  /// evenly along x_b x_k and keeps the one of lowest dE (association.h): the
  /// paper fixes x_bk before weighing the link, where Eq. 6 asks for the
  /// lowest energy. Where a tracklet's end is off by a few decimetres (a turn,
  /// a neighbour's points) the fixed points kink the trajectory more than a
  /// link saves. Measured on polyterrasse's whole 300 s: 74 -> 62 switches,
  /// 56 -> 47 fragmentations against "inlier_weighted" (seed 2: 141 -> 102,
  /// 109 -> 85), MOTA +0.1 % on both.
  std::string endpoint_merge{"least_energy"};
  /// Tracklets of consecutive windows are connection candidates when their
  /// endpoints are this close (Sec. 3.3.2: "far-away endpoints can be
  /// pre-filtered"; chosen 1 m). @pre > 0
  double max_link_distance_m{1.0};
  /// Semi-global pass: a track end may be linked to a track start up to this
  /// many empty windows later (Sec. 3.3.2: "a few"; chosen 4 = 2 s). @pre >= 0
  int max_gap_windows{4};
  /// Whether a semi-global link also counts the moving points of the gap that
  /// no tracklet took: the straight piece across the gap explains them, and
  /// Eq. 6 sums E(x_i) - E_m over every point a trajectory explains (our
  /// reading of Sec. 3.3.2, which leaves the energy of these links open; the
  /// paper bridges "occlusions or under detections", and an under-detected
  /// person leaves some moving points, too few for a tracklet). Off: only
  /// lambda_traj, the gap's density term and the smoothness at both junctions.
  bool gap_data_term{true};
  /// The gap's points are credited per bin of this length, each at most its
  /// density term lambda_track * gap_data_bin_s (chosen 0.1 s, one sweep at
  /// 10 Hz): an under-detected walker leaves a few points a sweep, a passing
  /// car hundreds in one or two. Without the bound, links on paris_square
  /// rode on the returns of cars at up to max_speed_mps: 71 tracks, MOTA
  /// 20 % (57 % with gap_data_term off, 55 % with the bound; docs/sdat.md).
  /// @pre in (0, window_s]
  double gap_data_bin_s{0.1};
  /// Whether a semi-global link may also leave from a trajectory as it would
  /// end without its last tracklet, when that tracklet joined it consecutively
  /// (our addition). A trajectory's last tracklet is where its person was lost,
  /// and is often off: pulled by a neighbour's returns or cut short by an
  /// occlusion, it runs at 2-2.5 m/s or sideways, and the straight piece from
  /// its end kinks more than a link saves (polyterrasse seed 1, 300 s: of 25
  /// new tracks on a person lost 0.5-3 s before, by more than 1.3 m/s in 15,
  /// docs/sdat.md). Dropping it costs its own
  /// terms of Eq. 6 (-dE at extraction), saves the smoothness at its start,
  /// and its points count as the gap's unexplained points.
  bool gap_drop_last_tracklet{true};
  /// The same at the other side (our addition): a semi-global link may also
  /// reach a new trajectory as it would start without its first tracklet,
  /// when the second continued it consecutively. The first tracklet is where
  /// its person came back out of an occlusion, seen in part, and is often as
  /// far off as a lost one (polyterrasse seed 2, 300 s: a start 0.3 m behind
  /// its person made a 0.5 s gap kink by 1.2 m/s). Dropping it costs its own
  /// terms of Eq. 6 (-dE at extraction), saves the smoothness at its end, and
  /// its points count as the gap's unexplained points.
  bool gap_drop_first_tracklet{true};
  /// Whether the semi-global pass also reconsiders the consecutive link it
  /// refused between a trajectory's last tracklet and a new trajectory's first
  /// (our addition). That link was weighed against the new tracklet's far end
  /// as RANSAC left it, where the new trajectory's next window has not yet
  /// pulled it (a tracklet's ends come from the sparse first and last sweeps);
  /// one window later the end is shared with its continuation, and the
  /// smoothness there counts too. The semi-global pass runs one window behind
  /// for every new trajectory for the same reason.
  bool gap_relink_consecutive{true};
  /// Whether links are selected by what they gain over dropping the
  /// trajectory they continue when that trajectory's energy is positive
  /// (SelectLinks with from_energy; our reading of Eq. 6 for the windowed
  /// optimisation: such a trajectory is removed at the end unless linked).
  /// Off: by their dE alone, as each pair of windows in isolation.
  bool count_ending_energy{true};
  /// The same at the other side of a consecutive link (our addition): when a
  /// trajectory can continue into a tracklet that stands on its own (negative
  /// energy) or into one that does not (a few dozen points a person's
  /// tracklet left beside it), a link to the latter gains only what it brings
  /// over that tracklet's being dropped, dE plus its positive energy. By dE
  /// alone the smoother link to the fragment won whenever the person sped up
  /// or turned, and the person's own tracklet began a new track (an identity
  /// switch, and a duplicate track on the fragments). Only where such an
  /// alternative exists: a weak tracklet that is a trajectory's one
  /// continuation keeps its link (counted always, the tracks of people seen
  /// in part broke: polyterrasse seed 1, 23 -> 42 ID switches, FN x 26).
  bool count_starting_energy{true};
  /// Tracks shorter than this are dropped at the end (our addition, like the
  /// model-selection term it removes single-window pieces: a tracklet inside a
  /// passing car, a person glimpsed once). @pre >= 0
  double min_track_duration_s{1.0};
  /// Tracks whose first and last control points are closer than this are
  /// dropped at the end (Sec. 4.1: false detections on fences and trees "can
  /// be filtered out as they do not move over time"; chosen 0.5 m). With the
  /// Nearest-point detector a person standing still yields no moving points
  /// anyway; with Max-Distance this is what removes the fences, and a person
  /// who stands still all the time with them. @pre >= 0
  double min_track_displacement_m{0.5};
  /// Threads for detection (the returns of a sweep are labelled in parallel)
  /// and RANSAC (complete control windows are extracted in parallel, each
  /// from its own random stream DeriveRng(seed, "sdat/ransac/c")); 0: every
  /// core. Association stays on one thread (Cliquer keeps static state). Not
  /// a parameter of the method: tracks and tracklets are identical whatever
  /// the value. @pre >= 0
  int num_threads{0};

  void Serialize(Archive& a);
};

}  // namespace footfall
