#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "sensors/stream/laser_return.h"
#include "tests/trackers/ray_cast_2d.h"
#include "trackers/sdat/labelled_sweep.h"

namespace footfall::testing {

/// A hand-built scene for the SDAT tests, cast with a small 2D ray caster so
/// that every label is known exactly. A scanner at (-10, -10) spins at 10 Hz
/// with 5 horizontal lasers at z = 0.3, 0.6, ..., 1.5 m and 1800 columns
/// (0.2 degrees) per sweep, column j of sweep k firing at k / 10 + j / 18000 s.
/// Each ray returns the nearest of:
///  - the walls of a 60 m square room centred on the origin (static, id 1);
///  - a fence along x = 6, y in [-8, 2], 1.2 m tall, that a ray passes with
///    probability 0.6 (penetrable: static, id 2);
///  - person 1, a cylinder of radius 0.15 m from (-4, -4) at (0.8, 0.8) m/s;
///  - person 2, from (4, -4.8) at (-0.8, 0.8) m/s: their paths cross at
///    (-0.4, -0.4), person 1 there at t = 4.5 s, person 2 at t = 5.5 s, and
///    they pass each other 0.8 m apart at t = 5 s;
///  - a car (vehicle 1), a 4 x 1.8 m box, 1.5 m tall, centred on y = 6,
///    driving +x at 10 m/s from x = -20 at t = 0.
/// Range noise: uniform +-1 cm from a fixed seed.
struct SdatScene {
  static constexpr double kSweepPeriodS = 0.1;
  static constexpr int kColumns = 1800;
  static constexpr int kLasers = 5;
  static constexpr double kPersonRadiusM = 0.15;
  static inline const Eigen::Vector2d kSensorW{-10.0, -10.0};

  static Eigen::Vector2d Person(int id, double t_s) {
    return id == 1 ? Eigen::Vector2d(-4.0 + 0.8 * t_s, -4.0 + 0.8 * t_s)
                   : Eigen::Vector2d(4.0 - 0.8 * t_s, -4.8 + 0.8 * t_s);
  }
  static Eigen::Vector2d Car(double t_s) { return {-20.0 + 10.0 * t_s, 6.0}; }

  /// Where a centre estimate of a person converges: the centroid of the arc
  /// the scanner sees, 2 r / pi from the centre towards the sensor (the mean
  /// of a uniformly sampled half circle; the arc seen from 8 m and more is
  /// within 1% of a half circle).
  static Eigen::Vector2d SeenCentre(int id, double t_s) {
    const Eigen::Vector2d c = Person(id, t_s);
    return c + (kSensorW - c).normalized() * (2.0 * kPersonRadiusM / M_PI);
  }

  /// Sweeps 0 .. n - 1.
  /// Returns within 30 m of sweeps [first, last) of a detector's output, and how
  /// many of them it labelled moving, per kind: wall, fence, person, car.
  struct KindCounts {
    int n[4] = {0, 0, 0, 0};
    int moving[4] = {0, 0, 0, 0};
  };
  static KindCounts CountByKind(const std::vector<LabelledSweep>& out, int first, int last) {
    KindCounts c;
    for (const LabelledSweep& l : out) {
      if (l.sweep.index < first || l.sweep.index >= last) continue;
      for (std::size_t i = 0; i < l.sweep.returns.size(); ++i) {
        const LaserReturn& r = l.sweep.returns[i];
        if (r.range_m > 30.0) continue;
        const int kind = r.label.kind == HitKind::kPerson    ? 2
                         : r.label.kind == HitKind::kVehicle ? 3
                                                             : r.label.id - 1;
        ++c.n[kind];
        c.moving[kind] += l.moving[i];
      }
    }
    return c;
  }

  static std::vector<LaserSweep> Sweeps(int n, bool with_car = true) {
    std::mt19937_64 noise(7);
    std::vector<LaserSweep> sweeps;
    for (int k = 0; k < n; ++k) sweeps.push_back(MakeSweep(k, with_car, noise));
    return sweeps;
  }

 private:
  struct Hit {
    double range_m{std::numeric_limits<double>::infinity()};
    HitLabel label;
  };

  static void Consider(std::optional<double> s, HitLabel label, Hit* hit) {
    if (s && *s < hit->range_m) *hit = {*s, label};
  }

  static LaserSweep MakeSweep(int k, bool with_car, std::mt19937_64& noise) {
    LaserSweep sweep;
    sweep.index = k;
    sweep.num_lasers = kLasers;
    sweep.t_start_s = k * kSweepPeriodS;
    sweep.t_end_s = sweep.t_start_s + (kColumns - 1) * kSweepPeriodS / kColumns;
    std::uniform_real_distribution<double> range_noise(-0.01, 0.01);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double h = 30.0;
    const Eigen::Vector2d room[4] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
    for (int j = 0; j < kColumns; ++j) {
      const double t_s = sweep.t_start_s + j * kSweepPeriodS / kColumns;
      const double azimuth_deg = j * 360.0 / kColumns;
      const Eigen::Vector2d d(std::cos(azimuth_deg * M_PI / 180), std::sin(azimuth_deg * M_PI / 180));
      for (int l = 0; l < kLasers; ++l) {
        const double z_m = 0.3 + 0.3 * l;
        Hit hit;
        for (int w = 0; w < 4; ++w) {
          Consider(RaySegment(kSensorW, d, room[w], room[(w + 1) % 4]), {HitKind::kStatic, 1}, &hit);
        }
        if (z_m <= 1.2 && unit(noise) < 0.4) {
          Consider(RaySegment(kSensorW, d, {6.0, -8.0}, {6.0, 2.0}), {HitKind::kStatic, 2}, &hit);
        }
        for (int id = 1; id <= 2; ++id) {
          Consider(RayCircle(kSensorW, d, Person(id, t_s), kPersonRadiusM), {HitKind::kPerson, id},
                   &hit);
        }
        if (with_car) {
          const Eigen::Vector2d c = Car(t_s);
          const Eigen::Vector2d box[4] = {c + Eigen::Vector2d(-2, -0.9), c + Eigen::Vector2d(2, -0.9),
                                          c + Eigen::Vector2d(2, 0.9), c + Eigen::Vector2d(-2, 0.9)};
          for (int e = 0; e < 4; ++e) {
            Consider(RaySegment(kSensorW, d, box[e], box[(e + 1) % 4]), {HitKind::kVehicle, 1}, &hit);
          }
        }
        LaserReturn r;
        r.t_s = t_s;
        r.beam = l;
        r.azimuth_deg = azimuth_deg;
        r.label = hit.label;
        r.has_return = true;
        r.range_m = hit.range_m + range_noise(noise);
        const Eigen::Vector2d p = kSensorW + r.range_m * d;
        r.p_W = {p.x(), p.y(), z_m};
        r.p_S = {r.range_m * d.x(), r.range_m * d.y(), 0.0};
        sweep.returns.push_back(r);
      }
    }
    return sweep;
  }
};

}  // namespace footfall::testing
