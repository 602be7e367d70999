// periodmatrix: the exact rational pipeline (`--precision exact`). Every quantity is a GMP
// rational (Rational, scalar.hpp): exact squared lengths, an exact sparse LDL^T of the pinned
// Laplacian, dense rational solves, and for genus 1 the closed form of τ (proofs/precision.md §5).
// The cotangent weights and the wedge are the generic kernels of lib/forms at T = Rational; the
// exact period data built from them is period/exact_periods.hpp. Rational sizes grow quickly:
// practical for small meshes with small rational geometry (toolchain notes).
//
// Conventions follow lib/core/complex.hpp: a 1-cochain is a value per edge along the edge's
// orientation, sign(h) on half-edges; (δf)(e) = f(head e) - f(tail e).
#pragma once
#include <Eigen/Dense>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/complex.hpp"
#include "solve/scalar.hpp"

namespace pm {

/// Exact value of a decimal or fraction: "[+-]digits[.digits][(e|E)[+-]digits]" (digits on at
/// least one side of the point), or "p/q" with p, q of that form and q != 0. "0.1" = 1/10,
/// "-2.5E+2" = -250, "7/3" = 7/3. |exponent| <= 100000. Throws Error(bad_token, ..., "\"text\"").
Rational parse_exact_rational(const std::string& text);

/// Exact squared length of every edge [E]. Embedded: |p_head - p_tail|^2 from the double
/// positions (exact binary rationals), or from Surface::position_text parsed exactly when
/// `exact_input` is set and the text is present. Intrinsic: from Surface::edge_sq_length_text
/// ("L:<decimal>" = a length, squared; "<decimal>" or "p/q" = the squared length), an empty text
/// (or no texts) meaning the double edge_sq_lengths[e] is exact. Throws Error(bad_token) on bad
/// text, Error(invalid_length, ..., "edge k") on a non-positive squared length.
std::vector<Rational> exact_squared_lengths(const Surface& surface, bool exact_input);

/// Exact sparse LDL^T of the pinned Laplacian L = Σ_e w_e (δ_u - δ_v)(δ_u - δ_v)^T (loops
/// skipped) without row/column `pinned`, in an AMD fill-reducing order (Eigen's AMDOrdering on the
/// pattern). Throws Error(numerical_failure) on a pivot <= 0 (L_pinned not positive definite,
/// e.g. a disconnected complex).
class ExactLaplacianSolver {
 public:
  ExactLaplacianSolver(int num_vertices, const std::vector<std::array<int, 2>>& edges,
                       const std::vector<Rational>& weights, int pinned);
  /// x with L_pinned x = b exactly; b has num_vertices entries (the pinned one ignored), x's pinned
  /// entry is 0.
  std::vector<Rational> solve(const std::vector<Rational>& b) const;
  /// Off-diagonal nonzeros of the factor L.
  long factor_nonzeros() const;
  /// Largest bit size (numerator + denominator) of an entry of the factor (L and D).
  long max_entry_bits() const;

 private:
  int num_vertices_, pinned_;
  std::vector<int> new_of_vertex_;  ///< [n] position in the elimination order, -1 for pinned
  std::vector<int> vertex_of_new_;  ///< [n-1]
  std::vector<Rational> pivots_;    ///< [n-1] D
  std::vector<std::vector<std::pair<int, Rational>>> columns_;  ///< [n-1] strictly lower L
};

/// A small dense rational matrix, row-major.
struct RationalMatrix {
  int rows = 0, cols = 0;
  std::vector<Rational> entries;
  RationalMatrix() = default;
  RationalMatrix(int r, int c) : rows(r), cols(c), entries(static_cast<std::size_t>(r) * c) {}
  Rational& operator()(int i, int j) { return entries[static_cast<std::size_t>(i) * cols + j]; }
  const Rational& operator()(int i, int j) const {
    return entries[static_cast<std::size_t>(i) * cols + j];
  }
  bool operator==(const RationalMatrix& o) const {
    return rows == o.rows && cols == o.cols && entries == o.entries;
  }
};

/// The matrix in Mpfr at the current MPFR precision, each entry correctly rounded (mpfr_set_q);
/// how callers evaluate the period matrix of any genus from the exact H and S.
Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic> to_mpfr(const RationalMatrix& m);

/// A^{-1} B exactly by Gauss–Jordan. Throws Error(numerical_failure) when A is singular.
RationalMatrix solve_exact(const RationalMatrix& A, const RationalMatrix& B);

/// Genus 1: τ = (-H_ab + i sqrt(det H)) / H_bb for the cochains (a*, b*) dual to a symplectic
/// basis (a, b) (W = J), proofs/precision.md §5. Im τ = im_coefficient · sqrt(im_radicand) with
/// im_radicand a positive integer free of square factors below 10^4 (1 when Im τ is rational).
struct ExactGenusOneTau {
  Rational re;
  Rational im_squared;      ///< (Im τ)² = det H / H_bb², exact
  Rational im_coefficient;
  BigInt im_radicand;
  /// "re = 1/2, im = sqrt(3)/2", "re = 0, im = 1", "re = -1/3, im = 7*sqrt(5)/2".
  std::string text() const;
  /// Decimal values with `digits` significant digits, correctly rounded (MPFR at
  /// ceil(digits log2 10) + 16 bits, then rounded to the printed digits).
  std::string re_decimal(int digits) const;
  std::string im_decimal(int digits) const;
};

/// Throws Error(usage) unless H is 2x2 symmetric with H_bb > 0 and det H > 0.
ExactGenusOneTau exact_genus_one_tau(const RationalMatrix& H);

}  // namespace pm
