#include "metrics/eval_sequence.h"

#include <algorithm>
#include <cmath>

#include "base/polygon.h"
#include "base/assignment.h"

namespace footfall {
namespace {

// The distinct ids of a table, ascending, and the dense index of each. Ids are
// usually compact (1..N), so a direct table is used when the id range is small
// (O(rows)); otherwise a binary search among the sorted ids. Looked up row by row
// rather than stored per row: 4 bytes a row less to fault in.
class DenseIds {
 public:
  explicit DenseIds(const RowVector<std::int64_t>& row_ids) {
    if (row_ids.empty()) return;
    const auto [min_it, max_it] = std::minmax_element(row_ids.begin(), row_ids.end());
    min_ = *min_it;
    const std::uint64_t range =
        static_cast<std::uint64_t>(*max_it) - static_cast<std::uint64_t>(min_);
    if (range < 4 * row_ids.size() + 1024) {
      index_.assign(range + 1, -1);
      for (std::int64_t id : row_ids) index_[id - min_] = 0;
      for (std::uint64_t k = 0; k <= range; ++k) {
        if (index_[k] < 0) continue;
        index_[k] = static_cast<std::int32_t>(ids_.size());
        ids_.push_back(min_ + static_cast<std::int64_t>(k));
      }
      return;
    }
    ids_.assign(row_ids.begin(), row_ids.end());
    std::sort(ids_.begin(), ids_.end());
    ids_.erase(std::unique(ids_.begin(), ids_.end()), ids_.end());
  }

  const std::vector<std::int64_t>& ids() const { return ids_; }
  // `id` must be one of the table's.
  std::int32_t operator()(std::int64_t id) const {
    if (!index_.empty()) return index_[id - min_];
    return static_cast<std::int32_t>(std::lower_bound(ids_.begin(), ids_.end(), id) - ids_.begin());
  }

 private:
  std::vector<std::int64_t> ids_;
  std::vector<std::int32_t> index_;  // id - min_ -> dense index, -1 for no such id
  std::int64_t min_{0};
};

// One frame's rows of one table, as the pair finder compares them: positions in
// the world plane or image boxes (the other pointers are null).
struct FrameRows {
  const double* x_m{nullptr};
  const double* y_m{nullptr};
  const ImageBox* box{nullptr};
  std::size_t size{0};
};

FrameRows Slice(const DetectionRows& rows, std::size_t begin, std::size_t end, MatchSpace space) {
  FrameRows f;
  f.size = end - begin;
  if (space == MatchSpace::kWorld) {
    f.x_m = rows.x_m.data() + begin;
    f.y_m = rows.y_m.data() + begin;
  } else {
    f.box = rows.box.data() + begin;
  }
  return f;
}

// Finds the pairs of one frame within reach, sorted by (gt, track).
class PairFinder {
 public:
  PairFinder(const MatchCriterion& criterion) : criterion_(criterion) {
    cutoff_m_ = std::max(criterion.threshold_m + MatchCriterion::kTolerance,
                         criterion.hota_zero_distance_m);
  }

  void Find(const FrameRows& gt, const FrameRows& tracks, std::vector<NearPair>* pairs) {
    pairs->clear();
    if (gt.size == 0 || tracks.size == 0) return;
    // Every branch emits pairs ordered by (gt, track).
    if (criterion_.space == MatchSpace::kBox) {
      FindBoxes(gt, tracks, pairs);
    } else if (gt.size * tracks.size <= 1024) {
      FindAll(gt, tracks, pairs);
    } else {
      FindWithGrid(gt, tracks, pairs);
    }
  }

 private:
  void AddIfNear(const FrameRows& gt, std::size_t g, const FrameRows& tracks, std::size_t t,
                 std::vector<NearPair>* pairs) const {
    // sqrt of the sum of squares, as numpy.linalg.norm computes it.
    const double dx = gt.x_m[g] - tracks.x_m[t];
    const double dy = gt.y_m[g] - tracks.y_m[t];
    const double d = std::sqrt(dx * dx + dy * dy);
    if (d <= cutoff_m_) {
      pairs->push_back({static_cast<std::uint32_t>(g), static_cast<std::uint32_t>(t), d});
    }
  }

