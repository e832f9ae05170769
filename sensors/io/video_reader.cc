#include "sensors/io/video_reader.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "base/input_error.h"

namespace footfall {

struct VideoReader::Impl {
  cv::VideoCapture capture;
  cv::Mat bgr;
  cv::Mat rgb;
};

VideoReader::VideoReader(const std::filesystem::path& file, std::string camera,
                         const VideoTiming& timing)
    : impl_(std::make_unique<Impl>()), camera_(std::move(camera)), start_s_(timing.start_s) {
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file.string() + ": does not exist; expected a video file");
  }
  if (!impl_->capture.open(file.string(), cv::CAP_FFMPEG)) {
    throw InputError(file.string() + ": cannot be decoded; expected a video FFmpeg reads (MP4, ...)");
  }
  fps_ = timing.fps.value_or(impl_->capture.get(cv::CAP_PROP_FPS));
  if (!(std::isfinite(fps_) && fps_ > 0 && fps_ <= 1000)) {
    throw InputError(file.string() + ": frame rate " + std::to_string(fps_) +
                     " is unusable; expected a rate in (0, 1000] frames per second (give it "
                     "with --video-fps)");
  }
}

VideoReader::~VideoReader() = default;

std::optional<CameraImage> VideoReader::Next() {
  Impl& s = *impl_;
  if (!s.capture.read(s.bgr) || s.bgr.empty()) return std::nullopt;
  cv::cvtColor(s.bgr, s.rgb, cv::COLOR_BGR2RGB);
  CameraImage image;
  image.camera = camera_;
  image.frame = frame_;
  image.t_s = start_s_ + static_cast<double>(frame_) / fps_;
  image.width_px = s.rgb.cols;
  image.height_px = s.rgb.rows;
  const std::size_t bytes = static_cast<std::size_t>(s.rgb.cols) * s.rgb.rows * 3;
  image.rgb.resize(bytes);
  // Row by row: a cv::Mat's rows need not be contiguous.
  for (int r = 0; r < s.rgb.rows; ++r) {
    std::copy_n(s.rgb.ptr<std::uint8_t>(r), static_cast<std::size_t>(s.rgb.cols) * 3,
                image.rgb.data() + static_cast<std::size_t>(r) * s.rgb.cols * 3);
  }
  ++frame_;
  return image;
}

}  // namespace footfall
