// periodmatrix: exact integer homology of a Δ-complex surface (pm::Complex), orientable or not,
// with or without boundary, any number of components.
//
// Chain groups: C_0 = Z^V (vertices), C_1 = Z^E (edges, each oriented from edge_tail to
// edge_head), C_2 = Z^F (faces, each oriented by its corner order 0 -> 1 -> 2).
// Boundary operators (proofs/homology.md, "Boundary operators"):
//   d1 : C_1 -> C_0, V x E,  d1 e = head(e) - tail(e)      (a loop edge gives a zero column)
//   d2 : C_2 -> C_1, E x F,  d2 f = sum_{i=0,1,2} s(3f+i) edge(3f+i), entries summed,
// where s(h) = +1 when half-edge h runs along its edge's orientation and -1 against it. An edge
// used twice by one face in the same direction thus gets +-2, in opposite directions 0.
// H_k = ker d_k / im d_{k+1} (d_0 = 0, d_3 = 0), computed from Smith normal forms of d1 and d2.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/complex.hpp"
#include "homology/integer_matrix.hpp"
#include "homology/smith.hpp"

namespace pm {

/// s(h) for every half-edge h ([3F] entries, each +-1), relative to the edge orientation fixed by
/// edge_halfedge. For a half-edge that is not a loop it is read off the vertices (tail(h) ==
/// edge_tail), which is right for parallel twins of non-orientable complexes too. For a loop the
/// vertices cannot tell, and Complex::sign is used (the canonical half-edge +1, its twin -1, i.e.
/// the twins are taken to be reversed). A loop glued parallel must be described by explicit
/// signs (the overloads below taking `halfedge_sign`).
std::vector<int> halfedge_signs(const Complex& complex);

/// d1, V x E: column e has +1 at edge_head(e) and -1 at edge_tail(e) (nothing for a loop).
SparseIntMatrix boundary_matrix_1(const Complex& complex);
/// d2, E x F: column f is sum_i s(3f+i) e_{edge(3f+i)} with s = halfedge_signs(complex).
SparseIntMatrix boundary_matrix_2(const Complex& complex);
/// d2 with explicit half-edge signs ([3F], each +-1). Error(usage) on a wrong size or value, or
/// on a non-loop half-edge whose sign contradicts its vertices.
SparseIntMatrix boundary_matrix_2(const Complex& complex, const std::vector<int>& halfedge_sign);

/// H_0, H_1, H_2 of the complex: H_k = Z^{betti[k]} ⊕ ⊕_j Z/torsion[k][j].
struct HomologyGroups {
  std::array<int, 3> betti{0, 0, 0};                ///< ranks over Q
  std::array<std::vector<ExactInteger>, 3> torsion;  ///< invariant factors > 1, each dividing the next
  int rank_boundary_1 = 0;                           ///< rank d1
  int rank_boundary_2 = 0;                           ///< rank d2
};

/// Number of connected components of the 1-skeleton (vertices and edges; an isolated vertex is a
/// component). One union-find pass over the edges, O(E α(V)).
int count_components_of_1_skeleton(const Complex& complex);

/// Exact homology (proofs/homology.md, Theorem H): betti = (V - r1, E - r1 - r2, F - r2), torsion
/// of H_1 = invariant factors > 1 of d2's Smith form, H_0 and H_2 = ker d2 free. r1 = rank d1 =
/// V - count_components_of_1_skeleton (Theorem D1: d1's invariant factors are all 1, so no
/// Smith form of d1 is computed). O(nnz) on a surface mesh: the Smith form of d2 is fill-free there (smith_invariants, Lemma E4).
HomologyGroups compute_homology(const Complex& complex);
HomologyGroups compute_homology(const Complex& complex, const std::vector<int>& halfedge_sign);

/// b1 integer 1-cycles (per-edge coefficients in the edge orientation, [E] each, in ker d1)
/// whose classes generate the free part H_1 / torsion (a Z-basis of it). Built from the Smith
/// form U2 d2 V2 = D2: the columns u_j (j >= r2) of U2^{-1} complement im d2 ⊗ Q, and a Z-basis of
/// the kernel of d1 restricted to span{u_j} (read off a third Smith form) is the answer
/// (proofs/homology.md, Theorem G). Error(numerical_failure) if a coefficient exceeds int64.
std::vector<std::vector<std::int64_t>> homology_generators_1(const Complex& complex);
std::vector<std::vector<std::int64_t>> homology_generators_1(const Complex& complex,
                                                             const std::vector<int>& halfedge_sign);

}  // namespace pm
