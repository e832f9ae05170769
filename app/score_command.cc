#include "app/score_command.h"

#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "metrics/detections.h"
#include "metrics/point_labels.h"
#include "metrics/report.h"
#include "metrics/score.h"

namespace footfall {
namespace {

struct ScoreFlags {
  std::string gt;
  std::string tracks;
  std::string convention{"clear"};
  std::string match;
  std::string threshold;
  std::string iou_threshold;
  std::string hota_zero_distance;
  std::string roi;
  std::string min_returns;
  std::string min_pixels;
  std::string visibility_above;
  std::vector<std::string> classes{"person"};
  std::vector<std::string> ignore_classes;
  std::string format{"auto"};
  std::string mot_benchmark{"MOT17"};
  std::string json;
  std::string events;
  std::string points;
};

double ParseDoubleFlag(const std::string& flag, const std::string& text, const char* expected) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw InputError(flag + ": '" + text + "' is not a number; expected " + expected);
  }
  return value;
}

std::int64_t ParseIntFlag(const std::string& flag, const std::string& text, const char* expected) {
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw InputError(flag + ": '" + text + "' is not an integer; expected " + expected);
  }
  return value;
}

// "gt", or "x,y;x,y;x,y".
void ParseRoi(const std::string& text, ScoreConfig* config) {
  if (text.empty()) return;
  if (text == "gt") {
    config->roi = RoiSource::kGtColumn;
    return;
  }
  config->roi = RoiSource::kPolygon;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t semicolon = std::min(text.find(';', start), text.size());
    const std::string vertex = text.substr(start, semicolon - start);
    const std::size_t comma = vertex.find(',');
    if (comma == std::string::npos) {
      throw InputError("--roi: vertex '" + vertex +
                       "' is not x,y; expected 'gt' or a polygon \"x,y;x,y;x,y\" (metres; "
                       "pixels with --match box)");
    }
    const double x = ParseDoubleFlag("--roi", vertex.substr(0, comma), "x,y");
    const double y = ParseDoubleFlag("--roi", vertex.substr(comma + 1), "x,y");
    config->roi_polygon.emplace_back(x, y);
    start = semicolon + 1;
  }
}

ScoreConfig MakeConfig(const ScoreFlags& f) {
  ScoreConfig c;
  if (f.convention == "clear") {
    c.convention = Convention::kClear;
  } else if (f.convention == "motchallenge") {
    c.convention = Convention::kMotChallenge;
  } else {
    throw InputError("--convention: '" + f.convention +
                     "' is not known; expected clear or "
                     "motchallenge");
  }
  if (f.match == "world") {
    c.space = MatchSpace::kWorld;
  } else if (f.match == "box") {
    c.space = MatchSpace::kBox;
  } else if (!f.match.empty()) {
    throw InputError("--match: '" + f.match + "' is not known; expected world or box");
  }
  if (!f.threshold.empty()) {
    c.threshold_m = ParseDoubleFlag("--threshold", f.threshold, "a distance in metres > 0");
  }
  if (!f.iou_threshold.empty()) {
    c.iou_threshold = ParseDoubleFlag("--iou-threshold", f.iou_threshold, "an IoU in (0, 1]");
  }
  if (!f.hota_zero_distance.empty()) {
    c.hota_zero_distance_m =
        ParseDoubleFlag("--hota-zero-distance", f.hota_zero_distance, "a distance in metres > 0");
  }
  ParseRoi(f.roi, &c);
  if (!f.min_returns.empty()) {
    c.min_returns = ParseIntFlag("--min-returns", f.min_returns, "an integer >= 1");
  }
  if (!f.min_pixels.empty()) {
    c.min_pixels = ParseIntFlag("--min-pixels", f.min_pixels, "an integer >= 1");
  }
  if (!f.visibility_above.empty()) {
    c.visibility_above =
        ParseDoubleFlag("--visibility-above", f.visibility_above, "a ratio in [0, 1)");
  }
  c.classes = f.classes;
  c.ignore_classes = f.ignore_classes;
  c.mot_benchmark = f.mot_benchmark;
  c.ValidateOrThrow();
  return c;
}

