#include "render/ground_truth_images.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <system_error>

#include "base/input_error.h"
#include "render/overlay.h"

namespace footfall {

namespace {
std::string FrameName(const char* prefix, std::int64_t frame) {
  char name[48];
  std::snprintf(name, sizeof name, "%s_%06lld.png", prefix, static_cast<long long>(frame));
  return name;
}
}  // namespace

std::uint16_t DepthMillimetres(float depth_m) {
  if (!std::isfinite(depth_m)) return 0;
  // At least 1: a surface is never confused with the sky (the near plane is
  // 5 cm away anyway).
  return static_cast<std::uint16_t>(std::clamp(std::lround(1000.0 * depth_m), 1L, 65535L));
}

GroundTruthImageWriter::GroundTruthImageWriter(const std::filesystem::path& out_dir,
                                               const std::string& camera_name)
    : target_(out_dir / ("camera_" + camera_name + "_gt")),
      temporary_(out_dir / (".camera_" + camera_name + "_gt.tmp-" + std::to_string(::getpid()))) {
  std::error_code error;
  std::filesystem::remove_all(temporary_, error);
  std::filesystem::create_directories(temporary_, error);
  if (error) {
    throw InputError(temporary_.string() + ": cannot create the folder (" + error.message() + ")");
  }
}

GroundTruthImageWriter::~GroundTruthImageWriter() {
  if (committed_) return;
  std::error_code ignored;
  std::filesystem::remove_all(temporary_, ignored);
}

void GroundTruthImageWriter::Write(const CameraFrame& f) {
  const int w = f.image.width_px, h = f.image.height_px;
  // OpenCV writes channels in B, G, R order: R (the file's first channel)
  // holds the code's high byte.
  cv::Mat instance(h, w, CV_8UC3);
  cv::Mat depth(h, w, CV_16U);
  for (int v = 0; v < h; ++v) {
    auto* bgr = instance.ptr<std::uint8_t>(v);
    auto* mm = depth.ptr<std::uint16_t>(v);
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const std::uint32_t code = f.instance[i];
      bgr[3 * u] = static_cast<std::uint8_t>(code);
      bgr[3 * u + 1] = static_cast<std::uint8_t>(code >> 8);
      bgr[3 * u + 2] = static_cast<std::uint8_t>(code >> 16);
      mm[u] = DepthMillimetres(f.depth_m[i]);
    }
  }
  overlay::WritePng(temporary_ / FrameName("instance", f.image.frame), instance);
  overlay::WritePng(temporary_ / FrameName("depth", f.image.frame), depth);
}

void GroundTruthImageWriter::Commit() {
  std::error_code error;
  std::filesystem::remove_all(target_, error);
  if (!error) std::filesystem::rename(temporary_, target_, error);
  if (error) {
    throw InputError(target_.string() + ": cannot be written (" + error.message() + ")");
  }
  committed_ = true;
}

}  // namespace footfall
