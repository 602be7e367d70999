// periodmatrix: a symplectic homology basis of the double adapted to the mirror involution, for
// genus-0 inputs (the double is then an M-curve). proofs/doubling.md, "Adapted basis".
#pragma once
#include <utility>
#include <vector>

#include "doubling/doubling.hpp"

namespace pm {

/// For a genus-0 input with k boundary loops L_0..L_{k-1} (numbered as boundary_loops of the
/// input: by smallest vertex), returns 2(k-1) closed walks on the double as (edge, dir) steps
/// (dir +1 along the edge's orientation), in the order a_0..a_{k-2}, b_0..b_{k-2}:
///  * a_i = L_i, oriented as the boundary of the input copy (sheet 0 on its left);
///  * b_i = P_i followed by the reverse of ι(P_i), where P_i is a shortest path on sheet 0 (edge
///    lengths sqrt of edge_sq_lengths, Dijkstra, ties by vertex index) from L_i to L_{k-1}.
/// Then ι_* a_i = a_i and ι_* b_i = -b_i exactly as chains, and a_i·b_j = δ_ij, a_i·a_j =
/// b_i·b_j = 0 for the intersection convention of proofs/conventions.md (a·b = +1 when (tangent a,
/// tangent b) is positive), so the walks form a canonical symplectic basis of H_1(double; Z).
/// Consequently the period matrix in this basis is purely imaginary (Re Ω = 0).
/// Throws Error(usage) when the input genus is not 0. k = 1 (a disk, the double a sphere) gives
/// no walks.
std::vector<Walk> adapted_cycles_genus0(const DoubledSurface& doubled);

/// The input copy (faces 0..F-1 of the double, vertices and edges of sheet 0) as the open
/// Δ-complex it came from: same vertex, edge and half-edge numbers as the input complex.
Complex input_copy(const DoubledSurface& doubled);

}  // namespace pm
