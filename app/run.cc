#include "app/run.h"

#include <cmath>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/laser_recording.h"
#include "app/output_dir.h"
#include "app/progress.h"
#include "app/run_tracker.h"
#include "base/atomic_file.h"
#include "base/number_text.h"
#include "metrics/detections.h"
#include "metrics/report.h"
#include "metrics/score.h"
#include "render/camera_recorder.h"
#include "sim/ground_truth.h"
#include "sim/world.h"

namespace footfall {

namespace {

void WriteJson(const std::filesystem::path& file, const nlohmann::ordered_json& json) {
  AtomicFile out(file);
  out.stream() << json.dump(2) << "\n";
  out.Commit();
}

// How long the world keeps its past during a run (the cameras' exposure).
constexpr double kHistoryS = 1.0;

// A score, or "undefined" where metrics.json has null: MOTA without ground
// truth in the region of interest, MOTP without a single match.
std::string ScoreText(double value, const char* unit) {
  if (!std::isfinite(value)) return "undefined";
  std::ostringstream s;
  s << value << unit;
  return s.str();
}

// Scores the run's tracks against its ground truth as `footfall score` does by
// default (CLEAR MOT at 0.5 m, region of interest from gt.csv's in_roi), into
// metrics.json; returns the one-line summary.
std::string ScoreRun(const std::filesystem::path& dir) {
  const DetectionTable gt = ReadDetections(dir / "gt.csv", TableRole::kGroundTruth);
  const DetectionTable tracks = ReadDetections(dir / "tracks.csv", TableRole::kTracks);
  ScoreConfig config;
  config.roi = RoiSource::kGtColumn;
  ScoreReport report = Score(gt, tracks, config);
  // Named within the run folder: the staging folder they were read from is gone
  // once the run is published.
  report.gt_path = "gt.csv";
  report.tracks_path = "tracks.csv";
  AtomicFile out(dir / "metrics.json");
  out.stream() << ScoreReportJson(report);
  out.Commit();
  return "MOTA " + ScoreText(report.all.clear.mota, "") + ", MOTP " +
         ScoreText(report.all.clear.motp, " m") + ", IDF1 " +
         ScoreText(report.all.identity.idf1, "");
}

}  // namespace

std::string RunSummary::Describe() const {
  const double rtf = simulated_s / std::max(wall_s, 1e-9);
  std::ostringstream s;
  s << "footfall: simulated " << simulated_s << " s in " << std::round(wall_s * 100) / 100
    << " s wall (" << FixedText(rtf, rtf < 10.0 ? 1 : 0)  // 0.3x, not 0x
    << "x real time): "
    << persons << " persons (at most " << max_persons_at_once << " at once), " << vehicles
    << " vehicles\n"
    << "footfall: results in " << out_dir.string() << "/: gt.csv (" << gt_rows << " rows, "
    << frames << " frames), scenario.yaml, run.json, timing.json";
  for (const std::string& file : outputs) s << ", " << file;
  s << "\n";
  if (!score.empty()) {
    s << "footfall: " << tracks << " tracks in tracks.csv, scored in metrics.json: " << score
      << "\n";
  }
  return s.str();
}

RunSummary RunScenario(const Scenario& scenario, const RunOptions& options) {
  OutputDir out(options.out_dir);
  Progress progress(scenario.name, scenario.duration_s);

  {
    AtomicFile resolved(out.staging() / "scenario.yaml");
    resolved.stream() << "# Resolved by footfall run: every key, defaults filled in.\n"
                      << WriteYaml(scenario);
    resolved.Commit();
  }

  World world({scenario.crowd, scenario.bodies, scenario.gait}, scenario.seed,
              scenario.duration_s, out.staging());
  LaserRecording lasers(scenario, out.staging());
  RunTracker tracker(scenario);
  std::vector<std::unique_ptr<CameraRecorder>> cameras;
  std::vector<std::string> camera_names;  // of cameras[i]
  std::vector<std::string> count_columns = lasers.count_columns();
  for (const SensorSpec& spec : scenario.sensors) {
    if (spec.type != "camera") continue;
    // The pose as the calibration has it (a Tsai block brings its own).
    const Eigen::Isometry3d X_WC =
        MakeCameraCalibration(spec.camera, spec.pose.ToIsometry()).X_WC;
    cameras.push_back(std::make_unique<CameraRecorder>(scenario.scene, spec.camera, X_WC,
                                                       spec.name, scenario.seed, out.staging()));
    camera_names.push_back(spec.name);
    count_columns.push_back("pixels_" + spec.name);
  }
  std::vector<std::map<int, int>> pixels(cameras.size());
  AtomicFile gt_file(out.staging() / "gt.csv");
  GroundTruthWriter gt(&gt_file.stream(), scenario.roi, count_columns);

  RunSummary summary;
  const double rate_hz = scenario.evaluation.rate_hz;
  // Frames k = 0..n at t = k / rate, never accumulated (STYLE.md, 4); the small
  // tolerance keeps the last frame when duration * rate is whole.
  const int last_frame = static_cast<int>(std::floor(scenario.duration_s * rate_hz + 1e-9));
  for (int k = 0; k <= last_frame; ++k) {
    const double t_s = k / rate_hz;
    world.AdvanceTo(t_s);
    if (!lasers.empty() && k > 0) tracker.Feed(lasers.Step(world, (k - 1) / rate_hz, t_s));
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      CameraRecorder& camera = *cameras[c];
      while (camera.FrameTime(camera.frames()) <= t_s) {
        camera.Frame(world, camera.FrameTime(camera.frames()));
        tracker.FeedImage(camera_names[c], camera.latest().image);
        pixels[c].clear();
        for (const PersonInImage& p : camera.latest().persons) pixels[c][p.id] = p.pixels;
      }
    }
    const std::vector<AgentState> agents = world.StateAt(t_s);
    GroundTruthWriter::Counts counts;
    for (const std::map<int, int>& c : lasers.counts()) counts.push_back(&c);
    for (const std::map<int, int>& c : pixels) counts.push_back(&c);
    gt.WriteFrame(k, t_s, agents, counts);
    int persons = 0;
    for (const AgentState& a : agents) persons += a.cls == AgentClass::kPerson;
    summary.max_persons_at_once = std::max(summary.max_persons_at_once, persons);
    // A camera's motion blur looks back over its exposure (well under a second).
    world.ForgetBefore(t_s - kHistoryS);
    progress.Update(t_s);
  }
  gt_file.Commit();
  lasers.Commit();
  for (auto& camera : cameras) camera->Finish();
  if (!tracker.empty()) {
    summary.tracks = tracker.Finish(scenario, out.staging());
    summary.score = ScoreRun(out.staging());
  }

