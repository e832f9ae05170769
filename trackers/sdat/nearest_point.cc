#include "trackers/sdat/nearest_point.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <nanoflann.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "base/check.h"

namespace footfall {

// The returns of one sweep that the detector considers, as nanoflann's dataset.
struct NearestPointDetector::Indexed {
  struct Cloud {
    std::vector<Eigen::Vector3d> p_W;
    std::vector<double> t_s;
    std::size_t kdtree_get_point_count() const { return p_W.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const { return p_W[i][dim]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                   Cloud, 3, std::uint32_t>;

  LaserSweep sweep;
  std::vector<std::int32_t> point_of_return;  // -1: not considered
  Cloud cloud;
  std::vector<double> range_m;  // by point
  std::unique_ptr<Tree> tree;
  // The point of each (laser, azimuth cell), -1 where none: the range image
  // of a static sensor, for the shortcut in Label().
  std::vector<std::int32_t> image;
  int num_cells{0};

  static int Cell(double azimuth_deg) {
    const int cell = static_cast<int>(std::floor(azimuth_deg / kImageCellDeg));
    return std::clamp(cell, 0, kImageCells - 1);
  }
  std::int32_t PointAt(int beam, int cell) const {
    if (beam < 0 || cell < 0 || cell >= kImageCells) return -1;
    const std::size_t i = static_cast<std::size_t>(beam) * kImageCells + cell;
    return i < image.size() ? image[i] : -1;
  }
  // Azimuth cells of the range image: finer than any Velodyne's column spacing
  // (0.08 degrees at 5 Hz), so that a cell holds one firing per sweep.
  static constexpr double kImageCellDeg = 0.05;
  static constexpr int kImageCells = 7200;
};

namespace {

// Returns labelled per TBB task: a few milliseconds of work when most are
// settled by the range-image shortcut, so that task overhead stays small.
constexpr std::size_t kReturnsPerTask = 4096;

// nanoflann result set that only counts neighbours whose time gap to the query
// lies in the window of Eq. 1 and stops the search once `needed` are found.
class WindowCounter {
 public:
  WindowCounter(double radius2, const std::vector<double>& t_s, double t_query, double gap_min_s,
                double gap_max_s, int needed)
      : radius2_(radius2), t_s_(t_s), t_query_(t_query), gap_min_s_(gap_min_s),
        gap_max_s_(gap_max_s), needed_(needed) {}
  std::size_t size() const { return static_cast<std::size_t>(count_); }
  bool full() const { return true; }
  bool addPoint(double distance2, std::uint32_t index) {
    if (distance2 < radius2_) {
      const double gap = std::abs(t_s_[index] - t_query_);
      if (gap > gap_min_s_ && gap < gap_max_s_) ++count_;
    }
    return count_ < needed_;
  }
  double worstDist() const { return radius2_; }
  int count() const { return count_; }

 private:
  double radius2_;
  const std::vector<double>& t_s_;
  double t_query_, gap_min_s_, gap_max_s_;
  int needed_;
  int count_{0};
};

}  // namespace

NearestPointDetector::NearestPointDetector(const NearestPointConfig& config, double max_range_m)
    : config_(config), max_range_m_(max_range_m) {}

NearestPointDetector::~NearestPointDetector() = default;

std::vector<LabelledSweep> NearestPointDetector::Add(LaserSweep sweep) {
  auto indexed = std::make_unique<Indexed>();
  indexed->point_of_return.assign(sweep.returns.size(), -1);
  for (std::size_t i = 0; i < sweep.returns.size(); ++i) {
    const LaserReturn& r = sweep.returns[i];
    if (!r.has_return || r.range_m > max_range_m_) continue;
    const auto p = static_cast<std::int32_t>(indexed->cloud.p_W.size());
    indexed->point_of_return[i] = p;
    if (r.beam >= 0) {
      const std::size_t cell =
          static_cast<std::size_t>(r.beam) * Indexed::kImageCells + Indexed::Cell(r.azimuth_deg);
      if (cell >= indexed->image.size()) indexed->image.resize(cell + 1, -1);
      indexed->image[cell] = p;
    }
    indexed->cloud.p_W.push_back(r.p_W);
    indexed->cloud.t_s.push_back(r.t_s);
    indexed->range_m.push_back(r.range_m);
  }
  indexed->sweep = std::move(sweep);
  Indexed* added = indexed.get();
  sweeps_.push_back(std::move(indexed));
  // Building the tree takes about as long as labelling a sweep (profile in
  // docs/benchmarks.md), so the two run side by side: a sweep is labelled only
  // once the newest starts a whole Eq. 1 window after it ends (LabelComplete),
  // so Label() never looks at the sweep whose tree is being built.
  std::vector<LabelledSweep> out;
  tbb::parallel_invoke(
      [added] {
        added->tree = std::make_unique<Indexed::Tree>(
            3, added->cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
      },
      [&] { out = LabelComplete(false); });
  Retire();
  return out;
}

std::vector<LabelledSweep> NearestPointDetector::Flush() {
  std::vector<LabelledSweep> out = LabelComplete(true);
  Retire();
  return out;
}

std::vector<LabelledSweep> NearestPointDetector::LabelComplete(bool all) {
  std::vector<LabelledSweep> out;
  const double newest_s = sweeps_.empty() ? 0.0 : sweeps_.back()->sweep.t_start_s;
  while (next_ < sweeps_.size() &&
         (all || newest_s >= sweeps_[next_]->sweep.t_end_s + config_.window_end_s())) {
    out.push_back(Label(next_));
    ++next_;
  }
  return out;
}

void NearestPointDetector::Retire() {
  // A labelled sweep is kept while it can still be a neighbour of an
  // unlabelled one (or of the next to arrive): until it ended a whole window
  // before that one starts.
  while (next_ > 0) {
    const double horizon_s =
        next_ < sweeps_.size() ? sweeps_[next_]->sweep.t_start_s : sweeps_.back()->sweep.t_end_s;
    if (sweeps_.front()->sweep.t_end_s + config_.window_end_s() >= horizon_s) break;
    sweeps_.pop_front();
    --next_;
  }
}

LabelledSweep NearestPointDetector::Label(std::size_t k) const {
  const Indexed& target = *sweeps_[k];
  const double gap_min_s = config_.window_begin_s(), gap_max_s = config_.window_end_s();
  // Only sweeps that can hold a firing in the window of some return of the target.
  std::vector<const Indexed*> others;
  for (const auto& s : sweeps_) {
    if (s.get() == &target) continue;
    const bool after = s->sweep.t_start_s < target.sweep.t_end_s + gap_max_s &&
                       s->sweep.t_end_s > target.sweep.t_start_s + gap_min_s;
    const bool before = s->sweep.t_end_s > target.sweep.t_start_s - gap_max_s &&
                        s->sweep.t_start_s < target.sweep.t_end_s - gap_min_s;
    if (after || before) {
      FOOTFALL_CHECK(s->tree != nullptr);  // see Add(): never the sweep being indexed
      others.push_back(s.get());
    }
  }
  const double radius2 = config_.neighbour_radius_m * config_.neighbour_radius_m;
  // static_min_each_side: what each half of the window needs, before and
  // after (sweeps do not overlap, so each other sweep lies in one half); a
  // half the capture has not seen whole needs none.
  const int total = config_.static_min_neighbours;
  const bool before_seen = sweeps_.front()->sweep.t_start_s <= target.sweep.t_start_s - gap_max_s;
  const bool after_seen = sweeps_.back()->sweep.t_end_s >= target.sweep.t_end_s + gap_max_s;
  const int each = config_.static_min_each_side;
  const std::array<int, 2> each_needed = {before_seen ? each : 0, after_seen ? each : 0};
  std::vector<int> half_of;  // by entry of `others`: 0 before the target, 1 after
  for (const Indexed* s : others) {
    half_of.push_back(s->sweep.t_start_s < target.sweep.t_start_s ? 0 : 1);
  }
  // The sweeps of `half` in the window in which return i could have been
  // seen again: its laser's firings near its azimuth (the shortcut's two
  // cells; firing times taken as the target's shifted by the sweeps' starts)
  // met its depth or beyond, or nothing, rather than only something in front
  // of it (neighbour_radius_m nearer).
  const auto clear_sweeps = [&](int half, std::size_t i) {
    const std::int32_t p = target.point_of_return[i];
    const LaserReturn& r = target.sweep.returns[i];
    const int cell = Indexed::Cell(r.azimuth_deg);
    const double front_m = target.range_m[p] - config_.neighbour_radius_m;
    int clear = 0;
    for (std::size_t j = 0; j < others.size(); ++j) {
      const double gap = std::abs(others[j]->sweep.t_start_s - target.sweep.t_start_s);
      if (half_of[j] != half || !(gap > gap_min_s && gap < gap_max_s)) continue;
      bool in_front = false, behind = false;
      for (int dc = -2; dc <= 2; ++dc) {
        const std::int32_t n = others[j]->PointAt(r.beam, cell + dc);
        if (n >= 0) (others[j]->range_m[n] < front_m ? in_front : behind) = true;
      }
      clear += behind || !in_front;
    }
    return clear;
  };
  // Whether return i is moving: a function of the sweeps alone, so the returns
  // are labelled in parallel (in the caller's TBB arena) with the same result
  // whatever the thread count. One byte per return, as std::vector<bool> packs
  // bits that two threads cannot write at once.
  auto is_moving = [&](std::size_t i) {
    const std::int32_t p = target.point_of_return[i];
    if (p < 0) return false;
    const Eigen::Vector3d& q = target.cloud.p_W[p];
    const double t_s = target.cloud.t_s[p];
    // Shortcut, same result: the returns of the same laser within two azimuth
    // cells (0.1 degrees, as each sweep's columns start at another phase) of
    // each other sweep are searched first (for a static sensor they are where
    // the same surface is, so nearly every static return is settled here);
    // only when they are too few does the k-d tree count every neighbour.
    const LaserReturn& r = target.sweep.returns[i];
    const int cell = Indexed::Cell(r.azimuth_deg);
    std::array<int, 2> found = {0, 0};  // by half
    // How many more neighbours a sweep of half h can usefully give.
    const auto wanted = [&](int h) {
      return std::max(total - found[0] - found[1], each_needed[h] - found[h]);
    };
    const auto done = [&] { return wanted(0) <= 0 && wanted(1) <= 0; };
    for (std::size_t j = 0; j < others.size(); ++j) {
      const Indexed* s = others[j];
      const int h = half_of[j];
      for (int dc = -2; dc <= 2 && wanted(h) > 0; ++dc) {
        const std::int32_t n = s->PointAt(r.beam, cell + dc);
        if (n < 0) continue;
        const double gap = std::abs(s->cloud.t_s[n] - t_s);
        found[h] +=
            gap > gap_min_s && gap < gap_max_s && (s->cloud.p_W[n] - q).squaredNorm() < radius2;
      }
      if (done()) return false;
    }
    found = {0, 0};
    for (std::size_t j = 0; j < others.size(); ++j) {
      const int h = half_of[j];
      if (wanted(h) <= 0) continue;
      WindowCounter counter(radius2, others[j]->cloud.t_s, t_s, gap_min_s, gap_max_s, wanted(h));
      others[j]->tree->findNeighbors(counter, q.data(), nanoflann::SearchParams());
      found[h] += counter.count();
      if (done()) return false;
    }
    if (found[0] + found[1] < total) return true;
    // A half asks no more neighbours than it had sweeps that could see the
    // return: where someone stood in front of it (a person passing between
    // the scanner and a wall), static surface leaves no neighbour.
    for (int h = 0; h < 2; ++h) {
      if (found[h] < each_needed[h] && found[h] < clear_sweeps(h, i)) return true;
    }
    return false;
  };
  std::vector<char> moving(target.sweep.returns.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, moving.size(), kReturnsPerTask),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        moving[i] = is_moving(i);
                      }
                    });
  LabelledSweep out;
  out.moving.assign(moving.begin(), moving.end());
  out.sweep = target.sweep;
  return out;
}

}  // namespace footfall
