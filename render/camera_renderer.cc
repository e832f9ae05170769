#include "render/camera_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "base/random.h"
#include "render/rasterizer.h"
#include "render/scene_mesh.h"

namespace footfall {

namespace {
// Sky colour of the colour pass (chosen: an overcast grey-blue).
constexpr std::array<std::uint8_t, 3> kSky{170, 190, 210};
// The canvas may grow to this multiple of the image per side before strong
// distortion is cut off (a fisheye's border would need an infinite pinhole).
constexpr double kMaxCanvasScale = 3.0;
}  // namespace

HitLabel CameraFrame::label(int u, int v) const {
  return DecodeInstance(instance[static_cast<std::size_t>(v) * image.width_px + u]);
}

struct CameraRenderer::Impl {
  CameraIntrinsics canvas;
  int offset_u_px{0};  // canvas pixel = undistorted image pixel + offset
  int offset_v_px{0};
  std::unique_ptr<Rasterizer> rasterizer;
  RenderMesh dynamic;
  // Per-frame buffers, kept (see Render).
  std::vector<std::uint8_t> rgb, codes;
  std::vector<float> depth;
  cv::Mat sum, as_float, colour, noise, remapped_colour, remapped_codes, remapped_depth;
  cv::Mat map_u, map_v;  // CV_32F, output pixel -> canvas pixel; empty without distortion
  std::mt19937_64 noise_rng;
  int static_triangles{0};
};

CameraRenderer::CameraRenderer(const SceneConfig& scene, const CameraConfig& config,
                               const CameraCalibration& calibration, std::string name,
                               std::uint64_t master_seed)
    : config_(config),
      calibration_(calibration),
      name_(std::move(name)),
      impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  const CameraIntrinsics& k = calibration_.intrinsics;
  s.canvas = k;
  if (!calibration_.distortion.IsZero()) {
    // Where the border of the output image comes from in the undistorted
    // pinhole image: the canvas covers it, plus a pixel for interpolation.
    double u_min = 0, u_max = k.width_px - 1, v_min = 0, v_max = k.height_px - 1;
    auto cover = [&](double u, double v) {
      const Eigen::Vector2d p = calibration_.UndistortPixel({u, v});
      u_min = std::min(u_min, p.x());
      u_max = std::max(u_max, p.x());
      v_min = std::min(v_min, p.y());
      v_max = std::max(v_max, p.y());
    };
    for (int u = 0; u < k.width_px; ++u) {
      cover(u, -0.5);
      cover(u, k.height_px - 0.5);
    }
    for (int v = 0; v < k.height_px; ++v) {
      cover(-0.5, v);
      cover(k.width_px - 0.5, v);
    }
    const double max_grow_u = kMaxCanvasScale * k.width_px,
                 max_grow_v = kMaxCanvasScale * k.height_px;
    s.offset_u_px = static_cast<int>(std::ceil(std::min(max_grow_u, -u_min))) + 1;
    s.offset_v_px = static_cast<int>(std::ceil(std::min(max_grow_v, -v_min))) + 1;
    s.canvas.width_px =
        s.offset_u_px + static_cast<int>(std::ceil(std::min(max_grow_u + k.width_px, u_max))) + 2;
    s.canvas.height_px =
        s.offset_v_px + static_cast<int>(std::ceil(std::min(max_grow_v + k.height_px, v_max))) + 2;
    s.canvas.cx_px += s.offset_u_px;
    s.canvas.cy_px += s.offset_v_px;
    s.map_u.create(k.height_px, k.width_px, CV_32F);
    s.map_v.create(k.height_px, k.width_px, CV_32F);
    for (int v = 0; v < k.height_px; ++v) {
      for (int u = 0; u < k.width_px; ++u) {
        const Eigen::Vector2d p = calibration_.UndistortPixel({double(u), double(v)});
        s.map_u.at<float>(v, u) = static_cast<float>(p.x() + s.offset_u_px);
        s.map_v.at<float>(v, u) = static_cast<float>(p.y() + s.offset_v_px);
      }
    }
  }
  s.rasterizer = std::make_unique<Rasterizer>(s.canvas);
  const RenderMesh static_mesh = BuildStaticMesh(scene);
  s.static_triangles = static_mesh.num_triangles();
  s.rasterizer->SetStatic(static_mesh);
  s.noise_rng = DeriveRng(master_seed, "sensor/" + name_ + "/noise");
}

CameraRenderer::~CameraRenderer() = default;

int CameraRenderer::num_static_triangles() const { return impl_->static_triangles; }

CameraFrame CameraRenderer::Render(const World& world, std::int64_t frame, double t_s) {
  CameraFrame f;
  Render(world, frame, t_s, &f);
  return f;
}

