#pragma once

/* The C side of MaxWeightClique (max_weight_clique.h): Cliquer's headers do not
   compile as C++, so cliquer_bridge.c is the only file that includes them. */

#ifdef __cplusplus
extern "C" {
#endif

/* Finds one maximum-weight clique of the graph with `num_vertices` vertices of
   positive `weights` and the `num_edges` undirected edges
   (edges[2k], edges[2k + 1]); writes its vertices in increasing order to
   `members` (room for num_vertices) and returns how many. Not thread-safe:
   Cliquer keeps its search state in static globals. Prints nothing. */
int FootfallCliquerMaxWeightClique(int num_vertices, const int* weights, int num_edges,
                                   const int* edges, int* members);

#ifdef __cplusplus
}
#endif
