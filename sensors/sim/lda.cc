#include "sensors/sim/lda.h"

#include <algorithm>
#include <cmath>

namespace footfall {

void LdaConfig::Serialize(Archive& a) {
  a.Visit("rate_hz", &rate_hz, Between(1, 100));
  a.Visit("num_beams", &num_beams, Between(2, 100000));
  a.Visit("fov_deg", &fov_deg, Range{.min = 0, .max = 360, .min_exclusive = true,
                                     .max_exclusive = true});
  a.Visit("max_range_m", &max_range_m, Positive());
  a.Visit("min_range_m", &min_range_m, NonNegative());
  a.Visit("range_noise_sigma_m", &range_noise_sigma_m, NonNegative());
  a.Visit("dropout_probability", &dropout_probability, Between(0, 1));
  a.Visit("phase_s", &phase_s, NonNegative());
  a.Require(max_range_m > min_range_m, "max_range_m must exceed min_range_m",
            {{"max_range_m", max_range_m}, {"min_range_m", min_range_m}});
  a.Require(phase_s < 1.0 / rate_hz, "phase_s must be below one scan period, 1 / rate_hz",
            {{"phase_s", phase_s}, {"rate_hz", rate_hz}});
}

LdaModel::LdaModel(const LdaConfig& config) : config_(config) {
  for (int j = 0; j < config.num_beams; ++j) {
    const double a =
        (config.angle_min_deg() + j * config.angle_increment_deg()) * std::numbers::pi / 180.0;
    direction_S_.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
}

void LdaModel::FiringsIn(double t_begin_s, double t_end_s, std::vector<Firing>* out) const {
  const LdaConfig& c = config_;
  const double scan_period_s = 1.0 / c.rate_hz;
  const double beam_period_s = c.beam_period_s();
  // Scans that may have beams in the interval: from the one before t_begin.
  const auto first_scan = static_cast<std::int64_t>(
      std::max(0.0, std::floor((t_begin_s - c.phase_s) * c.rate_hz) - 1.0));
  for (std::int64_t n = first_scan;; ++n) {
    const double t_scan_s = c.phase_s + static_cast<double>(n) * scan_period_s;
    if (t_scan_s >= t_end_s) break;
    for (int j = 0; j < c.num_beams; ++j) {
      const double t_s = t_scan_s + j * beam_period_s;
      if (t_s < t_begin_s) continue;
      if (t_s >= t_end_s) break;
      Firing f;
      f.index = n * c.num_beams + j;
      f.t_s = t_s;
      f.beam = j;
      f.direction = static_cast<std::uint32_t>(j);
      f.azimuth_deg = c.angle_min_deg() + j * c.angle_increment_deg();
      f.direction_S = direction_S_[static_cast<std::size_t>(j)];
      out->push_back(f);
    }
  }
}

LaserReturn LdaModel::Measure(const Firing& firing, const TrueHit& hit, FiringRng rng) const {
  const LdaConfig& c = config_;
  LaserReturn r = UnmeasuredReturn(firing, hit);
  // Draw every number whether it is used or not, so a firing's stream does not
  // depend on what it hit.
  const FiringRng::NormalDraw noise = rng.DrawNormal();
  const bool dropped = rng.Uniform() < c.dropout_probability;
  if (!hit.hit || dropped || hit.distance_m < c.min_range_m || hit.distance_m > c.max_range_m) {
    return r;
  }
  r.has_return = true;
  r.range_m = std::max(0.0, hit.distance_m + c.range_noise_sigma_m * noise.Value());
  r.p_S = firing.origin_S + r.range_m * firing.direction_S;
  r.intensity = static_cast<std::uint8_t>(
      std::min(RoundPositive(255.0 * hit.reflectivity * hit.cos_incidence), std::int64_t{255}));
  return r;
}

}  // namespace footfall
