#pragma once

#include <vector>

#include "trackers/cui/foot_candidates.h"

namespace footfall {

/// A step candidate: two foot candidates of one frame that may be one person's
/// two feet (Cui et al. 2005, Sec. III: foot candidates "are first paired up
/// into step candidates if the Euclidean distance between them is less than a
/// normal step size (e.g.50cm). A foot candidate may belong to a number of
/// people candidates, if there are multiple options"). Indices into the
/// frame's foot candidates, a < b.
struct StepCandidate {
  int a{0};
  int b{0};
  friend bool operator==(const StepCandidate&, const StepCandidate&) = default;
};

/// Every pair of `feet` closer than `max_step_m`, sorted by (a, b). All pairs,
/// not a matching: a foot may be in several step candidates, as the paper says.
std::vector<StepCandidate> PairSteps(const std::vector<FootCandidate>& feet, double max_step_m);

}  // namespace footfall
