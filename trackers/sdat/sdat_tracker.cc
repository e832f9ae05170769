#include "trackers/sdat/sdat_tracker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <optional>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "base/check.h"
#include "base/random.h"
#include "trackers/sdat/association.h"
#include "trackers/sdat/max_distance.h"
#include "trackers/sdat/nearest_point.h"
#include "trackers/sdat/ransac.h"

namespace footfall {
namespace {

// Adds the seconds since construction to `total` when it goes out of scope.
class StageTimer {
 public:
  explicit StageTimer(double* total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~StageTimer() {
    *total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  double* total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

struct SdatTracker::Arena {
  explicit Arena(int num_threads) : arena(num_threads) {}
  tbb::task_arena arena;
};

SdatTracker::SdatTracker(const SdatConfig& config, std::uint64_t seed,
                         LabelledSweepObserver observer)
    : config_(config),
      energy_(config),
      seed_(seed),
      observer_(std::move(observer)),
      arena_(std::make_unique<Arena>(config.num_threads > 0
                                         ? config.num_threads
                                         : tbb::this_task_arena::max_concurrency())) {
  if (config_.detector == "max_distance") {
    max_distance_ = std::make_unique<MaxDistanceDetector>(config_.max_distance, config_.max_range_m);
  } else {
    FOOTFALL_CHECK(config_.detector == "nearest_point");
    nearest_point_ =
        std::make_unique<NearestPointDetector>(config_.nearest_point, config_.max_range_m);
  }
}

SdatTracker::~SdatTracker() = default;

int SdatTracker::num_threads() const { return arena_->arena.max_concurrency(); }

void SdatTracker::AddSweep(const LaserSweep& sweep) {
  if (!started_) {
    started_ = true;
    t_origin_s_ = sweep.t_start_s;
  }
  scan_period_s_ = std::max(scan_period_s_, sweep.t_end_s - sweep.t_start_s);
  ++stats_.sweeps;
  for (const LaserReturn& r : sweep.returns) stats_.returns += r.has_return;
  std::vector<LabelledSweep> labelled;
  {
    StageTimer timer(&stats_.detection_s);
    arena_->arena.execute([&] {
      labelled = nearest_point_ ? nearest_point_->Add(sweep) : max_distance_->Add(sweep);
    });
  }
  for (const LabelledSweep& l : labelled) OnLabelled(l);
  // Windows are extracted in batches of one per thread (the first of a batch
  // waits for the others to complete: a latency of num_threads windows).
  if (static_cast<int>(complete_.size()) >= num_threads()) ProcessComplete();
}

void SdatTracker::OnLabelled(const LabelledSweep& labelled) {
  if (observer_) observer_(labelled);
  const LaserSweep& sweep = labelled.sweep;
  for (std::size_t i = 0; i < sweep.returns.size(); ++i) {
    if (!labelled.moving[i]) continue;
    const LaserReturn& r = sweep.returns[i];
    const int c = static_cast<int>(std::floor((r.t_s - t_origin_s_) / config_.window_s));
    // A window already complete gets no more points (cannot happen for sweeps
    // in time order; a point just before the origin is not in any window).
    if (c < next_window_) continue;
    points_[c].push_back({.p_W = r.p_W.head<2>(), .t_s = r.t_s});
    ++stats_.moving_points;
  }
  // Later sweeps fire after this one ended: every window that ends by then is complete.
  while (t_origin_s_ + (next_window_ + 1) * config_.window_s <= sweep.t_end_s) {
    CompleteWindow(next_window_++);
  }
}

// The window is frozen as soon as it is complete, scan period included, so
// that what RANSAC sees does not depend on how windows are batched.
void SdatTracker::CompleteWindow(int c) {
  ControlWindow window{.index = c,
                       .t_begin_s = t_origin_s_ + c * config_.window_s,
                       .t_end_s = t_origin_s_ + (c + 1) * config_.window_s,
                       .scan_period_s = scan_period_s_,
                       .points = {}};
  if (auto it = points_.find(c); it != points_.end()) {
    window.points = std::move(it->second);
    points_.erase(it);
  }
  complete_.push_back(std::move(window));
}

// RANSAC of the complete windows in parallel, each from its own random
// stream, then their association one after another in window order.
void SdatTracker::ProcessComplete() {
  std::vector<std::vector<Tracklet>> found(complete_.size());
  std::vector<std::vector<SpaceTimePoint>> unexplained(complete_.size());
  const bool keep_unexplained = config_.gap_data_term && config_.max_gap_windows > 0;
  {
    StageTimer timer(&stats_.ransac_s);
    arena_->arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, complete_.size(), [&](std::size_t i) {
        std::mt19937_64 rng =
            DeriveRng(seed_, "sdat/ransac/" + std::to_string(complete_[i].index));
        found[i] = ExtractTracklets(complete_[i], energy_, rng,
                                    keep_unexplained ? &unexplained[i] : nullptr);
      });
    });
  }
  for (std::size_t i = 0; i < complete_.size(); ++i) {
    Associate(complete_[i].index, std::move(found[i]), std::move(unexplained[i]));
  }
  complete_.clear();
}

void SdatTracker::Associate(int c, std::vector<Tracklet> found,
                            std::vector<SpaceTimePoint> unexplained) {
  ++stats_.windows;
  stats_.tracklets += static_cast<std::int64_t>(found.size());
  std::vector<int> current;
  for (Tracklet& t : found) {
    const int index = static_cast<int>(tracklets_.size());
    SdatTrajectory trajectory{.t_s = {t.t_begin_s, t.t_end_s},
                          .p_W = {t.begin_W, t.end_W},
                          .tracklets = {index},
                          .first_window = c,
                          .last_window = c,
                          .energy = t.delta_energy + config_.lambda_traj};
    open_.emplace(index, std::move(trajectory));
    trajectory_of_[index] = index;
    current.push_back(index);
    tracklets_.push_back(std::move(t));
  }
  {
    StageTimer timer(&stats_.association_s);
    std::swap(previous_, current);  // previous_: window c; current: window c - 1
    if (!current.empty() && !previous_.empty()) {
      std::vector<const Tracklet*> ending, starting;
      std::vector<std::optional<Eigen::Vector2d>> before;
      std::vector<double> ending_energy;
      for (int i : current) {
        ending.push_back(&tracklets_[i]);
        const SdatTrajectory& x = open_.at(trajectory_of_.at(i));
        ending_energy.push_back(config_.count_ending_energy ? x.energy : 0.0);
        before.push_back(x.p_W.size() >= 3 ? std::optional(x.p_W[x.p_W.size() - 3])
                                           : std::nullopt);
      }
      std::vector<double> starting_energy;
      for (int k : previous_) {
        starting.push_back(&tracklets_[k]);
        starting_energy.push_back(config_.count_starting_energy ? open_.at(k).energy : 0.0);
      }
      for (const Link& link :
           SelectLinks(ConsecutiveLinkCandidates(ending, before, starting, energy_),
                       ending_energy, starting_energy)) {
        Tracklet& a = tracklets_[current[link.from]];
        Tracklet& b = tracklets_[previous_[link.to]];
        const Eigen::Vector2d merged = link.merged_W;
        a.end_W = merged;
        b.begin_W = merged;
        const int x_key = trajectory_of_.at(current[link.from]);
        const int y_key = trajectory_of_.at(previous_[link.to]);
        SdatTrajectory& x = open_.at(x_key);
        SdatTrajectory& y = open_.at(y_key);
        x.p_W.back() = merged;
        x.t_s.push_back(b.t_end_s);
        x.p_W.push_back(b.end_W);
        x.tracklets.push_back(previous_[link.to]);
        x.last_window = c;
        x.energy += y.energy + link.delta_energy;
        trajectory_of_[previous_[link.to]] = x_key;
        open_.erase(y_key);
      }
    }
    LinkAcrossGaps(c);
    // Window c - 1 is associated on both sides and its new trajectories have
    // met the semi-global pass: its points are no longer needed, but where a
    // trajectory ends (a later link may drop that tracklet and count its
    // points in the gap, or reconsider the consecutive link from it).
    const bool keep_ends = config_.gap_drop_last_tracklet || config_.gap_relink_consecutive;
    for (int i : current) {
      const auto it = trajectory_of_.find(i);
      if (!keep_ends || it == trajectory_of_.end() || open_.at(it->second).tracklets.back() != i) {
        ReleaseInliers(i);
      }
    }
    RetireBefore(c - 1 - config_.max_gap_windows);
    // Window c can lie in the gaps of links made from window c + 2 on (to
    // trajectories that start in c + 1), up to c + 1 + max_gap_windows.
    if (!unexplained.empty()) unexplained_[c] = std::move(unexplained);
    unexplained_.erase(unexplained_.begin(), unexplained_.lower_bound(c - config_.max_gap_windows));
  }
}

// The semi-global pass, one window behind (SemiGlobalCandidates): the
// trajectories that started in window c - 1 meet those that ended before.
void SdatTracker::LinkAcrossGaps(int c) {
  std::vector<int> start_keys, end_keys;
  std::vector<OpenTrajectory> starts, ends;
  std::vector<double> end_energy;
  for (const auto& [key, t] : open_) {
    if (t.first_window == c - 1) {
      start_keys.push_back(key);
      starts.push_back({.trajectory = &t, .first = &tracklets_[t.tracklets.front()]});
    } else if (t.last_window <= c - 2) {
      end_keys.push_back(key);
      const std::size_t m = t.tracklets.size();
      ends.push_back({.trajectory = &t,
                      .last = &tracklets_[t.tracklets.back()],
                      .before_last = m >= 2 ? &tracklets_[t.tracklets[m - 2]] : nullptr});
      end_energy.push_back(config_.count_ending_energy ? t.energy : 0.0);
    }
  }
  if (starts.empty() || ends.empty()) return;
  // The unexplained points of the windows a gap can span: c - 1 - max_gap_windows .. c - 1
  // (window c - 1 only when the start's first tracklet there is dropped).
  std::vector<SpaceTimePoint> gap_points;
  for (auto it = unexplained_.lower_bound(c - 1 - config_.max_gap_windows);
       it != unexplained_.end() && it->first <= c - 1; ++it) {
    gap_points.insert(gap_points.end(), it->second.begin(), it->second.end());
  }
  const std::vector<Link> chosen =
      SelectLinks(SemiGlobalCandidates(c, ends, starts, energy_, gap_points), end_energy);
  for (const Link& link : chosen) {
    SdatTrajectory& x = open_.at(end_keys[link.from]);
    SdatTrajectory& y = open_.at(start_keys[link.to]);
    std::size_t shared = 0;  // control points of y that x already has
    if (link.kind == LinkKind::kGapDroppingLast) {
      const int dropped = x.tracklets.back();
      x.energy += DropLastTrackletCost(x, tracklets_[dropped], energy_);
      x.t_s.pop_back();
      x.p_W.pop_back();
      x.tracklets.pop_back();
      trajectory_of_.erase(dropped);
      ReleaseInliers(dropped);
    } else if (link.kind == LinkKind::kGapDroppingFirst) {
      const int dropped = y.tracklets.front();
      y.energy += DropFirstTrackletCost(y, tracklets_[dropped], energy_);
      y.t_s.erase(y.t_s.begin());
      y.p_W.erase(y.p_W.begin());
      y.tracklets.erase(y.tracklets.begin());
      trajectory_of_.erase(dropped);
      ReleaseInliers(dropped);
    } else if (link.kind == LinkKind::kConsecutive) {
      tracklets_[x.tracklets.back()].end_W = link.merged_W;
      tracklets_[y.tracklets.front()].begin_W = link.merged_W;
      x.p_W.back() = link.merged_W;
      shared = 1;
    }
    ReleaseInliers(x.tracklets.back());
    x.t_s.insert(x.t_s.end(), y.t_s.begin() + shared, y.t_s.end());
    x.p_W.insert(x.p_W.end(), y.p_W.begin() + shared, y.p_W.end());
    x.tracklets.insert(x.tracklets.end(), y.tracklets.begin(), y.tracklets.end());
    for (int i : y.tracklets) trajectory_of_[i] = end_keys[link.from];
    x.last_window = y.last_window;
    x.energy += y.energy + link.delta_energy;
    open_.erase(start_keys[link.to]);
  }
}

void SdatTracker::ReleaseInliers(int tracklet) {
  tracklets_[tracklet].inliers.clear();
  tracklets_[tracklet].inliers.shrink_to_fit();
}

// Trajectories that ended before `window` can no longer be linked.
void SdatTracker::RetireBefore(int window) {
  for (auto it = open_.begin(); it != open_.end();) {
    if (it->second.last_window < window) {
      ReleaseInliers(it->second.tracklets.back());
      for (int i : it->second.tracklets) trajectory_of_.erase(i);
      closed_.push_back(std::move(it->second));
      it = open_.erase(it);
    } else {
      ++it;
    }
  }
}

std::vector<Track> SdatTracker::Finish() {
  std::vector<LabelledSweep> rest;
  {
    StageTimer timer(&stats_.detection_s);
    arena_->arena.execute(
        [&] { rest = nearest_point_ ? nearest_point_->Flush() : max_distance_->Flush(); });
  }
  for (const LabelledSweep& l : rest) OnLabelled(l);
  while (!points_.empty()) CompleteWindow(next_window_++);
  ProcessComplete();
  // The trajectories that started in the last window.
  {
    StageTimer timer(&stats_.association_s);
    LinkAcrossGaps(next_window_);
  }
  RetireBefore(next_window_ + 1);
  std::vector<const SdatTrajectory*> kept;
  for (const SdatTrajectory& t : closed_) {
    if (t.energy < 0.0 && t.duration_s() >= config_.min_track_duration_s &&
        (t.p_W.back() - t.p_W.front()).norm() >= config_.min_track_displacement_m) {
      kept.push_back(&t);
    }
  }
  std::sort(kept.begin(), kept.end(), [](const SdatTrajectory* a, const SdatTrajectory* b) {
    if (a->t_s.front() != b->t_s.front()) return a->t_s.front() < b->t_s.front();
    if (a->p_W.front().x() != b->p_W.front().x()) return a->p_W.front().x() < b->p_W.front().x();
    return a->p_W.front().y() < b->p_W.front().y();
  });
  std::vector<Track> tracks;
  for (const SdatTrajectory* t : kept) {
    Track track{.id = static_cast<int>(tracks.size()) + 1, .samples = {}};
    for (std::size_t i = 0; i < t->t_s.size(); ++i) {
      track.samples.push_back({.t_s = t->t_s[i], .p_W = t->p_W[i]});
    }
    for (int i : t->tracklets) tracklets_[i].track_id = track.id;
    tracks.push_back(std::move(track));
  }
  for (Tracklet& t : tracklets_) {
    t.inliers.clear();
    t.inliers.shrink_to_fit();
  }
  return tracks;
}

void WriteTrackletsCsv(std::ostream& out, const std::vector<Tracklet>& tracklets) {
  out << "window,t_begin_s,x_begin_m,y_begin_m,t_end_s,x_end_m,y_end_m,num_inliers,"
         "delta_energy,track_id\n";
  out << std::fixed;
  for (const Tracklet& t : tracklets) {
    out << t.window << ',' << std::setprecision(6) << t.t_begin_s << ',' << std::setprecision(4)
        << t.begin_W.x() << ',' << t.begin_W.y() << ',' << std::setprecision(6) << t.t_end_s
        << ',' << std::setprecision(4) << t.end_W.x() << ',' << t.end_W.y() << ','
        << t.num_inliers << ',' << std::setprecision(3) << t.delta_energy << ',' << t.track_id
        << '\n';
  }
}

}  // namespace footfall
