#include "trackers/sdat/max_distance.h"

#include <algorithm>
#include <cmath>

namespace footfall {

MaxDistanceDetector::MaxDistanceDetector(const MaxDistanceConfig& config, double max_range_m)
    : config_(config),
      max_range_m_(max_range_m),
      num_bins_(static_cast<int>(std::ceil(360.0 / config.azimuth_bin_deg))) {}

int MaxDistanceDetector::Bin(double azimuth_deg) const {
  const int bin = static_cast<int>(std::floor(azimuth_deg / config_.azimuth_bin_deg));
  return ((bin % num_bins_) + num_bins_) % num_bins_;
}

double MaxDistanceDetector::max_range_m(int laser, double azimuth_deg) const {
  if (laser < 0 || laser >= static_cast<int>(map_m_.size())) return 0.0;
  return map_m_[laser][Bin(azimuth_deg)];
}

std::vector<LabelledSweep> MaxDistanceDetector::Add(LaserSweep sweep) {
  for (const LaserReturn& r : sweep.returns) {
    if (!r.has_return || r.beam < 0) continue;
    if (r.beam >= static_cast<int>(map_m_.size())) {
      map_m_.resize(r.beam + 1, std::vector<float>(num_bins_, 0.0f));
    }
    float& cell = map_m_[r.beam][Bin(r.azimuth_deg)];
    cell = std::max(cell, static_cast<float>(r.range_m));
  }
  const double newest_s = sweep.t_end_s;
  pending_.push_back(std::move(sweep));
  std::vector<LabelledSweep> out;
  while (!pending_.empty() && pending_.front().t_end_s + config_.lookahead_s <= newest_s) {
    out.push_back(Label(std::move(pending_.front())));
    pending_.pop_front();
  }
  return out;
}

std::vector<LabelledSweep> MaxDistanceDetector::Flush() {
  std::vector<LabelledSweep> out;
  for (LaserSweep& s : pending_) out.push_back(Label(std::move(s)));
  pending_.clear();
  return out;
}

LabelledSweep MaxDistanceDetector::Label(LaserSweep sweep) const {
  LabelledSweep out;
  out.moving.assign(sweep.returns.size(), false);
  for (std::size_t i = 0; i < sweep.returns.size(); ++i) {
    const LaserReturn& r = sweep.returns[i];
    if (!r.has_return || r.range_m > max_range_m_) continue;
    out.moving[i] = r.range_m < max_range_m(r.beam, r.azimuth_deg) - config_.range_margin_m;
  }
  out.sweep = std::move(sweep);
  return out;
}

}  // namespace footfall