void RunScore(const ScoreFlags& f) {
  const ScoreConfig config = MakeConfig(f);
  FileFormat format = FileFormat::kFootfallCsv;
  const FileFormat* chosen = nullptr;
  if (f.format == "csv") {
    format = FileFormat::kFootfallCsv;
    chosen = &format;
  } else if (f.format == "motchallenge") {
    format = FileFormat::kMotChallenge;
    chosen = &format;
  } else if (f.format != "auto") {
    throw InputError("--format: '" + f.format +
                     "' is not known; expected auto, csv or "
                     "motchallenge");
  }
  const DetectionTable gt = ReadDetections(f.gt, TableRole::kGroundTruth, chosen);
  const DetectionTable tracks = ReadDetections(f.tracks, TableRole::kTracks, chosen);
  if (gt.format != tracks.format) {
    throw InputError(
        f.tracks + ": is " +
        (tracks.format == FileFormat::kMotChallenge ? "MOTChallenge text" : "footfall CSV") +
        " but " + f.gt + " is " +
        (gt.format == FileFormat::kMotChallenge ? "MOTChallenge text" : "footfall CSV") +
        "; expected both files in one format");
  }
  ScoreReport report = Score(gt, tracks, config, !f.events.empty());
  if (!f.points.empty()) report.points = ScorePointLabels(ReadPointLabels(f.points));

  if (!f.json.empty()) {
    AtomicFile out(f.json);
    out.stream() << ScoreReportJson(report);
    out.Commit();
  }
  if (!f.events.empty()) {
    AtomicFile out(f.events);
    WriteEventsCsv(report, out.stream());
    out.Commit();
  }
  std::cout << FormatScoreTable(report);
}

}  // namespace

void AddScoreCommand(CLI::App& app) {
  auto f = std::make_shared<ScoreFlags>();
  CLI::App* score = app.add_subcommand(
      "score",
      "Score tracks against ground truth: CLEAR MOT (MOTA, MOTP, FN, FP, ID switches, MT/PT/ML,\n"
      "fragmentations), IDF1/IDP/IDR and HOTA/DetA/AssA/LocA, for all objects and for the\n"
      "observable ones. Reads footfall CSV (gt.csv, tracks.csv) or MOTChallenge text.\n"
      "Definitions, conventions and outputs: docs/metrics.md.");
  score->add_option("GT", f->gt, "Ground truth: gt.csv or MOTChallenge gt.txt")->required();
  score->add_option("TRACKS", f->tracks, "Tracks: tracks.csv or MOTChallenge results")->required();
  score->add_option("--convention", f->convention,
                    "clear (Bernardin & Stiefelhagen 2008, as py-motmetrics 1.4.0; default) or "
                    "motchallenge (as TrackEval)");
  score->add_option("--match", f->match,
                    "world (distance on the ground plane; default for CSV) or box (image IoU; "
                    "default for MOTChallenge text)");
  score->add_option("--threshold", f->threshold,
                    "World match distance in metres, inclusive (default 0.5)");
  score->add_option("--iou-threshold", f->iou_threshold, "Box match IoU, inclusive (default 0.5)");
  score->add_option("--hota-zero-distance", f->hota_zero_distance,
                    "Distance in metres where HOTA's world similarity reaches 0 (default: the "
                    "threshold)");
  score->add_option("--roi", f->roi,
                    "Region of interest: 'gt' (the in_roi column) or a polygon \"x,y;x,y;x,y\" "
                    "in metres (in pixels with --match box, tested at each box's bottom centre); "
                    "objects outside are ignored");
  score->add_option("--min-returns", f->min_returns,
                    "Observable: at least this many laser returns (default 1)");
  score->add_option("--min-pixels", f->min_pixels,
                    "Observable: or at least this many visible pixels (default 1)");
  score->add_option("--visibility-above", f->visibility_above,
                    "Observable: or, for MOTChallenge ground truth, a visibility ratio above "
                    "this (default 0)");
  score->add_option("--classes", f->classes, "CSV classes scored (default person)")->delimiter(',');
  score
      ->add_option("--ignore-classes", f->ignore_classes,
                   "CSV classes ignored: tracks on them are not false positives")
      ->delimiter(',');
  score->add_option("--format", f->format, "auto (default), csv or motchallenge");
  score->add_option("--mot-benchmark", f->mot_benchmark,
                    "MOTChallenge rules for --convention motchallenge: MOT15, MOT16, MOT17 "
                    "(default) or MOT20");
  score->add_option("--json", f->json, "Write the full report as JSON to this file");
  score->add_option("--events", f->events, "Write per-frame events as CSV to this file");
  score->add_option("--points", f->points,
                    "Also score point labels: CSV with moving_true, moving_predicted (0/1)");
  score->callback([f] { RunScore(*f); });
}

}  // namespace footfall
