#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace footfall {

/// `footfall track cui (--bag FILE [--topic T]... | --scan-log FILE...) [--scanner-pose
/// NAME=X,Y,Z[,YAW_DEG]]... [--video FILE --camera-calibration FILE [--video-start-s S]
/// [--video-fps F] [--vision-only]] [--config cui.yaml] [--set key=value]... --out DIR`:
/// runs the tracker of Cui et al. 2005
/// (trackers/cui, docs/cui.md) on recorded scans, without the simulator: a ROS 1
/// bag of sensor_msgs/LaserScan (one scanner per topic, in its own frame) or footfall's own
/// LD-A scan logs (one file per scanner, world frame); laser-only, or with a
/// video and its camera's calibration (pose included) the laser + vision fusion,
/// or with --vision-only its vision-only variant (CuiFusionSources::kVisionOnly).
/// --scanner-pose replaces the pose of the scanner NAME (the scan log's `sensor`,
/// the bag's frame_id) and with it its points' world coordinates, as a pose
/// measured on site would (register_scanners then refines it).
/// Writes DIR/tracks.csv (docs/formats.md, sampled at --rate, by default the
/// tracker's frame rate, over the recording), DIR/cui.yaml (the resolved configuration) and
/// DIR/cui_run.yaml (seconds spent reading the scans and in the tracker alone, the
/// tracker's real-time factor over the recording, and with register_scanners each
/// scanner's given and found pose). Unless
/// the configuration sets frame_rate_hz, it is the first scanner's scan rate.
/// Registers `cui` under `footfall track` (app/track_command.cc).
void AddTrackCuiCommand(CLI::App& track);

/// What the command does, for tests: returns the number of tracks written.
/// @throws InputError for bad files, flags and configuration values.
struct TrackCuiOptions {
  std::string bag{};                     ///< --bag
  std::vector<std::string> topics{};     ///< --topic: one scanner each
  std::vector<std::string> scan_logs{};  ///< --scan-log
  std::vector<std::string> scanner_poses{};  ///< --scanner-pose NAME=X,Y,Z[,YAW_DEG]
  std::string video{};                   ///< --video: runs the fusion
  std::string camera_calibration{};      ///< --camera-calibration
  double video_start_s{0.0};             ///< --video-start-s
  std::optional<double> video_fps{};     ///< --video-fps
  bool vision_only{false};               ///< --vision-only
  std::optional<double> rate_hz{};       ///< --rate (default: the tracker's frame rate)
  std::string config{};                  ///< --config
  std::vector<std::string> overrides{};  ///< --set
  std::string out{};                     ///< --out
};
int RunTrackCui(const TrackCuiOptions& options);

}  // namespace footfall
