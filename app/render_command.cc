#include "app/render_command.h"

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <system_error>

#include "app/scenario.h"
#include "base/input_error.h"
#include "metrics/detections.h"
#include "render/camera_config.h"
#include "render/hdl_points.h"
#include "render/run_pictures.h"
#include "sensors/io/scan_log.h"
#include "sim/world.h"

namespace footfall {

namespace {

// Persons of a footfall CSV (all rows when the file has no class column).
std::vector<TrackPoint> PersonRows(const DetectionTable& table) {
  std::vector<TrackPoint> out;
  for (const Detection& d : table.rows) {
    if (table.has_class && d.class_id >= 0 && table.class_names[d.class_id] != "person") continue;
    if (!table.has_world || !table.has_t) continue;
    out.push_back({d.t_s, d.id, d.x_m, d.y_m});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const TrackPoint& a, const TrackPoint& b) { return a.t_s < b.t_s; });
  return out;
}

// A folder for SUMO's files while the world is re-created, removed afterwards.
class ScratchDir {
 public:
  explicit ScratchDir(const std::filesystem::path& parent)
      : path_(parent / (".render-world-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

std::vector<std::filesystem::path> RenderRun(const RenderOptions& options) {
  const std::filesystem::path scenario_file = options.run_dir / "scenario.yaml";
  const std::filesystem::path gt_file = options.run_dir / "gt.csv";
  if (!std::filesystem::is_regular_file(scenario_file) ||
      !std::filesystem::is_regular_file(gt_file)) {
    throw InputError(options.run_dir.string() +
                     ": not a run folder; expected scenario.yaml and gt.csv from footfall run");
  }
  const Scenario scenario = LoadScenario(scenario_file);
  RunPictureInputs in;
  in.scene = scenario.scene;
  in.roi = scenario.roi;
  in.duration_s = scenario.duration_s;
  in.ground_truth = PersonRows(ReadFootfallCsv(gt_file, TableRole::kGroundTruth));
  const std::filesystem::path tracks_file = options.run_dir / "tracks.csv";
  if (std::filesystem::is_regular_file(tracks_file)) {
    in.tracks = PersonRows(ReadFootfallCsv(tracks_file, TableRole::kTracks));
  }
  // Laser returns from every LD-A scan log of the run (lda_NAME.csv) ...
  for (const auto& entry : std::filesystem::directory_iterator(options.run_dir)) {
    const std::string file_name = entry.path().filename().string();
    if (!entry.is_regular_file() || !file_name.starts_with("lda_") ||
        entry.path().extension() != ".csv") {
      continue;
    }
    for (const LaserScan& scan : ReadScanLog(entry.path())) {
      for (const LaserReturn& r : scan.returns) {
        if (r.has_return) {
          in.laser.push_back({r.t_s, r.p_W.x(), r.p_W.y(), r.label.kind, r.label.id});
        }
      }
    }
  }
  // And from every HDL-64E capture (hdl_NAME.pcap, .labels, .yaml), height-
  // filtered and thinned (render/hdl_points.h), placed by the sensor's pose (or
  // its moving mount's, at each return's time).
  for (const auto& entry : std::filesystem::directory_iterator(options.run_dir)) {
    const std::string file_name = entry.path().filename().string();
    if (!entry.is_regular_file() || !file_name.starts_with("hdl_") ||
        entry.path().extension() != ".pcap") {
      continue;
    }
    const std::string name = entry.path().stem().string().substr(4);
    const auto spec = std::find_if(
        scenario.sensors.begin(), scenario.sensors.end(),
        [&](const SensorSpec& s) { return s.type == "hdl64e" && s.name == name; });
    if (spec == scenario.sensors.end()) {
      throw InputError(entry.path().string() + ": the run's scenario.yaml has no hdl64e sensor '" +
                       name + "'; expected the capture of one of its sensors");
    }
    std::filesystem::path labels = entry.path();
    labels.replace_extension(".labels");
    if (!std::filesystem::is_regular_file(labels)) labels.clear();
    std::filesystem::path yaml = entry.path();
    yaml.replace_extension(".yaml");
    AppendHdlPoints(entry.path(), labels, yaml, spec->pose.ToIsometry(), spec->Trajectory(),
                    &in.laser);
  }
  std::stable_sort(in.laser.begin(), in.laser.end(),
                   [](const LaserPoint& a, const LaserPoint& b) { return a.t_s < b.t_s; });
  const std::filesystem::path out =
      options.out_dir.empty() ? options.run_dir / "render" : options.out_dir;
  std::filesystem::create_directories(out);
  std::vector<std::filesystem::path> written;

  WriteBirdsEyeVideo(out / "birdseye.mp4", in, scenario.evaluation.rate_hz);
  written.push_back(out / "birdseye.mp4");
  WriteDensityMap(out / "density.png", in);
  written.push_back(out / "density.png");
  if (!in.laser.empty()) {
    WriteLaserDensityMap(out / "density_laser.png", in);
    written.push_back(out / "density_laser.png");
  }
  WriteSpaceTime(out / "spacetime.png", in);
  written.push_back(out / "spacetime.png");
  if (!options.camera) return written;

  // The cameras of the scenario at their poses, with their own keys.
  struct Camera {
    std::string name;
    CameraConfig config;
    Eigen::Isometry3d X_WS;
  };
  std::vector<Camera> cameras;
  for (const SensorSpec& s : scenario.sensors) {
    if (s.type == "camera") cameras.push_back({s.name, s.camera, s.pose.ToIsometry()});
  }
  if (cameras.empty()) {
    cameras.push_back({"auto", CameraConfig{}, AutomaticCameraPose(in, CameraConfig{})});
  }
  for (const Camera& c : cameras) {
    // The resolved scenario re-creates the run's world exactly (same seed).
    const ScratchDir scratch(out);
    World world({scenario.crowd, scenario.bodies, scenario.gait}, scenario.seed,
                scenario.duration_s, scratch.path());
    const std::filesystem::path file = out / ("camera_" + c.name + ".mp4");
    WriteCameraVideo(file, world, in, c.config, MakeCameraCalibration(c.config, c.X_WS), c.name,
                     scenario.seed);
    written.push_back(file);
  }
  return written;
}

void AddRenderCommand(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  auto no_camera = std::make_shared<bool>(false);
  CLI::App* render = app.add_subcommand(
      "render",
      "Draw a finished run: the camera view with ground-truth ellipses and tracks (one MP4 per\n"
      "camera; an automatic camera when the scenario has none), a bird's-eye MP4 of the laser\n"
      "returns (LD-A and HDL-64E), ground truth and tracks, a density map and a space-time\n"
      "picture (PNG). Writes into\n"
      "RUN_DIR/render unless --out is given (docs/camera.md).");
  render->add_option("RUN_DIR", options->run_dir, "Output folder of footfall run")->required();
  render->add_option("--out", options->out_dir, "Folder for the pictures (default RUN_DIR/render)");
  render->add_flag("--no-camera", *no_camera,
                   "Skip the camera videos (they re-run the crowd, the slow part)");
  render->callback([options, no_camera] {
    RenderOptions o = *options;
    o.camera = !*no_camera;
    for (const std::filesystem::path& p : RenderRun(o)) std::cout << "wrote " << p.string() << "\n";
  });
}

}  // namespace footfall
