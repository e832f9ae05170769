#pragma once

#include <optional>
#include <vector>

#include "trackers/sdat/energy.h"
#include "trackers/sdat/trajectory.h"

namespace footfall {

/// How a link joins what ends to what starts.
enum class LinkKind {
  kConsecutive,       ///< Tracklets of consecutive windows meet at merged_W.
  kGap,               ///< A straight piece across the empty windows between them.
  kGapDroppingLast,   ///< The same from `from` without its last tracklet.
  kGapDroppingFirst,  ///< The same to `to` without its first tracklet.
};

/// A candidate connection of `from` (a tracklet or trajectory that ends) to
/// `to` (one that starts later) and the energy change of Eq. 6 it brings.
struct Link {
  int from{0};
  int to{0};
  double delta_energy{0.0};
  /// Consecutive links: the control point x_bk where both tracklets meet.
  Eigen::Vector2d merged_W{0.0, 0.0};
  LinkKind kind{LinkKind::kConsecutive};
};

/// The control point where tracklet a (window c) and its continuation b
/// (window c+1) meet: a.end_W and b.begin_W weighted by their inlier counts
/// ("inlier_weighted", and the first guess of "least_energy"), or their middle
/// ("midpoint"; config.endpoint_merge, docs/sdat.md says why).
/// @pre a.num_inliers + b.num_inliers > 0 unless "midpoint".
Eigen::Vector2d MergedEndpoint(const Tracklet& a, const Tracklet& b, const SdatConfig& config);

/// Tracklet association between consecutive windows (Xiao et al. 2016, Sec.
/// 3.3.2). For every tracklet a of window c (`ending`) and k of window c+1
/// (`starting`) whose endpoints x_b = a.end_W and x_k = k.begin_W lie within
/// max_link_distance_m, the endpoints are merged at x_bk (MergedEndpoint;
/// the paper's (x_b + x_k) / 2 with endpoint_merge "midpoint"; with
/// "least_energy" the point of the segment x_b x_k, of kMergeSamples evenly
/// spaced and the inlier-weighted one, that gives the lowest change) and the
/// change of Eq. 6 is computed: the data terms of both tracklets' own
/// inliers against the moved segments, minus lambda_traj (one trajectory
/// fewer), plus the smoothness term at x_bk and its change at a's start (when
/// a's trajectory has a control point before it, `before[i]`) and, when k's
/// trajectory already goes on after it (`after[k]`, if given), at k's end.
/// Only links with dE < 0 and both moved segments within max_speed_mps are
/// returned.
std::vector<Link> ConsecutiveLinkCandidates(
    const std::vector<const Tracklet*>& ending,
    const std::vector<std::optional<Eigen::Vector2d>>& before,
    const std::vector<const Tracklet*>& starting, const SdatEnergy& energy,
    const std::vector<std::optional<Eigen::Vector2d>>& after = {});

/// The semi-global pass (Sec. 3.3.2): a trajectory that ended (`ends`) and one
/// that started at least one empty window later (`starts`, gap up to
/// max_gap_windows) are joined by a straight piece across the gap. Its change
/// of Eq. 6: minus lambda_traj, plus the density term of the gap (lambda_track
/// per second without points), plus the smoothness terms at both junctions
/// (lambda_rigid times window_s times the change of velocity, which is the
/// paper's ||P_c-1 P_c - P_c P_c+1|| for equal spacing). Links faster than
/// max_speed_mps are not candidates; only dE < 0 is returned.
/// With config.gap_data_term, dE also has the data term (Eq. 5, E(x_i) - E_m)
/// of the `gap_points` (moving points that no tracklet took) that fall within
/// the gap in time, against the straight piece: points within r_out of it
/// lower dE, the others add nothing; each gap_data_bin_s of the gap (from its
/// start) is credited at most its density term, lambda_track gap_data_bin_s.
/// `end_costs`, if given, holds one more change of Eq. 6 per end that every
/// link from it brings (a dropped last tracklet; or, all equal, the dropped
/// first tracklet of the one start).
/// @pre each trajectory has at least two control points.
std::vector<Link> GapLinkCandidates(const std::vector<const SdatTrajectory*>& ends,
                                    const std::vector<const SdatTrajectory*>& starts,
                                    const SdatEnergy& energy,
                                    const std::vector<SpaceTimePoint>& gap_points = {},
                                    const std::vector<double>& end_costs = {});

/// A trajectory as the semi-global pass sees it: an end (`last` its last
/// tracklet, `before_last` the one before or null) or a start (`first`).
/// Tracklets the pass may drop or relink must still hold their inliers.
struct OpenTrajectory {
  const SdatTrajectory* trajectory{nullptr};
  const Tracklet* last{nullptr};
  const Tracklet* before_last{nullptr};
  const Tracklet* first{nullptr};
};

/// The candidates of the semi-global pass run after window c is associated,
/// one window behind (Sec. 3.3.2; docs/sdat.md): `starts` began in window
/// c - 1, so their first tracklet has met its continuation in c; `ends` are
/// trajectories that ended in c - 2 or before. Per (end, start), the cheapest
/// of:
///  - kGap: GapLinkCandidates for ends in c - 2 - max_gap_windows .. c - 3;
///  - kGapDroppingLast (gap_drop_last_tracklet): the same from the end
///    without its last tracklet, when that tracklet continued the one before
///    it in the next window, at the extra cost of the dropped tracklet's
///    terms of Eq. 6 (-dE at extraction) less the smoothness at its start,
///    its inliers counted among the gap's unexplained points;
///  - kGapDroppingFirst (gap_drop_first_tracklet): a gap link to the start
///    without its first tracklet, when the second continued it in window c,
///    for ends in c - 2 - max_gap_windows .. c - 2, at the extra cost of the
///    dropped tracklet's terms of Eq. 6 less the smoothness at its end, its
///    inliers counted among the gap's unexplained points;
///  - kConsecutive (gap_relink_consecutive): for ends in c - 2, the
///    consecutive link to the start's first tracklet again
///    (ConsecutiveLinkCandidates, with the smoothness at that tracklet's end).
/// `gap_points` are the unexplained moving points of windows
/// c - 1 - max_gap_windows .. c - 1 (each link counts those of its own gap).
/// Links index `ends` (from) and `starts` (to), sorted by (from, to).
std::vector<Link> SemiGlobalCandidates(int c, const std::vector<OpenTrajectory>& ends,
                                       const std::vector<OpenTrajectory>& starts,
                                       const SdatEnergy& energy,
                                       const std::vector<SpaceTimePoint>& gap_points);

/// What dropping its last tracklet `last` changes in the terms of Eq. 6 of
/// trajectory x: the tracklet's own terms leave (-dE at extraction) and so
/// does the smoothness at its start. @pre x has three or more control points.
double DropLastTrackletCost(const SdatTrajectory& x, const Tracklet& last,
                            const SdatEnergy& energy);

/// The same for dropping its first tracklet `first`: its own terms and the
/// smoothness at its end leave. @pre y has three or more control points.
double DropFirstTrackletCost(const SdatTrajectory& y, const Tracklet& first,
                             const SdatEnergy& energy);

/// The best compatible set of links: a maximum-weight clique (Cliquer) of the
/// graph with one vertex per candidate, weighted by its energy reduction, and
/// an edge between two candidates that share neither `from` nor `to` (so no
/// track splits or merges). Weights are -dE in units of 1/kWeightPerEnergy E_m,
/// rounded, in [1, 1e6]. Candidates that share no tracklet, even through
/// others, are searched apart (one Cliquer call per connected component of
/// the conflict graph): the same optimum, without a search that grows
/// exponentially with every candidate of the window. Returns the chosen links
/// sorted by (from, to).
std::vector<Link> SelectLinks(const std::vector<Link>& candidates);

/// SelectLinks, weighing each candidate by what it gains over the alternative
/// in Eq. 6 when the trajectory it continues has a positive energy
/// (`from_energy[link.from]`, its terms of Eq. 6 so far): such a trajectory
/// raises the energy on its own, so without the link it is dropped (Finish
/// keeps only negative ones), and the link gains dE + from_energy, not dE.
/// Without this, a spurious tracklet of a few dozen points that ends next to
/// a person's track wins that person's next tracklet whenever its own link is
/// cheaper, and the person's track ends there (an identity switch). Only
/// candidates that still gain are selected; the chosen links keep their own
/// dE (the change of Eq. 6 they make to the trajectory).
/// The same for `to_energy` (if given; count_starting_energy): a candidate to
/// a tracklet of positive energy gains dE plus that energy, but only when its
/// `from` has another candidate to a tracklet of negative energy.
std::vector<Link> SelectLinks(const std::vector<Link>& candidates,
                              const std::vector<double>& from_energy,
                              const std::vector<double>& to_energy = {});

inline constexpr double kWeightPerEnergy = 100.0;
/// Points tried along x_b x_k by endpoint_merge "least_energy", ends included.
inline constexpr int kMergeSamples = 9;

}  // namespace footfall
