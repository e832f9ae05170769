#include "base/assignment.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <limits>
#include <numeric>

namespace footfall {
namespace {

template <class Cost>
struct CostTraits;

template <>
struct CostTraits<double> {
  static double Zero() { return 0.0; }
  static double Infinity() { return std::numeric_limits<double>::infinity(); }
};

template <>
struct CostTraits<LexCost> {
  static LexCost Zero() { return {}; }
  static LexCost Infinity() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {inf, inf};
  }
};

// Shortest augmenting path assignment for rows <= cols (Jonker-Volgenant without
// the initialisation heuristics; Crouse 2016, algorithm 2). Rows are added one
// at a time; for each, a Dijkstra search over reduced costs
// cost(i, j) - u(i) - v(j) >= 0 finds the cheapest path to a free column, the
// potentials are updated so that reduced costs stay non-negative and zero on the
// matching, and the path is flipped.
template <class Cost>
std::vector<int> SolveRowsNotMoreThanCols(int rows, int cols, const Cost* cost) {
  using T = CostTraits<Cost>;
  std::vector<Cost> u(rows, T::Zero()), v(cols, T::Zero()), shortest(cols);
  std::vector<int> col_for_row(rows, -1), row_for_col(cols, -1), path(cols, -1);
  std::vector<int> remaining(cols);
  std::vector<char> row_visited(rows), col_visited(cols);

  for (int current = 0; current < rows; ++current) {
    std::fill(shortest.begin(), shortest.end(), T::Infinity());
    std::fill(row_visited.begin(), row_visited.end(), 0);
    std::fill(col_visited.begin(), col_visited.end(), 0);
    // Columns not yet reached by the search, in a fixed order so that ties are
    // broken the same way every time.
    int num_remaining = cols;
    for (int j = 0; j < cols; ++j) remaining[j] = cols - 1 - j;

    Cost min_value = T::Zero();
    int i = current;
    int sink = -1;
    while (sink < 0) {
      row_visited[i] = 1;
      int best = -1;
      Cost lowest = T::Infinity();
      for (int k = 0; k < num_remaining; ++k) {
        const int j = remaining[k];
        const Cost reduced = min_value + cost[static_cast<std::size_t>(i) * cols + j] - u[i] - v[j];
        if (reduced < shortest[j]) {
          path[j] = i;
          shortest[j] = reduced;
        }
        // Prefer a free column among equals: the search ends sooner.
        if (shortest[j] < lowest || (shortest[j] == lowest && row_for_col[j] < 0)) {
          lowest = shortest[j];
          best = k;
        }
      }
      // Every cost is finite, so some column is always reachable.
      assert(best >= 0 && lowest < T::Infinity());
      if (best < 0) std::abort();
      min_value = lowest;
      const int j = remaining[best];
      col_visited[j] = 1;
      remaining[best] = remaining[--num_remaining];
      if (row_for_col[j] < 0) {
        sink = j;
      } else {
        i = row_for_col[j];
      }
    }

    // Dual update.
    u[current] = u[current] + min_value;
    for (int r = 0; r < rows; ++r) {
      if (row_visited[r] && r != current) {
        u[r] = u[r] + (min_value - shortest[col_for_row[r]]);
      }
    }
    for (int j = 0; j < cols; ++j) {
      if (col_visited[j]) v[j] = v[j] - (min_value - shortest[j]);
    }

    // Flip the augmenting path.
    int j = sink;
    while (true) {
      const int r = path[j];
      row_for_col[j] = r;
      std::swap(col_for_row[r], j);
      if (r == current) break;
    }
  }
  return col_for_row;
}

template <class Cost>
std::vector<int> SolveDense(int rows, int cols, std::span<const Cost> cost) {
  assert(cost.size() == static_cast<std::size_t>(rows) * cols);
  if (rows == 0 || cols == 0) return std::vector<int>(rows, -1);
  if (rows <= cols) return SolveRowsNotMoreThanCols(rows, cols, cost.data());
  std::vector<Cost> transposed(cost.size());
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      transposed[static_cast<std::size_t>(j) * rows + i] =
          cost[static_cast<std::size_t>(i) * cols + j];
    }
  }
  const std::vector<int> row_for_col = SolveRowsNotMoreThanCols(cols, rows, transposed.data());
  std::vector<int> col_for_row(rows, -1);
  for (int j = 0; j < cols; ++j) col_for_row[row_for_col[j]] = j;
  return col_for_row;
}

