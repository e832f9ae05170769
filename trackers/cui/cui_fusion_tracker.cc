#include "trackers/cui/cui_fusion_tracker.h"

#include <algorithm>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include <Eigen/Eigenvalues>

#include "base/input_error.h"
#include "trackers/cui/body_region.h"
#include "trackers/cui/mean_shift.h"

namespace footfall {

namespace {

// Camera frames and laser frames fall on the same instants (k / 15 and
// 2k / 30 s) up to rounding; this much counts as the same time.
constexpr double kSameTimeS = 1e-6;

}  // namespace

CuiFusionTracker::CuiFusionTracker(const CuiLaserConfig& laser, const CuiFusionConfig& fusion,
                                   const CameraCalibration& camera, CuiFusionSources sources)
    : config_(fusion),
      camera_(camera),
      sources_(sources),
      laser_(laser, [this](const LaserFrame& frame) { laser_frames_.push_back(frame); }) {}

void CuiFusionTracker::AddScan(const LaserScan& scan) {
  laser_.AddScan(scan);
  ProcessReadyImages(false);
}

void CuiFusionTracker::AddImage(CameraImage image) {
  if (image.width_px != camera_.intrinsics.width_px ||
      image.height_px != camera_.intrinsics.height_px) {
    throw InputError("camera '" + image.camera + "' frame " + std::to_string(image.frame) + ": " +
                     std::to_string(image.width_px) + "x" + std::to_string(image.height_px) +
                     " pixels; expected the calibration's " +
                     std::to_string(camera_.intrinsics.width_px) + "x" +
                     std::to_string(camera_.intrinsics.height_px));
  }
  if (last_image_s_ && !(image.t_s > *last_image_s_)) {
    throw InputError("camera '" + image.camera + "' frame " + std::to_string(image.frame) +
                     ": time " + std::to_string(image.t_s) +
                     " s does not follow the previous frame's " + std::to_string(*last_image_s_) +
                     " s; expected increasing times");
  }
  last_image_s_ = image.t_s;
  images_.push_back(std::move(image));
  ProcessReadyImages(false);
}

std::vector<Track> CuiFusionTracker::Finish() {
  laser_.Finish();
  ProcessReadyImages(true);
  for (std::vector<Object>* objects : {&objects_, &lost_}) {
    for (Object& o : *objects) finished_.push_back(std::move(o.track));
    objects->clear();
  }
  std::erase_if(finished_, [](const Track& t) { return t.samples.empty(); });
  std::sort(finished_.begin(), finished_.end(),
            [](const Track& a, const Track& b) { return a.id < b.id; });
  return std::move(finished_);
}

void CuiFusionTracker::ProcessReadyImages(bool finishing) {
  while (!images_.empty()) {
    const double t_s = images_.front().t_s;
    // The laser subsystem may still process a frame at or before t.
    if (!finishing && (laser_frames_.empty() || laser_frames_.back().t_s < t_s - kSameTimeS)) {
      return;
    }
    // The newest laser frame at or before t; older ones are no longer needed.
    while (laser_frames_.size() > 1 && laser_frames_[1].t_s <= t_s + kSameTimeS) {
      laser_frames_.pop_front();
    }
    const bool usable = !laser_frames_.empty() && laser_frames_.front().t_s <= t_s + kSameTimeS;
    Step(images_.front(), usable ? laser_frames_.front()
                                 : LaserFrame{.t_s = t_s, .live = {}, .free_feet_W = {}});
    images_.pop_front();
  }
}

void CuiFusionTracker::Step(const CameraImage& image, const LaserFrame& laser) {
  const double t_s = image.t_s;
  if (last_step_s_) step_period_s_ = t_s - *last_step_s_;
  std::map<int, const LaserTrajectoryState*> live;
  for (const LaserTrajectoryState& s : laser.live) live[s.id] = &s;
  // A laser trajectory observes its object when it associated a foot since
  // the previous step; its position is moved on from the laser frame to t.
  const auto laser_at_t = [&](const LaserTrajectoryState& s) -> std::optional<Eigen::Vector2d> {
    if (last_step_s_ && s.last_seen_s <= *last_step_s_ + kSameTimeS) return std::nullopt;
    return s.p_W + s.v_W * (t_s - laser.t_s);
  };

  for (Object& o : objects_) {
    o.filter.Predict();
    if (o.laser_id != 0 && !live.contains(o.laser_id)) o.laser_id = 0;  // it broke

    const std::optional<Eigen::Vector2d> laser_W =
        o.laser_id != 0 ? laser_at_t(*live.at(o.laser_id)) : std::nullopt;
    std::optional<MeanShiftResult> vision;
    if (o.model) vision = MeanShiftTrack(image, camera_, *o.model, o.filter.position_W(), config_);
    // A zero score is no observation at all (an infinite noise intensity); a
    // result beyond the local neighbourhood of the prediction is not one either.
    if (vision && !(vision->score > 0)) vision.reset();
    if (vision && (vision->ground_W - o.filter.position_W()).norm() > config_.vision_max_offset_m) {
      vision.reset();
    }
    const std::optional<Eigen::Vector2d> vision_W =
        vision ? std::optional(vision->ground_W) : std::nullopt;
    const double score = vision ? vision->score : 0.0;
    const Eigen::Matrix2d shape =
        vision ? VisionNoiseShape(vision->ground_W) : Eigen::Matrix2d::Identity();
    // The laser result fuses only in the paper's variant; vision-only still
    // takes the appearance model where the laser trajectory stands (below).
    // Without a trajectory, the feet that no trajectory took may stand in.
    std::optional<Eigen::Vector2d> fused_laser_W;
    if (sources_ == CuiFusionSources::kLaserAndVision) {
      fused_laser_W = laser_W;
      if (!laser_W && vision_W && config_.free_foot_gate_m > 0) {
        fused_laser_W = FreeFeetNear(laser.free_feet_W, o.filter.position_W());
      }
    }
    FusionConfidence c = o.filter.Correct(fused_laser_W, vision_W, score, shape);
    // Situation II: the laser errs where another trajectory is close by.
    const auto laser_confusable = [&] {
      if (config_.laser_conflict_neighbour_m <= 0) return true;
      const Eigen::Vector2d& p_W = live.at(o.laser_id)->p_W;
      return std::any_of(laser.live.begin(), laser.live.end(), [&](const LaserTrajectoryState& s) {
        return s.id != o.laser_id && (s.p_W - p_W).norm() <= config_.laser_conflict_neighbour_m;
      });
    };
    // Only a trajectory can be unlinked: free feet are no one's.
    if (laser_W && fused_laser_W && vision_W && c.laser < config_.laser_conflict_confidence &&
        c.vision >= config_.match_min_score && laser_confusable()) {
      o.laser_id = 0;
      ++conflicts_;
      c = o.filter.Correct(std::nullopt, vision_W, score, shape);
    }
    if (!o.model && laser_W) {
      if (const auto region = UsableBodyRegion(camera_, *laser_W, config_)) {
        o.model = ComputeColourHistogram(image, *region, config_.colour_bits);
      }
    }
    if (c.overall > config_.accept_confidence) {
      o.active = true;
      o.track.samples.push_back({.t_s = t_s, .p_W = o.filter.position_W()});
    } else if (o.active) {
      o.active = false;
      o.inactive_since_s = t_s;
    }
  }
  // The dead leave (ids stay in order of birth); with a model and a sample
  // they may still be re-linked for relink_memory_s.
  std::vector<Object> alive;
  for (Object& o : objects_) {
    if (o.active || t_s - o.inactive_since_s <= config_.inactive_timeout_s) {
      alive.push_back(std::move(o));
    } else if (config_.relink_memory_s > 0 && o.model && !o.track.samples.empty()) {
      o.laser_id = 0;
      lost_.push_back(std::move(o));
    } else {
      finished_.push_back(std::move(o.track));
    }
  }
  objects_ = std::move(alive);
  std::vector<Object> remembered;
  for (Object& o : lost_) {
    if (t_s - o.track.samples.back().t_s > config_.relink_memory_s) {
      finished_.push_back(std::move(o.track));
    } else {
      remembered.push_back(std::move(o));
    }
  }
  lost_ = std::move(remembered);

  LinkLaserTrajectories(image, laser, t_s);
  last_step_s_ = t_s;
}

// The mean of the one or two feet nearest `p_W` within free_foot_gate_m (of
// equally near ones the first, in the laser's order: deterministic).
std::optional<Eigen::Vector2d> CuiFusionTracker::FreeFeetNear(
    const std::vector<Eigen::Vector2d>& feet_W, const Eigen::Vector2d& p_W) const {
  const Eigen::Vector2d* nearest = nullptr;
  const Eigen::Vector2d* second = nullptr;
  double nearest_m = std::numeric_limits<double>::infinity(), second_m = nearest_m;
  for (const Eigen::Vector2d& f : feet_W) {
    const double d_m = (f - p_W).norm();
    if (d_m > config_.free_foot_gate_m) continue;
    if (d_m < nearest_m) {
      second = nearest;
      second_m = nearest_m;
      nearest = &f;
      nearest_m = d_m;
    } else if (d_m < second_m) {
      second = &f;
      second_m = d_m;
    }
  }
  if (!nearest) return std::nullopt;
  if (!second) return *nearest;
  return Eigen::Vector2d(0.5 * (*nearest + *second));
}

// The shape of a vision result's noise on the ground at `ground_W`
// (CuiFusionConfig::vision_noise_from_image): J J^T scaled to a smallest
// eigenvalue of 1, so that across the line of sight it is the paper's. Only
// where the laser can fix the distance: in the vision-only variant nothing
// else does, and a filter that trusts vision little along the line of sight
// drifts along it (scenarios/ci_crowd: MOTA 0.186 -> 0.051, docs/cui.md).
Eigen::Matrix2d CuiFusionTracker::VisionNoiseShape(const Eigen::Vector2d& ground_W) const {
  if (!config_.vision_noise_from_image || sources_ == CuiFusionSources::kVisionOnly) {
    return Eigen::Matrix2d::Identity();
  }
  const std::optional<BodyEllipse> e =
      ComputeBodyEllipse(camera_, ground_W, config_.body_height_m, config_.body_width_m);
  if (!e) return Eigen::Matrix2d::Identity();
  const std::optional<Eigen::Matrix2d> j =
      GroundPerPixel(camera_, Eigen::Vector2d(e->x_px, e->y_px), config_);
  if (!j) return Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d jj = *j * j->transpose();
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(jj).eigenvalues()(0);
  return smallest > 0 ? Eigen::Matrix2d(jj / smallest) : Eigen::Matrix2d::Identity();
}

void CuiFusionTracker::LinkLaserTrajectories(const CameraImage& image, const LaserFrame& laser,
                                             double t_s) {
  std::vector<const LaserTrajectoryState*> free;
  for (const LaserTrajectoryState& s : laser.live) {
    const bool held = std::any_of(objects_.begin(), objects_.end(),
                                  [&](const Object& o) { return o.laser_id == s.id; });
    if (!held) free.push_back(&s);
  }
  const auto position_at_t = [&](const LaserTrajectoryState& s) -> Eigen::Vector2d {
    return s.p_W + s.v_W * (t_s - laser.t_s);
  };
  // Every acceptable (trajectory, object) match, best first; objects j <
  // objects_.size() are live, the others lost_[j - objects_.size()].
  struct Match {
    double score;
    std::size_t trajectory, object;
  };
  std::vector<Match> matches;
  const auto try_match = [&](std::size_t i, std::size_t j, const Object& o,
                             const Eigen::Vector2d& p_W) {
    const std::optional<MeanShiftResult> m = MeanShiftTrack(image, camera_, *o.model, p_W, config_);
    if (!m || m->score < config_.relink_min_score) return;
    if ((m->ground_W - p_W).norm() > config_.relink_max_offset_m) return;
    matches.push_back({m->score, i, j});
  };
  for (std::size_t i = 0; i < free.size(); ++i) {
    const Eigen::Vector2d p_W = position_at_t(*free[i]);
    for (std::size_t j = 0; j < objects_.size(); ++j) {
      const Object& o = objects_[j];
      if (o.laser_id != 0 || !o.model) continue;
      if ((o.filter.position_W() - p_W).norm() > config_.relink_gate_m) continue;
      try_match(i, j, o, p_W);
    }
    for (std::size_t j = 0; j < lost_.size(); ++j) {
      const TrackSample& last = lost_[j].track.samples.back();
      const double gate_m = config_.relink_gate_m + config_.relink_speed_mps * (t_s - last.t_s);
      if ((last.p_W - p_W).norm() > gate_m) continue;
      try_match(i, objects_.size() + j, lost_[j], p_W);
    }
  }
  // Ties by trajectory, then object order: deterministic.
  std::stable_sort(matches.begin(), matches.end(),
                   [](const Match& a, const Match& b) { return a.score > b.score; });
  const std::size_t live_objects = objects_.size();
  std::vector<char> linked(free.size(), 0), taken(live_objects + lost_.size(), 0);
  for (const Match& m : matches) {
    if (linked[m.trajectory] || taken[m.object]) continue;
    linked[m.trajectory] = 1;
    taken[m.object] = 1;
    ++relinks_;
    const LaserTrajectoryState& s = *free[m.trajectory];
    if (m.object < live_objects) {
      objects_[m.object].laser_id = s.id;
      continue;
    }
    // A dead object revives at the trajectory, with its model and id.
    Object o = std::move(lost_[m.object - live_objects]);
    const Eigen::Vector2d p_W = position_at_t(s);
    o.filter = FusionFilter(p_W, s.v_W * step_period_s_, config_);
    o.laser_id = s.id;
    o.active = true;
    o.track.samples.push_back({.t_s = t_s, .p_W = p_W});
    objects_.push_back(std::move(o));
  }
  for (std::size_t j = lost_.size(); j-- > 0;) {
    if (taken[live_objects + j]) lost_.erase(lost_.begin() + static_cast<std::ptrdiff_t>(j));
  }
  // Laser trajectories that joined no one are new people (Fig. 1: "Link to an
  // existing object" or "Create a new object"), also those just unlinked for a
  // conflict: they are someone, and vision has just said it is not this object.
  for (std::size_t i = 0; i < free.size(); ++i) {
    const LaserTrajectoryState& s = *free[i];
    if (linked[i]) continue;
    const Eigen::Vector2d p_W = position_at_t(s);
    const std::optional<BodyEllipse> region = UsableBodyRegion(camera_, p_W, config_);
    if (sources_ == CuiFusionSources::kVisionOnly && !region) continue;
    const Eigen::Vector2d v_per_step =
        step_period_s_ > 0 ? Eigen::Vector2d(s.v_W * step_period_s_) : Eigen::Vector2d(0.0, 0.0);
    Object o{.id = next_id_,
             .filter = FusionFilter(p_W, v_per_step, config_),
             .model = std::nullopt,
             .laser_id = s.id,
             .track = {.id = next_id_, .samples = {}}};
    ++next_id_;
    o.track.samples.push_back({.t_s = t_s, .p_W = p_W});
    if (region) o.model = ComputeColourHistogram(image, *region, config_.colour_bits);
    objects_.push_back(std::move(o));
  }
}

}  // namespace footfall
