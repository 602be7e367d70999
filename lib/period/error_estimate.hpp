// periodmatrix: the residual-based a-posteriori estimate of the error of the energy-method Ω
// (proofs/error-bounds.md §1–§3), in four named phases: the weight errors, the residual norms of
// the harmonic forms, the error of H, and its propagation to Ω by the sensitivity of the
// extraction. Conventions: period/period_matrix.hpp (Ω = X + iY, cycles a_1..a_g, b_1..b_g).
#pragma once
#include <cstdint>
#include <vector>

#include "core/complex.hpp"
#include "period/period_matrix.hpp"
#include "solve/scalar.hpp"

namespace pm {

/// Absolute errors (max over entries); lambda2 is the estimate used for λ₂.
template <class T>
struct ErrorEstimate {
  T residual_term = 0;   ///< max_kl ‖r_k‖₂ ‖r_l‖₂ / λ₂ (r_k enlarged by their rounding bounds)
  T rounding_term = 0;   ///< max_kl rounding of forming h and H and of the weights
  T h_error = 0;         ///< residual_term + rounding_term ≥ max_kl |H_kl − H^exact_kl| (estimate)
  T omega_first_order = 0;  ///< Σ_kl |∂Ω/∂H_kl| ΔH_kl (max over Ω entries, re and im)
  T omega_rounding = 0;     ///< |Ω_T(H) − Ω_hi(H)|: the rounding of the 2g×2g extraction
  T omega_error = 0;        ///< omega_first_order + omega_rounding
  T omega_scale = 0;        ///< max |Ω entry| (re, im)
  int correct_digits = 0;   ///< floor(−log10(omega_error / omega_scale)), clamped to [0, bits·log10 2]
  double lambda2 = 0;
  bool exhaustive_sensitivity = true;  ///< all 2g(2g+1)/2 directions (else 8 fixed directions)
};

/// Computes the estimate from a result of compute_period_matrices<T> run with
/// PeriodOptions::estimate_inputs (else Error(usage)): phases 1–3 were evaluated there, in double
/// (gram_rounding_in_u); here ΔH is formed in T with λ₂ = result.lambda_min and propagated to Ω by
/// (2g)(2g+1) evaluations of the energy method at max(2·bits, 160) bits (2g ≤ 16; above that 16
/// evaluations along fixed directions, flagged as a sampled estimate). No pass over the mesh.
/// The MPFR default precision is unchanged afterwards (MpfrPrecisionScope).
template <class T>
ErrorEstimate<T> estimate_period_error(const PeriodResult<T>& result);

/// Phase 1 of the estimate (proofs/error-bounds.md §2, §2b): the weight errors δw_e / u [E], in double,
/// from the squared lengths, areas and cotangents. Throws Error(usage) on size mismatch.
template <class T>
std::vector<double> weight_errors_in_u(const Complex& complex, const Geometry<T>& geometry);

/// Phases 2–3 (residual norms, the rounding part of ΔH) on the complex the forms live on, evaluated in
/// double in units of T's unit roundoff u (§2, §2b) from the cotan weights, the weight errors of
/// weight_errors_in_u and the harmonic stage's forms, potentials and residual_in_u: O(E·(2g)²), no
/// allocation per number. Throws Error(usage) on size mismatch.
template <class T>
GramRoundingInU gram_rounding_in_u(const Complex& complex, const std::vector<T>& weights,
                                   const std::vector<double>& weight_errors, const HarmonicForms<T>& hf,
                                   const std::vector<std::vector<std::int64_t>>& cochains);

/// x converted exactly to Mpfr at the current precision (which must hold T's bits).
template <class T>
Mpfr exact_mpfr(const T& x);
template <class T>
PmMatrix<Mpfr> exact_mpfr_matrix(const PmMatrix<T>& m);
/// max_ij |m_ij| (0 for an empty matrix).
template <class T>
T max_abs_entry(const PmMatrix<T>& m);

}  // namespace pm
