#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "base/archive.h"
#include "sensors/sim/firing.h"

namespace footfall {

/// An IBEO LD-A single-row laser scanner, as Cui et al. (2005, "Tracking multiple
/// people using laser and vision", IROS; Sec. III) used them: "1080 range
/// distances equally in 270 degrees on the scanning plane", "a maximum range
/// distance of 70 meter and an average distance error of 3 cm", "Frequency of
/// LD-A is 30Hz", "set on the floor (about 16cm above the ground surface) doing
/// horizontal scanning". The height is the sensor's pose (SensorSpec.pose,
/// position_m z = 0.16); the keys here are the sensor's own.
///
/// Timing. A mirror turning at rate_hz sweeps the beam once per revolution; the
/// 270 degrees of the field of view take 270/360 of the revolution and the rest
/// is the blind quarter behind the sensor. Beam j of scan n therefore fires at
///
///     t = phase_s + n / rate_hz + j * (fov_deg / num_beams) / (360 * rate_hz),
///
/// 23.1 us apart at the defaults, so that a scan takes 25 ms of every 33.3 ms.
///
/// Geometry. Beam j points at angle_min_deg + j * increment counter-clockwise
/// from +x_S in the sensor's x-y plane, with the beams centred on +x_S
/// (angle_min_deg = -fov_deg / 2 + increment / 2). All beams leave from the
/// sensor's origin.
///
/// Measurement. A beam that hits a surface between min_range_m and max_range_m
/// returns its range plus Gaussian noise of range_noise_sigma_m (Cui's "average
/// distance error of 3 cm" read as the 1-sigma error), except for a share
/// dropout_probability of beams, which return nothing. The intensity is the
/// surface's reflectivity times the cosine of the incidence angle on 0..255
/// (the LD-A reports echo pulse widths that footfall does not model further).
struct LdaConfig {
  double rate_hz{30.0};          ///< Scans (mirror revolutions) per second. @pre in [1, 100]
  int num_beams{1080};           ///< Beams per scan. @pre in [2, 100000]
  double fov_deg{270.0};         ///< Field of view, centred on +x_S. @pre in (0, 360)
  double max_range_m{70.0};      ///< @pre > min_range_m
  /// Closest return (chosen: the LD-A's own figure is not in the paper).
  double min_range_m{0.3};
  double range_noise_sigma_m{0.03};  ///< 1-sigma, Gaussian. @pre >= 0
  double dropout_probability{0.0};   ///< Share of hits that return nothing. @pre in [0, 1]
  /// Time of the first scan's first beam; give scanners different phases, as
  /// unsynchronised real ones have. @pre in [0, 1 / rate_hz)
  double phase_s{0.0};

  void Serialize(Archive& a);
  double angle_increment_deg() const { return fov_deg / num_beams; }
  double angle_min_deg() const { return -0.5 * fov_deg + 0.5 * angle_increment_deg(); }
  double beam_period_s() const { return angle_increment_deg() / (360.0 * rate_hz); }
};

/// The LD-A's firing schedule and measurement model; immutable, thread-safe.
class LdaModel {
 public:
  explicit LdaModel(const LdaConfig& config);

  const LdaConfig& config() const { return config_; }

  /// Every firing with t_s in [t_begin_s, t_end_s), in firing order; firing
  /// index g = scan * num_beams + beam.
  void FiringsIn(double t_begin_s, double t_end_s, std::vector<Firing>* out) const;
  /// The directions a firing can take in the sensor frame (Firing::direction):
  /// its beam.
  std::size_t num_directions() const { return static_cast<std::size_t>(config_.num_beams); }
  /// The sensor's reading of a beam's true hit (range, noise, dropout,
  /// intensity); `label`, `t_s`, `beam`, `azimuth_deg` and p_S are filled, p_W
  /// is left to the caller (it knows the pose). `rng` is the firing's own stream.
  LaserReturn Measure(const Firing& firing, const TrueHit& hit, FiringRng rng) const;

 private:
  LdaConfig config_;
  // Each beam's direction in the sensor frame: the mirror's angles repeat
  // every scan.
  std::vector<Eigen::Vector3d> direction_S_;
};

}  // namespace footfall
