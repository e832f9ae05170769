#include "metrics/identity.h"

#include <algorithm>
#include <unordered_map>
#include <vector>

#include "base/assignment.h"

namespace footfall {

IdentityResult ComputeIdentity(const EvalSequence& seq, Convention convention,
                               const MatchCriterion& criterion) {
  // Frames in which each (object, hypothesis) pair matches.
  std::unordered_map<std::uint64_t, std::int64_t> together;
  together.reserve(seq.gt_ids.size() + seq.track_ids.size());
  // Most objects keep their hypothesis from frame to frame: remember each
  // object's last counter (map nodes do not move) to skip the hash look-up.
  std::vector<std::int32_t> last_track(seq.gt_ids.size(), -1);
  std::vector<std::int64_t*> last_counter(seq.gt_ids.size(), nullptr);
  for (const EvalSequence::Frame& f : seq.frames) {
    for (std::uint32_t k = f.pair_begin; k < f.pair_end; ++k) {
      const NearPair& p = seq.pairs[k];
      if (!criterion.Matches(p.value)) continue;
      const std::int32_t o = seq.gt[f.gt_begin + p.gt];
      const std::int32_t h = seq.track[f.track_begin + p.track];
      if (last_track[o] != h) {
        last_track[o] = h;
        last_counter[o] =
            &together[(static_cast<std::uint64_t>(o) << 32) | static_cast<std::uint32_t>(h)];
      }
      ++*last_counter[o];
    }
  }
  std::vector<WeightedEdge> edges;
  edges.reserve(together.size());
  for (const auto& [key, count] : together) {
    edges.push_back({static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu),
                     static_cast<double>(count)});
  }
  // Input order must not depend on the hash map, so that ties resolve alike.
  std::sort(edges.begin(), edges.end(), [](const WeightedEdge& a, const WeightedEdge& b) {
    return a.row < b.row || (a.row == b.row && a.col < b.col);
  });
  MatchingWorkspace workspace;
  IdentityResult r;
  for (const MatchedPair& m : workspace.MaxWeight(static_cast<int>(seq.gt_ids.size()),
                                                  static_cast<int>(seq.track_ids.size()), edges)) {
    r.idtp +=
        together.at((static_cast<std::uint64_t>(m.row) << 32) | static_cast<std::uint64_t>(m.col));
  }
  const std::int64_t gt_rows = static_cast<std::int64_t>(seq.num_gt_rows());
  const std::int64_t track_rows = static_cast<std::int64_t>(seq.num_track_rows());
  r.idfn = gt_rows - r.idtp;
  r.idfp = track_rows - r.idtp;
  const double tp = static_cast<double>(r.idtp);
  const double gt = static_cast<double>(gt_rows);
  const double pred = static_cast<double>(track_rows);
  if (convention == Convention::kClear) {
    if (track_rows > 0) r.idp = tp / pred;
    if (gt_rows > 0) r.idr = tp / gt;
    if (gt_rows + track_rows > 0) r.idf1 = 2.0 * tp / (gt + pred);
  } else {
    r.idp = tp / std::max(1.0, pred);
    r.idr = tp / std::max(1.0, gt);
    r.idf1 = tp / std::max(1.0, tp + 0.5 * static_cast<double>(r.idfp) +
                                    0.5 * static_cast<double>(r.idfn));
  }
  return r;
}

}  // namespace footfall
