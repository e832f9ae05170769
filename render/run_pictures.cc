#include "render/run_pictures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sensors/stream/body_ellipse.h"
#include "render/camera_renderer.h"
#include "render/overlay.h"

namespace footfall {

namespace {

using ById = std::map<long long, std::vector<TrackPoint>>;

ById GroupById(const std::vector<TrackPoint>& points) {
  ById out;
  for (const TrackPoint& p : points) out[p.id].push_back(p);
  return out;  // each list keeps the input's time order
}

// The points of one id with t in (t_s - window_s, t_s].
std::pair<std::size_t, std::size_t> Window(const std::vector<TrackPoint>& points, double t_s,
                                           double window_s) {
  const auto by_t = [](const TrackPoint& p, double t) { return p.t_s < t; };
  const auto end = std::upper_bound(points.begin(), points.end(), t_s,
                                    [](double t, const TrackPoint& p) { return t < p.t_s; });
  const auto begin = std::lower_bound(points.begin(), end, t_s - window_s + 1e-9, by_t);
  return {static_cast<std::size_t>(begin - points.begin()),
          static_cast<std::size_t>(end - points.begin())};
}

// A point is "present" at t when its id has a row at most this long before t.
constexpr double kPresent_s = 0.5;

struct Bounds {
  double x0{std::numeric_limits<double>::infinity()}, y0{x0};
  double x1{-std::numeric_limits<double>::infinity()}, y1{x1};
  void Add(double x, double y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
  bool empty() const { return !(x1 >= x0); }
};

Bounds SceneBounds(const RunPictureInputs& in) {
  Bounds b;
  for (const TrackPoint& p : in.ground_truth) b.Add(p.x_m, p.y_m);
  for (const TrackPoint& p : in.tracks) b.Add(p.x_m, p.y_m);
  for (const Eigen::Vector2d& p : in.roi) b.Add(p.x(), p.y());
  if (b.empty()) {
    for (const WallConfig& w : in.scene.walls) {
      b.Add(w.from_m.x(), w.from_m.y());
      b.Add(w.to_m.x(), w.to_m.y());
    }
    for (const BoxConfig& x : in.scene.boxes) b.Add(x.center_m.x(), x.center_m.y());
  }
  if (b.empty()) {
    b.Add(-10, -10);
    b.Add(10, 10);
  }
  const double margin_m = 2.0;
  b.x0 -= margin_m;
  b.y0 -= margin_m;
  b.x1 += margin_m;
  b.y1 += margin_m;
  return b;
}

// World metres to top-view pixels (north up).
struct TopView {
  Bounds b;
  double px_per_m{1.0};
  int width_px{0}, height_px{0};