void CameraRenderer::Render(const World& world, std::int64_t frame, double t_s, CameraFrame* out) {
  Impl& s = *impl_;
  CameraFrame& f = *out;
  const CameraIntrinsics& k = calibration_.intrinsics;
  const int W = s.canvas.width_px, H = s.canvas.height_px;
  const bool distorted = !s.map_u.empty();

  // Colour: the mean of the sub-frames, in float. Every buffer is kept from
  // frame to frame: fresh multi-megabyte allocations cost more in page faults
  // than the rasterisation itself.
  const int n = config_.motion_blur_subframes;
  for (int j = 0; j < n; ++j) {
    const double t_j =
        n == 1 ? t_s : std::max(0.0, t_s - config_.exposure_s * (n - 1 - j) / (n - 1));
    s.dynamic.Clear();
    AppendAgents(world, t_j, &s.dynamic);
    s.rasterizer->SetDynamic(s.dynamic);
    s.rasterizer->Draw(calibration_.X_WC, Rasterizer::Pass::kColour, kSky, &s.rgb, nullptr);
    const cv::Mat view(H, W, CV_8UC3, s.rgb.data());
    if (j == 0) {
      view.convertTo(s.sum, CV_32FC3);
    } else {
      view.convertTo(s.as_float, CV_32FC3);
      s.sum += s.as_float;
    }
  }
  s.sum.convertTo(s.colour, CV_32FC3, config_.gain / n);

  // Instance codes and depth at t_s: the last sub-frame (j = n - 1) was posed at
  // t_s and is still uploaded.
  s.rasterizer->Draw(calibration_.X_WC, Rasterizer::Pass::kInstance, kSky, &s.codes, &s.depth);
  const cv::Mat code_image(H, W, CV_8UC3, s.codes.data());
  const cv::Mat depth_image(H, W, CV_32F, s.depth.data());

  cv::Mat out_colour = s.colour, out_codes = code_image, out_depth = depth_image;
  if (distorted) {
    cv::remap(s.colour, s.remapped_colour, s.map_u, s.map_v, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
              cv::Scalar(kSky[0], kSky[1], kSky[2]) * config_.gain);
    cv::remap(code_image, s.remapped_codes, s.map_u, s.map_v, cv::INTER_NEAREST,
              cv::BORDER_CONSTANT, cv::Scalar(0, 0, 0));
    cv::remap(depth_image, s.remapped_depth, s.map_u, s.map_v, cv::INTER_NEAREST,
              cv::BORDER_CONSTANT, cv::Scalar(std::numeric_limits<float>::infinity()));
    out_colour = s.remapped_colour;
    out_codes = s.remapped_codes;
    out_depth = s.remapped_depth;
  }
  if (config_.noise_sigma > 0.0) {
    // OpenCV's generator (multiply-with-carry, Ziggurat normals) fills the
    // image several times faster than std::normal_distribution; it is seeded
    // per frame from the sensor's own stream, so frames stay reproducible.
    cv::RNG rng(s.noise_rng());
    s.noise.create(k.height_px, k.width_px, CV_32FC3);
    rng.fill(s.noise, cv::RNG::NORMAL, 0.0, config_.noise_sigma);
    out_colour += s.noise;
  }

  f.image.camera = name_;
  f.image.frame = frame;
  f.image.t_s = t_s;
  f.image.width_px = k.width_px;
  f.image.height_px = k.height_px;
  const std::size_t pixels = static_cast<std::size_t>(k.width_px) * k.height_px;
  f.image.rgb.resize(pixels * 3);
  cv::Mat image(k.height_px, k.width_px, CV_8UC3, f.image.rgb.data());
  out_colour.convertTo(image, CV_8UC3);  // rounds and saturates
  f.instance.resize(pixels);
  f.depth_m.resize(pixels);
  struct Box {
    int count{0}, u0{std::numeric_limits<int>::max()}, v0{std::numeric_limits<int>::max()}, u1{-1},
        v1{-1};
  };
  std::map<int, Box> boxes;
  Box* last = nullptr;  // runs of one person along a row: one map lookup per run
  int last_id = -1;
  for (int v = 0; v < k.height_px; ++v) {
    const std::uint8_t* c = out_codes.ptr<std::uint8_t>(v);
    const float* d = out_depth.ptr<float>(v);
    for (int u = 0; u < k.width_px; ++u) {
      const std::uint32_t code =
          (std::uint32_t{c[3 * u]} << 16) | (std::uint32_t{c[3 * u + 1]} << 8) | c[3 * u + 2];
      const std::size_t i = static_cast<std::size_t>(v) * k.width_px + u;
      f.instance[i] = code;
      f.depth_m[i] = d[u];
      const HitLabel label = DecodeInstance(code);
      if (label.kind != HitKind::kPerson) continue;
      if (label.id != last_id) {
        last = &boxes[label.id];
        last_id = label.id;
      }
      Box& b = *last;
      ++b.count;
      b.u0 = std::min(b.u0, u);
      b.v0 = std::min(b.v0, v);
      b.u1 = std::max(b.u1, u);
      b.v1 = std::max(b.v1, v);
    }
  }
  f.persons.clear();
  for (const AgentState& a : world.StateAt(t_s)) {
    if (a.cls != AgentClass::kPerson) continue;
    PersonInImage p;
    p.id = a.id;
    if (auto it = boxes.find(a.id); it != boxes.end()) {
      const Box& b = it->second;
      p.pixels = b.count;
      p.bb_left_px = b.u0 - 0.5;
      p.bb_top_px = b.v0 - 0.5;
      p.bb_width_px = b.u1 - b.u0 + 1;
      p.bb_height_px = b.v1 - b.v0 + 1;
    }
    p.ellipse =
        ComputeBodyEllipse(calibration_, a.p_W, config_.ellipse_height_m, config_.ellipse_width_m);
    f.persons.push_back(p);
  }
}

}  // namespace footfall
