#include "trackers/sdat/max_weight_clique.h"

#include <gtest/gtest.h>

namespace footfall {
namespace {

// Vertices 0-4 with weights 5, 1, 1, 1, 4. Triangle {1, 2, 3} (weight 3),
// edge {0, 4} (weight 9), vertex 0 also joined to 1 and 2, and {0, 1, 2} a
// triangle (weight 7). The maximum-weight clique is {0, 4}, although
// {0, 1, 2} has more vertices.
TEST(MaxWeightCliqueTest, FindsTheHeaviestCliqueNotTheLargest) {
  const std::vector<int> weights = {5, 1, 1, 1, 4};
  const std::vector<std::pair<int, int>> edges = {{1, 2}, {2, 3}, {1, 3}, {0, 4}, {0, 1}, {0, 2}};
  ::testing::internal::CaptureStdout();
  const std::vector<int> clique = MaxWeightClique(weights, edges);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "") << "Cliquer must print nothing";
  EXPECT_EQ(clique, (std::vector<int>{0, 4}));
}

TEST(MaxWeightCliqueTest, EmptyGraphAndSingleVertex) {
  EXPECT_TRUE(MaxWeightClique({}, {}).empty());
  EXPECT_EQ(MaxWeightClique({3}, {}), (std::vector<int>{0}));
  // No edges: the heaviest single vertex.
  EXPECT_EQ(MaxWeightClique({3, 8, 2}, {}), (std::vector<int>{1}));
}

}  // namespace
}  // namespace footfall
