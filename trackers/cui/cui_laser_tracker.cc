#include "trackers/cui/cui_laser_tracker.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "trackers/cui/foot_candidates.h"

namespace footfall {

CuiLaserTracker::CuiLaserTracker(const CuiLaserConfig& config, FrameListener on_frame)
    : config_(config), on_frame_(std::move(on_frame)), placement_(config), seeds_(config) {}

void CuiLaserTracker::AddScan(const LaserScan& scan) {
  // Frame k holds the scans that ended in ((k - 1) / rate, k / rate]; the
  // nanosecond slack keeps a scan ending exactly on a frame time in that frame
  // despite rounding.
  const auto k = static_cast<std::int64_t>(std::ceil(scan.t_end_s * config_.frame_rate_hz - 1e-9));
  if (!started_) {
    started_ = true;
    frame_ = k;
  }
  if (k > frame_) {
    ProcessFrame(frame_, std::move(points_W_));
    points_W_.clear();
    // Empty frames in between let trajectories coast and end. Past this many,
    // every trajectory has ended and the seed history is empty, so the rest of
    // a long gap changes nothing and is skipped.
    const std::int64_t useful =
        config_.seed_frames +
        static_cast<std::int64_t>(std::ceil(config_.max_coast_s * config_.frame_rate_hz)) + 1;
    const std::int64_t last_empty = std::min(k - 1, frame_ + useful);
    for (std::int64_t e = frame_ + 1; e <= last_empty; ++e) ProcessFrame(e, {});
    frame_ = k;
  }
  auto it = backgrounds_.try_emplace(scan.sensor_id, config_).first;
  std::vector<Eigen::Vector2d> moving = it->second.Subtract(scan);
  if (config_.register_scanners) {
    const std::optional<Eigen::Isometry2d> correction = placement_.Correction(scan, backgrounds_);
    if (!correction) return;  // not placed yet
    for (Eigen::Vector2d& p : moving) p = *correction * p;
  }
  points_W_.insert(points_W_.end(), moving.begin(), moving.end());
}

void CuiLaserTracker::ProcessFrame(std::int64_t k, std::vector<Eigen::Vector2d> points_W) {
  const double t_s = static_cast<double>(k) / config_.frame_rate_hz;
  ++frames_processed_;
  std::vector<FootCandidate> feet =
      ClusterFeet(std::move(points_W), config_.foot_radius_m, config_.min_points_per_foot);

  // Extend: every trajectory's two predicted feet against the foot candidates.
  std::vector<WeightedEdge> edges;
  for (std::size_t i = 0; i < live_.size(); ++i) {
    live_[i].Predict(t_s);
    for (int slot = 0; slot < 2; ++slot) {
      for (std::size_t c = 0; c < feet.size(); ++c) {
        const double d_m = (live_[i].predicted_foot_W(slot) - feet[c].p_W).norm();
        if (d_m < config_.foot_gate_m) {
          edges.push_back(
              {.row = static_cast<int>(2 * i) + slot, .col = static_cast<int>(c), .weight = d_m});
        }
      }
    }
  }
  const std::vector<MatchedPair> matches = matching_.MaxCardinalityMinCost(
      static_cast<int>(2 * live_.size()), static_cast<int>(feet.size()), edges);
  std::vector<std::optional<Eigen::Vector2d>> seen(2 * live_.size());
  std::vector<char> taken(feet.size(), 0);
  for (const MatchedPair& m : matches) {
    seen[m.row] = feet[m.col].p_W;
    taken[m.col] = 1;
  }
  for (std::size_t i = 0; i < live_.size(); ++i) live_[i].Update(seen[2 * i], seen[2 * i + 1]);

  // End the trajectories that have gone unseen too long (ids stay in order).
  std::vector<WalkingTrack> still;
  for (WalkingTrack& track : live_) {
    if (t_s - track.last_seen_s() > config_.max_coast_s) {
      finished_.push_back(track.TakeTrack());
    } else {
      still.push_back(std::move(track));
    }
  }
  live_ = std::move(still);

  // Seeds from the foot candidates that no trajectory took.
  std::vector<FootCandidate> free_feet;
  for (std::size_t c = 0; c < feet.size(); ++c) {
    if (!taken[c]) free_feet.push_back(feet[c]);
  }
  LaserFrame frame{.t_s = t_s, .live = {}, .free_feet_W = {}};
  if (on_frame_) {
    for (const FootCandidate& foot : free_feet) frame.free_feet_W.push_back(foot.p_W);
  }
  std::vector<Eigen::Vector2d> live_mid;
  for (const WalkingTrack& track : live_) live_mid.push_back(track.position_W());
  for (const Seed& seed : seeds_.AddFrame(t_s, std::move(free_feet), live_mid)) {
    live_.emplace_back(next_id_++, seed, config_);
  }
  if (on_frame_) {
    for (const WalkingTrack& track : live_) {
      frame.live.push_back({.id = track.id(),
                            .p_W = track.position_W(),
                            .v_W = track.velocity_W(),
                            .last_seen_s = track.last_seen_s()});
    }
    on_frame_(frame);
  }
}

std::vector<Track> CuiLaserTracker::Finish() {
  if (started_) ProcessFrame(frame_, std::move(points_W_));
  points_W_.clear();
  for (WalkingTrack& track : live_) finished_.push_back(track.TakeTrack());
  live_.clear();
  std::sort(finished_.begin(), finished_.end(),
            [](const Track& a, const Track& b) { return a.id < b.id; });
  return std::move(finished_);
}

}  // namespace footfall
