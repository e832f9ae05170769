#pragma once

// Hand-built 2D laser scenes for the Cui tracker's tests: ideal walkers whose
// feet alternate steps, a straight wall, and single-row scanners that cast
// their beams at them analytically (no simulator), so that every answer can be
// worked out by hand.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "sensors/stream/laser_return.h"
#include "tests/trackers/ray_cast_2d.h"

namespace footfall::testing {

/// A walker on a straight line at constant speed with a rigid alternating gait
/// and no double support: each foot stands for `step_s`, then swings for
/// `step_s`, moving 2 * speed * step_s forward, while the other stands. The
/// feet sit `half_width_m` left and right of the line, and their midpoint is
/// exactly start + velocity * t (derivation: with foot phase u = t / step_s +
/// foot, n = floor(u), a foot stands at n for even n and swings from n - 1 to
/// n + 1 for odd n, in units of v step_s; the two feet then average to
/// t / step_s - 1/2 in every phase, hence the half-step shift below).
struct Walker {
  Eigen::Vector2d start_W{0.0, 0.0};
  Eigen::Vector2d velocity_W{1.3, 0.0};
  double step_s{0.35};
  double half_width_m{0.1};

  Eigen::Vector2d Body(double t_s) const { return start_W + velocity_W * t_s; }
  Eigen::Vector2d Foot(int foot, double t_s) const {
    const Eigen::Vector2d dir = velocity_W.normalized();
    const Eigen::Vector2d left(-dir.y(), dir.x());
    const double u = t_s / step_s + foot;
    const double n = std::floor(u);
    const bool swinging = static_cast<long>(n) % 2 != 0;
    const double along = swinging ? (n - 1 + 2 * (u - n)) : n;
    // Foot 1 runs one step ahead in phase: shifting it back one step and both
    // half a step forward makes their midpoint Body(t) in every phase.
    const double shift = foot - 0.5;
    return start_W + velocity_W * step_s * (along - shift) +
           (foot == 0 ? 1.0 : -1.0) * half_width_m * left;
  }
};

/// A scanner standing still in the plane, 16 cm up, with LD-A beams by default.
struct Scanner {
  int id{0};
  Eigen::Vector2d p_W{0.0, 0.0};
  double yaw_deg{90.0};  ///< +x_S in world, counter-clockwise from +x_W
  int num_beams{1080};
  double fov_deg{270.0};
  double rate_hz{30.0};
  double phase_s{0.0};
  double scan_duration_s{0.025};
};

struct Wall {
  Eigen::Vector2d from_W, to_W;
};

/// What the scanners see: walkers' feet (circles of `foot_radius_m` at ankle
/// height) and walls. `noise_sigma_m` adds Gaussian range noise from `rng`.
struct Scene {
  std::vector<Walker> walkers;
  std::vector<Wall> walls;
  double foot_radius_m{0.06};
  double max_range_m{70.0};
  double noise_sigma_m{0.0};
};

/// The four sides of the axis-aligned box [x0, x1] x [y0, y1] as walls.
inline void AddBox(Scene* scene, double x0, double y0, double x1, double y1) {
  scene->walls.push_back({{x0, y0}, {x1, y0}});
  scene->walls.push_back({{x1, y0}, {x1, y1}});
  scene->walls.push_back({{x1, y1}, {x0, y1}});
  scene->walls.push_back({{x0, y1}, {x0, y0}});
}

inline std::optional<double> RaySegment(const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                                        const Wall& w) {
  return RaySegment(o, d, w.from_W, w.to_W);
}

/// Scan `index` of `scanner`, every beam cast at its own firing time.
inline LaserScan CastScan(const Scene& scene, const Scanner& scanner, std::int64_t index,
                          std::mt19937* rng = nullptr) {
  LaserScan scan;
  scan.sensor_id = scanner.id;
  scan.sensor_name = "s" + std::to_string(scanner.id);
  scan.index = index;
  scan.t_start_s = scanner.phase_s + static_cast<double>(index) / scanner.rate_hz;
  scan.t_end_s = scan.t_start_s + scanner.scan_duration_s;
  const double yaw = scanner.yaw_deg * std::numbers::pi / 180.0;
  scan.X_WS = Eigen::Translation3d(scanner.p_W.x(), scanner.p_W.y(), 0.16) *
              Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  const double inc = scanner.fov_deg / scanner.num_beams;
  scan.angle_min_deg = -0.5 * scanner.fov_deg + 0.5 * inc;
  scan.angle_increment_deg = inc;
  std::normal_distribution<double> noise(0.0, scene.noise_sigma_m);
  for (int j = 0; j < scanner.num_beams; ++j) {
    LaserReturn r;
    r.beam = j;
    r.t_s = scan.t_start_s + scanner.scan_duration_s * j / (scanner.num_beams - 1);
    r.azimuth_deg = scan.angle_min_deg + j * inc;
    const double a = r.azimuth_deg * std::numbers::pi / 180.0;
    const Eigen::Vector2d d_W(std::cos(a + yaw), std::sin(a + yaw));
    double best = scene.max_range_m;
    bool hit = false;
    for (const Walker& w : scene.walkers) {
      for (int f = 0; f < 2; ++f) {
        if (auto t = RayCircle(scanner.p_W, d_W, w.Foot(f, r.t_s), scene.foot_radius_m);
            t && *t < best) {
          best = *t;
          hit = true;
          r.label = {HitKind::kPerson, static_cast<int>(&w - scene.walkers.data()) + 1};
        }
      }
    }
    for (const Wall& wall : scene.walls) {
      if (auto t = RaySegment(scanner.p_W, d_W, wall); t && *t < best) {
        best = *t;
        hit = true;
        r.label = {HitKind::kStatic, 2};
      }
    }
    if (hit) {
      r.has_return = true;
      r.range_m = best + (rng != nullptr && scene.noise_sigma_m > 0 ? noise(*rng) : 0.0);
      r.p_S = Eigen::Vector3d(r.range_m * std::cos(a), r.range_m * std::sin(a), 0.0);
      r.p_W = scan.X_WS * r.p_S;
    }
    scan.returns.push_back(r);
  }
  return scan;
}

/// Every scanner's scans with t_start in [0, duration_s), interleaved by end time.
inline std::vector<LaserScan> CastAll(const Scene& scene, const std::vector<Scanner>& scanners,
                                      double duration_s, std::mt19937* rng = nullptr) {
  std::vector<LaserScan> scans;
  for (const Scanner& s : scanners) {
    for (std::int64_t n = 0; s.phase_s + n / s.rate_hz < duration_s; ++n) {
      scans.push_back(CastScan(scene, s, n, rng));
    }
  }
  std::stable_sort(scans.begin(), scans.end(),
                   [](const LaserScan& a, const LaserScan& b) { return a.t_end_s < b.t_end_s; });
  return scans;
}

}  // namespace footfall::testing
