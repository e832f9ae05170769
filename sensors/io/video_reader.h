#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "sensors/stream/camera.h"

namespace footfall {

/// Frame times of a recorded video: frame k shows t_s = start_s + k / fps, the
/// convention of footfall's own camera videos (docs/camera.md), whose first
/// frame is at t = 0.
struct VideoTiming {
  double start_s{0.0};
  /// Frames per second; unset: the rate the file declares.
  std::optional<double> fps{};
};

/// Reads a video file (MP4 and what else OpenCV's FFmpeg backend decodes) frame
/// by frame into the stream type CameraImage (RGB), for the trackers that use a
/// camera on recorded data.
///
///   VideoReader video("camera_booth.mp4", "booth", {});
///   while (std::optional<CameraImage> image = video.Next()) tracker.AddImage(*image);
class VideoReader {
 public:
  /// @throws InputError when the file is missing or cannot be decoded, or when
  /// its declared rate is unusable and `timing` gives none.
  VideoReader(const std::filesystem::path& file, std::string camera, const VideoTiming& timing);
  ~VideoReader();
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  /// The next frame, or nullopt at the end of the file.
  std::optional<CameraImage> Next();
  double fps() const { return fps_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string camera_;
  double start_s_;
  double fps_;
  std::int64_t frame_{0};
};

}  // namespace footfall
