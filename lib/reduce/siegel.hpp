// periodmatrix: Siegel reduction of a Riemann matrix (Deconinck, Heil, Bobenko, van Hoeij,
// Schmies, "Computing Riemann theta functions", Math. Comp. 73 (2004), Section 6; Siegel,
// "Topics in complex function theory" III). Proofs and the exact stopping rule:
// proofs/siegel.md.
//
// One iteration on Ω = X + iY (conventions of reduce/symplectic.hpp):
//   (a) lattice step: U = Minkowski-reduced basis of Y (exact enumeration for g ≤ 4, LLL for
//       larger g), Ω ← UᵀΩU            (transform [[U⁻¹, 0], [0, Uᵀ]]);
//   (b) shift: Ω ← Ω − S, S_ij = floor(X_ij + 1/2), so X_ij ∈ [−1/2, 1/2)  ([[I, 0], [−S, I]]);
//   (c) if |Ω_11|² < 1 − δ: quasi-inversion (quasi_inversion_transform), and iterate again;
//       otherwise stop.
// Stopping rule: the loop stops right after (a), (b) with |Ω_11|² ≥ 1 − δ. Then Y is Minkowski
// (or LLL) reduced, |X_ij| ≤ 1/2 and, since X_11² ≤ 1/4, Y_11² ≥ 3/4 − δ (Y_11 ≥ √3/2 up to δ).
// δ = SiegelOptions::boundary_tolerance (default 2^10 u, u the unit roundoff of T).
#pragma once
#include "reduce/symplectic.hpp"

namespace pm {

struct SiegelOptions {
  /// δ of the stopping rule, as a double; 0 selects 2^10·u of the scalar (u = unit roundoff).
  /// Points within δ of the boundary |Ω_11| = 1 are accepted as reduced (no inversion).
  double boundary_tolerance = 0;
  /// Iteration cap; exceeding it throws Error(numerical_failure).
  int max_iterations = 1000;
  /// Largest genus reduced with exact Minkowski reduction; above it LLL (δ = 0.99) is used.
  int max_minkowski_genus = 4;
};

template <class T>
struct SiegelResult {
  ComplexMatrix<T> reduced;  ///< == apply_symplectic(transform, Ω) (computed that way, bitwise)
  IntMatrix transform;       ///< M ∈ Sp(2g, Z), the product of all steps (last step leftmost)
  int iterations = 0;        ///< number of (a)-(b)-(c) rounds
  int inversions = 0;        ///< number of quasi-inversions applied
  bool minkowski = true;     ///< the lattice step was exact Minkowski (false: LLL)
};

/// Siegel-reduces Ω (g×g, symmetric, Im Ω positive definite; checked: Error(usage)). The result
/// satisfies the conditions above; `reduced` is recomputed from Ω in one application of the
/// composed transform, then symmetrised, so reduced == apply_symplectic(transform, Ω) exactly.
template <class T>
SiegelResult<T> siegel_reduce(const ComplexMatrix<T>& omega, const SiegelOptions& options = {});

/// Checks the Siegel conditions within `tol` (absolute): |X_ij| ≤ 1/2 + tol, |Ω_11| ≥ 1 − tol,
/// Y_11 ≥ √3/2 − tol, y_{k,k+1} ≥ −tol and y_kk ≤ vᵀYv + tol for all v ∈ {−2..2}^g with
/// gcd(v_k..v_g) = 1 (Minkowski's conditions on a box; g ≤ 4). Used by tests and as a
/// post-condition.
template <class T>
bool is_siegel_reduced(const ComplexMatrix<T>& omega, const T& tol);

/// Throws Error(usage) unless Ω is square, symmetric within 2^10 u·max|Ω| and Im Ω is positive
/// definite.
template <class T>
void check_riemann_matrix(const ComplexMatrix<T>& omega);

}  // namespace pm
