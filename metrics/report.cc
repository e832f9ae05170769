#include "metrics/report.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace footfall {
namespace {

using nlohmann::ordered_json;

ordered_json Num(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

ordered_json Array(const HotaResult::PerAlpha& values) {
  ordered_json a = ordered_json::array();
  for (double v : values) a.push_back(Num(v));
  return a;
}

const char* FormatName(FileFormat f) {
  return f == FileFormat::kFootfallCsv ? "footfall_csv" : "motchallenge";
}

const char* ConventionReference(Convention c) {
  return c == Convention::kClear
             ? "Bernardin and Stiefelhagen 2008, as py-motmetrics 1.4.0 computes it"
             : "MOTChallenge, as the official TrackEval computes it";
}

const char* MotpUnit(const ScoreReport& r) {
  if (r.criterion.space == MatchSpace::kWorld) return "m";
  return r.config.convention == Convention::kClear ? "1-iou" : "iou";
}

ordered_json SetJson(const ScoreSet& s, const ScoreReport& report) {
  const ClearMotResult& c = s.clear;
  ordered_json j;
  j["frames"] = c.num_frames;
  j["gt_rows"] = c.num_gt;
  j["track_rows"] = c.num_tracks;
  j["gt_ids"] = c.num_gt_ids;
  j["track_ids"] = c.num_track_ids;
  ordered_json& m = j["clear_mot"];
  m["mota"] = Num(c.mota);
  m["motp"] = Num(c.motp);
  m["motp_unit"] = MotpUnit(report);
  m["matches"] = c.matches;
  m["false_negatives"] = c.false_negatives;
  m["false_positives"] = c.false_positives;
  m["id_switches"] = c.id_switches;
  m["fn_ratio"] = Num(c.fn_ratio);
  m["fp_ratio"] = Num(c.fp_ratio);
  m["id_switch_ratio"] = Num(c.id_switch_ratio);
  m["recall"] = Num(c.recall);
  m["precision"] = Num(c.precision);
  m["mostly_tracked"] = c.mostly_tracked;
  m["partly_tracked"] = c.partly_tracked;
  m["mostly_lost"] = c.mostly_lost;
  m["fragmentations"] = c.fragmentations;
  const IdentityResult& i = s.identity;
  ordered_json& id = j["identity"];
  id["idf1"] = Num(i.idf1);
  id["idp"] = Num(i.idp);
  id["idr"] = Num(i.idr);
  id["idtp"] = i.idtp;
  id["idfn"] = i.idfn;
  id["idfp"] = i.idfp;
  const HotaResult& h = s.hota;
  ordered_json& hj = j["hota"];
  hj["hota"] = Num(h.hota_mean);
  hj["det_a"] = Num(h.det_a_mean);
  hj["ass_a"] = Num(h.ass_a_mean);
  hj["loc_a"] = Num(h.loc_a_mean);
  hj["det_re"] = Num(h.det_re_mean);
  hj["det_pr"] = Num(h.det_pr_mean);
  hj["ass_re"] = Num(h.ass_re_mean);
  hj["ass_pr"] = Num(h.ass_pr_mean);
  ordered_json& pa = hj["per_alpha"];
  pa["alpha"] = Array(h.alpha);
  pa["hota"] = Array(h.hota);
  pa["det_a"] = Array(h.det_a);
  pa["ass_a"] = Array(h.ass_a);
  pa["loc_a"] = Array(h.loc_a);
  pa["tp"] = h.tp;
  pa["fn"] = h.fn;
  pa["fp"] = h.fp;
  return j;
}

std::string Percent(double v) {
  if (!std::isfinite(v)) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f %%", 100.0 * v);
  return buffer;
}

std::string Fixed(double v, int digits, const char* unit) {
  if (!std::isfinite(v)) return "-";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f%s", digits, v, unit);
  return buffer;
}

void AppendShortest(std::string* out, double v) {
  char buffer[32];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out->append(buffer, ptr);
}

void AppendInt(std::string* out, std::int64_t v) {
  char buffer[24];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out->append(buffer, ptr);
}

const char* EventName(EventType t) {
  switch (t) {
    case EventType::kMatch:
      return "match";
    case EventType::kSwitch:
      return "switch";
    case EventType::kMiss:
      return "miss";
    case EventType::kFalsePositive:
      return "fp";
    case EventType::kIgnored:
      return "ignored";
  }
  return "?";
}

}  // namespace

std::string ScoreReportJson(const ScoreReport& r) {
  ordered_json j;
  j["schema"] = "footfall-score-1";
  j["ground_truth"] = {{"path", r.gt_path}, {"format", FormatName(r.gt_format)}};
  j["tracks"] = {{"path", r.tracks_path}, {"format", FormatName(r.tracks_format)}};
  j["convention"] = ConventionName(r.config.convention);
  j["convention_reference"] = ConventionReference(r.config.convention);
  ordered_json& match = j["match"];
  match["space"] = MatchSpaceName(r.criterion.space);
  if (r.criterion.space == MatchSpace::kWorld) {
    match["threshold_m"] = r.criterion.threshold_m;
    match["hota_zero_distance_m"] = r.criterion.hota_zero_distance_m;
  } else {
    match["iou_threshold"] = r.criterion.iou_threshold;
  }
  ordered_json& roi = j["roi"];
  switch (r.config.roi) {
    case RoiSource::kNone:
      roi["source"] = "none";
      break;
    case RoiSource::kGtColumn:
      roi["source"] = "gt_column";
      break;
    case RoiSource::kPolygon: {
      roi["source"] = "polygon";
      ordered_json vertices = ordered_json::array();
      for (const Eigen::Vector2d& p : r.config.roi_polygon) vertices.push_back({p.x(), p.y()});
      // In metres matching in the world, in pixels (box bottom centres) for boxes.
      roi[r.criterion.space == MatchSpace::kWorld ? "polygon_m" : "polygon_px"] = vertices;
      break;
    }
  }
  j["observable_rule"] = {{"min_returns", r.config.min_returns},
                          {"min_pixels", r.config.min_pixels},
                          {"visibility_above", r.config.visibility_above}};
  if (r.gt_format == FileFormat::kFootfallCsv) {
    j["classes"] = r.config.classes;
    j["ignore_classes"] = r.config.ignore_classes;
  } else {
    j["mot_benchmark"] = r.config.mot_benchmark;
  }
  ordered_json& scores = j["scores"];
  scores["all"] = SetJson(r.all, r);
  scores["observable"] = r.observable ? SetJson(*r.observable, r) : ordered_json(nullptr);
  if (!r.observable) j["observable_note"] = r.observable_note;
  if (r.points) {
    const PointLabelResult& p = *r.points;
    j["points"] = {{"num_points", p.num_points},
                   {"true_moving", p.true_moving},
                   {"false_moving", p.false_moving},
                   {"missed_moving", p.missed_moving},
                   {"true_static", p.true_static},
                   {"recall", Num(p.recall)},
                   {"precision", Num(p.precision)},
                   {"f1", Num(p.f1)},
                   {"static_recall", Num(p.static_recall)},
                   {"static_precision", Num(p.static_precision)},
                   {"static_f1", Num(p.static_f1)}};
  }
  return j.dump(2) + "\n";
}

std::string FormatScoreTable(const ScoreReport& r) {
  std::ostringstream out;
  const bool world = r.criterion.space == MatchSpace::kWorld;
  out << "footfall score\n";
  out << "  ground truth  " << r.gt_path << " (" << FormatName(r.gt_format) << ")\n";
  out << "  tracks        " << r.tracks_path << " (" << FormatName(r.tracks_format) << ")\n";
  out << "  convention    " << ConventionName(r.config.convention) << ": "
      << ConventionReference(r.config.convention) << "\n";
  if (world) {
    out << "  matching      world plane, distance <= " << r.criterion.threshold_m
        << " m; HOTA similarity max(0, 1 - d / " << r.criterion.hota_zero_distance_m << " m)\n";
  } else {
    out << "  matching      image boxes, IoU >= " << r.criterion.iou_threshold << "\n";
  }
  if (r.config.roi != RoiSource::kNone) {
    out << "  roi           "
        << (r.config.roi == RoiSource::kGtColumn ? "in_roi column of the ground truth" : "polygon")
        << "\n";
  }
  if (r.observable) {
    out << "  observable    >= " << r.config.min_returns << " laser returns or >= "
        << r.config.min_pixels << " visible pixels or visibility > " << r.config.visibility_above
        << "\n";
  } else {
    out << "  observable    not scored: " << r.observable_note << "\n";
  }
  out << "\n";

  std::vector<const ScoreSet*> sets{&r.all};
  if (r.observable) sets.push_back(&*r.observable);
  char line[160];
  auto row = [&](const char* label, auto value_of) {
    std::snprintf(line, sizeof line, "  %-22s", label);
    out << line;
    for (const ScoreSet* s : sets) {
      std::snprintf(line, sizeof line, "%16s", value_of(*s).c_str());
      out << line;
    }
    out << "\n";
  };
  auto count = [](std::int64_t v) { return std::to_string(v); };
  row("", [](const ScoreSet& s) { return s.name; });
  row("frames", [&](const ScoreSet& s) { return count(s.clear.num_frames); });
  row("ground-truth rows", [&](const ScoreSet& s) { return count(s.clear.num_gt); });
  row("track rows", [&](const ScoreSet& s) { return count(s.clear.num_tracks); });
  row("objects / tracks", [&](const ScoreSet& s) {
    return count(s.clear.num_gt_ids) + " / " + count(s.clear.num_track_ids);
  });
  out << "  CLEAR MOT\n";
  row("MOTA", [](const ScoreSet& s) { return Percent(s.clear.mota); });
  row("MOTP", [&](const ScoreSet& s) {
    if (world) return Fixed(s.clear.motp, 4, " m");
    return Fixed(s.clear.motp, 4,
                 r.config.convention == Convention::kClear ? " (1-IoU)" : " (IoU)");
  });
  row("FN", [&](const ScoreSet& s) { return count(s.clear.false_negatives); });
  row("FP", [&](const ScoreSet& s) { return count(s.clear.false_positives); });
  row("ID switches", [&](const ScoreSet& s) { return count(s.clear.id_switches); });
  row("FN / GT", [](const ScoreSet& s) { return Percent(s.clear.fn_ratio); });
  row("FP / GT", [](const ScoreSet& s) { return Percent(s.clear.fp_ratio); });
  row("ID switches / GT", [](const ScoreSet& s) { return Percent(s.clear.id_switch_ratio); });
  row("recall", [](const ScoreSet& s) { return Percent(s.clear.recall); });
  row("precision", [](const ScoreSet& s) { return Percent(s.clear.precision); });
  row("MT / PT / ML", [&](const ScoreSet& s) {
    return count(s.clear.mostly_tracked) + " / " + count(s.clear.partly_tracked) + " / " +
           count(s.clear.mostly_lost);
  });
  row("fragmentations", [&](const ScoreSet& s) { return count(s.clear.fragmentations); });
  out << "  identity\n";
  row("IDF1", [](const ScoreSet& s) { return Percent(s.identity.idf1); });
  row("IDP", [](const ScoreSet& s) { return Percent(s.identity.idp); });
  row("IDR", [](const ScoreSet& s) { return Percent(s.identity.idr); });
  out << "  HOTA (mean over alpha 0.05..0.95)\n";
  row("HOTA", [](const ScoreSet& s) { return Percent(s.hota.hota_mean); });
  row("DetA", [](const ScoreSet& s) { return Percent(s.hota.det_a_mean); });
  row("AssA", [](const ScoreSet& s) { return Percent(s.hota.ass_a_mean); });
  row("LocA", [](const ScoreSet& s) { return Percent(s.hota.loc_a_mean); });
  if (r.points) {
    const PointLabelResult& p = *r.points;
    out << "  moving points (" << p.num_points << " returns)\n";
    std::snprintf(line, sizeof line, "  %-22s%16s\n", "recall", Percent(p.recall).c_str());
    out << line;
    std::snprintf(line, sizeof line, "  %-22s%16s\n", "precision", Percent(p.precision).c_str());
    out << line;
    std::snprintf(line, sizeof line, "  %-22s%16s\n", "F1", Percent(p.f1).c_str());
    out << line;
  }
  return out.str();
}

void WriteEventsCsv(const ScoreReport& r, std::ostream& out) {
  std::string buffer = "set,frame,t_s,event,gt_id,track_id,previous_track_id,";
  buffer += r.criterion.space == MatchSpace::kWorld ? "distance_m\n" : "iou\n";
  std::vector<const ScoreSet*> sets{&r.all};
  if (r.observable) sets.push_back(&*r.observable);
  for (const ScoreSet* s : sets) {
    for (const FrameEvent& e : s->events) {
      buffer += s->name;
      buffer += ',';
      AppendInt(&buffer, e.frame);
      buffer += ',';
      if (std::isfinite(e.t_s)) AppendShortest(&buffer, e.t_s);
      buffer += ',';
      buffer += EventName(e.type);
      buffer += ',';
      if (e.gt_id != kNoId) AppendInt(&buffer, e.gt_id);
      buffer += ',';
      if (e.track_id != kNoId) AppendInt(&buffer, e.track_id);
      buffer += ',';
      if (e.previous_track_id != kNoId) AppendInt(&buffer, e.previous_track_id);
      buffer += ',';
      if (std::isfinite(e.value)) AppendShortest(&buffer, e.value);
      buffer += '\n';
      if (buffer.size() > (1u << 20)) {
        out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        buffer.clear();
      }
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

}  // namespace footfall
