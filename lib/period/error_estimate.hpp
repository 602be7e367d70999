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

/// Computes the estimate. `result` must come from compute_period_matrices<T>(complex,
/// sq_lengths, dual_cochains, options) with options.keep_harmonic_forms = true (else
/// Error(usage)); with options.intrinsic_delaunay the flips are recomputed (deterministic) to
/// recover the complex the forms live on. Cost: one pass over the edges plus, for the
/// sensitivity, (2g)(2g+1) evaluations of the energy method at max(2·bits, 160) bits
/// (2g ≤ 16; above that 16 evaluations along fixed directions, flagged as a sampled estimate).
/// The MPFR default precision is unchanged afterwards (MpfrPrecisionScope).
template <class T>
ErrorEstimate<T> estimate_period_error(const Complex& complex, const std::vector<T>& sq_lengths,
                                       const std::vector<std::vector<std::int64_t>>& dual_cochains,
                                       const PeriodOptions& options, const PeriodResult<T>& result);

/// x converted exactly to Mpfr at the current precision (which must hold T's bits).
template <class T>
Mpfr exact_mpfr(const T& x);
template <class T>
PmMatrix<Mpfr> exact_mpfr_matrix(const PmMatrix<T>& m);
/// max_ij |m_ij| (0 for an empty matrix).
template <class T>
T max_abs_entry(const PmMatrix<T>& m);

}  // namespace pm