// Successive shortest paths on a sparse component, for components too large
// for the dense solver (a crowd where tracks drift between people can join
// hundreds of identities into one component). Each row also has a private
// "unmatched" column of cost `unmatched`, so every row is assigned and the
// problem is a rectangular assignment; costs must be >= 0 so that the first
// Dijkstra search starts from zero potentials. Same dual updates as above, over
// the edge lists instead of full rows: O(rows x explored edges x log).
template <class Cost>
std::vector<int> SolveSparse(int rows, int cols, const std::vector<int>& row_begin,
                             const std::vector<int>& edge_col, const std::vector<Cost>& edge_cost,
                             Cost unmatched) {
  using T = CostTraits<Cost>;
  const int all_cols = cols + rows;  // column cols + i is row i's "unmatched"
  std::vector<Cost> u(rows, T::Zero()), v(all_cols, T::Zero()), dist(all_cols, T::Infinity());
  std::vector<int> col_for_row(rows, -1), row_for_col(all_cols, -1), pred(all_cols, -1);
  std::vector<char> done(all_cols, 0);
  std::vector<int> reached_cols, finished;
  struct Item {
    Cost d;
    int col;
  };
  auto later = [](const Item& a, const Item& b) {
    return b.d < a.d || (a.d == b.d && a.col > b.col);
  };
  std::vector<Item> heap;

  for (int current = 0; current < rows; ++current) {
    heap.clear();
    reached_cols.clear();
    finished.clear();
    auto relax = [&](int i, Cost d_i) {
      for (int e = row_begin[i]; e < row_begin[i + 1]; ++e) {
        const int j = edge_col[e];
        if (done[j]) continue;
        const Cost d = d_i + edge_cost[e] - u[i] - v[j];
        if (d < dist[j]) {
          if (dist[j] == T::Infinity()) reached_cols.push_back(j);
          dist[j] = d;
          pred[j] = i;
          heap.push_back({d, j});
          std::push_heap(heap.begin(), heap.end(), later);
        }
      }
      const int j = cols + i;
      if (!done[j]) {
        const Cost d = d_i + unmatched - u[i] - v[j];
        if (d < dist[j]) {
          if (dist[j] == T::Infinity()) reached_cols.push_back(j);
          dist[j] = d;
          pred[j] = i;
          heap.push_back({d, j});
          std::push_heap(heap.begin(), heap.end(), later);
        }
      }
    };
    relax(current, T::Zero());
    int sink = -1;
    Cost min_value = T::Zero();
    while (sink < 0) {
      // A free column is always reachable: the current row's own "unmatched".
      assert(!heap.empty());
      if (heap.empty()) std::abort();
      std::pop_heap(heap.begin(), heap.end(), later);
      const Item top = heap.back();
      heap.pop_back();
      if (done[top.col] || dist[top.col] < top.d) continue;
      done[top.col] = 1;
      finished.push_back(top.col);
      if (row_for_col[top.col] < 0) {
        sink = top.col;
        min_value = top.d;
      } else {
        relax(row_for_col[top.col], top.d);
      }
    }
    // Dual update, as in the dense solver, over the finished columns.
    u[current] = u[current] + min_value;
    for (int j : finished) {
      if (j != sink) {
        const int i = row_for_col[j];
        u[i] = u[i] + (min_value - dist[j]);
      }
      v[j] = v[j] - (min_value - dist[j]);
    }
    // Flip the path.
    int j = sink;
    while (true) {
      const int r = pred[j];
      row_for_col[j] = r;
      std::swap(col_for_row[r], j);
      if (r == current) break;
    }
    for (int c : reached_cols) {
      dist[c] = T::Infinity();
      done[c] = 0;
    }
  }
  for (int& c : col_for_row) {
    if (c >= cols) c = -1;
  }
  return col_for_row;
}

}  // namespace

std::vector<int> SolveDenseAssignment(int rows, int cols, std::span<const double> cost) {
  return SolveDense<double>(rows, cols, cost);
}

std::vector<int> SolveDenseAssignment(int rows, int cols, std::span<const LexCost> cost) {
  return SolveDense<LexCost>(rows, cols, cost);
}

int MatchingWorkspace::Find(int v) {
  while (parent_[v] != v) {
    parent_[v] = parent_[parent_[v]];
    v = parent_[v];
  }
  return v;
}

