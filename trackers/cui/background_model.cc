#include "trackers/cui/background_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/input_error.h"

namespace footfall {

ScannerBackground::ScannerBackground(const CuiLaserConfig& config) : config_(config) {}

std::vector<Eigen::Vector2d> ScannerBackground::Subtract(const LaserScan& scan) {
  if (!started_) {
    started_ = true;
    num_beams_ = scan.returns.size();
    learning_end_s_ = scan.t_start_s + config_.background_learning_s;
  }
  if (scan.returns.size() != num_beams_) {
    throw InputError("scanner '" + scan.sensor_name + "' (id " + std::to_string(scan.sensor_id) +
                     "), scan " + std::to_string(scan.index) + ": " +
                     std::to_string(scan.returns.size()) + " beams; expected " +
                     std::to_string(num_beams_) + " as in its first scan");
  }
  std::vector<Eigen::Vector2d> moving;
  if (!learned_) {
    if (scan.t_end_s <= learning_end_s_) {
      Learn(scan);
      return moving;
    }
    Fix();
  }
  // Behind the leg's near side, towards its axis (CuiLaserConfig).
  const double offset_m = config_.leg_depth_offset_m;
  const Eigen::Vector2d scanner_W = scan.X_WS.translation().head<2>();
  for (std::size_t j = 0; j < num_beams_; ++j) {
    const LaserReturn& r = scan.returns[j];
    if (!r.has_return || r.range_m > config_.max_range_m) continue;
    if (r.range_m < background_range_m_[j] - config_.background_margin_m) {
      Eigen::Vector2d p_W = r.p_W.head<2>();
      const Eigen::Vector2d beam_W = p_W - scanner_W;
      if (offset_m > 0 && beam_W.norm() > 0) p_W += offset_m * beam_W.normalized();
      moving.push_back(p_W);
    }
  }
  return moving;
}

void ScannerBackground::Learn(const LaserScan& scan) {
  for (const LaserReturn& r : scan.returns) {
    learning_ranges_m_.push_back(r.has_return ? static_cast<float>(r.range_m)
                                              : std::numeric_limits<float>::infinity());
    learning_points_S_.push_back(r.p_S.head<2>().cast<float>());
  }
}

void ScannerBackground::Fix() {
  learned_ = true;
  background_range_m_.assign(num_beams_, std::numeric_limits<double>::infinity());
  background_point_S_.assign(num_beams_, Eigen::Vector2d::Zero());
  const std::size_t scans = num_beams_ == 0 ? 0 : learning_ranges_m_.size() / num_beams_;
  std::vector<std::size_t> beam(scans);  // the beam's entries in the learning buffers
  for (std::size_t j = 0; j < num_beams_ && scans > 0; ++j) {
    for (std::size_t s = 0; s < scans; ++s) beam[s] = s * num_beams_ + j;
    // The upper median: with an even count it leans towards the far surface.
    auto mid = beam.begin() + static_cast<std::ptrdiff_t>(scans / 2);
    std::nth_element(beam.begin(), mid, beam.end(), [&](std::size_t a, std::size_t b) {
      return learning_ranges_m_[a] < learning_ranges_m_[b];
    });
    background_range_m_[j] = learning_ranges_m_[*mid];
    background_point_S_[j] = learning_points_S_[*mid].cast<double>();
  }
  learning_ranges_m_.clear();
  learning_ranges_m_.shrink_to_fit();
  learning_points_S_.clear();
  learning_points_S_.shrink_to_fit();
}

std::vector<Eigen::Vector2d> ScannerBackground::BackgroundPoints_S() const {
  std::vector<Eigen::Vector2d> points;
  for (std::size_t j = 0; j < background_range_m_.size(); ++j) {
    if (std::isfinite(background_range_m_[j])) points.push_back(background_point_S_[j]);
  }
  return points;
}

}  // namespace footfall
