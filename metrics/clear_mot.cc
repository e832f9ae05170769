#include "metrics/clear_mot.h"

#include <algorithm>
#include <cfloat>

#include "base/assignment.h"

namespace footfall {
namespace {

// The pair (g, t) of a frame, or nullptr. Pairs of a frame are sorted by (gt, track).
const NearPair* FindPair(const NearPair* begin, const NearPair* end, std::uint32_t g,
                         std::uint32_t t) {
  const NearPair key{g, t, 0.0};
  const NearPair* it = std::lower_bound(begin, end, key, [](const NearPair& a, const NearPair& b) {
    return a.gt < b.gt || (a.gt == b.gt && a.track < b.track);
  });
  return it != end && it->gt == g && it->track == t ? it : nullptr;
}

struct ObjectState {
  std::int64_t present{0};
  std::int64_t tracked{0};
  std::int32_t last_match{-1};  // dense hypothesis id of the most recent match ever
  // kClear fragmentation: tracked at some earlier present frame; missed since.
  bool ever_tracked{false};
  bool missed_since{false};
  // kMotChallenge: step of the last processed frame where it was matched, and to
  // which hypothesis; number of times it became tracked.
  std::int64_t matched_step{-2};
  std::int32_t matched_track{-1};
  std::int64_t became_tracked{0};
};

}  // namespace

ClearMotResult ComputeClearMot(const EvalSequence& seq, Convention convention,
                               const MatchCriterion& criterion, std::vector<FrameEvent>* events) {
  ClearMotResult r;
  std::vector<ObjectState> objects(seq.gt_ids.size());
  std::vector<char> track_seen(seq.track_ids.size(), 0);
  // Local index of each hypothesis in the current frame, valid when its stamp is
  // the frame's.
  std::vector<std::uint32_t> track_local(seq.track_ids.size(), 0);
  std::vector<std::int64_t> track_stamp(seq.track_ids.size(), -1);
  std::vector<char> gt_done, track_done;
  std::vector<WeightedEdge> edges;
  std::vector<MatchedPair> matched;
  MatchingWorkspace workspace;
  double cost_sum = 0.0;
  std::int64_t step = 0;  // kMotChallenge: frames with objects and hypotheses so far
  std::size_t next_ignored = 0;

  const bool clear = convention == Convention::kClear;
  for (std::int64_t fi = 0; fi < static_cast<std::int64_t>(seq.frames.size()); ++fi) {
    const EvalSequence::Frame& f = seq.frames[fi];
    const std::int32_t* gt = seq.gt.data() + f.gt_begin;
    const std::int32_t* tracks = seq.track.data() + f.track_begin;
    const std::uint32_t n_gt = f.gt_end - f.gt_begin;
    const std::uint32_t n_tracks = f.track_end - f.track_begin;
    const NearPair* pairs = seq.pairs.data() + f.pair_begin;
    const NearPair* pairs_end = seq.pairs.data() + f.pair_end;
    ++r.num_frames;
    r.num_gt += n_gt;
    r.num_tracks += n_tracks;
    for (std::uint32_t t = 0; t < n_tracks; ++t) {
      track_seen[tracks[t]] = 1;
      track_local[tracks[t]] = t;
      track_stamp[tracks[t]] = fi;
    }
    gt_done.assign(n_gt, 0);
    track_done.assign(n_tracks, 0);
    matched.clear();

    auto record_match = [&](std::uint32_t g, std::uint32_t t, double value) {
      ObjectState& o = objects[gt[g]];
      const bool is_switch = o.last_match >= 0 && o.last_match != tracks[t];
      if (events) {
        events->push_back({f.frame, f.t_s, is_switch ? EventType::kSwitch : EventType::kMatch,
                           seq.gt_ids[gt[g]], seq.track_ids[tracks[t]],
                           is_switch ? seq.track_ids[o.last_match] : kNoId, value});
      }
      r.id_switches += is_switch;
      o.last_match = tracks[t];
      gt_done[g] = 1;
      track_done[t] = 1;
      ++r.matches;
      ++o.tracked;
      // kClear: d or 1 - IoU; kMotChallenge: d (world MOTP in metres) or IoU.
      cost_sum += clear ? criterion.ClearCost(value) : value;
    };

    if (clear) {
      if (n_gt > 0 && n_tracks > 0) {
        // 1. Objects keep their most recent match when it is still valid.
        for (std::uint32_t g = 0; g < n_gt; ++g) {
          const std::int32_t previous = objects[gt[g]].last_match;
          if (previous < 0 || track_stamp[previous] != fi) continue;
          const std::uint32_t t = track_local[previous];
          if (track_done[t]) continue;
          const NearPair* p = FindPair(pairs, pairs_end, g, t);
          if (p && criterion.Matches(p->value)) record_match(g, t, p->value);
        }
        // 2. The rest: most matches, then least total cost.
        edges.clear();
        for (const NearPair* p = pairs; p != pairs_end; ++p) {
          if (gt_done[p->gt] || track_done[p->track] || !criterion.Matches(p->value)) continue;
          edges.push_back(
              {static_cast<int>(p->gt), static_cast<int>(p->track), criterion.ClearCost(p->value)});
        }
        for (const MatchedPair& m : workspace.MaxCardinalityMinCost(
                 static_cast<int>(n_gt), static_cast<int>(n_tracks), edges)) {
          record_match(m.row, m.col, FindPair(pairs, pairs_end, m.row, m.col)->value);
        }
      }
      for (std::uint32_t g = 0; g < n_gt; ++g) {
        ObjectState& o = objects[gt[g]];
        ++o.present;
        if (gt_done[g]) {
          if (o.missed_since) ++r.fragmentations;
          o.missed_since = false;
          o.ever_tracked = true;
        } else if (o.ever_tracked) {
          o.missed_since = true;
        }
      }
    } else if (n_gt > 0 && n_tracks > 0) {
      edges.clear();
      for (const NearPair* p = pairs; p != pairs_end; ++p) {
        if (!criterion.Matches(p->value)) continue;
        const ObjectState& o = objects[gt[p->gt]];
        const bool continues = o.matched_step == step - 1 && o.matched_track == tracks[p->track];
        const double score =
            1000.0 * (continues ? 1.0 : 0.0) + criterion.MotChallengeSimilarity(p->value);
        if (score > DBL_EPSILON) {
          edges.push_back({static_cast<int>(p->gt), static_cast<int>(p->track), score});
        }
      }
      const std::vector<MatchedPair> chosen =
          workspace.MaxWeight(static_cast<int>(n_gt), static_cast<int>(n_tracks), edges);
      for (const MatchedPair& m : chosen) {
        ObjectState& o = objects[gt[m.row]];
        if (o.matched_step != step - 1) ++o.became_tracked;
        record_match(m.row, m.col, FindPair(pairs, pairs_end, m.row, m.col)->value);
      }
      for (const MatchedPair& m : chosen) {
        ObjectState& o = objects[gt[m.row]];
        o.matched_step = step;
        o.matched_track = tracks[m.col];
      }
      for (std::uint32_t g = 0; g < n_gt; ++g) ++objects[gt[g]].present;
      ++step;
    } else {
      for (std::uint32_t g = 0; g < n_gt; ++g) ++objects[gt[g]].present;
    }

    for (std::uint32_t g = 0; g < n_gt; ++g) {
      if (gt_done[g]) continue;
      ++r.false_negatives;
      if (events) {
        events->push_back(
            {f.frame, f.t_s, EventType::kMiss, seq.gt_ids[gt[g]], kNoId, kNoId, Detection::kNaN});
      }
    }
    for (std::uint32_t t = 0; t < n_tracks; ++t) {
      if (track_done[t]) continue;
      ++r.false_positives;
      if (events) {
        events->push_back({f.frame, f.t_s, EventType::kFalsePositive, kNoId,
                           seq.track_ids[tracks[t]], kNoId, Detection::kNaN});
      }
    }
    while (next_ignored < seq.ignored_tracks.size() &&
           seq.ignored_tracks[next_ignored].frame == f.frame) {
      const IgnoredTrack& ig = seq.ignored_tracks[next_ignored++];
      if (events) {
        events->push_back(
            {f.frame, f.t_s, EventType::kIgnored, ig.gt_id, ig.track_id, kNoId, ig.value});
      }
    }
  }

  for (const ObjectState& o : objects) {
    if (o.present == 0) continue;
    ++r.num_gt_ids;
    const double ratio = static_cast<double>(o.tracked) / static_cast<double>(o.present);
    const bool mostly = clear ? ratio >= 0.8 : ratio > 0.8;
    if (mostly) {
      ++r.mostly_tracked;
    } else if (ratio >= 0.2) {
      ++r.partly_tracked;
    } else {
      ++r.mostly_lost;
    }
    if (!clear && o.became_tracked > 0) r.fragmentations += o.became_tracked - 1;
  }
  for (char seen : track_seen) r.num_track_ids += seen;

  const double gt_rows = static_cast<double>(r.num_gt);
  const double tp = static_cast<double>(r.matches);
  const double fn = static_cast<double>(r.false_negatives);
  const double fp = static_cast<double>(r.false_positives);
  const double idsw = static_cast<double>(r.id_switches);
  constexpr double kNaN = Detection::kNaN;
  if (r.num_gt > 0) {
    r.fn_ratio = fn / gt_rows;
    r.fp_ratio = fp / gt_rows;
    r.id_switch_ratio = idsw / gt_rows;
  }
  if (clear) {
    r.mota = r.num_gt > 0 ? 1.0 - (fn + fp + idsw) / gt_rows : kNaN;
    r.motp = r.matches > 0 ? cost_sum / tp : kNaN;
    r.recall = r.num_gt > 0 ? tp / gt_rows : kNaN;
    r.precision = r.matches + r.false_positives > 0 ? tp / (tp + fp) : kNaN;
  } else {
    r.mota = (tp - fp - idsw) / std::max(1.0, tp + fn);
    if (criterion.space == MatchSpace::kBox) {
      r.motp = cost_sum / std::max(1.0, tp);
    } else {
      r.motp = r.matches > 0 ? cost_sum / tp : kNaN;
    }
    r.recall = tp / std::max(1.0, tp + fn);
    r.precision = tp / std::max(1.0, tp + fp);
  }
  return r;
}

}  // namespace footfall
