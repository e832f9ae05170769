#include "sensors/sim/hdl64e.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <Eigen/Geometry>

#include "base/check.h"
#include "base/input_error.h"
#include "sensors/io/velodyne_calibration_io.h"

namespace footfall {

// sensors/data/hdl64e_s2.1_sztaki.yaml, embedded by the build (CMakeLists.txt).
extern const char kDefaultHdl64eCalibrationYaml[];

void Hdl64eConfig::Serialize(Archive& a) {
  a.Visit("rotation_rate_hz", &rotation_rate_hz, Between(5, 20));
  a.Visit("calibration", &calibration);
  if (a.reading() && calibration != "default") {
    std::filesystem::path file = calibration;
    if (file.is_relative()) file = a.base_dir() / file;
    file = file.lexically_normal();
    if (!std::filesystem::is_regular_file(file)) {
      a.FailAt("calibration", "file '" + calibration + "' does not exist (looked for " +
                                  file.string() + "); expected 'default' or an existing db.xml "
                                                  "or YAML calibration file");
    }
    calibration = file.string();
  }
  a.Visit("range_noise_sigma_m", &range_noise_sigma_m, NonNegative());
  a.Visit("min_range_m", &min_range_m, NonNegative());
  a.Visit("range_at_10pct_m", &range_at_10pct_m, Positive());
  a.Visit("range_at_80pct_m", &range_at_80pct_m, Positive());
  a.Visit("max_range_m", &max_range_m, Positive());
  a.Visit("dropout_probability", &dropout_probability, Between(0, 1));
  a.Visit("intensity_reference_range_m", &intensity_reference_range_m, Positive());
  a.Visit("phase_s", &phase_s, NonNegative());
  a.Visit("beam_divergence_mrad", &beam_divergence_mrad, Between(0, 20));
  a.Visit("beam_subrays", &beam_subrays);
  if (a.reading() && !BeamDivergence::IsSubrayCount(beam_subrays)) {
    a.FailAt("beam_subrays", std::to_string(beam_subrays) +
                                 " is not a sub-ray count of the pattern; expected 7, 19, 37 or "
                                 "61 (the centre and 1 to 4 hexagonal rings)");
  }
  a.Visit("range_resolution_m", &range_resolution_m, Positive());
  a.Require(range_at_80pct_m > range_at_10pct_m,
            "range_at_80pct_m must exceed range_at_10pct_m (a brighter target is seen farther)",
            {{"range_at_80pct_m", range_at_80pct_m}, {"range_at_10pct_m", range_at_10pct_m}});
  a.Require(max_range_m > min_range_m, "max_range_m must exceed min_range_m",
            {{"max_range_m", max_range_m}, {"min_range_m", min_range_m}});
  // The packet's 16-bit distance in 2 mm units reaches 131 m.
  a.Require(max_range_m <= 130.0, "max_range_m must be at most 130 (the packet's reach)",
            {{"max_range_m", max_range_m}});
}

VelodyneCalibration LoadHdl64eCalibration(const Hdl64eConfig& config) {
  VelodyneCalibration c =
      config.calibration == "default"
          ? ParseVelodyneCalibrationYaml(kDefaultHdl64eCalibrationYaml,
                                         "<built-in hdl64e_s2.1_sztaki.yaml>")
          : ReadVelodyneCalibration(config.calibration);
  if (c.num_lasers() != 64) {
    throw InputError(config.calibration + ": has " + std::to_string(c.num_lasers()) +
                     " lasers; expected 64 for an HDL-64E");
  }
  return c;
}

Hdl64eModel::Hdl64eModel(const Hdl64eConfig& config, VelodyneCalibration calibration)
    : config_(config),
      calibration_(std::move(calibration)),
      exponent_(std::log(0.8 / 0.1) / std::log(config.range_at_80pct_m / config.range_at_10pct_m)),
      range_at_10pct_k_(std::pow(config.range_at_10pct_m, exponent_)),
      reference_range_k_(std::pow(config.intensity_reference_range_m, exponent_)) {
  FOOTFALL_CHECK(calibration_.num_lasers() == 2 * kLasersPerBlock);
  origin0_S_.resize(calibration_.num_lasers());
  direction0_S_.resize(calibration_.num_lasers());
  for (int laser = 0; laser < num_lasers(); ++laser) {
    calibration_.BeamAt(laser, 0.0, &origin0_S_[laser], &direction0_S_[laser]);
  }
  if (config.beam_divergence_mrad > 0.0) {
    divergence_.emplace(config.beam_divergence_mrad * 1e-3, config.beam_subrays,
                        config.range_resolution_m, exponent_);
  }
}

double Hdl64eModel::ColumnTime(std::int64_t column) const {
  return config_.phase_s + static_cast<double>(column) * column_period_s();
}

// Revolutions completed at a column: rate * c * period, computed from the
// integer column so that it never drifts.
static double Revolutions(double rate_hz, std::int64_t column) {
  return static_cast<double>(column) * rate_hz /
         (Hdl64eModel::kPacketsPerSecond * Hdl64eModel::kColumnsPerPacket);
}

int Hdl64eModel::ColumnRotationStep(std::int64_t column) const {
  const double rev = Revolutions(config_.rotation_rate_hz, column);
  const double hundredths = std::floor((rev - std::floor(rev)) * kRotationSteps);
  return static_cast<int>(std::min(hundredths, kRotationSteps - 1.0));
}

double Hdl64eModel::ColumnRotationDeg(std::int64_t column) const {
  return ColumnRotationStep(column) / 100.0;
}

std::int64_t Hdl64eModel::SweepOfColumn(std::int64_t column) const {
  return static_cast<std::int64_t>(std::floor(Revolutions(config_.rotation_rate_hz, column)));
}

void Hdl64eModel::FiringsIn(double t_begin_s, double t_end_s, std::vector<Firing>* out) const {
  const double period_s = column_period_s();
  const double laser_step_s = period_s / kLasersPerBlock;
  const auto first = static_cast<std::int64_t>(
      std::max(0.0, std::floor((t_begin_s - config_.phase_s) / period_s) - 1.0));
  for (std::int64_t c = first;; ++c) {
    const double t_column_s = ColumnTime(c);
    if (t_column_s >= t_end_s) break;
    const int step = ColumnRotationStep(c);
    const double rotation_deg = step / 100.0;
    // Directions step * 64 + laser (num_directions).
    const auto column_direction = static_cast<std::uint32_t>(step * num_lasers());
    // The encoder turns clockwise seen from above.
    const double rotation_rad = rotation_deg * std::numbers::pi / 180.0;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(-rotation_rad, Eigen::Vector3d::UnitZ()).matrix();
    for (int laser = 0; laser < num_lasers(); ++laser) {
      const double t_s = t_column_s + (laser % kLasersPerBlock) * laser_step_s;
      if (t_s < t_begin_s || t_s >= t_end_s) continue;
      Firing f;
      f.index = c * num_lasers() + laser;
      f.t_s = t_s;
      f.beam = laser;
      f.direction = column_direction + static_cast<std::uint32_t>(laser);
      f.azimuth_deg = rotation_deg;
      f.origin_S = R * origin0_S_[laser];
      f.direction_S = R * direction0_S_[laser];
      out->push_back(f);
    }
  }
}

LaserReturn Hdl64eModel::Measure(const Firing& firing, const TrueHit& hit, FiringRng rng) const {
  const Hdl64eConfig& c = config_;
  LaserReturn r = UnmeasuredReturn(firing, hit);
  // Draw every number whether it is used or not, so a firing's stream does not
  // depend on what it hit.
  const FiringRng::NormalDraw noise = rng.DrawNormal();
  const bool dropped = rng.Uniform() < c.dropout_probability;
  if (!hit.hit || dropped) return r;
  const double d = hit.distance_m;
  if (d < c.min_range_m || d > c.max_range_m) return r;
  const double rho = std::clamp(hit.reflectivity * hit.cos_incidence, 0.0, 1.0);
  // Detection law rho / d^k >= 0.1 / R10^k, with d^k computed once for the
  // intensity's falloff too. Within the intensity's reference range neither
  // needs d^k of a target that would be seen at that range (d^k is at most
  // the reference's, the falloff 1), and most of a sweep's returns lie there.
  const bool near = d <= c.intensity_reference_range_m &&
                    rho * range_at_10pct_k_ >= 0.1 * reference_range_k_;
  double d_k = 0.0;
  if (!near) {
    d_k = std::pow(d, exponent_);
    if (rho * range_at_10pct_k_ < 0.1 * d_k) return r;
  }
  // Quantised as the packet carries it: raw = (distance - dist_correction) / LSB.
  const VelodyneLaser& laser = calibration_.lasers[static_cast<std::size_t>(firing.beam)];
  const double lsb_m = calibration_.distance_resolution_m;
  const double noise_m = c.range_noise_sigma_m * noise.Value();
  const double units = (d + noise_m - laser.dist_correction_m) / lsb_m;
  // 0 means "no return" in the packet: raw in [1, 65535], units rounded.
  if (!(units >= 0.5 && units < 65535.5)) return r;
  const double raw = static_cast<double>(RoundPositive(units));
  r.has_return = true;
  r.range_m = raw * lsb_m + laser.dist_correction_m;
  r.p_S = firing.origin_S + r.range_m * firing.direction_S;
  // (reference / max(d, reference))^k
  const double falloff = d > c.intensity_reference_range_m ? reference_range_k_ / d_k : 1.0;
  r.intensity = static_cast<std::uint8_t>(
      std::clamp(RoundPositive(255.0 * rho * falloff), std::int64_t{1}, std::int64_t{255}));
  return r;
}

}  // namespace footfall
