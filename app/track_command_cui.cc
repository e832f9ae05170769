#include "app/track_command_cui.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <set>
#include <string>

#include "app/output_dir.h"
#include "app/placed_scanners_yaml.h"
#include "app/pose_option.h"
#include "base/archive.h"
#include "base/input_error.h"
#include "sensors/io/ros_laser_bag.h"
#include "sensors/io/camera_calibration_io.h"
#include "sensors/io/scan_log.h"
#include "sensors/io/video_reader.h"
#include "trackers/cui/cui_fusion_tracker.h"
#include "trackers/cui/cui_laser_tracker.h"
#include "trackers/tracks.h"

namespace footfall {
namespace {

// Wall seconds spent in the calls it times, summed: the tracker's share of a
// loop that also decodes video.
class TimeSpent {
 public:
  template <class F>
  void Add(F&& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  double s() const { return s_; }

 private:
  double s_{0.0};
};

// "--scanner-pose NAME=X,Y,Z[,YAW_DEG]": that scanner's scans as if recorded
// with that pose, their world points placed by it from the sensor frame.
void SetScannerPose(const std::string& option, std::vector<LaserScan>* scans) {
  const std::size_t equals = option.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw InputError("--scanner-pose: '" + option + "'; expected NAME=X,Y,Z[,YAW_DEG]");
  }
  const std::string name = option.substr(0, equals);
  const Eigen::Isometry3d X_WS =
      ParsePoseOption("--scanner-pose " + name, option.substr(equals + 1));
  std::set<std::string> names;
  bool found = false;
  for (LaserScan& scan : *scans) {
    names.insert(scan.sensor_name);
    if (scan.sensor_name != name) continue;
    found = true;
    scan.X_WS = X_WS;
    for (LaserReturn& r : scan.returns) {
      if (r.has_return) r.p_W = X_WS * r.p_S;
    }
  }
  if (!found) {
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    throw InputError("--scanner-pose: no scanner '" + name + "' in the input; its scanners: " +
                     known);
  }
}

std::vector<LaserScan> LoadScans(const TrackCuiOptions& o) {
  if (o.bag.empty() == o.scan_logs.empty()) {
    throw InputError(
        "track cui: give either --bag FILE or --scan-log FILE..., not both or neither");
  }
  if (!o.topics.empty() && o.bag.empty()) throw InputError("track cui: --topic needs --bag");
  std::vector<LaserScan> scans;
  if (!o.bag.empty()) {
    // Several topics: one scanner each, on one clock.
    scans = o.topics.size() > 1
                ? ReadRosLaserBagTopics(o.bag, o.topics)
                : ReadRosLaserBag(o.bag, {.topic = o.topics.empty() ? "" : o.topics.front()});
  } else {
    for (const std::string& file : o.scan_logs) {
      std::vector<LaserScan> log = ReadScanLog(file);
      scans.insert(scans.end(), std::make_move_iterator(log.begin()),
                   std::make_move_iterator(log.end()));
    }
  }
  if (scans.empty()) throw InputError("track cui: the input holds no scans");
  for (const std::string& option : o.scanner_poses) SetScannerPose(option, &scans);
  // Several scanners interleaved by the end of each scan, as the tracker wants.
  std::stable_sort(scans.begin(), scans.end(),
                   [](const LaserScan& a, const LaserScan& b) { return a.t_end_s < b.t_end_s; });
  return scans;
}

// The first scanner's scan rate: the median time between its scans.
double ScanRateHz(const std::vector<LaserScan>& scans) {
  const int first = scans.front().sensor_id;
  std::vector<double> starts, gaps;
  for (const LaserScan& s : scans) {
    if (s.sensor_id == first) starts.push_back(s.t_start_s);
  }
  for (std::size_t i = 1; i < starts.size(); ++i) gaps.push_back(starts[i] - starts[i - 1]);
  if (gaps.empty()) return CuiLaserConfig{}.frame_rate_hz;
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  const double gap_s = gaps[gaps.size() / 2];
  if (!(gap_s > 0)) return CuiLaserConfig{}.frame_rate_hz;
  // To 0.1 Hz: stamps jitter, and 10.03 Hz is the same device as 10 Hz.
  return std::clamp(std::round(10.0 / gap_s) / 10.0, 0.1, 1000.0);
}

// The configuration file's keys: the laser subsystem's, and with a video the
// fusion's beside them (as a scenario's tracker: block has them).
struct TrackCuiConfig {
  CuiLaserConfig laser;
  CuiFusionConfig fusion;
  bool with_video{false};
  void Serialize(Archive& a) {
    laser.Serialize(a);
    if (with_video) fusion.Serialize(a);
  }
};

// Laser scans and video frames to the fusion in time order, as they would
// arrive live: a scan when it ends, a frame at its time.
std::vector<Track> RunFusion(const TrackCuiOptions& o, const TrackCuiConfig& config,
                             const std::vector<LaserScan>& scans, int* frames,
                             TimeSpent* tracking, std::string* diagnostics) {
  const CameraCalibrationFile calibration = ReadCameraCalibration(o.camera_calibration);
  if (!calibration.has_pose) {
    throw InputError(o.camera_calibration +
                     ": has no world_from_camera; expected the camera's pose in the world, "
                     "as the fusion projects the laser's feet positions into the image");
  }
  VideoTiming timing;
  timing.start_s = o.video_start_s;
  timing.fps = o.video_fps;
  VideoReader video(o.video, "camera", timing);
  CuiFusionTracker tracker(
      config.laser, config.fusion, calibration.calibration,
      o.vision_only ? CuiFusionSources::kVisionOnly : CuiFusionSources::kLaserAndVision);
  std::size_t next_scan = 0;
  for (std::optional<CameraImage> image = video.Next(); image; image = video.Next()) {
    tracking->Add([&] {
      while (next_scan < scans.size() && scans[next_scan].t_end_s <= image->t_s) {
        tracker.AddScan(scans[next_scan++]);
      }
      tracker.AddImage(std::move(*image));
    });
    ++*frames;
  }
  std::vector<Track> tracks;
  tracking->Add([&] {
    for (; next_scan < scans.size(); ++next_scan) tracker.AddScan(scans[next_scan]);
    tracks = tracker.Finish();
  });
  *diagnostics = "relinks: " + std::to_string(tracker.relinks()) +
                 "\nconflicts: " + std::to_string(tracker.conflicts()) + "\n" +
                 PlacedScannersYaml(tracker.placed_scanners());
  return tracks;
}

}  // namespace

int RunTrackCui(const TrackCuiOptions& o) {
  if (o.out.empty()) throw InputError("track cui: --out DIR is required");
  if (o.video.empty() != o.camera_calibration.empty()) {
    throw InputError("track cui: --video and --camera-calibration go together (the fusion "
                     "needs both)");
  }
  if (o.vision_only && o.video.empty()) {
    throw InputError("track cui: --vision-only needs --video and --camera-calibration");
  }
  TimeSpent reading;
  std::vector<LaserScan> scans;
  reading.Add([&] { scans = LoadScans(o); });
  TrackCuiConfig config;
  config.with_video = !o.video.empty();
  config.laser.frame_rate_hz = ScanRateHz(scans);
  // Read over the data's defaults: keys absent from the file keep them.
  Archive archive =
      o.config.empty()
          ? Archive::ForReadingText("{}", "--set", std::filesystem::current_path(), o.overrides)
          : Archive::ForReading(o.config, o.overrides);
  archive.ReadRoot(&config);

  int frames = 0;
  std::vector<Track> tracks;
  TimeSpent tracking;
  std::string diagnostics;
  if (config.with_video) {
    tracks = RunFusion(o, config, scans, &frames, &tracking, &diagnostics);
  } else {
    tracking.Add([&] {
      CuiLaserTracker tracker(config.laser);
      for (const LaserScan& s : scans) tracker.AddScan(s);
      tracks = tracker.Finish();
      diagnostics = PlacedScannersYaml(tracker.placed_scanners());
    });
  }
  const double duration_s = scans.back().t_end_s - scans.front().t_start_s;

  OutputDir out(o.out);
  {
    std::ofstream csv(out.staging() / "tracks.csv");
    WriteTracksCsv(csv, tracks, o.rate_hz.value_or(config.laser.frame_rate_hz),
                   scans.back().t_end_s);
    std::ofstream yaml(out.staging() / "cui.yaml");
    yaml << WriteYaml(config);
    // What the run took: reading the scans, and the tracker alone (video decoding
    // not counted), against the recording's duration (docs/benchmarks.md).
    std::ofstream run(out.staging() / "cui_run.yaml");
    run << "duration_s: " << duration_s << "\nscans: " << scans.size()
        << "\nvideo_frames: " << frames << "\ntracks: " << tracks.size()
        << "\nread_scans_s: " << reading.s() << "\ntrack_s: " << tracking.s()
        << "\nrealtime_factor: " << duration_s / tracking.s() << "\n"
        << diagnostics;
    if (!csv || !yaml || !run) {
      throw InputError(o.out + ": cannot write tracks.csv, cui.yaml and cui_run.yaml");
    }
  }
  out.Commit();
  std::cout << "track cui: " << scans.size() << " scans over " << scans.back().t_end_s
            << " s, frame rate " << config.laser.frame_rate_hz << " Hz";
  if (config.with_video) {
    std::cout << ", " << frames << " video frames ("
              << (o.vision_only ? "vision only" : "laser + vision fusion") << ")";
  }
  std::cout << ": " << tracks.size() << " tracks in " << tracking.s() << " s ("
            << duration_s / tracking.s() << "x real time) -> "
            << (std::filesystem::path(o.out) / "tracks.csv").string() << "\n";
  return static_cast<int>(tracks.size());
}

void AddTrackCuiCommand(CLI::App& track) {
  auto options = std::make_shared<TrackCuiOptions>();
  CLI::App* cmd = track.add_subcommand(
      "cui",
      "People tracking after Cui et al. 2005 (docs/cui.md) on recorded 2D scans: a ROS 1 bag\n"
      "of sensor_msgs/LaserScan or footfall LD-A scan logs; laser-only, or fused with a\n"
      "calibrated camera's video (--video, --camera-calibration). Writes tracks.csv, cui.yaml\n"
      "and cui_run.yaml (time spent, real-time factor).");
  cmd->add_option("--bag", options->bag, "ROS 1 bag with sensor_msgs/LaserScan messages");
  cmd->add_option("--topic", options->topics,
                  "LaserScan topic (default: the bag's only one); several: one scanner each");
  cmd->add_option("--scan-log", options->scan_logs, "footfall LD-A scan log(s), one per scanner");
  cmd->add_option("--scanner-pose", options->scanner_poses,
                  "NAME=X,Y,Z[,YAW_DEG]: scanner NAME's pose instead of the recorded one "
                  "(its points placed by it; register_scanners=true refines it)");
  cmd->add_option("--video", options->video,
                  "Recorded video of a calibrated camera: runs the laser + vision fusion");
  cmd->add_option("--camera-calibration", options->camera_calibration,
                  "The video's camera calibration with its pose (OpenCV FileStorage YAML, as "
                  "footfall run writes camera_NAME.yaml)");
  cmd->add_option("--video-start-s", options->video_start_s,
                  "Time of the video's first frame on the scans' clock (default 0)");
  cmd->add_option("--video-fps", options->video_fps,
                  "Frames per second (default: the rate the file declares)");
  cmd->add_flag("--vision-only", options->vision_only,
               "With --video: the vision-only variant (the laser only detects new people)");
  cmd->add_option("--rate", options->rate_hz,
                  "tracks.csv frame rate in Hz (default: the tracker's; give a ground truth's "
                  "rate, e.g. 10 for footfall's gt.csv, to score against it)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--config", options->config,
                  "YAML with CuiLaserConfig keys, and with --video CuiFusionConfig's (docs/cui.md)");
  cmd->add_option("--set", options->overrides, "override a configuration key: key=value");
  cmd->add_option("--out", options->out, "output folder (created or replaced)")->required();
  cmd->callback([options] { RunTrackCui(*options); });
}

}  // namespace footfall
