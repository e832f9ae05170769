#include "render/overlay.h"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <system_error>
#include <vector>

#include "base/input_error.h"

namespace footfall::overlay {

cv::Scalar IdColour(long long id) {
  // Hues spaced by the golden angle, full saturation: neighbouring ids differ.
  const double hue = std::fmod(static_cast<double>(id) * 137.50776405, 360.0);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue / 2.0, 230, 255));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return cv::Scalar(c[0], c[1], c[2]);
}

cv::Mat ToBgr(const CameraImage& image) {
  cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
              const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

void DrawEllipse(cv::Mat* bgr, const BodyEllipse& e, const cv::Scalar& colour, int thickness) {
  // Far outside the image cv::ellipse draws nothing useful and can be slow.
  if (std::abs(e.x_px) > 1e5 || std::abs(e.y_px) > 1e5 || e.w_px > 1e5 || e.h_px > 1e5) return;
  cv::ellipse(*bgr,
              cv::RotatedRect(cv::Point2f(e.x_px, e.y_px), cv::Size2f(e.w_px, e.h_px),
                              static_cast<float>(e.theta_deg)),
              colour, thickness, cv::LINE_AA);
}

struct AtomicVideo::Writer {
  cv::VideoWriter video;
};

AtomicVideo::AtomicVideo(std::filesystem::path target, double fps, int width_px, int height_px,
                         VideoCodec codec)
    : target_(std::move(target)) {
  // The container follows the extension, so the temporary name keeps it.
  temporary_ = target_.parent_path() / ("." + target_.stem().string() + ".tmp-" +
                                        std::to_string(::getpid()) + target_.extension().string());
  writer_ = std::make_unique<Writer>();
  const cv::Size size(width_px, height_px);
  const std::vector<const char*> codecs =
      codec == VideoCodec::kFfv1 ? std::vector{"FFV1"} : std::vector{"avc1", "mp4v"};
  for (const char* name : codecs) {
    const int fourcc = cv::VideoWriter::fourcc(name[0], name[1], name[2], name[3]);
    if (writer_->video.open(temporary_.string(), cv::CAP_FFMPEG, fourcc, fps, size)) {
      codec_ = name;
      break;
    }
  }
  if (codec_.empty()) {
    throw InputError(target_.string() + ": cannot open a video writer (" +
                     (codec == VideoCodec::kFfv1 ? "FFV1" : "neither avc1 nor mp4v") +
                     "); expected OpenCV with its FFmpeg backend");
  }
}

AtomicVideo::~AtomicVideo() {
  writer_.reset();
  if (!committed_) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void AtomicVideo::Write(const cv::Mat& bgr) {
  writer_->video.write(bgr);
  ++frames_;
}

void AtomicVideo::Commit() {
  writer_->video.release();
  std::error_code error;
  if (frames_ == 0 || !std::filesystem::is_regular_file(temporary_, error)) {
    throw InputError(target_.string() + ": the video has no frames or was not written");
  }
  std::filesystem::rename(temporary_, target_, error);
  if (error) {
    throw InputError(target_.string() + ": cannot be written (" + error.message() + ")");
  }
  committed_ = true;
}

void WritePng(const std::filesystem::path& target, const cv::Mat& bgr) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", bgr, bytes)) {
    throw InputError(target.string() + ": cannot encode the PNG picture");
  }
  const std::filesystem::path temporary =
      target.parent_path() /
      ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw InputError(target.string() + ": cannot be written");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) throw InputError(target.string() + ": cannot be written (" + error.message() + ")");
}

}  // namespace footfall::overlay
