// periodmatrix: exact period data (`--precision exact`) through the kernels every scalar shares:
// the cotangent weights of compute_geometry<Rational> (forms/geometry.hpp), the wedge matrix of
// wedge_matrix<Rational> (forms/wedge.hpp), and the exact LDLᵀ of solve/exact.hpp. Exact weights
// exist iff every face has a rational 4A (proofs/precision.md §4); the harmonic forms, H, W (= J
// for a cochain basis dual to a symplectic basis) and S = W⁻¹H follow (proofs/precision.md §5).
#pragma once
#include <vector>

#include "core/complex.hpp"
#include "solve/exact.hpp"

namespace pm {

/// Exact cotangent weights [E]: compute_geometry<Rational>(complex, sq_lengths).weight, w_e = ½ Σ
/// over the faces at e of cot(angle opposite e), cot = (b + c − a)/(4A) in a face with squared
/// sides a, b, c (a opposite the angle), 16A² = 2(ab + bc + ca) − (a² + b² + c²); a boundary edge
/// gets one term. Throws Error(degenerate_face, ..., face k) when 16A² ≤ 0 and
/// Error(not_rational, ..., face k) naming the first face (in face order) whose 16A² is not a
/// rational square.
std::vector<Rational> exact_cotan_weights(const Complex& complex,
                                          const std::vector<Rational>& sq_lengths);

/// exact_cotan_weights of a Surface's complex from exact_squared_lengths(surface, exact_input);
/// errors name the face in the input file's numbering (Surface::input_face) when it is present.
std::vector<Rational> exact_cotan_weights(const Surface& surface, bool exact_input);

/// Exact period data of a closed (or open) surface for 2g integer closed cochains.
struct ExactPeriodData {
  std::vector<Rational> weights;                ///< [E] cotangent weights
  std::vector<std::vector<Rational>> harmonic;  ///< [2g][E] h_k = ω_k + δf_k, harmonic
  RationalMatrix H;  ///< [2g x 2g] H_kl = Σ_e w_e h_k(e) h_l(e)
  RationalMatrix W;  ///< [2g x 2g] W_kl = Σ_f (h_k ∧ h_l)(f); = J for a dual symplectic basis
  RationalMatrix S;  ///< [2g x 2g] W⁻¹ H
  long factor_nonzeros = 0, max_entry_bits = 0;
};

/// Harmonic representatives, H, W and S. f_k solves L_pinned f_k = −δᵀ(w ω_k) (pinned vertex 0;
/// proofs/precision.md §5). Throws Error(bad_cycles, ..., face k) when a cochain is not closed
/// (Σ_i sign(3f+i) ω(edge(3f+i)) ≠ 0), Error(usage) on wrong sizes, and whatever
/// exact_cotan_weights throws. The complex must be connected and orientable.
ExactPeriodData exact_periods(const Complex& complex, const std::vector<Rational>& sq_lengths,
                              const std::vector<std::vector<long long>>& cochains);

}  // namespace pm