template <class Cost, class MakeCost, class Default, class MakeSparseCost, class SparseUnmatched>
std::vector<MatchedPair> MatchingWorkspace::Solve(int rows, int cols,
                                                  std::span<const WeightedEdge> edges,
                                                  MakeCost make_cost, Default non_edge,
                                                  MakeSparseCost make_sparse_cost,
                                                  SparseUnmatched sparse_unmatched) {
  std::vector<MatchedPair> result;
  if (edges.empty()) return result;
  const int vertices = rows + cols;
  parent_.resize(vertices);
  std::iota(parent_.begin(), parent_.end(), 0);
  for (const WeightedEdge& e : edges) {
    assert(e.row >= 0 && e.row < rows && e.col >= 0 && e.col < cols);
    const int a = Find(e.row);
    const int b = Find(rows + e.col);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  // Group the edges by component (root vertex), keeping input order inside one.
  component_of_edge_.resize(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k) component_of_edge_[k] = Find(edges[k].row);
  order_.resize(edges.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](int a, int b) { return component_of_edge_[a] < component_of_edge_[b]; });
  // Kept all -1 between calls: each component resets what it set.
  if (local_index_.size() < static_cast<std::size_t>(vertices)) local_index_.resize(vertices, -1);

  std::vector<Cost> dense;
  std::vector<int> edge_at;
  for (std::size_t begin = 0; begin < order_.size();) {
    std::size_t end = begin + 1;
    while (end < order_.size() &&
           component_of_edge_[order_[end]] == component_of_edge_[order_[begin]]) {
      ++end;
    }
    if (end - begin == 1) {
      const WeightedEdge& e = edges[order_[begin]];
      result.push_back({e.row, e.col});
      begin = end;
      continue;
    }
    comp_rows_.clear();
    comp_cols_.clear();
    for (std::size_t k = begin; k < end; ++k) {
      const WeightedEdge& e = edges[order_[k]];
      if (local_index_[e.row] < 0) {
        local_index_[e.row] = static_cast<int>(comp_rows_.size());
        comp_rows_.push_back(e.row);
      }
      if (local_index_[rows + e.col] < 0) {
        local_index_[rows + e.col] = static_cast<int>(comp_cols_.size());
        comp_cols_.push_back(e.col);
      }
    }
    const int r = static_cast<int>(comp_rows_.size());
    const int c = static_cast<int>(comp_cols_.size());
    if (static_cast<std::size_t>(r) * c <= kDenseLimit) {
      dense.assign(static_cast<std::size_t>(r) * c, non_edge);
      edge_at.assign(static_cast<std::size_t>(r) * c, -1);
      for (std::size_t k = begin; k < end; ++k) {
        const WeightedEdge& e = edges[order_[k]];
        const std::size_t at =
            static_cast<std::size_t>(local_index_[e.row]) * c + local_index_[rows + e.col];
        dense[at] = make_cost(e.weight);
        edge_at[at] = order_[k];
      }
    }
    std::vector<int> col_for_row;
    if (static_cast<std::size_t>(r) * c <= kDenseLimit) {
      col_for_row = SolveDense<Cost>(r, c, dense);
    } else {
      // Edge lists by local row, costs made non-negative for the sparse solver.
      row_begin_.assign(r + 1, 0);
      for (std::size_t k = begin; k < end; ++k)
        ++row_begin_[local_index_[edges[order_[k]].row] + 1];
      for (int i = 0; i < r; ++i) row_begin_[i + 1] += row_begin_[i];
      std::vector<int> fill(row_begin_.begin(), row_begin_.end() - 1);
      std::vector<int> edge_col(end - begin);
      std::vector<Cost> edge_cost(end - begin);
      double max_weight = 0.0;
      for (std::size_t k = begin; k < end; ++k)
        max_weight = std::max(max_weight, edges[order_[k]].weight);
      for (std::size_t k = begin; k < end; ++k) {
        const WeightedEdge& e = edges[order_[k]];
        const int at = fill[local_index_[e.row]]++;
        edge_col[at] = local_index_[rows + e.col];
        edge_cost[at] = make_sparse_cost(e.weight, max_weight);
      }
      col_for_row =
          SolveSparse<Cost>(r, c, row_begin_, edge_col, edge_cost, sparse_unmatched(max_weight));
    }
    for (int i = 0; i < r; ++i) {
      const int j = col_for_row[i];
      if (j < 0) continue;
      if (static_cast<std::size_t>(r) * c <= kDenseLimit) {
        const int edge = edge_at[static_cast<std::size_t>(i) * c + j];
        if (edge >= 0) result.push_back({edges[edge].row, edges[edge].col});
      } else {
        // The sparse solver assigns only along edges (or "unmatched", -1).
        result.push_back({comp_rows_[i], comp_cols_[j]});
      }
    }
    for (int row : comp_rows_) local_index_[row] = -1;
    for (int col : comp_cols_) local_index_[rows + col] = -1;
    begin = end;
  }
  std::sort(result.begin(), result.end(),
            [](const MatchedPair& a, const MatchedPair& b) { return a.row < b.row; });
  return result;
}

std::vector<MatchedPair> MatchingWorkspace::MaxCardinalityMinCost(
    int rows, int cols, std::span<const WeightedEdge> edges) {
  // A pair left out costs one unit of `primary`; a pair taken costs its distance
  // in `secondary`: fewest pairs left out first, least distance second.
  return Solve<LexCost>(
      rows, cols, edges,
      [](double cost) {
        return LexCost{0.0, cost};
      },
      LexCost{1.0, 0.0},
      [](double cost, double) {
        return LexCost{0.0, cost};
      },
      [](double) {
        return LexCost{1.0, 0.0};
      });
}

std::vector<MatchedPair> MatchingWorkspace::MaxWeight(int rows, int cols,
                                                      std::span<const WeightedEdge> edges) {
  // Sparse: cost max - score >= 0 and "unmatched" max, the same optimum shifted
  // by a constant per row.
  return Solve<double>(
      rows, cols, edges, [](double score) { return -score; }, 0.0,
      [](double score, double max_score) { return max_score - score; },
      [](double max_score) { return max_score; });
}

}  // namespace footfall