  TopView(const Bounds& bounds, double longest_side_px) : b(bounds) {
    px_per_m = longest_side_px / std::max(b.x1 - b.x0, b.y1 - b.y0);
    // Even sizes: H.264 in MP4 needs them.
    width_px = 2 * static_cast<int>(std::ceil(0.5 * (b.x1 - b.x0) * px_per_m));
    height_px = 2 * static_cast<int>(std::ceil(0.5 * (b.y1 - b.y0) * px_per_m));
  }
  cv::Point2f operator()(double x, double y) const {
    return {static_cast<float>((x - b.x0) * px_per_m), static_cast<float>((b.y1 - y) * px_per_m)};
  }
};

void DrawFootprints(cv::Mat* image, const TopView& view, const RunPictureInputs& in,
                    const cv::Scalar& colour) {
  const double s = view.px_per_m;
  auto thick = [&](double m) { return std::max(1, static_cast<int>(std::lround(m * s))); };
  for (const WallConfig& w : in.scene.walls) {
    cv::line(*image, view(w.from_m.x(), w.from_m.y()), view(w.to_m.x(), w.to_m.y()), colour,
             thick(w.thickness_m));
  }
  for (const BoxConfig& x : in.scene.boxes) {
    const cv::RotatedRect r(view(x.center_m.x(), x.center_m.y()),
                            cv::Size2f(x.size_m.x() * s, x.size_m.y() * s),
                            static_cast<float>(-x.yaw_deg));
    cv::Point2f corners[4];
    r.points(corners);
    std::vector<cv::Point> polygon(corners, corners + 4);
    cv::fillConvexPoly(*image, polygon, colour);
  }
  for (const PillarConfig& p : in.scene.pillars) {
    cv::circle(*image, view(p.center_m.x(), p.center_m.y()), thick(p.radius_m), colour, cv::FILLED);
  }
  for (const FenceConfig& f : in.scene.fences) {
    cv::line(*image, view(f.from_m.x(), f.from_m.y()), view(f.to_m.x(), f.to_m.y()), colour, 1);
  }
  for (const TreeConfig& t : in.scene.trees) {
    cv::circle(*image, view(t.center_m.x(), t.center_m.y()), thick(t.crown_radius_m), colour, 1);
    cv::circle(*image, view(t.center_m.x(), t.center_m.y()), thick(t.trunk_radius_m), colour,
               cv::FILLED);
  }
  if (in.roi.size() >= 3) {
    std::vector<cv::Point> polygon;
    for (const Eigen::Vector2d& p : in.roi) polygon.push_back(view(p.x(), p.y()));
    cv::polylines(*image, polygon, true, cv::Scalar(0, 200, 255), 1, cv::LINE_AA);
  }
}

void DrawGrid(cv::Mat* image, const TopView& view) {
  const cv::Scalar grid(40, 40, 40);
  for (double x = std::ceil(view.b.x0); x <= view.b.x1; x += 1.0) {
    cv::line(*image, view(x, view.b.y0), view(x, view.b.y1), grid, 1);
  }
  for (double y = std::ceil(view.b.y0); y <= view.b.y1; y += 1.0) {
    cv::line(*image, view(view.b.x0, y), view(view.b.x1, y), grid, 1);
  }
}

int Frames(double duration_s, double fps) {
  return static_cast<int>(std::floor(duration_s * fps + 1e-9)) + 1;
}

}  // namespace

void WriteBirdsEyeVideo(const std::filesystem::path& file, const RunPictureInputs& in, double fps) {
  const TopView view(SceneBounds(in), 800.0);
  cv::Mat background(view.height_px, view.width_px, CV_8UC3, cv::Scalar(20, 20, 20));
  DrawGrid(&background, view);
  DrawFootprints(&background, view, in, cv::Scalar(140, 140, 140));
  const ById gt = GroupById(in.ground_truth), tracks = GroupById(in.tracks);
  overlay::AtomicVideo video(file, fps, view.width_px, view.height_px);
  const int radius_px = std::max(2, static_cast<int>(std::lround(0.25 * view.px_per_m)));
  for (int k = 0; k < Frames(in.duration_s, fps); ++k) {
    const double t_s = k / fps;
    cv::Mat frame = background.clone();
    // The returns of the last frame interval, coloured by what they hit.
    const auto first = std::lower_bound(in.laser.begin(), in.laser.end(), t_s - 1.0 / fps + 1e-9,
                                        [](const LaserPoint& p, double t) { return p.t_s < t; });
    for (auto it = first; it != in.laser.end() && it->t_s <= t_s; ++it) {
      const cv::Scalar colour = it->kind == HitKind::kPerson    ? overlay::IdColour(it->id)
                                : it->kind == HitKind::kVehicle ? cv::Scalar(255, 200, 120)
                                : it->kind == HitKind::kStatic  ? cv::Scalar(90, 90, 90)
                                                                : cv::Scalar(255, 255, 255);
      const cv::Point2f q = view(it->x_m, it->y_m);
      cv::rectangle(frame, cv::Rect(static_cast<int>(q.x) - 1, static_cast<int>(q.y) - 1, 2, 2),
                    colour, cv::FILLED);
    }
    for (const auto& [id, points] : gt) {
      const auto [begin, end] = Window(points, t_s, 3.0);
      if (begin == end) continue;
      const cv::Scalar colour = overlay::IdColour(id);
      for (std::size_t i = begin + 1; i < end; ++i) {
        cv::line(frame, view(points[i - 1].x_m, points[i - 1].y_m),
                 view(points[i].x_m, points[i].y_m), colour * 0.6, 1, cv::LINE_AA);
      }
      const TrackPoint& p = points[end - 1];
      if (t_s - p.t_s <= kPresent_s) {
        // A ring, so that the returns on the person's legs stay visible.
        cv::circle(frame, view(p.x_m, p.y_m), radius_px, colour, 2, cv::LINE_AA);
      }
    }
    for (const auto& [id, points] : tracks) {
      const auto [begin, end] = Window(points, t_s, 3.0);
      if (begin == end) continue;
      const cv::Scalar colour = overlay::IdColour(id);
      for (std::size_t i = begin + 1; i < end; ++i) {
        cv::line(frame, view(points[i - 1].x_m, points[i - 1].y_m),
                 view(points[i].x_m, points[i].y_m), colour, 3, cv::LINE_AA);
      }
      const TrackPoint& p = points[end - 1];
      if (t_s - p.t_s <= kPresent_s) {
        cv::drawMarker(frame, view(p.x_m, p.y_m), cv::Scalar(255, 255, 255), cv::MARKER_CROSS,
                       2 * radius_px + 4, 2);
      }
    }
    cv::putText(frame,
                "t = " + std::to_string(t_s).substr(0, std::to_string(t_s).find('.') + 2) + " s",
                {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    video.Write(frame);
  }
  video.Commit();
}

namespace {

constexpr double kCell_m = 0.1;

// A density grid of kCell_m cells over the pictures' bounds.
struct Grid {
  Bounds b;
  int w{0}, h{0};
  cv::Mat value;  // CV_64F

  explicit Grid(const Bounds& bounds) : b(bounds) {
    w = static_cast<int>(std::ceil((b.x1 - b.x0) / kCell_m));
    h = static_cast<int>(std::ceil((b.y1 - b.y0) / kCell_m));
    value = cv::Mat(h, w, CV_64F, cv::Scalar(0));
  }
  void Add(double x, double y, double v) {
    const int i = static_cast<int>(std::floor((x - b.x0) / kCell_m));
    const int j = static_cast<int>(std::floor((b.y1 - y) / kCell_m));
    if (i >= 0 && i < w && j >= 0 && j < h) value.at<double>(j, i) += v;
  }
  // Log colour scale (TURBO), black where empty, footprints in white, 800 px.
  void Write(const std::filesystem::path& file, const RunPictureInputs& in,
             const std::string& caption) const {
    double max_value = 0.0;
    cv::minMaxLoc(value, nullptr, &max_value);
    cv::Mat scaled;
    cv::log(value + 1.0, scaled);
    scaled.convertTo(scaled, CV_8U, max_value > 0.0 ? 255.0 / std::log(max_value + 1.0) : 0.0);
    cv::Mat colour;
    cv::applyColorMap(scaled, colour, cv::COLORMAP_TURBO);
    colour.setTo(cv::Scalar(0, 0, 0), value == 0.0);
    const double zoom = std::max(1.0, 800.0 / std::max(w, h));
    cv::resize(colour, colour, cv::Size(), zoom, zoom, cv::INTER_NEAREST);
    // The same metres-to-pixels as the zoomed cells: zoom / kCell_m pixels per metre.
    const TopView view(b, zoom / kCell_m * std::max(b.x1 - b.x0, b.y1 - b.y0));
    DrawFootprints(&colour, view, in, cv::Scalar(255, 255, 255));
    const std::string max_text = std::to_string(max_value);
    cv::putText(colour, caption + ", log scale, max " + max_text.substr(0, 5) + " per 10 cm cell",
                {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    overlay::WritePng(file, colour);
  }
};

bool Moving(HitKind kind) { return kind == HitKind::kPerson || kind == HitKind::kVehicle; }

}  // namespace

void WriteDensityMap(const std::filesystem::path& file, const RunPictureInputs& in) {
  Grid grid(SceneBounds(in));
  // Each row stands for the interval to the next sample time of the file,
  // spread along the segment to the id's next row (so that a walker leaves a
  // continuous trail, not one dot per sample).
  std::vector<double> times;
  for (const TrackPoint& p : in.ground_truth) times.push_back(p.t_s);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  const double dt_s = times.size() >= 2 ? times[1] - times[0] : 1.0;
  for (const auto& [id, list] : GroupById(in.ground_truth)) {
    for (std::size_t k = 0; k < list.size(); ++k) {
      const TrackPoint& p = list[k];
      const bool joined = k + 1 < list.size() && list[k + 1].t_s - p.t_s <= 1.5 * dt_s;
      if (!joined) {
        grid.Add(p.x_m, p.y_m, dt_s);
        continue;
      }
      const TrackPoint& q = list[k + 1];
      const int steps = std::max(
          1,
          static_cast<int>(std::ceil(std::hypot(q.x_m - p.x_m, q.y_m - p.y_m) / (0.2 * kCell_m))));
      for (int i = 0; i < steps; ++i) {
        const double f = (i + 0.5) / steps;
        grid.Add(p.x_m + f * (q.x_m - p.x_m), p.y_m + f * (q.y_m - p.y_m), dt_s / steps);
      }
    }
  }
  grid.Write(file, in, "ground-truth occupancy (s)");
}

void WriteLaserDensityMap(const std::filesystem::path& file, const RunPictureInputs& in) {
  Grid grid(SceneBounds(in));
  for (const LaserPoint& p : in.laser) {
    if (Moving(p.kind)) grid.Add(p.x_m, p.y_m, 1.0);
  }
  grid.Write(file, in, "moving laser points (returns on persons and vehicles)");
}

void WriteSpaceTime(const std::filesystem::path& file, const RunPictureInputs& in) {
  const Bounds b = SceneBounds(in);
  const double extent_m = std::max(b.x1 - b.x0, b.y1 - b.y0);
  const double duration_s = std::max(in.duration_s, 1e-3);
  const double m_per_s = extent_m / duration_s;  // time axis as tall as the ground is wide
  // Axonometric: ground axes at +-30 degrees, time straight up.
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  auto project = [&](double x, double y, double t) {
    const double X = x - b.x0, Y = y - b.y0;
    return Eigen::Vector2d((X - Y) * c, -((X + Y) * s + t * m_per_s));
  };
  Bounds screen;
  for (const double x : {b.x0, b.x1}) {
    for (const double y : {b.y0, b.y1}) {
      for (const double t : {0.0, duration_s}) {
        const Eigen::Vector2d p = project(x, y, t);
        screen.Add(p.x(), p.y());
      }
    }
  }
  const int size_px = 900, margin_px = 30;
  const double scale =
      (size_px - 2 * margin_px) / std::max(screen.x1 - screen.x0, screen.y1 - screen.y0);
  auto pixel = [&](double x, double y, double t) {
    const Eigen::Vector2d p = project(x, y, t);
    return cv::Point2f(static_cast<float>(margin_px + (p.x() - screen.x0) * scale),
                       static_cast<float>(margin_px + (p.y() - screen.y0) * scale));
  };
  const int width_px = static_cast<int>(2 * margin_px + (screen.x1 - screen.x0) * scale);
  const int height_px = static_cast<int>(2 * margin_px + (screen.y1 - screen.y0) * scale);
  cv::Mat image(height_px, width_px, CV_8UC3, cv::Scalar(255, 255, 255));
  // The cube's edges.
  const cv::Scalar edge(160, 160, 160);
  for (const double t : {0.0, duration_s}) {
    cv::line(image, pixel(b.x0, b.y0, t), pixel(b.x1, b.y0, t), edge, 1, cv::LINE_AA);
    cv::line(image, pixel(b.x1, b.y0, t), pixel(b.x1, b.y1, t), edge, 1, cv::LINE_AA);
    cv::line(image, pixel(b.x1, b.y1, t), pixel(b.x0, b.y1, t), edge, 1, cv::LINE_AA);
    cv::line(image, pixel(b.x0, b.y1, t), pixel(b.x0, b.y0, t), edge, 1, cv::LINE_AA);
  }
  for (const double x : {b.x0, b.x1}) {
    for (const double y : {b.y0, b.y1}) {
      cv::line(image, pixel(x, y, 0), pixel(x, y, duration_s), edge, 1, cv::LINE_AA);
    }
  }
  const cv::Scalar text(60, 60, 60);
  cv::putText(image, "x", pixel(b.x1, b.y0, 0) + cv::Point2f(6, 6), cv::FONT_HERSHEY_SIMPLEX, 0.6,
              text, 1, cv::LINE_AA);
  cv::putText(image, "y", pixel(b.x0, b.y1, 0) + cv::Point2f(-16, 6), cv::FONT_HERSHEY_SIMPLEX, 0.6,
              text, 1, cv::LINE_AA);
  cv::putText(image, "t = " + std::to_string(static_cast<int>(duration_s)) + " s",
              pixel(b.x1, b.y0, duration_s) + cv::Point2f(-60, -8), cv::FONT_HERSHEY_SIMPLEX, 0.6,
              text, 1, cv::LINE_AA);
  auto draw = [&](const std::vector<TrackPoint>& points, bool coloured) {
    for (const auto& [id, list] : GroupById(points)) {
      const cv::Scalar colour = coloured ? overlay::IdColour(id) : cv::Scalar(150, 150, 150);
      for (std::size_t i = 1; i < list.size(); ++i) {
        // A gap (an id that left and came back) is not joined.
        if (list[i].t_s - list[i - 1].t_s > 1.0) continue;
        cv::line(image, pixel(list[i - 1].x_m, list[i - 1].y_m, list[i - 1].t_s),
                 pixel(list[i].x_m, list[i].y_m, list[i].t_s), colour, coloured ? 2 : 1,
                 cv::LINE_AA);
      }
    }
  };
  // Moving laser points as dots in their person's colour, at most 200,000.
  std::size_t moving = 0;
  for (const LaserPoint& p : in.laser) moving += Moving(p.kind);
  const std::size_t stride = std::max<std::size_t>(1, moving / 200000);
  std::size_t n = 0;
  for (const LaserPoint& p : in.laser) {
    if (!Moving(p.kind) || n++ % stride != 0) continue;
    const cv::Scalar colour = overlay::IdColour(p.id) * 0.5 + cv::Scalar(128, 128, 128);
    const cv::Point2f q = pixel(p.x_m, p.y_m, p.t_s);
    image.at<cv::Vec3b>(std::clamp(static_cast<int>(q.y), 0, image.rows - 1),
                        std::clamp(static_cast<int>(q.x), 0, image.cols - 1)) =
        cv::Vec3b(static_cast<std::uint8_t>(colour[0]), static_cast<std::uint8_t>(colour[1]),
                  static_cast<std::uint8_t>(colour[2]));
  }
  draw(in.ground_truth, in.tracks.empty());
  draw(in.tracks, true);
  overlay::WritePng(file, image);
}

void WriteCameraVideo(const std::filesystem::path& file, World& world, const RunPictureInputs& in,
                      const CameraConfig& config, const CameraCalibration& calibration,
                      const std::string& name, std::uint64_t master_seed) {
  CameraRenderer renderer(in.scene, config, calibration, name, master_seed);
  overlay::AtomicVideo video(file, config.fps, calibration.intrinsics.width_px,
                             calibration.intrinsics.height_px);
  const ById tracks = GroupById(in.tracks);
  const bool with_tracks = !tracks.empty();
  CameraFrame f;
  for (int k = 0; k < Frames(in.duration_s, config.fps); ++k) {
    const double t_s = k / config.fps;
    world.AdvanceTo(t_s);
    renderer.Render(world, k, t_s, &f);
    world.ForgetBefore(t_s - config.exposure_s - 1.0);
    cv::Mat bgr = overlay::ToBgr(f.image);
    for (const PersonInImage& p : f.persons) {
      if (!p.ellipse) continue;
      overlay::DrawEllipse(&bgr, *p.ellipse,
                           with_tracks ? cv::Scalar(255, 255, 255) : overlay::IdColour(p.id),
                           with_tracks ? 1 : 2);
    }
    for (const auto& [id, points] : tracks) {
      const auto [begin, end] = Window(points, t_s, 10.0);
      if (begin == end || t_s - points[end - 1].t_s > kPresent_s) continue;
      const cv::Scalar colour = overlay::IdColour(id);
      std::vector<cv::Point> curve;
      for (std::size_t i = begin; i < end; ++i) {
        const auto uv = calibration.Project({points[i].x_m, points[i].y_m, 0.0});
        if (uv && std::abs(uv->x()) < 1e5 && std::abs(uv->y()) < 1e5) {
          curve.emplace_back(static_cast<int>(std::lround(uv->x())),
                             static_cast<int>(std::lround(uv->y())));
        }
      }
      cv::polylines(bgr, curve, false, colour, 2, cv::LINE_AA);
      const TrackPoint& last = points[end - 1];
      if (const auto e = ComputeBodyEllipse(calibration, {last.x_m, last.y_m},
                                            config.ellipse_height_m, config.ellipse_width_m)) {
        overlay::DrawEllipse(&bgr, *e, colour, 2);
      }
    }
    video.Write(bgr);
  }
  video.Commit();
}

Eigen::Isometry3d AutomaticCameraPose(const RunPictureInputs& in, const CameraConfig& config) {
  const Bounds b = SceneBounds(in);
  const double pitch = 35.0 * std::numbers::pi / 180.0;
  const double f_px =
      FocalLengthFromDiagonalFov(config.width_px, config.height_px, config.diagonal_fov_deg);
  const double half_v = std::atan(0.5 * config.height_px / f_px);
  // The optical axis meets the ground at the area's centre, and the near edge
  // is seen at 80% of the lower half field of view: with horizontal distance
  // D to the centre and height h, h = D tan(pitch) and
  // h = (D - depth / 2) tan(pitch + 0.8 half_v).
  const double depth_m = b.y1 - b.y0;
  const double a = std::tan(pitch + 0.8 * half_v), c = std::tan(pitch);
  const double D = 0.5 * depth_m * a / (a - c);
  PoseConfig pose;
  pose.position_m = {0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1) - D, D * c};
  pose.pitch_deg = 35.0;
  pose.yaw_deg = 90.0;
  return pose.ToIsometry();
}

}  // namespace footfall
