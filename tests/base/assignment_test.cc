#include "base/assignment.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace footfall {
namespace {

using ::testing::ElementsAre;

TEST(SolveDenseAssignmentTest, SquareKnownOptimum) {
  // Rows -> cols 0->1 (1), 1->0 (2), 2->2 (2): total 5. Every other permutation
  // costs more: identity 4+0+2 = 6, (0->2,1->0,2->1) 3+2+2 = 7, ...
  const std::vector<double> cost{4, 1, 3,  //
                                 2, 0, 5,  //
                                 3, 2, 2};
  EXPECT_THAT(SolveDenseAssignment(3, 3, cost), ElementsAre(1, 0, 2));
}

TEST(SolveDenseAssignmentTest, WideAndTall) {
  // 2 x 3: row 0 wants col 2 (0.5), row 1 wants col 0 (1): total 1.5.
  const std::vector<double> wide{9, 8, 0.5,  //
                                 1, 7, 6};
  EXPECT_THAT(SolveDenseAssignment(2, 3, wide), ElementsAre(2, 0));
  // The transpose, 3 x 2: row 1 gets no column.
  const std::vector<double> tall{9,   1,  //
                                 8,   7,  //
                                 0.5, 6};
  EXPECT_THAT(SolveDenseAssignment(3, 2, tall), ElementsAre(1, -1, 0));
}

TEST(SolveDenseAssignmentTest, EmptyProblems) {
  EXPECT_TRUE(SolveDenseAssignment(0, 3, std::vector<double>{}).empty());
  EXPECT_THAT(SolveDenseAssignment(2, 0, std::vector<double>{}), ElementsAre(-1, -1));
}

// The least total over all ways of giving each row a distinct column (rows <= cols).
double BruteForceMinimum(int rows, int cols, const std::vector<double>& cost) {
  std::vector<int> columns(cols);
  std::iota(columns.begin(), columns.end(), 0);
  double best = 1e300;
  do {
    double total = 0;
    for (int i = 0; i < rows; ++i) total += cost[i * cols + columns[i]];
    best = std::min(best, total);
  } while (std::next_permutation(columns.begin(), columns.end()));
  return best;
}

TEST(SolveDenseAssignmentTest, MatchesBruteForceOnRandomProblems) {
  const unsigned seed = 20260514;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> small(0, 9);  // integer costs force many ties
  std::uniform_real_distribution<double> real(0.0, 10.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = 1 + trial % 5;
    const int cols = rows + (trial / 5) % 3;
    std::vector<double> cost(rows * cols);
    for (double& c : cost) c = trial % 2 ? small(rng) : real(rng);
    const std::vector<int> assignment = SolveDenseAssignment(rows, cols, cost);
    std::vector<int> used;
    double total = 0;
    for (int i = 0; i < rows; ++i) {
      ASSERT_GE(assignment[i], 0);
      used.push_back(assignment[i]);
      total += cost[i * cols + assignment[i]];
    }
    std::sort(used.begin(), used.end());
    EXPECT_EQ(std::adjacent_find(used.begin(), used.end()), used.end()) << "column used twice";
    // Sums of at most 5 values of 0..10: exact to well under 1e-9.
    EXPECT_NEAR(total, BruteForceMinimum(rows, cols, cost), 1e-9) << "trial " << trial;
  }
}

TEST(SolveDenseAssignmentTest, LexicographicCost) {
  // Primary 1 marks a forbidden pair. The cheapest secondary total (0.1, via
  // row 0 -> col 0) forces row 1 onto a forbidden pair; the optimum takes two
  // allowed pairs, 0->1 and 1->0, total (0, 0.8).
  const std::vector<LexCost> cost{{0, 0.1},
                                  {0, 0.4},  //
                                  {0, 0.4},
                                  {1, 0}};
  EXPECT_THAT(SolveDenseAssignment(2, 2, cost), ElementsAre(1, 0));
}

TEST(MatchingWorkspaceTest, MaxCardinalityBeatsLowerCost) {
  // As above, sparse: taking (0,0) alone costs 0.1 but leaves row 1 unmatched;
  // the most matches are (0,1) and (1,0).
  MatchingWorkspace w;
  const std::vector<WeightedEdge> edges{{0, 0, 0.1}, {0, 1, 0.4}, {1, 0, 0.4}};
  EXPECT_THAT(w.MaxCardinalityMinCost(2, 2, edges),
              ElementsAre(MatchedPair{0, 1}, MatchedPair{1, 0}));
}

TEST(MatchingWorkspaceTest, MaxCardinalityTiesBrokenByDistance) {
  // Both perfect matchings have two pairs; (0,0)+(1,1) costs 0.2, (0,1)+(1,0) 1.8.
  MatchingWorkspace w;
  const std::vector<WeightedEdge> edges{{0, 0, 0.1}, {0, 1, 0.9}, {1, 0, 0.9}, {1, 1, 0.1}};
  EXPECT_THAT(w.MaxCardinalityMinCost(2, 2, edges),
              ElementsAre(MatchedPair{0, 0}, MatchedPair{1, 1}));
}

TEST(MatchingWorkspaceTest, MaxWeightMayLeaveRowsUnmatched) {
  // (0,0) alone scores 1000.5; (0,1)+(1,0) only 1.8: one pair beats two.
  MatchingWorkspace w;
  const std::vector<WeightedEdge> edges{{0, 0, 1000.5}, {0, 1, 0.9}, {1, 0, 0.9}};
  EXPECT_THAT(w.MaxWeight(2, 2, edges), ElementsAre(MatchedPair{0, 0}));
}

TEST(MatchingWorkspaceTest, ComponentsAreSolvedIndependently) {
  // Two components {rows 0,1; cols 0,1} and {row 3; col 5}, and a lone edge
  // (2, 2). Component one: (0,1)+(1,0) = 9 beats (0,0) = 5.
  MatchingWorkspace w;
  const std::vector<WeightedEdge> edges{
      {3, 5, 1.0}, {0, 0, 5.0}, {0, 1, 4.0}, {1, 0, 5.0}, {2, 2, 0.5}};
  EXPECT_THAT(w.MaxWeight(4, 6, edges), ElementsAre(MatchedPair{0, 1}, MatchedPair{1, 0},
                                                    MatchedPair{2, 2}, MatchedPair{3, 5}));
  EXPECT_TRUE(w.MaxWeight(4, 6, {}).empty());
  // The workspace is reusable: the same call again gives the same answer.
  EXPECT_EQ(w.MaxWeight(4, 6, edges).size(), 4u);
}

TEST(MatchingWorkspaceTest, MaxWeightMatchesBruteForce) {
  const unsigned seed = 77;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> weight(0.1, 5.0);
  std::bernoulli_distribution present(0.5);
  MatchingWorkspace w;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 4;
    std::vector<WeightedEdge> edges;
    std::vector<double> dense(n * n, 0.0);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (!present(rng)) continue;
        edges.push_back({i, j, weight(rng)});
        dense[i * n + j] = edges.back().weight;
      }
    }
    double total = 0;
    for (const MatchedPair& m : w.MaxWeight(n, n, edges)) total += dense[m.row * n + m.col];
    // Max weight = - min of the negated full assignment (absent pairs weigh 0).
    std::vector<double> negated(dense.size());
    for (std::size_t k = 0; k < dense.size(); ++k) negated[k] = -dense[k];
    EXPECT_NEAR(total, -BruteForceMinimum(n, n, negated), 1e-9) << "trial " << trial;
  }
}

