#include "metrics/eval_sequence.h"

#include <algorithm>
#include <cmath>

#include "base/polygon.h"
#include "base/assignment.h"

namespace footfall {
namespace {

// The distinct ids of a table, ascending, and each row's index among them.
// Ids are usually compact (1..N), so a direct table is used when the id range is
// small (O(rows)); otherwise a sort.
void DenseIds(const DetectionTable& table, std::vector<std::int64_t>* ids,
              std::vector<std::int32_t>* dense) {
  ids->clear();
  dense->resize(table.rows.size());
  if (table.rows.empty()) return;
  std::int64_t min = table.rows[0].id, max = table.rows[0].id;
  for (const Detection& d : table.rows) {
    min = std::min(min, d.id);
    max = std::max(max, d.id);
  }
  const std::uint64_t range = static_cast<std::uint64_t>(max) - static_cast<std::uint64_t>(min);
  if (range < 4 * table.rows.size() + 1024) {
    std::vector<std::int32_t> index(range + 1, -1);
    for (const Detection& d : table.rows) index[d.id - min] = 0;
    for (std::uint64_t k = 0; k <= range; ++k) {
      if (index[k] < 0) continue;
      index[k] = static_cast<std::int32_t>(ids->size());
      ids->push_back(min + static_cast<std::int64_t>(k));
    }
    for (std::size_t r = 0; r < table.rows.size(); ++r) (*dense)[r] = index[table.rows[r].id - min];
    return;
  }
  ids->reserve(table.rows.size());
  for (const Detection& d : table.rows) ids->push_back(d.id);
  std::sort(ids->begin(), ids->end());
  ids->erase(std::unique(ids->begin(), ids->end()), ids->end());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    (*dense)[r] = static_cast<std::int32_t>(
        std::lower_bound(ids->begin(), ids->end(), table.rows[r].id) - ids->begin());
  }
}

// Finds the pairs of one frame within reach, sorted by (gt, track).
class PairFinder {
 public:
  PairFinder(const MatchCriterion& criterion) : criterion_(criterion) {
    cutoff_m_ = std::max(criterion.threshold_m + MatchCriterion::kTolerance,
                         criterion.hota_zero_distance_m);
  }

  void Find(const Detection* gt, std::size_t n_gt, const Detection* tracks, std::size_t n_tracks,
            std::vector<NearPair>* pairs) {
    pairs->clear();
    if (n_gt == 0 || n_tracks == 0) return;
    // Every branch emits pairs ordered by (gt, track).
    if (criterion_.space == MatchSpace::kBox) {
      FindBoxes(gt, n_gt, tracks, n_tracks, pairs);
    } else if (n_gt * n_tracks <= 1024) {
      FindAll(gt, n_gt, tracks, n_tracks, pairs);
    } else {
      FindWithGrid(gt, n_gt, tracks, n_tracks, pairs);
    }
  }

