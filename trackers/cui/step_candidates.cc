#include "trackers/cui/step_candidates.h"

namespace footfall {

std::vector<StepCandidate> PairSteps(const std::vector<FootCandidate>& feet, double max_step_m) {
  std::vector<StepCandidate> steps;
  const int n = static_cast<int>(feet.size());
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if ((feet[a].p_W - feet[b].p_W).norm() < max_step_m) steps.push_back({a, b});
    }
  }
  return steps;
}

}  // namespace footfall