  summary.out_dir = out.target();
  summary.frames = static_cast<std::size_t>(last_frame) + 1;
  summary.gt_rows = gt.rows();
  summary.persons = world.persons_seen();
  summary.vehicles = world.vehicles_seen();
  summary.simulated_s = scenario.duration_s;
  summary.laser_frames = lasers.frames();
  summary.laser_firings = lasers.firings();
  summary.outputs = lasers.files();
  for (const SensorSpec& spec : scenario.sensors) {
    if (spec.type != "camera") continue;
    summary.outputs.push_back(CameraVideoFile(spec.name, spec.camera));
    if (spec.camera.write_ground_truth_images) {
      summary.outputs.push_back("camera_" + spec.name + "_gt/");
    }
  }

  nlohmann::ordered_json run;
  run["footfall_version"] = "0.1.0";
  run["scenario"] = scenario.name;
  run["seed"] = scenario.seed;
  run["duration_s"] = scenario.duration_s;
  run["evaluation_rate_hz"] = rate_hz;
  run["frames"] = summary.frames;
  run["gt_rows"] = summary.gt_rows;
  run["persons"] = summary.persons;
  run["vehicles"] = summary.vehicles;
  run["max_persons_at_once"] = summary.max_persons_at_once;
  run["laser_frames"] = summary.laser_frames;
  run["laser_firings"] = summary.laser_firings;
  run["tracker"] = scenario.tracker.type;
  if (!tracker.empty()) run["tracks"] = summary.tracks;
  WriteJson(out.staging() / "run.json", run);

  summary.wall_s = progress.elapsed_s();
  nlohmann::ordered_json timing;
  timing["wall_s"] = summary.wall_s;
  timing["realtime_factor"] = summary.simulated_s / std::max(summary.wall_s, 1e-9);
  WriteJson(out.staging() / "timing.json", timing);

  out.Commit();
  return summary;
}

}  // namespace footfall
