// periodmatrix: a fill-reducing ordering from the mesh graph itself: nested dissection by BFS
// level sets. On a triangulated surface the level sets of a breadth-first search from a
// pseudo-peripheral vertex are closed curves of O(sqrt n) vertices, so the smallest level near the
// median splits the graph into two halves with a small separator; the level sets from both ends of
// the pseudo-diameter are tried and the smaller separator kept; the halves are ordered first
// (recursively), the separator last. O(n log n) time, O(n) memory, deterministic.
#pragma once
#include <vector>

namespace pm {

/// order[k] = the vertex placed at position k, for the graph with adjacency lists
/// adj[start[v] .. start[v+1]) (symmetric; duplicates and self-loops are ignored).
/// Subgraphs of at most `leaf_size` vertices are kept in BFS order (16: the least fill measured,
/// bench/RESULTS.md).
std::vector<int> bfs_nested_dissection(int n, const std::vector<int>& start, const std::vector<int>& adj,
                                       int leaf_size = 16);

}  // namespace pm
