#pragma once

// Drawing helpers shared by the recorder and the pictures of a run. This header
// exposes OpenCV types: it is for render's own sources and tests only.

#include <array>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "sensors/stream/body_ellipse.h"
#include "sensors/stream/camera.h"

namespace footfall::overlay {

/// A distinct, stable colour per id (BGR), the same in every picture of a run.
cv::Scalar IdColour(long long id);

/// The image as a BGR cv::Mat (a copy), for drawing and VideoWriter.
cv::Mat ToBgr(const CameraImage& image);

/// Draws Cui's body ellipse (the convention of BodyEllipse is cv::ellipse's).
void DrawEllipse(cv::Mat* bgr, const BodyEllipse& e, const cv::Scalar& colour, int thickness);

/// How AtomicVideo encodes.
enum class VideoCodec {
  /// H.264 (fourcc avc1) when OpenCV's FFmpeg backend has an encoder for it,
  /// else MPEG-4 part 2 (mp4v), for an .mp4 target: small and lossy, at the
  /// bitrate OpenCV's FFmpeg writer chooses (it offers no control of it,
  /// opencv/opencv#8961).
  kH264,
  /// FFV1 (fourcc FFV1, BGRA), for an .avi target: lossless, every frame reads
  /// back bit-identical through cv::VideoCapture. AVI rather than Matroska:
  /// FFmpeg's Matroska muxer writes a random segment id, so two equal runs
  /// would not give byte-identical files.
  kFfv1,
};

/// Writes a video frame by frame into a temporary file beside `target`,
/// renamed to `target` on Commit(); destroyed without Commit it removes the
/// temporary file (as base/atomic_file.h does for text). The container
/// follows `target`'s extension (.mp4 for kH264, .avi for kFfv1).
class AtomicVideo {
 public:
  AtomicVideo(std::filesystem::path target, double fps, int width_px, int height_px,
              VideoCodec codec = VideoCodec::kH264);
  ~AtomicVideo();
  AtomicVideo(const AtomicVideo&) = delete;
  AtomicVideo& operator=(const AtomicVideo&) = delete;

  void Write(const cv::Mat& bgr);
  /// @throws InputError when the video could not be written.
  void Commit();
  const std::string& codec() const { return codec_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::string codec_;
  struct Writer;  // cv::VideoWriter, kept out of this header
  std::unique_ptr<Writer> writer_;
  int frames_{0};
  bool committed_{false};
};

/// Writes a PNG atomically: 8-bit BGR or any image cv::imencode takes (16-bit
/// grey for depth). @throws InputError when it cannot be written.
void WritePng(const std::filesystem::path& target, const cv::Mat& bgr);

}  // namespace footfall::overlay