 private:
  void AddIfNear(const Detection* gt, std::size_t g, const Detection* tracks, std::size_t t,
                 std::vector<NearPair>* pairs) const {
    // sqrt of the sum of squares, as numpy.linalg.norm computes it.
    const double dx = gt[g].x_m - tracks[t].x_m;
    const double dy = gt[g].y_m - tracks[t].y_m;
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
  void FindWithGrid(const Detection* gt, std::size_t n_gt, const Detection* tracks,
                    std::size_t n_tracks, std::vector<NearPair>* pairs) {
    cells_.clear();
    gt_cells_.clear();
    for (std::size_t t = 0; t < n_tracks; ++t) {
      const double cx = CellOf(tracks[t].x_m), cy = CellOf(tracks[t].y_m);
      if (!(std::abs(cx) < kMaxCell && std::abs(cy) < kMaxCell)) {
        return FindAll(gt, n_gt, tracks, n_tracks, pairs);
      }
      cells_.push_back({Key(cx, cy), static_cast<std::uint32_t>(t), 0.0, 0.0});
    }
    for (std::size_t g = 0; g < n_gt; ++g) {
      const double cx = CellOf(gt[g].x_m), cy = CellOf(gt[g].y_m);
      if (!(std::abs(cx) < kMaxCell - 2 && std::abs(cy) < kMaxCell - 2)) {
        return FindAll(gt, n_gt, tracks, n_tracks, pairs);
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

  void FindAll(const Detection* gt, std::size_t n_gt, const Detection* tracks, std::size_t n_tracks,
               std::vector<NearPair>* pairs) const {
    pairs->clear();
    for (std::size_t g = 0; g < n_gt; ++g) {
      for (std::size_t t = 0; t < n_tracks; ++t) AddIfNear(gt, g, tracks, t, pairs);
    }
  }

  void FindBoxes(const Detection* gt, std::size_t n_gt, const Detection* tracks,
                 std::size_t n_tracks, std::vector<NearPair>* pairs) const {
    for (std::size_t g = 0; g < n_gt; ++g) {
      for (std::size_t t = 0; t < n_tracks; ++t) {
        const double iou = BoxIou(gt[g].box, tracks[t].box);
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

Eigen::Vector2d RoiPoint(const Detection& d, MatchSpace space) {
  if (space == MatchSpace::kWorld) return {d.x_m, d.y_m};
  return {d.box.left_px + d.box.width_px / 2, d.box.top_px + d.box.height_px};
}

std::vector<EvalSequence> BuildEvalSequences(
    const DetectionTable& gt, const DetectionTable& tracks,
    const std::vector<std::vector<GtRole>>& roles_per_set, const MatchCriterion& criterion,
    Convention convention, const std::optional<std::vector<Eigen::Vector2d>>& roi_polygon) {
  const std::size_t n_sets = roles_per_set.size();
  std::vector<EvalSequence> sets(n_sets);
  std::vector<std::int64_t> gt_ids, track_ids;
  std::vector<std::int32_t> gt_dense, track_dense;
  DenseIds(gt, &gt_ids, &gt_dense);
  DenseIds(tracks, &track_ids, &track_dense);
  for (EvalSequence& s : sets) {
    s.space = criterion.space;
    s.gt_ids = gt_ids;
    s.track_ids = track_ids;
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

  std::size_t g0 = 0, t0 = 0;
  while (g0 < gt.rows.size() || t0 < tracks.rows.size()) {
    std::int64_t frame;
    if (g0 < gt.rows.size() && t0 < tracks.rows.size()) {
      frame = std::min(gt.rows[g0].frame, tracks.rows[t0].frame);
    } else if (g0 < gt.rows.size()) {
      frame = gt.rows[g0].frame;
    } else {
      frame = tracks.rows[t0].frame;
    }
    std::size_t g1 = g0, t1 = t0;
    while (g1 < gt.rows.size() && gt.rows[g1].frame == frame) ++g1;
    while (t1 < tracks.rows.size() && tracks.rows[t1].frame == frame) ++t1;
    const std::size_t n_gt = g1 - g0, n_tracks = t1 - t0;
    const Detection* frame_gt = gt.rows.data() + g0;
    const Detection* frame_tracks = tracks.rows.data() + t0;
    double t_s = Detection::kNaN;
    if (n_gt > 0 && gt.has_t) {
      t_s = frame_gt[0].t_s;
    } else if (n_tracks > 0 && tracks.has_t) {
      t_s = frame_tracks[0].t_s;
    }

    finder.Find(frame_gt, n_gt, frame_tracks, n_tracks, &raw);
    bool any_outside = false;
    if (roi_polygon) {
      outside.assign(n_tracks, 0);
      for (std::size_t t = 0; t < n_tracks; ++t) {
        outside[t] = !InsidePolygon(*roi_polygon, RoiPoint(frame_tracks[t], criterion.space));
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
            IgnoredTrack ignored{frame, t_s, frame_tracks[t].id, kNoId, Detection::kNaN};
            if (g >= 0) {
              ignored.gt_id = frame_gt[g].id;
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
        s.gt.push_back(gt_dense[g0 + g]);
      }
      f.gt_end = static_cast<std::uint32_t>(s.gt.size());
      f.track_begin = static_cast<std::uint32_t>(s.track.size());
      for (std::size_t t = 0; t < n_tracks; ++t) {
        if (new_track_index[t] < 0) continue;
        new_track_index[t] = static_cast<int>(s.track.size() - f.track_begin);
        s.track.push_back(track_dense[t0 + t]);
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
