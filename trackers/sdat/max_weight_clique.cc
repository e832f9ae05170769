#include "trackers/sdat/max_weight_clique.h"

#include <mutex>

#include "base/check.h"
#include "trackers/sdat/cliquer_bridge.h"

namespace footfall {

std::vector<int> MaxWeightClique(const std::vector<int>& weights,
                                 const std::vector<std::pair<int, int>>& edges) {
  const int n = static_cast<int>(weights.size());
  if (n == 0) return {};
  std::vector<int> flat;
  flat.reserve(2 * edges.size());
  for (const auto& [u, v] : edges) {
    FOOTFALL_CHECK(u >= 0 && u < n && v >= 0 && v < n && u != v);
    flat.push_back(u);
    flat.push_back(v);
  }
  for (int w : weights) FOOTFALL_CHECK(w >= 1);
  std::vector<int> members(n);
  static std::mutex cliquer_mutex;  // Cliquer's static search state
  int count = 0;
  {
    std::lock_guard<std::mutex> lock(cliquer_mutex);
    count = FootfallCliquerMaxWeightClique(n, weights.data(), static_cast<int>(edges.size()),
                                           flat.data(), members.data());
  }
  members.resize(count);
  return members;
}

}  // namespace footfall
