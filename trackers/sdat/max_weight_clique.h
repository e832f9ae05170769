#pragma once

#include <utility>
#include <vector>

namespace footfall {

/// One maximum-weight clique of an undirected graph, by Cliquer (Niskanen and
/// Östergård 2003; Debian libcliquer-dev, GPL-2.0-or-later), as SDAT's tracklet
/// association uses it (Xiao et al. 2016, Sec. 3.3.2). Vertices are 0..n-1
/// with weights[v] >= 1 (Cliquer takes positive integers); returns the
/// clique's vertices in increasing order (empty for an empty graph).
///
/// Thread-safe: Cliquer keeps its search state in static globals, so calls are
/// serialised with a mutex. Ties between cliques of equal weight are broken by
/// Cliquer's deterministic search order.
/// @pre weights.size() == n, each >= 1; edges name vertices < n, no self-loops.
std::vector<int> MaxWeightClique(const std::vector<int>& weights,
                                 const std::vector<std::pair<int, int>>& edges);

}  // namespace footfall
