#include "metrics/hota.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "base/assignment.h"
#include "metrics/huge_page_allocator.h"

namespace footfall {

HotaResult::PerAlpha HotaAlphas() {
  HotaResult::PerAlpha alphas{};
  // numpy fills arange as start + i * step.
  for (int a = 0; a < HotaResult::kNumAlphas; ++a) alphas[a] = 0.05 + a * 0.05;
  return alphas;
}

HotaResult ComputeHota(const EvalSequence& seq, const MatchCriterion& criterion) {
  constexpr int kA = HotaResult::kNumAlphas;
  HotaResult r;
  r.alpha = HotaAlphas();

  // Pass 1: per (object, hypothesis) slot the summed normalised similarity P.
  std::unordered_map<std::uint64_t, std::int32_t> slot_of;
  std::vector<std::int32_t> slot_object, slot_track;
  std::vector<double> potential;
  // The similarity of a pair is computed again where needed rather than stored:
  // 8 bytes a pair less to fault in, the same value.
  RowVector<std::int32_t> pair_slot(seq.pairs.size(), -1);
  std::vector<double> gt_count(seq.gt_ids.size(), 0.0), track_count(seq.track_ids.size(), 0.0);
  std::vector<double> row_sum, col_sum;
  std::vector<std::int32_t> last_track(seq.gt_ids.size(), -1), last_slot(seq.gt_ids.size(), -1);
  for (const EvalSequence::Frame& f : seq.frames) {
    const std::uint32_t n_gt = f.gt_end - f.gt_begin;
    const std::uint32_t n_tracks = f.track_end - f.track_begin;
    for (std::uint32_t g = 0; g < n_gt; ++g) gt_count[seq.gt[f.gt_begin + g]] += 1.0;
    for (std::uint32_t t = 0; t < n_tracks; ++t) track_count[seq.track[f.track_begin + t]] += 1.0;
    row_sum.assign(n_gt, 0.0);
    col_sum.assign(n_tracks, 0.0);
    for (std::uint32_t k = f.pair_begin; k < f.pair_end; ++k) {
      const double s = criterion.HotaSimilarity(seq.pairs[k].value);
      row_sum[seq.pairs[k].gt] += s;
      col_sum[seq.pairs[k].track] += s;
    }
    for (std::uint32_t k = f.pair_begin; k < f.pair_end; ++k) {
      const NearPair& p = seq.pairs[k];
      const double similarity = criterion.HotaSimilarity(p.value);
      if (similarity <= 0.0) continue;
      const double denominator = row_sum[p.gt] + col_sum[p.track] - similarity;
      const double normalised = denominator > DBL_EPSILON ? similarity / denominator : 0.0;
      const std::int32_t o = seq.gt[f.gt_begin + p.gt];
      const std::int32_t h = seq.track[f.track_begin + p.track];
      // Objects mostly keep their hypothesis: try the object's last slot first.
      if (last_track[o] != h) {
        const std::uint64_t key =
            (static_cast<std::uint64_t>(o) << 32) | static_cast<std::uint32_t>(h);
        auto [it, inserted] = slot_of.try_emplace(key, static_cast<std::int32_t>(potential.size()));
        if (inserted) {
          slot_object.push_back(o);
          slot_track.push_back(h);
          potential.push_back(0.0);
        }
        last_track[o] = h;
        last_slot[o] = it->second;
      }
      potential[last_slot[o]] += normalised;
      pair_slot[k] = last_slot[o];
    }
  }
  std::vector<double> alignment(potential.size());
  for (std::size_t s = 0; s < potential.size(); ++s) {
    alignment[s] =
        potential[s] / (gt_count[slot_object[s]] + track_count[slot_track[s]] - potential[s]);
  }

  // Pass 2: per frame, the assignment maximising alignment x similarity.
  RowVector<std::array<std::int32_t, kA>> matches(potential.size());
  std::array<double, kA> loc_sum{};
  std::vector<WeightedEdge> edges;
  std::vector<std::uint32_t> edge_pair;
  std::vector<std::uint32_t> row_edges;  // edges of row g: row_edges[g] .. row_edges[g + 1]
  MatchingWorkspace workspace;
  for (const EvalSequence::Frame& f : seq.frames) {
    const std::int64_t n_gt = f.gt_end - f.gt_begin;
    const std::int64_t n_tracks = f.track_end - f.track_begin;
    if (n_gt == 0 || n_tracks == 0) {
      for (int a = 0; a < kA; ++a) {
        r.fp[a] += n_tracks;
        r.fn[a] += n_gt;
      }
      continue;
    }
    edges.clear();
    edge_pair.clear();
    for (std::uint32_t k = f.pair_begin; k < f.pair_end; ++k) {
      if (pair_slot[k] < 0) continue;
      const double score = alignment[pair_slot[k]] * criterion.HotaSimilarity(seq.pairs[k].value);
      if (score <= 0.0) continue;
      edges.push_back(
          {static_cast<int>(seq.pairs[k].gt), static_cast<int>(seq.pairs[k].track), score});
      edge_pair.push_back(k);
    }
    // Edges follow the pairs, sorted by (row, col); a chosen edge is found among
    // its row's few (a binary search over all of them took a third of HOTA's time).
    row_edges.assign(n_gt + 1, 0);
    for (const WeightedEdge& e : edges) ++row_edges[e.row + 1];
    for (std::int64_t g = 0; g < n_gt; ++g) row_edges[g + 1] += row_edges[g];
    std::array<std::int64_t, kA> frame_tp{};
    const std::vector<MatchedPair> chosen =
        workspace.MaxWeight(static_cast<int>(n_gt), static_cast<int>(n_tracks), edges);
    for (const MatchedPair& m : chosen) {
      std::uint32_t e = row_edges[m.row];
      while (edges[e].col != m.col) ++e;
      const std::uint32_t k = edge_pair[e];
      const double similarity = criterion.HotaSimilarity(seq.pairs[k].value);
      for (int a = 0; a < kA; ++a) {
        if (similarity >= r.alpha[a] - DBL_EPSILON) {
          ++frame_tp[a];
          loc_sum[a] += similarity;
          ++matches[pair_slot[k]][a];
        }
      }
    }
    for (int a = 0; a < kA; ++a) {
      r.tp[a] += frame_tp[a];
      r.fn[a] += n_gt - frame_tp[a];
      r.fp[a] += n_tracks - frame_tp[a];
    }
  }

  for (int a = 0; a < kA; ++a) {
    double ass_a = 0.0, ass_re = 0.0, ass_pr = 0.0;
    for (std::size_t s = 0; s < matches.size(); ++s) {
      const double m = matches[s][a];
      if (m == 0.0) continue;
      const double gc = gt_count[slot_object[s]];
      const double tc = track_count[slot_track[s]];
      ass_a += m * (m / std::max(1.0, gc + tc - m));
      ass_re += m * (m / std::max(1.0, gc));
      ass_pr += m * (m / std::max(1.0, tc));
    }
    const double tp = static_cast<double>(r.tp[a]);
    const double fn = static_cast<double>(r.fn[a]);
    const double fp = static_cast<double>(r.fp[a]);
    r.ass_a[a] = ass_a / std::max(1.0, tp);
    r.ass_re[a] = ass_re / std::max(1.0, tp);
    r.ass_pr[a] = ass_pr / std::max(1.0, tp);
    r.loc_a[a] = std::max(1e-10, loc_sum[a]) / std::max(1e-10, tp);
    r.det_re[a] = tp / std::max(1.0, tp + fn);
    r.det_pr[a] = tp / std::max(1.0, tp + fp);
    r.det_a[a] = tp / std::max(1.0, tp + fn + fp);
    r.hota[a] = std::sqrt(r.det_a[a] * r.ass_a[a]);
  }
  auto mean = [](const HotaResult::PerAlpha& v) {
    double sum = 0.0;
    for (double x : v) sum += x;
    return sum / kA;
  };
  r.hota_mean = mean(r.hota);
  r.det_a_mean = mean(r.det_a);
  r.ass_a_mean = mean(r.ass_a);
  r.loc_a_mean = mean(r.loc_a);
  r.det_re_mean = mean(r.det_re);
  r.det_pr_mean = mean(r.det_pr);
  r.ass_re_mean = mean(r.ass_re);
  r.ass_pr_mean = mean(r.ass_pr);
  return r;
}

}  // namespace footfall
