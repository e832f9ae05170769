#include "metrics/score.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/input_error.h"
#include "base/polygon.h"

namespace footfall {
namespace {

std::string Number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

bool Contains(const std::vector<std::string>& list, const std::string& value) {
  return std::find(list.begin(), list.end(), value) != list.end();
}

// MOTChallenge class numbers (TrackEval mot_challenge_2d_box.py).
constexpr int kPedestrian = 1;
constexpr int kLastValidClass = 13;
bool IsDistractor(int mot_class, const std::string& benchmark) {
  // person_on_vehicle, static_person, distractor, reflection; MOT20 adds
  // non_mot_vehicle.
  if (mot_class == 2 || mot_class == 7 || mot_class == 8 || mot_class == 12) return true;
  return benchmark == "MOT20" && mot_class == 6;
}

// The role of each ground-truth row before ROI and observability.
std::vector<GtRole> BaseRoles(const DetectionTable& gt, const ScoreConfig& config) {
  std::vector<GtRole> roles(gt.rows.size(), GtRole::kScored);
  if (gt.format == FileFormat::kFootfallCsv) {
    if (!gt.has_class) return roles;
    std::vector<GtRole> by_class(gt.class_names.size(), GtRole::kDropped);
    for (std::size_t c = 0; c < gt.class_names.size(); ++c) {
      if (Contains(config.classes, gt.class_names[c])) {
        by_class[c] = GtRole::kScored;
      } else if (Contains(config.ignore_classes, gt.class_names[c])) {
        by_class[c] = GtRole::kIgnored;
      }
    }
    for (std::size_t k = 0; k < gt.rows.size(); ++k) roles[k] = by_class[gt.rows.class_id[k]];
    return roles;
  }
  if (config.convention == Convention::kClear) {
    // py-motmetrics' MOTChallenge app reads ground truth with min_confidence=1.
    for (std::size_t k = 0; k < gt.rows.size(); ++k) {
      if (gt.rows[k].confidence < 1.0) roles[k] = GtRole::kDeleted;
    }
    return roles;
  }
  if (config.mot_benchmark == "MOT15") {
    for (std::size_t k = 0; k < gt.rows.size(); ++k) {
      if (gt.rows[k].confidence == 0.0) roles[k] = GtRole::kDropped;
    }
    return roles;
  }
  if (!gt.has_class) {
    throw InputError(gt.path + ": " + config.mot_benchmark +
                     " rules need the class field (field 8 of 9: frame, id, bb_left, bb_top, "
                     "bb_width, bb_height, conf, class, visibility); expected MOT16/17/20 "
                     "ground truth, or --mot-benchmark MOT15");
  }
  for (std::size_t k = 0; k < gt.rows.size(); ++k) {
    const Detection& d = gt.rows[k];
    if (d.class_id < kPedestrian || d.class_id > kLastValidClass) {
      throw InputError(Located(gt.path, d.line, 0,
                               "class (field 8): " + std::to_string(d.class_id) +
                                   " is not a MOTChallenge class; expected 1 to 13"));
    }
    if (IsDistractor(d.class_id, config.mot_benchmark)) {
      roles[k] = GtRole::kIgnored;
    } else if (d.class_id != kPedestrian || d.confidence == 0.0) {
      roles[k] = GtRole::kDropped;
    }
  }
  return roles;
}

void RequireSpace(const DetectionTable& table, MatchSpace space) {
  if (space == MatchSpace::kWorld && !table.has_world) {
    throw InputError(table.path +
                     ": no world positions (x_m, y_m columns, or fields 8 and 9 of 10 in "
                     "MOTChallenge text); expected them for --match world");
  }
  if (space == MatchSpace::kBox && !table.has_box) {
    throw InputError(table.path +
                     ": no image boxes (bb_left_px, bb_top_px, bb_width_px, bb_height_px "
                     "columns); expected them for --match box");
  }
}

}  // namespace

const char* ConventionName(Convention convention) {
  return convention == Convention::kClear ? "clear" : "motchallenge";
}

const char* MatchSpaceName(MatchSpace space) {
  return space == MatchSpace::kWorld ? "world" : "box";
}

void ScoreConfig::ValidateOrThrow() const {
  if (!(std::isfinite(threshold_m) && threshold_m > 0.0)) {
    throw InputError("--threshold: " + Number(threshold_m) +
                     " is out of range; expected a distance in metres > 0");
  }
  if (!(std::isfinite(iou_threshold) && iou_threshold > 0.0 && iou_threshold <= 1.0)) {
    throw InputError("--iou-threshold: " + Number(iou_threshold) +
                     " is out of range; expected an IoU in (0, 1]");
  }
  if (hota_zero_distance_m &&
      !(std::isfinite(*hota_zero_distance_m) && *hota_zero_distance_m > 0.0)) {
    throw InputError("--hota-zero-distance: " + Number(*hota_zero_distance_m) +
                     " is out of range; expected a distance in metres > 0");
  }
  if (min_returns < 1) {
    throw InputError("--min-returns: " + std::to_string(min_returns) +
                     " is out of range; expected an integer >= 1");
  }
  if (min_pixels < 1) {
    throw InputError("--min-pixels: " + std::to_string(min_pixels) +
                     " is out of range; expected an integer >= 1");
  }
  if (!(visibility_above >= 0.0 && visibility_above < 1.0)) {
    throw InputError("--visibility-above: " + Number(visibility_above) +
                     " is out of range; expected a visibility ratio in [0, 1)");
  }
  if (roi == RoiSource::kPolygon) {
    if (roi_polygon.size() < 3) {
      throw InputError("--roi: " + std::to_string(roi_polygon.size()) +
                       " vertices; expected a polygon of at least 3 vertices \"x,y;x,y;x,y\"");
    }
    for (const Eigen::Vector2d& p : roi_polygon) {
      if (!p.allFinite()) {
        throw InputError("--roi: a vertex is not finite; expected finite x,y in metres");
      }
    }
    if (std::abs(SignedArea(roi_polygon)) <= 0.0) {
      throw InputError("--roi: the polygon has zero area; expected a region");
    }
  }
  for (const std::string& c : ignore_classes) {
    if (Contains(classes, c)) {
      throw InputError("--ignore-classes: '" + c +
                       "' is also in --classes; expected each class in at most one list");
    }
  }
  if (mot_benchmark != "MOT15" && mot_benchmark != "MOT16" && mot_benchmark != "MOT17" &&
      mot_benchmark != "MOT20") {
    throw InputError("--mot-benchmark: '" + mot_benchmark +
                     "' is not known; expected MOT15, MOT16, MOT17 or MOT20");
  }
}

ScoreReport Score(const DetectionTable& gt, const DetectionTable& tracks, const ScoreConfig& config,
                  bool collect_events) {
  config.ValidateOrThrow();
  ScoreReport report;
  report.config = config;
  report.gt_path = gt.path;
  report.tracks_path = tracks.path;
  report.gt_format = gt.format;
  report.tracks_format = tracks.format;
  const MatchSpace space = config.space.value_or(
      gt.format == FileFormat::kMotChallenge ? MatchSpace::kBox : MatchSpace::kWorld);
  report.config.space = space;
  report.config.hota_zero_distance_m = config.hota_zero_distance_m.value_or(config.threshold_m);
  RequireSpace(gt, space);
  RequireSpace(tracks, space);

  MatchCriterion criterion;
  criterion.space = space;
  criterion.threshold_m = config.threshold_m;
  criterion.iou_threshold = config.iou_threshold;
  criterion.hota_zero_distance_m = *report.config.hota_zero_distance_m;
  report.criterion = criterion;

  std::vector<GtRole> roles = BaseRoles(gt, config);
  std::optional<std::vector<Eigen::Vector2d>> polygon;
  if (config.roi == RoiSource::kGtColumn) {
    if (!gt.has_in_roi) {
      throw InputError(gt.path + ": no in_roi column; expected it for --roi gt");
    }
    for (std::size_t k = 0; k < gt.rows.size(); ++k) {
      if (roles[k] == GtRole::kScored && gt.rows.in_roi[k] == 0) roles[k] = GtRole::kIgnored;
    }
  } else if (config.roi == RoiSource::kPolygon) {
    // RequireSpace has checked that both files have what `space` compares.
    polygon = config.roi_polygon;
    for (std::size_t k = 0; k < gt.rows.size(); ++k) {
      if (roles[k] == GtRole::kScored && !InsidePolygon(*polygon, RoiPoint(gt.rows, k, space))) {
        roles[k] = GtRole::kIgnored;
      }
    }
  }

  const bool has_visibility = !gt.returns_columns.empty() || !gt.pixels_columns.empty() ||
                              gt.has_visibility_ratio;
  std::vector<std::vector<GtRole>> roles_per_set;
  roles_per_set.push_back(std::move(roles));
  if (has_visibility) {
    std::vector<GtRole> observable = roles_per_set[0];
    const DetectionRows& rows = gt.rows;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      // An empty column is a file without it: Detection's -1 and NaN, never seen.
      const bool seen =
          (!rows.returns.empty() && rows.returns[k] >= 0 &&
           rows.returns[k] >= config.min_returns) ||
          (!rows.pixels.empty() && rows.pixels[k] >= 0 && rows.pixels[k] >= config.min_pixels) ||
          (!rows.visibility.empty() && rows.visibility[k] > config.visibility_above);
      if (observable[k] == GtRole::kScored && !seen) observable[k] = GtRole::kIgnored;
    }
    roles_per_set.push_back(std::move(observable));
  } else {
    report.observable_note =
        "the ground truth has no visibility columns (returns_SENSOR, pixels_CAMERA, or "
        "MOTChallenge's visibility)";
  }

  std::vector<EvalSequence> sequences =
      BuildEvalSequences(gt, tracks, roles_per_set, criterion, config.convention, polygon);
  auto score = [&](const EvalSequence& seq, const char* name) {
    ScoreSet set;
    set.name = name;
    set.clear =
        ComputeClearMot(seq, config.convention, criterion, collect_events ? &set.events : nullptr);
    set.identity = ComputeIdentity(seq, config.convention, criterion);
    set.hota = ComputeHota(seq, criterion);
    return set;
  };
  report.all = score(sequences[0], "all");
  if (sequences.size() > 1) report.observable = score(sequences[1], "observable");
  return report;
}

}  // namespace footfall
