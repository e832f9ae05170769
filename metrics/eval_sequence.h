#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "metrics/detections.h"
#include "metrics/huge_page_allocator.h"

namespace footfall {

/// The two reference implementations whose numbers the scorer reproduces
/// (docs/metrics.md lists every difference).
enum class Convention {
  /// Bernardin and Stiefelhagen 2008 as py-motmetrics 1.4.0 computes it.
  kClear,
  /// The official MOTChallenge evaluation, TrackEval.
  kMotChallenge,
};

/// What is compared: positions on the ground plane or boxes in an image.
enum class MatchSpace {
  kWorld,  ///< Euclidean distance of (x_m, y_m).
  kBox,    ///< Intersection over union of image boxes.
};

/// When a ground-truth row and a track row may be matched, and the similarity
/// each score uses. A pair is stored with its `value`: the distance in metres
/// (world) or the IoU (box).
struct MatchCriterion {
  /// Slack of the threshold comparisons, so that a pair exactly at the threshold
  /// matches even when decimal input makes the computed distance one rounding
  /// step larger (1.6 - 1.1 = 0.5000000000000002 in binary floating point).
  static constexpr double kTolerance = 1e-9;

  MatchSpace space{MatchSpace::kWorld};
  /// World: match when distance <= threshold_m. @pre > 0.
  double threshold_m{0.5};
  /// Box: match when IoU >= iou_threshold. @pre in (0, 1].
  double iou_threshold{0.5};
  /// World HOTA similarity max(0, 1 - d / hota_zero_distance_m). @pre > 0.
  double hota_zero_distance_m{0.5};

  /// CLEAR MOT and IDF1 match test.
  bool Matches(double value) const {
    return space == MatchSpace::kWorld ? value <= threshold_m + kTolerance
                                       : value >= iou_threshold - kTolerance;
  }
  /// The distance py-motmetrics minimises and averages for MOTP: d, or 1 - IoU.
  double ClearCost(double value) const { return space == MatchSpace::kWorld ? value : 1.0 - value; }
  /// TrackEval's similarity: IoU, or in the world plane
  /// max(0, 1 - d / (2 threshold_m)), TrackEval's Euclidean similarity with its
  /// zero distance at twice the threshold, so that its fixed 0.5 similarity
  /// threshold is the distance threshold (as its MOT15-3D setting: 1 m, zero at
  /// 2 m).
  double MotChallengeSimilarity(double value) const {
    if (space == MatchSpace::kBox) return value;
    const double s = 1.0 - value / (2.0 * threshold_m);
    return s > 0.0 ? s : 0.0;
  }
  /// HOTA's similarity: IoU, or max(0, 1 - d / hota_zero_distance_m).
  double HotaSimilarity(double value) const {
    if (space == MatchSpace::kBox) return value;
    const double s = 1.0 - value / hota_zero_distance_m;
    return s > 0.0 ? s : 0.0;
  }
};

/// How a ground-truth row takes part in a score.
enum class GtRole : std::uint8_t {
  kScored,  ///< An object the tracker must find.
  /// Not scored, and a track matched to it in its frame is removed too (neither
  /// a hit nor a false positive): objects outside the region of interest, not
  /// observable, or of a distractor class (MOT17's person on vehicle, static
  /// person, distractor, reflection).
  kIgnored,
  /// Not scored; a track on it still counts as a false positive. Under the
  /// `motchallenge` convention it still competes in the matching that decides
  /// which tracks are removed, as in TrackEval (zero-marked rows, other classes).
  kDropped,
  /// Removed before anything else (MOTChallenge rows with conf < 1 under the
  /// `clear` convention, as py-motmetrics reads them).
  kDeleted,
};

inline constexpr std::int64_t kNoId = std::numeric_limits<std::int64_t>::min();

/// A pair of a ground-truth row and a track row of one frame that are near
/// enough to matter to some score: distance <= max(threshold, HOTA zero
/// distance), or boxes that overlap. Indices are within the frame.
struct NearPair {
  std::uint32_t gt{};
  std::uint32_t track{};
  double value{};  ///< Distance in metres (world) or IoU (box).
};

/// A track row removed from scoring because it matched an ignored object, or
/// lay outside the region of interest unmatched.
struct IgnoredTrack {
  std::int64_t frame{};
  double t_s{};
  std::int64_t track_id{};
  std::int64_t gt_id{kNoId};  ///< The ignored object it matched, if any.
  double value{Detection::kNaN};
};

/// The rows that one score set sees, frame by frame, with dense ids and the near
/// pairs. Built once, read by every metric.
struct EvalSequence {
  struct Frame {
    std::int64_t frame{};
    double t_s{Detection::kNaN};
    std::uint32_t gt_begin{}, gt_end{};        ///< Slice of `gt`.
    std::uint32_t track_begin{}, track_end{};  ///< Slice of `track`.
    std::uint32_t pair_begin{}, pair_end{};    ///< Slice of `pairs`, by (gt, track).
  };

  MatchSpace space{MatchSpace::kWorld};
  std::vector<std::int64_t> gt_ids;     ///< Dense index -> id in the file.
  std::vector<std::int64_t> track_ids;  ///< Dense index -> id in the file.
  std::vector<Frame> frames;            ///< Every frame of either file, ascending.
  RowVector<std::int32_t> gt;           ///< Dense id of each scored row.
  RowVector<std::int32_t> track;        ///< Dense id of each kept track row.
  RowVector<NearPair> pairs;
  RowVector<IgnoredTrack> ignored_tracks;

  std::size_t num_gt_rows() const { return gt.size(); }
  std::size_t num_track_rows() const { return track.size(); }
};

/// The point of a row a region-of-interest polygon is tested with: its world
/// position, or for image boxes the bottom centre of its box in pixels (where
/// the feet are, as a ground-plane region seen in the image).
Eigen::Vector2d RoiPoint(const DetectionRows& rows, std::size_t k, MatchSpace space);

/// Selects the rows of each score set and pairs them up.
///
/// `roles_per_set` has one role vector per score set ("all", "observable"), each
/// with one entry per row of `gt`; one EvalSequence per set is returned. Per
/// frame: the pairs within reach are found once; then for each set, when the
/// frame has an ignored object (or, with `roi_polygon`, a track outside it) the
/// tracks are matched once to the non-deleted objects as the convention matches
/// (most matches then least distance for kClear, greatest similarity for
/// kMotChallenge, where kDropped rows take part too); a track matched to an
/// ignored object is removed, and so is a track outside `roi_polygon` (tested at
/// its RoiPoint) that matched no scored object; then only the scored objects are
/// kept.
/// @pre the tables have the positions `criterion.space` needs.
std::vector<EvalSequence> BuildEvalSequences(
    const DetectionTable& gt, const DetectionTable& tracks,
    const std::vector<std::vector<GtRole>>& roles_per_set, const MatchCriterion& criterion,
    Convention convention, const std::optional<std::vector<Eigen::Vector2d>>& roi_polygon);

/// Intersection over union of two boxes, computed as TrackEval does (corners
/// first; zero for an empty box or union).
double BoxIou(const ImageBox& a, const ImageBox& b);

}  // namespace footfall
