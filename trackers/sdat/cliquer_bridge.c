#include "trackers/sdat/cliquer_bridge.h"

#include <cliquer/cliquer.h>

int FootfallCliquerMaxWeightClique(int num_vertices, const int* weights, int num_edges,
                                   const int* edges, int* members) {
  graph_t* g = graph_new(num_vertices);
  for (int i = 0; i < num_vertices; ++i) g->weights[i] = weights[i];
  for (int k = 0; k < num_edges; ++k) GRAPH_ADD_EDGE(g, edges[2 * k], edges[2 * k + 1]);
  /* Our own options: the defaults' time_function prints progress to stdout. */
  clique_options options = {0};
  options.reorder_function = reorder_by_greedy_coloring;
  options.output = stderr;
  /* min_weight 0 and max_weight 0: a clique of the maximum weight. */
  set_t clique = clique_find_single(g, 0, 0, FALSE, &options);
  int count = 0;
  if (clique != NULL) {
    for (int i = 0; i < num_vertices; ++i) {
      if (SET_CONTAINS(clique, i)) members[count++] = i;
    }
    set_free(clique);
  }
  graph_free(g);
  return count;
}
