// periodmatrix: deciding whether two period matrices describe the same Riemann surface, i.e.
// are Sp(2g, Z)-equivalent (or equivalent after reversing the orientation), with a
// basis-independent distance. Proofs: proofs/compare.md.
//
// Distance. For Riemann matrices Ω, Ω' let Q, Q' be their Riemann forms (reduce/symplectic.hpp)
// and λ_1..λ_2g the eigenvalues of Q'⁻¹Q. The pair distance
//     ρ(Ω, Ω') = max_k |log λ_k|
// is a metric on Siegel space invariant under the simultaneous action of Sp(2g, R), and
//     d(Ω1, Ω2) = min_{M ∈ Sp(2g, Z)} ρ(M·Ω1, Ω2)
// depends only on the two surfaces, not on the symplectic bases (proofs/compare.md, §2). To
// first order ρ(Ω2 + E, Ω2) = ‖Y2^{-1/2} E Y2^{-1/2}‖₂ (spectral norm).
//
// Search. Both matrices are Siegel-reduced; then every M with ρ(M·R1, R2) ≤ r satisfies
// |(PᵀQ1P − Q2)_ij| ≤ (e^r − 1) √(Q2_ii Q2_jj) for P = Mᵀ, and PᵀJP = J exactly. The search
// enumerates the images of one Lagrangian half of the basis among the short vectors of Q1 under
// these constraints and solves for the other half (proofs/compare.md, §3). It is exhaustive, so
// the non-uniqueness of reduced forms near the boundary of the fundamental domain is harmless.
#pragma once
#include <string>
#include <vector>

#include "reduce/modular.hpp"
#include "reduce/symplectic.hpp"

namespace pm {

struct CompareOptions {
  /// The search radius r (in ρ) is max(tol, search_radius): candidates up to r are found, so a
  /// distance above tol but below r is still reported exactly.
  double search_radius = 0.1;
  /// Cap on backtracking nodes; exceeding it throws Error(numerical_failure).
  long long max_nodes = 5000000;
};

template <class T>
struct CompareResult {
  int genus = 0;
  /// Ω2 is equivalent to Ω1 or to its mirror −conj(Ω1) within tol (same unoriented surface).
  bool equivalent = false;
  /// The equivalence found reverses orientation: only −conj(Ω1) matches Ω2 within tol.
  bool mirror = false;
  /// M ∈ Sp(2g, Z) with M·Ω1 ≈ Ω2 (or M·(−conj Ω1) ≈ Ω2 when mirror): the best candidate of the
  /// search (also when not equivalent, if any candidate lies within the search radius); 0×0
  /// when the search found none.
  IntMatrix transform;
  /// d(Ω1, Ω2) (or of the mirror, when mirror) for the reported transform; when no candidate was
  /// found it is the search radius r and distance_is_lower_bound is true (d > r).
  T distance = 0;
  bool distance_is_lower_bound = false;
  T direct_distance = 0;   ///< best ρ for Ω1 itself (r with direct_lower_bound when none found)
  bool direct_lower_bound = false;
  T mirror_distance = 0;   ///< best ρ for −conj(Ω1)
  bool mirror_lower_bound = false;
  /// Genus 1 only: |j(Ω1) − j(Ω2)| and |conj j(Ω1) − j(Ω2)| = |j(−conj Ω1) − j(Ω2)|.
  bool has_j = false;
  ComplexScalar<T> j1{T(0), T(0)}, j2{T(0), T(0)};
  T j_difference = 0, mirror_j_difference = 0;
  long long nodes = 0;  ///< backtracking nodes visited (both searches)
};

/// ρ(Ω, Ω') = max_k |log λ_k(Q(Ω')⁻¹ Q(Ω))| (see above). Both g×g, Im positive definite.
template <class T>
T pair_distance(const ComplexMatrix<T>& omega, const ComplexMatrix<T>& omega_prime);

/// All M ∈ Sp(2g, Z) (one of each pair ±M, which act identically) with ρ(M·Ω1, Ω2) ≤ radius,
/// found by the search described above, with their distances; sorted by distance (ties kept in
/// search order). Intended for Siegel-reduced inputs (otherwise the enumeration may be large).
template <class T>
std::vector<std::pair<IntMatrix, T>> find_symplectic_matches(const ComplexMatrix<T>& omega1,
                                                             const ComplexMatrix<T>& omega2,
                                                             const T& radius,
                                                             long long max_nodes,
                                                             long long* nodes = nullptr);

/// Decides equivalence within tol (0 < tol; g·tol ≤ 1/2 is not required, but the search cost
/// grows with max(tol, search_radius)). Both g×g Riemann matrices (Error(usage) otherwise; also
/// when the genera differ).
template <class T>
CompareResult<T> compare_period_matrices(const ComplexMatrix<T>& omega1,
                                         const ComplexMatrix<T>& omega2, const T& tol,
                                         const CompareOptions& options = {});

/// A period matrix as decimal text, row-major g×g, real and imaginary parts (the JSON edge
/// reads one from a document, keeping every digit).
struct PeriodMatrixText {
  std::vector<std::vector<std::string>> re, im;
  int genus() const { return static_cast<int>(re.size()); }
};

/// The text converted to T with parse_scalar<T> (Error(bad_token) on a bad number).
template <class T>
ComplexMatrix<T> period_matrix_from_text(const PeriodMatrixText& text);

/// compare_period_matrices on text input; tol as decimal text.
template <class T>
CompareResult<T> compare_period_matrix_text(const PeriodMatrixText& a, const PeriodMatrixText& b,
                                            const std::string& tol,
                                            const CompareOptions& options = {});

}  // namespace pm
