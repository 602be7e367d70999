// periodmatrix: the integral symplectic group Sp(2g, Z) and its action on period matrices.
//
// Conventions (proofs/compare.md, section 1):
//  * Ω is the g×g period matrix Ω_ij = ∫_{b_i} φ_j with ∫_{a_i} φ_j = δ_ij. A complex g×g matrix
//    is stored as a pair (re, im) of real Eigen matrices (no std::complex for Boost scalars).
//  * A change of symplectic basis (a'; b') = M (a; b), M = [[A, B], [C, D]] (g×g blocks), acts by
//        M·Ω = (C + D Ω)(A + B Ω)^{-1}.
//    This is a left action: (M1 M2)·Ω = M1·(M2·Ω).
//  * Sp(2g, Z) = { M ∈ Z^{2g×2g} : Mᵀ J M = J }, J = [[0, I], [-I, 0]] (a_i · b_j = δ_ij).
//  * Riemann form: for x = (m; n) ∈ Z^{2g} (the cycle Σ m_i a_i + n_i b_i) the period vector is
//    Π x with Π = [I, Ω] (g×2g), and Q(Ω) = Re(Π* Y^{-1} Π) = [[Y⁻¹, Y⁻¹X], [XY⁻¹, Y + XY⁻¹X]]
//    (2g×2g, X = Re Ω, Y = Im Ω). Then Q(M·Ω) = M Q(Ω) Mᵀ and Im(Π*Y⁻¹Π) = J.
#pragma once
#include <Eigen/Dense>
#include <cstdint>

#include "homology/integer_matrix.hpp"  // IntMatrix, IntVector, exact_determinant
#include "solve/scalar.hpp"

namespace pm {

template <class T>
using RealMatrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

/// A complex matrix as its real and imaginary parts (same shape).
template <class T>
struct ComplexMatrix {
  RealMatrix<T> re;
  RealMatrix<T> im;
  int rows() const { return static_cast<int>(re.rows()); }
};

/// Exact test of Mᵀ J M = J (computed in big integers; no overflow). False for a non-square or
/// odd-sized M.
bool is_symplectic(const IntMatrix& M);

/// Exact product; throws Error(numerical_failure) on int64 overflow.
IntMatrix multiply_exact(const IntMatrix& a, const IntMatrix& b);

/// M⁻¹ = -J Mᵀ J for M ∈ Sp(2g, Z) (exact). Precondition: is_symplectic(M).
IntMatrix symplectic_inverse(const IntMatrix& M);

/// [[I, 0], [S, I]]: Ω ↦ Ω + S. S must be a symmetric integer g×g matrix.
IntMatrix shift_transform(const IntMatrix& S);
/// [[U⁻¹, 0], [0, Uᵀ]]: Ω ↦ Uᵀ Ω U, for U unimodular (det ±1; inverse computed exactly).
IntMatrix basis_change_transform(const IntMatrix& U);
/// The quasi-inversion of the first coordinate: A = D = diag(0, 1, …, 1), B = diag(1, 0, …, 0),
/// C = diag(-1, 0, …, 0), i.e. a'_1 = b_1, b'_1 = -a_1. It maps Ω_11 to -1/Ω_11.
IntMatrix quasi_inversion_transform(int g);

/// Exact inverse of a unimodular integer matrix (det ±1); throws Error(numerical_failure)
/// otherwise.
IntMatrix unimodular_inverse(const IntMatrix& U);

/// Whether apply_symplectic returns (W + Wᵀ)/2 (period matrices, which are symmetric) or W itself
/// (a method whose Ω is not exactly symmetric, e.g. Gu, Wang and Yau's, in the covariance test).
enum class Symmetrise { yes, no };

/// M·Ω = (C + DΩ)(A + BΩ)⁻¹ evaluated in T (complex solve as a real 2g×2g system with full
/// pivoting), symmetrised as (W + Wᵀ)/2 unless told not to. The one Sp(2g, Z) action of the
/// library (compare, Siegel reduction, extrapolation, the period covariance diagnostic). Shapes:
/// M 2g×2g, re/im g×g. Throws Error(numerical_failure) when A + BΩ is singular to working
/// precision.
template <class T>
ComplexMatrix<T> apply_symplectic(const IntMatrix& M, const RealMatrix<T>& re,
                                  const RealMatrix<T>& im, Symmetrise symmetrise = Symmetrise::yes);
template <class T>
ComplexMatrix<T> apply_symplectic(const IntMatrix& M, const ComplexMatrix<T>& omega,
                                  Symmetrise symmetrise = Symmetrise::yes) {
  return apply_symplectic<T>(M, omega.re, omega.im, symmetrise);
}

/// The Riemann form Q(Ω) (2g×2g, symmetric positive definite when Y > 0); see the header comment.
template <class T>
RealMatrix<T> riemann_form(const ComplexMatrix<T>& omega);

/// The integer matrix converted to T.
template <class T>
RealMatrix<T> to_real(const IntMatrix& M);

/// −conj(Ω): the period matrix of the same surface with the opposite orientation (basis (a, −b)).
template <class T>
ComplexMatrix<T> mirror_image(const ComplexMatrix<T>& omega) {
  return {-omega.re, omega.im};
}

}  // namespace pm