  // Cells of side cutoff_m_; a cell index is packed into 32 bits, so positions
  // beyond about 1e9 cutoffs from the origin fall back to comparing every pair.
  static constexpr double kMaxCell = 2.0e9;
  double CellOf(double v) const { return std::floor(v / cutoff_m_); }
  static std::uint64_t Key(double cx, double cy) {
    const auto x =
        static_cast<std::uint64_t>(static_cast<std::int64_t>(cx) + (std::int64_t{1} << 31));
    const auto y =
        static_cast<std::uint64_t>(static_cast<std::int64_t>(cy) + (std::int64_t{1} << 31));
    return (x << 32) | y;
  }

  // Objects and tracks are both sorted by cell key. For each column offset dx,
  // the key range [cell(x + dx, y - 1), cell(x + dx, y + 1)] of an object grows
  // with the object's own key, so one forward sweep over the sorted tracks finds
  // every neighbour: O(n log n) for the sorts, then linear.
  void FindWithGrid(const FrameRows& gt, const FrameRows& tracks, std::vector<NearPair>* pairs) {
    cells_.clear();
    gt_cells_.clear();
    for (std::size_t t = 0; t < tracks.size; ++t) {
      const double cx = CellOf(tracks.x_m[t]), cy = CellOf(tracks.y_m[t]);
      if (!(std::abs(cx) < kMaxCell && std::abs(cy) < kMaxCell)) {
        return FindAll(gt, tracks, pairs);
      }
      cells_.push_back({Key(cx, cy), static_cast<std::uint32_t>(t), 0.0, 0.0});
    }
    for (std::size_t g = 0; g < gt.size; ++g) {
      const double cx = CellOf(gt.x_m[g]), cy = CellOf(gt.y_m[g]);
      if (!(std::abs(cx) < kMaxCell - 2 && std::abs(cy) < kMaxCell - 2)) {
        return FindAll(gt, tracks, pairs);
      }
      gt_cells_.push_back({Key(cx, cy), static_cast<std::uint32_t>(g), cx, cy});
    }
    auto by_key = [](const CellEntry& a, const CellEntry& b) {
      return a.key < b.key || (a.key == b.key && a.index < b.index);
    };
    std::sort(cells_.begin(), cells_.end(), by_key);
    std::sort(gt_cells_.begin(), gt_cells_.end(), by_key);
    for (double dx = -1; dx <= 1; ++dx) {
      std::size_t from = 0;
      for (const CellEntry& g : gt_cells_) {
        const std::uint64_t low = Key(g.cx + dx, g.cy - 1), high = Key(g.cx + dx, g.cy + 1);
        while (from < cells_.size() && cells_[from].key < low) ++from;
        for (std::size_t k = from; k < cells_.size() && cells_[k].key <= high; ++k) {
          AddIfNear(gt, g.index, tracks, cells_[k].index, pairs);
        }
      }
    }
    std::sort(pairs->begin(), pairs->end(), [](const NearPair& a, const NearPair& b) {
      return a.gt < b.gt || (a.gt == b.gt && a.track < b.track);
    });
  }

  void FindAll(const FrameRows& gt, const FrameRows& tracks, std::vector<NearPair>* pairs) const {
    pairs->clear();
    for (std::size_t g = 0; g < gt.size; ++g) {
      for (std::size_t t = 0; t < tracks.size; ++t) AddIfNear(gt, g, tracks, t, pairs);
    }
  }

  void FindBoxes(const FrameRows& gt, const FrameRows& tracks, std::vector<NearPair>* pairs) const {
    for (std::size_t g = 0; g < gt.size; ++g) {
      for (std::size_t t = 0; t < tracks.size; ++t) {
        const double iou = BoxIou(gt.box[g], tracks.box[t]);
        if (iou > 0.0) {
          pairs->push_back({static_cast<std::uint32_t>(g), static_cast<std::uint32_t>(t), iou});
        }
      }
    }
  }

  struct CellEntry {
    std::uint64_t key;
    std::uint32_t index;  // row within the frame
    double cx, cy;        // cell coordinates (objects only)
  };

