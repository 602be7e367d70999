// periodmatrix: the canonical (symplectic) homology basis a_1..a_g, b_1..b_g of a closed
// orientable surface, exact in integers, with its Kronecker-dual integer closed cochains.
//
// Conventions (proofs/intersection.md, proofs/symplectic.md):
//  * intersection(i, j) = cycles[i]·cycles[j], +1 when (tangent i, tangent j) is positively
//    oriented; for the canonical basis it equals J = [[0, I], [-I, 0]] (a_i·b_i = +1).
//  * dual_cochains[k] is an integer closed 1-cochain per edge with <h_k, cycles[j]> = δ_jk.
#pragma once
#include <cstdint>
#include <vector>

#include "core/complex.hpp"
#include "homology/integer_matrix.hpp"  // IntMatrix, exact_determinant
#include "topology/walk.hpp"

namespace pm {

struct BasisOptions {
  int root_vertex = 0;  ///< base point of the greedy loops
  bool dual_cochains = true;  ///< false: dual_cochains stays empty (topology only; cycles and J checked as always)
};

struct SymplecticBasis {
  int genus = 0;
  int root_vertex = 0;                              ///< root of the greedy loops (-1 for user walks)
  std::vector<Walk> cycles;                         ///< [2g] a_1..a_g, b_1..b_g (closed walks)
  std::vector<std::vector<std::int64_t>> dual_cochains;  ///< [2g][E] closed, <h_k, cycles[j]> = δ_jk
  IntMatrix intersection;                           ///< [2g×2g] cycles[i]·cycles[j]
  bool canonical = false;                           ///< intersection == J
};

/// For an alternating unimodular integer matrix C ([2g×2g]), an integer P with Pᵀ C P = J, by
/// symplectic Gram-Schmidt over Z (proofs/symplectic.md, Theorem 2). Columns of P: the new
/// basis a_1..a_g, b_1..b_g in terms of the old one. Pivot: the vector with the fewest nonzero
/// pairings (ties: lowest index), partner an existing one with pairing ±1 when there is one. Throws Error(usage) when C is not alternating or not
/// unimodular, Error(internal) on int64 overflow of an entry of P.
IntMatrix symplectic_change_of_basis(const IntMatrix& C);

/// Canonical basis from the greedy system of loops (generators.hpp): C = intersection matrix of
/// the loops, P from symplectic_change_of_basis, a_i/b_i = loops concatenated at the root with
/// multiplicity P_ji (reversed when negative), backtracks cancelled; dual cochains
/// h_k = Σ_j (J⁻¹)_kj η_j with η_j the Poincaré duals of the output cycles. Verifies
/// (always) intersection == J and Kronecker duality, else Error(internal).
/// edge_lengths: [E] lengths (not squared). Deterministic. O(E log E + g·(total loop length)).
/// Throws Error(open_surface | non_orientable | usage) unless the complex is closed, orientable and
/// connected, Error(invalid_length) on a non-positive or non-finite length, Error(usage) on a bad
/// root vertex.
SymplecticBasis compute_symplectic_basis(const Complex& complex, const std::vector<double>& edge_lengths,
                                         const BasisOptions& options = {});

/// Basis from user walks (CLI --cycles): checks each is closed, the count is 2g and
/// |det C| = 1 (a basis of H1(M; Z)), else Error(bad_cycles) naming the cycle. Keeps the walks
/// as given; intersection = C (canonical says whether C == J); dual cochains
/// h_k = Σ_j (C⁻¹)_kj η_j, Kronecker dual to the given walks (verified).
SymplecticBasis symplectic_basis_from_walks(const Complex& complex, const std::vector<Walk>& user_cycles);

/// The closed walk Σ_j coefficients[j]·loops[j], all loops closed at one common vertex:
/// concatenation with multiplicity (reversed for negative coefficients), then backtracks
/// cancelled (proofs/symplectic.md, Lemmas 3-4).
Walk combine_loops(const std::vector<Walk>& loops, const std::vector<std::int64_t>& coefficients);

}  // namespace pm
