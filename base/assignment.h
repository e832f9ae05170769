#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace footfall {

/// Linear assignment: the matching step of every score in metrics/ and of the
/// trackers' data association (it lives in base so that trackers need not see metrics).
///
/// Why our own solver: CLEAR MOT, IDF1 and HOTA all need an exact optimal
/// assignment (Kuhn-Munkres / Jonker-Volgenant), never a greedy one, and no
/// Debian 12 package offers one for C++ (OpenCV, Eigen and TBB have none; the
/// `lap`/SciPy solvers the reference implementations call are Python). This is the
/// shortest augmenting path form of Jonker and Volgenant (1987), as described for
/// rectangular problems by Crouse, "On implementing 2D rectangular assignment
/// algorithms", IEEE TAES 52(4), 2016: one Dijkstra search per row over reduced
/// costs kept non-negative by dual potentials, O(rows^2 cols).
///
/// Tracking problems are sparse (a person is near few hypotheses), so the two
/// sparse entry points below split the bipartite graph into its connected
/// components and solve each one densely. That is exact: a matching of one
/// component never constrains another. Components of a single edge are matched
/// without calling the solver.

/// A cost that is compared lexicographically: first `primary`, then `secondary`.
/// Adding and subtracting are component-wise, so it is an ordered group and the
/// shortest-path solver is exact on it. Used to maximise the number of matches
/// first (primary counts non-edges) and minimise the total distance second,
/// without the "large constant" of py-motmetrics losing precision.
struct LexCost {
  double primary{0.0};
  double secondary{0.0};

  friend LexCost operator+(LexCost a, LexCost b) {
    return {a.primary + b.primary, a.secondary + b.secondary};
  }
  friend LexCost operator-(LexCost a, LexCost b) {
    return {a.primary - b.primary, a.secondary - b.secondary};
  }
  friend bool operator<(LexCost a, LexCost b) {
    return a.primary < b.primary || (a.primary == b.primary && a.secondary < b.secondary);
  }
  friend bool operator==(LexCost a, LexCost b) = default;
};

/// Solves the dense assignment problem: `cost` is `rows` x `cols`, row-major.
/// When rows <= cols every row gets a distinct column, otherwise every column gets
/// a distinct row, so that the total cost is least. Returns, for each row, its
/// column or -1. Ties between equally good solutions are broken deterministically
/// (same input, same answer). @pre every cost is finite.
std::vector<int> SolveDenseAssignment(int rows, int cols, std::span<const double> cost);
std::vector<int> SolveDenseAssignment(int rows, int cols, std::span<const LexCost> cost);

/// An allowed pairing of `row` with `col` and its weight (a cost or a score,
/// depending on the function it is passed to).
struct WeightedEdge {
  int row{};
  int col{};
  double weight{};
};

/// A chosen (row, col) pair.
struct MatchedPair {
  int row{};
  int col{};
  friend bool operator==(const MatchedPair&, const MatchedPair&) = default;
};

/// Reusable buffers for the sparse matchers, so that scoring a million rows does
/// not allocate per frame. Not thread-safe; one per thread.
class MatchingWorkspace {
 public:
  /// Among the matchings that use only `edges` (weight = cost, finite), one with
  /// the most pairs and, among those, the least total cost. This is what
  /// py-motmetrics' linear_sum_assignment gives on a distance matrix with NaN for
  /// pairs beyond the threshold. Pairs are returned sorted by row.
  /// @pre 0 <= row < rows, 0 <= col < cols, no (row, col) twice.
  std::vector<MatchedPair> MaxCardinalityMinCost(int rows, int cols,
                                                 std::span<const WeightedEdge> edges);

  /// A matching that uses only `edges` (weight = score > 0) with the greatest total
  /// score; rows and columns without a chosen edge stay unmatched. This is what
  /// SciPy's linear_sum_assignment(-score) gives on a dense score matrix with zero
  /// for disallowed pairs (TrackEval), once pairs of zero score are dropped.
  /// Pairs are returned sorted by row. @pre as above, and every weight > 0.
  std::vector<MatchedPair> MaxWeight(int rows, int cols, std::span<const WeightedEdge> edges);

  /// Components with more than this many (rows x cols) cells are solved by a
  /// sparse shortest-path solver, smaller ones densely; both are exact.
  static constexpr std::size_t kDenseLimit = 4096;

 private:
  template <class Cost, class MakeCost, class Default, class MakeSparseCost, class SparseUnmatched>
  std::vector<MatchedPair> Solve(int rows, int cols, std::span<const WeightedEdge> edges,
                                 MakeCost make_cost, Default non_edge,
                                 MakeSparseCost make_sparse_cost, SparseUnmatched sparse_unmatched);
  int Find(int v);

  std::vector<int> parent_;
  std::vector<int> component_of_edge_;
  std::vector<int> local_index_;
  std::vector<int> order_;
  std::vector<int> comp_rows_;
  std::vector<int> comp_cols_;
  std::vector<int> row_begin_;
};

}  // namespace footfall
