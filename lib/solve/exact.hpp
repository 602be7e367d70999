// periodmatrix: the exact rational pipeline (`--precision exact`). Every quantity is a GMP
// rational (Rational, scalar.hpp): exact squared lengths, exact cotangent weights (which exist
// iff every face has a rational 4A, proofs/precision.md §4), an exact sparse LDL^T of the pinned
// Laplacian, exact harmonic forms, the exact Gram matrix H and wedge matrix W (= J for a cochain
// basis dual to a symplectic basis), S = W^{-1} H, and for genus 1 the closed form of τ
// (proofs/precision.md §5). Rational sizes grow quickly: practical for small meshes with small
// rational geometry (toolchain notes).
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

/// sqrt(x) when x >= 0 is the square of a rational (numerator and denominator of the reduced
/// fraction both perfect squares), else nullopt.
std::optional<Rational> exact_rational_sqrt(const Rational& x);

/// Exact squared length of every edge [E]. Embedded: |p_head - p_tail|^2 from the double
/// positions (exact binary rationals), or from Surface::position_text parsed exactly when
/// `exact_input` is set and the text is present. Intrinsic: from Surface::edge_sq_length_text
/// ("L:<decimal>" = a length, squared; "<decimal>" or "p/q" = the squared length), an empty text
/// (or no texts) meaning the double edge_sq_lengths[e] is exact. Throws Error(bad_token) on bad
/// text, Error(invalid_length, ..., "edge k") on a non-positive squared length.
std::vector<Rational> exact_squared_lengths(const Surface& surface, bool exact_input);

/// Exact cotangent weights [E]: w_e = ½ Σ over the faces at e of cot(angle opposite e), where in
/// a face with squared side lengths a, b, c (a opposite the angle), cot = (b + c - a) / (4A) and
/// 16A² = 2(ab + bc + ca) - (a² + b² + c²). Boundary edges get one term. Throws
/// Error(degenerate_face, ..., "face k") when 16A² <= 0 and Error(not_rational, ..., "face k")
/// naming the first face (in face order, complex numbering) whose 16A² is not a rational square.
std::vector<Rational> exact_cotan_weights(const Complex& complex,
                                          const std::vector<Rational>& sq_lengths);

/// exact_cotan_weights of a Surface's complex from exact_squared_lengths(surface, exact_input);
/// errors name the face in the input file's numbering (Surface::input_face) when it is present.
std::vector<Rational> exact_cotan_weights(const Surface& surface, bool exact_input);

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

/// Exact period data of a closed (or open) surface for 2g integer closed cochains.
struct ExactPeriodData {
  std::vector<Rational> weights;                ///< [E] cotangent weights
  std::vector<std::vector<Rational>> harmonic;  ///< [2g][E] h_k = ω_k + δf_k, harmonic
  RationalMatrix H;  ///< [2g x 2g] H_kl = Σ_e w_e h_k(e) h_l(e)
  RationalMatrix W;  ///< [2g x 2g] W_kl = Σ_f (h_k ∧ h_l)(f); = J for a dual symplectic basis
  RationalMatrix S;  ///< [2g x 2g] W^{-1} H
  long factor_nonzeros = 0, max_entry_bits = 0;
};

/// The wedge of two closed cochains on face f: ½(x0 y1 - x1 y0) with x_i = sign(3f+i) x(edge(3f+i))
/// (seed eq. 16).
Rational exact_wedge_on_face(const Complex& complex, int f, const std::vector<Rational>& x,
                             const std::vector<Rational>& y);

/// Harmonic representatives, H, W and S. f_k solves L_pinned f_k = -δ^T(w ω_k) (pinned vertex 0;
/// proofs/precision.md §5). Throws Error(bad_cycles, ..., "face k") when a cochain is not closed
/// (Σ_i sign(3f+i) ω(edge(3f+i)) != 0), Error(usage) on wrong sizes, and whatever
/// exact_cotan_weights throws. The complex must be connected and orientable.
ExactPeriodData exact_periods(const Complex& complex, const std::vector<Rational>& sq_lengths,
                              const std::vector<std::vector<long long>>& cochains);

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
