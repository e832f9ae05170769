#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include <Eigen/Core>

#include "sensors/stream/laser_return.h"

namespace footfall {

/// One beam firing of a simulated sensor, before it is cast: the input of the
/// ray caster and of the sensor's measurement model. Sensor frame.
struct Firing {
  std::int64_t index{0};  ///< Global firing number of the sensor, from 0 at the start.
  double t_s{0.0};        ///< Exact firing time.
  int beam{0};            ///< Beam (LD-A) or laser id (Velodyne).
  /// Which of the sensor's fixed directions in its own frame it fires in (the
  /// model's num_directions()): the key of a static mount's StaticHitCache.
  std::uint32_t direction{0};
  double azimuth_deg{0.0};  ///< As reported (see LaserReturn::azimuth_deg).
  Eigen::Vector3d origin_S{0.0, 0.0, 0.0};
  Eigen::Vector3d direction_S{1.0, 0.0, 0.0};  ///< Unit.
};

/// std::round of x >= 0 (half away from zero) as an integer, inline: the
/// library's calls took 15 % of the HDL-64E's measuring (perf). x - trunc(x)
/// is exact, so halves go the same way. @pre 0 <= x < 2^63
inline std::int64_t RoundPositive(double x) {
  const auto n = static_cast<std::int64_t>(x);
  return x - static_cast<double>(n) >= 0.5 ? n + 1 : n;
}

/// What a beam truly hit (the ray caster's answer).
struct TrueHit {
  bool hit{false};
  double distance_m{0.0};    ///< Along the beam from its origin.
  double reflectivity{0.0};  ///< Of the surface hit, in [0, 1].
  double cos_incidence{1.0}; ///< |cos| of the angle between beam and surface normal.
  HitLabel label;
};

/// The return of `firing` before measurement: its time, beam, azimuth and true
/// label, with no range yet (has_return false). Both sensor models start here.
inline LaserReturn UnmeasuredReturn(const Firing& firing, const TrueHit& hit) {
  LaserReturn r;
  r.t_s = firing.t_s;
  r.beam = firing.beam;
  r.azimuth_deg = firing.azimuth_deg;
  r.label = hit.label;
  return r;
}

/// The random stream of one firing (or one ray of it): a counter-based
/// generator, SplitMix64 (Steele, Lea & Flood 2014, "Fast splittable pseudorandom
/// number generators") over the sensor's key and the firing's index. Written
/// here rather than taking a std:: engine because a firing is the unit of work
/// (STYLE.md, 5): seeding an mt19937_64 per firing would cost more than casting
/// the ray, and a stream that depends only on (key, index) makes every draw the
/// same whichever thread casts the firing and in whatever order.
class FiringRng {
 public:
  FiringRng(std::uint64_t sensor_key, std::uint64_t firing_index)
      : state_(Mix(sensor_key ^ Mix(firing_index + 0x632be59bd9b4e019ULL))) {}

  /// Uniform in [0, 1), 53 bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// The two uniforms of a standard normal (Box-Muller; one of the pair is used
  /// so that the number of draws is fixed), drawn now; the normal itself is
  /// computed only if asked for (a beam that returns nothing needs none).
  struct NormalDraw {
    double u1;  ///< In (0, 1].
    double u2;
    double Value() const {
      return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }
  };
  NormalDraw DrawNormal() {
    const double u1 = 1.0 - Uniform();
    return {u1, Uniform()};
  }

 private:
  static std::uint64_t Mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t Next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return Mix(state_);
  }
  std::uint64_t state_;
};

}  // namespace footfall