  const MatchCriterion& criterion_;
  double cutoff_m_;
  std::vector<CellEntry> cells_;
  std::vector<CellEntry> gt_cells_;
};

}  // namespace

double BoxIou(const ImageBox& a, const ImageBox& b) {
  constexpr double kEps = 2.220446049250313e-16;  // numpy.finfo(float).eps
  const double ax0 = a.left_px, ay0 = a.top_px;
  const double ax1 = a.left_px + a.width_px, ay1 = a.top_px + a.height_px;
  const double bx0 = b.left_px, by0 = b.top_px;
  const double bx1 = b.left_px + b.width_px, by1 = b.top_px + b.height_px;
  const double iw = std::max(std::min(ax1, bx1) - std::max(ax0, bx0), 0.0);
  const double ih = std::max(std::min(ay1, by1) - std::max(ay0, by0), 0.0);
  const double intersection = iw * ih;
  const double area_a = (ax1 - ax0) * (ay1 - ay0);
  const double area_b = (bx1 - bx0) * (by1 - by0);
  const double union_area = area_a + area_b - intersection;
  if (area_a <= kEps || area_b <= kEps || union_area <= kEps) return 0.0;
  return intersection / union_area;
}

Eigen::Vector2d RoiPoint(const DetectionRows& rows, std::size_t k, MatchSpace space) {
  if (space == MatchSpace::kWorld) return {rows.x_m[k], rows.y_m[k]};
  const ImageBox& box = rows.box[k];
  return {box.left_px + box.width_px / 2, box.top_px + box.height_px};
}

std::vector<EvalSequence> BuildEvalSequences(
    const DetectionTable& gt, const DetectionTable& tracks,
    const std::vector<std::vector<GtRole>>& roles_per_set, const MatchCriterion& criterion,
    Convention convention, const std::optional<std::vector<Eigen::Vector2d>>& roi_polygon) {
  const std::size_t n_sets = roles_per_set.size();
  std::vector<EvalSequence> sets(n_sets);
  const DenseIds gt_dense(gt.rows.id), track_dense(tracks.rows.id);
  for (EvalSequence& s : sets) {
    s.space = criterion.space;
    s.gt_ids = gt_dense.ids();
    s.track_ids = track_dense.ids();
    s.gt.reserve(gt.rows.size());
    s.track.reserve(tracks.rows.size());
    s.pairs.reserve(std::min(gt.rows.size(), tracks.rows.size()) + 1024);
  }

  PairFinder finder(criterion);
  MatchingWorkspace workspace;
  std::vector<NearPair> raw;
  std::vector<WeightedEdge> edges;
  std::vector<int> matched_gt_of_track, new_gt_index, new_track_index;
  std::vector<char> outside;

  const RowVector<std::int64_t>& gt_frames = gt.rows.frame;
  const RowVector<std::int64_t>& track_frames = tracks.rows.frame;
  std::size_t g0 = 0, t0 = 0;
  while (g0 < gt_frames.size() || t0 < track_frames.size()) {
    std::int64_t frame;
    if (g0 < gt_frames.size() && t0 < track_frames.size()) {
      frame = std::min(gt_frames[g0], track_frames[t0]);
    } else if (g0 < gt_frames.size()) {
      frame = gt_frames[g0];
    } else {
      frame = track_frames[t0];
    }
    std::size_t g1 = g0, t1 = t0;
    while (g1 < gt_frames.size() && gt_frames[g1] == frame) ++g1;
    while (t1 < track_frames.size() && track_frames[t1] == frame) ++t1;
    const std::size_t n_gt = g1 - g0, n_tracks = t1 - t0;
    double t_s = Detection::kNaN;
    if (n_gt > 0 && gt.has_t) {
      t_s = gt.rows.t_s[g0];
    } else if (n_tracks > 0 && tracks.has_t) {
      t_s = tracks.rows.t_s[t0];
    }

    finder.Find(Slice(gt.rows, g0, g1, criterion.space),
                Slice(tracks.rows, t0, t1, criterion.space), &raw);
    bool any_outside = false;
    if (roi_polygon) {
      outside.assign(n_tracks, 0);
      for (std::size_t t = 0; t < n_tracks; ++t) {
        outside[t] = !InsidePolygon(*roi_polygon, RoiPoint(tracks.rows, t0 + t, criterion.space));
        any_outside = any_outside || outside[t];
      }
    }

    for (std::size_t set = 0; set < n_sets; ++set) {
      const GtRole* roles = roles_per_set[set].data() + g0;
      EvalSequence& s = sets[set];
      EvalSequence::Frame f;
      f.frame = frame;
      f.t_s = t_s;

      bool any_ignored = false;
      for (std::size_t g = 0; g < n_gt; ++g)
        any_ignored = any_ignored || roles[g] == GtRole::kIgnored;
      new_track_index.assign(n_tracks, 0);
      if ((any_ignored || any_outside) && n_tracks > 0) {
        edges.clear();
        for (const NearPair& p : raw) {
          const GtRole role = roles[p.gt];
          const bool takes_part =
              role == GtRole::kScored || role == GtRole::kIgnored ||
              (role == GtRole::kDropped && convention == Convention::kMotChallenge);
          if (!takes_part || !criterion.Matches(p.value)) continue;
          const double weight = convention == Convention::kClear
                                    ? criterion.ClearCost(p.value)
                                    : criterion.MotChallengeSimilarity(p.value);
          edges.push_back({static_cast<int>(p.gt), static_cast<int>(p.track), weight});
        }
        const std::vector<MatchedPair> matched =
            convention == Convention::kClear
                ? workspace.MaxCardinalityMinCost(static_cast<int>(n_gt),
                                                  static_cast<int>(n_tracks), edges)
                : workspace.MaxWeight(static_cast<int>(n_gt), static_cast<int>(n_tracks), edges);
        matched_gt_of_track.assign(n_tracks, -1);
        for (const MatchedPair& m : matched) matched_gt_of_track[m.col] = m.row;
        for (std::size_t t = 0; t < n_tracks; ++t) {
          const int g = matched_gt_of_track[t];
          const bool on_ignored = g >= 0 && roles[g] == GtRole::kIgnored;
          const bool lost_outside =
              any_outside && outside[t] && (g < 0 || roles[g] != GtRole::kScored);
          if (on_ignored || lost_outside) {
            new_track_index[t] = -1;
            IgnoredTrack ignored{frame, t_s, tracks.rows.id[t0 + t], kNoId, Detection::kNaN};
            if (g >= 0) {
              ignored.gt_id = gt.rows.id[g0 + g];
              const NearPair key{static_cast<std::uint32_t>(g), static_cast<std::uint32_t>(t), 0};
              const auto it = std::lower_bound(
                  raw.begin(), raw.end(), key, [](const NearPair& a, const NearPair& b) {
                    return a.gt < b.gt || (a.gt == b.gt && a.track < b.track);
                  });
              if (it != raw.end() && it->gt == key.gt && it->track == key.track) {
                ignored.value = it->value;
              }
            }
            s.ignored_tracks.push_back(ignored);
          }
        }
      }

      f.gt_begin = static_cast<std::uint32_t>(s.gt.size());
      new_gt_index.assign(n_gt, -1);
      for (std::size_t g = 0; g < n_gt; ++g) {
        if (roles[g] != GtRole::kScored) continue;
        new_gt_index[g] = static_cast<int>(s.gt.size() - f.gt_begin);
        s.gt.push_back(gt_dense(gt.rows.id[g0 + g]));
      }
      f.gt_end = static_cast<std::uint32_t>(s.gt.size());
      f.track_begin = static_cast<std::uint32_t>(s.track.size());
      for (std::size_t t = 0; t < n_tracks; ++t) {
        if (new_track_index[t] < 0) continue;
        new_track_index[t] = static_cast<int>(s.track.size() - f.track_begin);
        s.track.push_back(track_dense(tracks.rows.id[t0 + t]));
      }
      f.track_end = static_cast<std::uint32_t>(s.track.size());
      f.pair_begin = static_cast<std::uint32_t>(s.pairs.size());
      for (const NearPair& p : raw) {
        const int g = new_gt_index[p.gt];
        const int t = new_track_index[p.track];
        if (g < 0 || t < 0) continue;
        s.pairs.push_back({static_cast<std::uint32_t>(g), static_cast<std::uint32_t>(t), p.value});
      }
      f.pair_end = static_cast<std::uint32_t>(s.pairs.size());
      s.frames.push_back(f);
    }
    g0 = g1;
    t0 = t1;
  }
  return sets;
}

}  // namespace footfall
