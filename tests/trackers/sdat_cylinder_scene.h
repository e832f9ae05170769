#pragma once

// The scene of the SDAT tests of people as cylinders (sdat_side_by_side_test.cc,
// sdat_standing_person_test.cc): a scanner at the origin spins at 10 Hz with 5
// horizontal lasers at z = 0.3, 0.6, ..., 1.5 m and 1800 columns (0.2 degrees)
// per sweep, column j of sweep k firing at k / 10 + j / 18000 s. Person i
// (id i + 1) is a cylinder of radius_m whose centre follows persons[i]; the
// walls of a 60 m square room give the static scene. Range noise: uniform
// +-1 cm from a fixed seed.

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "sensors/stream/laser_return.h"
#include "tests/trackers/ray_cast_2d.h"

namespace footfall::testing {

using CentrePath = std::function<Eigen::Vector2d(double t_s)>;

inline std::vector<LaserSweep> CylinderSweeps(const std::vector<CentrePath>& persons,
                                              double radius_m, int num_sweeps) {
  constexpr int kColumns = 1800, kLasers = 5;
  std::mt19937_64 noise(7);
  std::uniform_real_distribution<double> range_noise(-0.01, 0.01);
  const double h = 30.0;
  const Eigen::Vector2d room[4] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  std::vector<LaserSweep> sweeps;
  for (int k = 0; k < num_sweeps; ++k) {
    LaserSweep sweep;
    sweep.index = k;
    sweep.num_lasers = kLasers;
    sweep.t_start_s = 0.1 * k;
    sweep.t_end_s = sweep.t_start_s + (kColumns - 1) * 0.1 / kColumns;
    for (int j = 0; j < kColumns; ++j) {
      const double t_s = sweep.t_start_s + j * 0.1 / kColumns;
      const double azimuth_deg = j * 360.0 / kColumns;
      const Eigen::Vector2d o(0.0, 0.0);
      const Eigen::Vector2d d(std::cos(azimuth_deg * M_PI / 180),
                              std::sin(azimuth_deg * M_PI / 180));
      double range_m = std::numeric_limits<double>::infinity();
      HitLabel label;
      for (int w = 0; w < 4; ++w) {
        const auto s = RaySegment(o, d, room[w], room[(w + 1) % 4]);
        if (s && *s < range_m) {
          range_m = *s;
          label = {HitKind::kStatic, 1};
        }
      }
      for (std::size_t p = 0; p < persons.size(); ++p) {
        const auto s = RayCircle(o, d, persons[p](t_s), radius_m);
        if (s && *s < range_m) {
          range_m = *s;
          label = {HitKind::kPerson, static_cast<int>(p) + 1};
        }
      }
      for (int l = 0; l < kLasers; ++l) {
        LaserReturn r;
        r.t_s = t_s;
        r.beam = l;
        r.azimuth_deg = azimuth_deg;
        r.label = label;
        r.has_return = true;
        r.range_m = range_m + range_noise(noise);
        r.p_W = {r.range_m * d.x(), r.range_m * d.y(), 0.3 + 0.3 * l};
        r.p_S = r.p_W;
        sweep.returns.push_back(r);
      }
    }
    sweeps.push_back(std::move(sweep));
  }
  return sweeps;
}

}  // namespace footfall::testing
