// periodmatrix: a canonical symplectic basis of the double of an open surface (any genus) whose
// a-cycles are fixed by the mirror involution ι, and the integer matrix K of the normal form
//     ι_* a_i = a_i,   ι_* b_i = −b_i + Σ_l K_il a_l,
// in which the period matrix of the double satisfies Re Ω = K/2 (exactly for the smooth surface,
// to rounding for the discrete energy method). Proofs: proofs/real-curves.md.
#pragma once
#include <cstdint>
#include <vector>

#include "doubling/doubling.hpp"
#include "topology/symplectic.hpp"

namespace pm {

/// The matrix of ι_* on H_1(double; Z) in a basis with Kronecker-dual cochains: column j holds
/// the coordinates of ι_*(cycles[j]), N(k, j) = <dual_cochains[k], mirror_chain(cycles[j])>
/// ([n×n], n = basis.cycles.size()). For a canonical basis N² = I and Nᵀ J N = −J
/// (ι reverses the orientation). Exact.
IntMatrix involution_matrix(const DoubledSurface& doubled, const SymplecticBasis& basis);

/// The result of involution_adapted_basis.
struct RealSymplecticBasis {
  /// Canonical (intersection J) basis a_1..a_G, b_1..b_G of the double, closed walks with their
  /// Kronecker-dual cochains; G = doubled.double_genus.
  SymplecticBasis basis;
  /// [2G×2G] involution_matrix of `basis`: [[I, Kᵀ], [0, −I]] in the column convention above.
  IntMatrix involution;
  /// [G×G] symmetric integer matrix with ι_* b_i = −b_i + Σ_l K(i, l) a_l.
  IntMatrix K;
};

/// Builds the involution-adapted basis (proofs/real-curves.md, "Construction"):
///  1. the greedy system of 2G loops at root_vertex on the double (topology/generators.hpp) and
///     their Kronecker-dual cochains and intersection matrix C;
///  2. N = involution_matrix in the loop basis; a Z-basis a_1..a_G of L+ = ker(N − I), a
///     primitive Lagrangian sublattice, by unimodular integer column reduction;
///  3. b'_j with a_i·b'_j = δ_ij (solving aᵀ C x = e_j over Z, solvable because L+ is primitive
///     and C unimodular), made isotropic by b_j = b'_j − Σ_{m<j} (b'_j·b'_m) a_m;
///  4. the cycles as closed walks: combine_loops of the greedy loops with these coefficients.
/// Verifies (always) that the result is canonical and that its involution matrix has the normal
/// form with K symmetric, else Error(internal). edge_lengths: [E2] lengths (not squared) of the
/// double, used only to choose short loops. Double genus 0 gives an empty basis.
/// Throws Error(internal) on int64 overflow of the integer reduction.
RealSymplecticBasis involution_adapted_basis(const DoubledSurface& doubled,
                                             const std::vector<double>& edge_lengths,
                                             int root_vertex = 0);

/// Rank over F_2 of an integer matrix (K mod 2: the basis-independent invariant; it equals
/// 2g = G + 1 − k for the double of a genus-g surface with k boundary loops,
/// proofs/real-curves.md, Theorem 3).
int rank_mod2(const IntMatrix& m);

}  // namespace pm
