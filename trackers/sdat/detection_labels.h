#pragma once

#include <vector>

#include "metrics/point_labels.h"
#include "trackers/sdat/labelled_sweep.h"

namespace footfall {

/// The detector's labels of one sweep as point-level scoring input
/// (metrics/point_labels.h, the paper's Table 1), appended to `labels`: one
/// PointLabel per return with has_return and a ground-truth label (kUnknown
/// returns of a real capture are skipped), truth from IsMovingTruth. Called
/// from the tracker's observer, so no sweep is kept. Header-only on purpose: the `trackers` library never
/// links metrics; only programs that already do (the track command, scenario
/// tests) include this.
inline void AppendPointLabels(const LabelledSweep& s, std::vector<PointLabel>* labels) {
  for (std::size_t i = 0; i < s.sweep.returns.size(); ++i) {
    const LaserReturn& r = s.sweep.returns[i];
    if (!r.has_return || r.label.kind == HitKind::kUnknown) continue;
    labels->push_back({.moving_true = IsMovingTruth(r.label), .moving_predicted = s.moving[i]});
  }
}

}  // namespace footfall
