#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "metrics/clear_mot.h"
#include "metrics/detections.h"
#include "metrics/eval_sequence.h"
#include "metrics/hota.h"
#include "metrics/identity.h"
#include "metrics/point_labels.h"

namespace footfall {

/// Everything `footfall score` computes, for programs: CLEAR MOT, identity and
/// HOTA scores of a track file against ground truth, once for all objects and
/// once for the observable ones (docs/metrics.md).
///
///   DetectionTable gt = ReadDetections("gt.csv", TableRole::kGroundTruth);
///   DetectionTable tracks = ReadDetections("tracks.csv", TableRole::kTracks);
///   ScoreReport report = Score(gt, tracks, ScoreConfig{});
///   double mota = report.all.clear.mota;

/// Where the region of interest comes from.
enum class RoiSource {
  kNone,      ///< Every object counts.
  kGtColumn,  ///< Ground-truth rows with in_roi = 0 are ignored (tracks unrestricted).
  kPolygon,   ///< Rows outside `roi_polygon` are ignored, objects and tracks alike.
};

struct ScoreConfig {
  Convention convention{Convention::kClear};
  /// Unset: the world plane for footfall CSV ground truth, boxes for
  /// MOTChallenge text.
  std::optional<MatchSpace> space{};
  /// World plane match distance, inclusive. @pre > 0.
  double threshold_m{0.5};
  /// Image box match IoU, inclusive. @pre in (0, 1].
  double iou_threshold{0.5};
  /// Distance at which HOTA's world similarity reaches zero. Unset: threshold_m.
  /// (TrackEval's MOT15-3D setting is twice the CLEAR threshold.) @pre > 0.
  std::optional<double> hota_zero_distance_m{};

  RoiSource roi{RoiSource::kNone};
  /// For RoiSource::kPolygon: matching in the world plane, a polygon of (x_m,
  /// y_m); matching boxes, a polygon in image pixels that a box's bottom centre
  /// (where the feet are) must lie in (RoiPoint). Points on an edge are inside.
  /// @pre >= 3 vertices, non-zero area.
  std::vector<Eigen::Vector2d> roi_polygon{};

  /// An object is observable in a frame when its laser returns (summed over the
  /// returns_* columns) reach min_returns or its visible pixels (pixels_*) reach
  /// min_pixels. @pre >= 1.
  std::int64_t min_returns{1};
  std::int64_t min_pixels{1};
  /// MOTChallenge ground truth with a visibility column (MOT16/17/20, field 9):
  /// an object is observable in a frame when its visibility ratio is above this
  /// (default: any part of it visible). @pre in [0, 1).
  double visibility_above{0.0};

  /// footfall CSV `class` values that are scored, and those ignored (a track on
  /// them is neither a hit nor a false positive). Rows of other classes are left
  /// out, so a track on them is a false positive. Files without `class`: all rows
  /// are scored.
  std::vector<std::string> classes{"person"};
  std::vector<std::string> ignore_classes{};

  /// MOTChallenge ground truth under the `motchallenge` convention: which
  /// benchmark's rules apply (MOT15: no classes; MOT16/MOT17: distractor classes
  /// 2, 7, 8, 12; MOT20: also 6). One of MOT15, MOT16, MOT17, MOT20.
  std::string mot_benchmark{"MOT17"};

  /// @throws InputError naming the option, its value and the constraint.
  void ValidateOrThrow() const;
};

/// The scores of one set of objects.
struct ScoreSet {
  std::string name;  ///< "all" or "observable".
  ClearMotResult clear;
  IdentityResult identity;
  HotaResult hota;
  std::vector<FrameEvent> events;  ///< Filled when events were asked for.
};

struct ScoreReport {
  ScoreConfig config;  ///< As used: space and HOTA zero distance resolved.
  MatchCriterion criterion;
  std::string gt_path;
  std::string tracks_path;
  FileFormat gt_format{FileFormat::kFootfallCsv};
  FileFormat tracks_format{FileFormat::kFootfallCsv};
  ScoreSet all;
  /// Unset when the ground truth has no visibility columns; then
  /// observable_note says why.
  std::optional<ScoreSet> observable;
  std::string observable_note;
  std::optional<PointLabelResult> points;
};

/// Scores `tracks` against `gt`. With `collect_events`, every ScoreSet gets its
/// per-frame events.
/// @throws InputError when the config is invalid or the files lack what it needs
/// (positions for the chosen space, in_roi for RoiSource::kGtColumn, MOTChallenge
/// classes for MOT16/17/20 rules, a class number outside 1..13).
ScoreReport Score(const DetectionTable& gt, const DetectionTable& tracks, const ScoreConfig& config,
                  bool collect_events = false);

/// Name of a convention as written in outputs: "clear" or "motchallenge".
const char* ConventionName(Convention convention);
/// "world" or "box".
const char* MatchSpaceName(MatchSpace space);

}  // namespace footfall
