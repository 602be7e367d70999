// periodmatrix: the one sort of half-edges by edge key, shared by mesh validation and
// build_complex (implemented in lib/core/complex.cpp; proofs/mesh.md, Claim 6).
#pragma once
#include <array>
#include <vector>

#include "core/complex.hpp"

namespace pm {

/// Half-edges 0..3F-1 of a face list ordered by (min(tail, head), max(tail, head), index): a
/// counting sort by the smaller vertex, then each vertex's run sorted by (larger vertex, index);
/// O(F + V) for bounded degree. The two sides of an edge are adjacent; the order is unchanged by
/// any increasing renumbering of the vertices. Precondition: vertices in [0, num_vertices).
std::vector<int> halfedges_by_edge_key(int num_vertices, const std::vector<std::array<int, 3>>& faces);
/// build_complex with the half-edge order of halfedges_by_edge_key already computed (for these
/// faces, or for faces numbered by an increasing map of their vertices). Same result. O(F + V).
Complex build_complex_sorted(int num_vertices, const std::vector<std::array<int, 3>>& faces,
                             const std::vector<int>& order, bool allow_nonorientable = false);

}  // namespace pm