TEST(MatchingWorkspaceTest, LargeComponentsMatchTheDenseSolver) {
  // 90 x 90 with about 8 edges a row: one component of 8100 > kDenseLimit cells,
  // so the sparse solver runs. Its totals must equal the dense solver's on the
  // full matrix (absent pairs: weight 0, or a forbidden pair for the cardinality
  // problem).
  const unsigned seed = 31337;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> weight(0.1, 5.0);
  std::bernoulli_distribution present(0.09);
  const int n = 90;
  static_assert(90 * 90 > MatchingWorkspace::kDenseLimit);
  MatchingWorkspace w;
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<WeightedEdge> edges;
    std::vector<double> negated(n * n, 0.0);
    std::vector<LexCost> lex(n * n, LexCost{1.0, 0.0});
    std::vector<double> dense_weight(n * n, 0.0);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (!present(rng)) continue;
        const double x = trial % 2 ? std::round(weight(rng)) : weight(rng);  // ties too
        edges.push_back({i, j, x});
        negated[i * n + j] = -x;
        lex[i * n + j] = {0.0, x};
        dense_weight[i * n + j] = x;
      }
    }
    double sparse_total = 0;
    for (const MatchedPair& m : w.MaxWeight(n, n, edges)) {
      sparse_total += dense_weight[m.row * n + m.col];
    }
    double dense_total = 0;
    const std::vector<int> a = SolveDenseAssignment(n, n, negated);
    for (int i = 0; i < n; ++i) dense_total -= negated[i * n + a[i]];
    EXPECT_NEAR(sparse_total, dense_total, 1e-9) << "trial " << trial;

    const std::vector<MatchedPair> card = w.MaxCardinalityMinCost(n, n, edges);
    double card_cost = 0;
    for (const MatchedPair& m : card) card_cost += dense_weight[m.row * n + m.col];
    const std::vector<int> b = SolveDenseAssignment(n, n, lex);
    int dense_pairs = 0;
    double dense_cost = 0;
    for (int i = 0; i < n; ++i) {
      if (lex[i * n + b[i]].primary == 0.0) {
        ++dense_pairs;
        dense_cost += lex[i * n + b[i]].secondary;
      }
    }
    EXPECT_EQ(static_cast<int>(card.size()), dense_pairs) << "trial " << trial;
    EXPECT_NEAR(card_cost, dense_cost, 1e-9) << "trial " << trial;
    // Each row and column at most once.
    std::vector<int> rows_used(n), cols_used(n);
    for (const MatchedPair& m : card) {
      EXPECT_EQ(++rows_used[m.row], 1);
      EXPECT_EQ(++cols_used[m.col], 1);
    }
  }
}

}  // namespace
}  // namespace footfall
