// periodmatrix: the precision-related parts of the period JSON — exact mode (`--precision exact`),
// the cross-precision check (`--verify`), the residual-based a-posteriori error estimate
// ("error_estimate") and the certified enclosure of Im Ω (`--certify`, solve/certify.hpp).
// Each function returns JSON members that the pipeline (pipeline/analysis.cpp) adds to a
// component's object. Matrices are arrays of rows of decimal strings, Ω as {"re", "im"}, the same
// format as "period_matrix". Conventions: period/period_matrix.hpp (cycles a_1..a_g, b_1..b_g,
// J = [[0, I], [−I, 0]], Ω = X + iY). Proofs: proofs/error-bounds.md, proofs/precision.md.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/complex.hpp"
#include "core/json.hpp"
#include "doubling/doubling.hpp"
#include "period/period_matrix.hpp"
#include "solve/scalar.hpp"

namespace pm {

// ---- exact mode ------------------------------------------------------------------------------

/// Exact squared edge lengths [E] of `surface` (solve/exact.hpp exact_squared_lengths), after
/// checking that every face has a rational 4A: throws Error(not_rational, ..., "face k") naming
/// the first such face in the input file's numbering, Error(degenerate_face) likewise, and
/// Error(bad_token) / Error(invalid_length) from the length text. For a doubled surface, pull the
/// result back with pull_back_edge_values(doubled, lengths).
std::vector<Rational> exact_lengths_for(const Surface& surface, bool exact_input);

/// Exact period data of a closed connected orientable complex for the 2g integer cochains
/// Kronecker dual to a symplectic basis, as JSON members:
///   "exact": {"H": [["p/q",..],..], "W": .., "S": .., "W_equals_J": true,
///             "tau": {"text": "re = 1/2, im = 1", "re": "...", "im": "..."} (genus 1 only),
///             "factor_nonzeros": n, "max_entry_bits": n, "evaluation_bits": b},
///   "period_matrix": {"re", "im"}  (energy method, from the exact H at b bits),
///   "methods": {"energy": {"period_matrix"}, "gwy": {"period_matrix"},
///               "gwy_reading2": {"period_matrix"}}.
/// Decimals have `digits` significant digits; they are evaluated in MPFR at
/// b = ceil(3.33 digits) + 64 bits from the exactly rounded H (the MPFR default precision is
/// restored afterwards). Genus 1's τ is also given in closed form (proofs/precision.md §5).
/// Throws what exact_periods throws (not_rational, bad_cycles, numerical_failure), and
/// Error(bad_cycles) when the exact wedge matrix W is not J.
JsonValue exact_period_fields(const Complex& complex, const std::vector<Rational>& sq_lengths,
                              const std::vector<std::vector<std::int64_t>>& dual_cochains,
                              int digits = 40);

// ---- --verify: the same computation at twice the bits -----------------------------------------

/// The bits of the verification run for scalar T: double → 106, long double → 128, float128 →
/// 226, MPFR at b bits → min(2b, 4096).
template <class T>
int verification_bits();

/// Recomputes everything at verification_bits<T>() in MPFR from the same exact input (squared
/// lengths recomputed from `input` at the higher precision, pulled back to the double when
/// `doubled` is non-null; the same cochains and options) and returns
///   {"bits": b2, "agreeing_digits": {"H": d, "W": d, "energy_re": d, "energy_im": d,
///    "gwy_re": d, "gwy_im": d}, "min_agreeing_digits": d, "seconds": s}
/// with d = −log10(max|A − A₂| / max|A₂|) (normwise, one decimal; "all" when A = A₂ exactly);
/// for Re Ω and Im Ω the denominator is max |Ω₂| over real and imaginary parts together.
/// `result` is what compute_period_matrices<T>(complex, squared_lengths<T>(input) [pulled back],
/// dual_cochains, options) returned. The MPFR default precision is restored afterwards.
template <class T>
JsonValue verify_fields(const Surface& input, const DoubledSurface* doubled,
                        const std::vector<std::vector<std::int64_t>>& dual_cochains,
                        const PeriodOptions& options, const PeriodResult<T>& result);

/// Normwise agreeing digits −log10(max|A − B| / max|B|), evaluated in MPFR at the current
/// precision; +infinity (returned as 1e9) when A == B.
double agreeing_digits(const PmMatrix<Mpfr>& A, const PmMatrix<Mpfr>& B);
/// −log10(max|A − B| / reference_scale): digits relative to a given scale (for Re Ω and Im Ω,
/// the scale is max |Ω| over both, since Re Ω may vanish).
double agreeing_digits(const PmMatrix<Mpfr>& A, const PmMatrix<Mpfr>& B, const Mpfr& reference_scale);

// ---- a-posteriori error estimate --------------------------------------------------------------

/// The residual-based estimate of proofs/error-bounds.md §1–§3, for the energy-method Ω.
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
template <class T>
ErrorEstimate<T> estimate_period_error(const Complex& complex, const std::vector<T>& sq_lengths,
                                       const std::vector<std::vector<std::int64_t>>& dual_cochains,
                                       const PeriodOptions& options, const PeriodResult<T>& result);

/// {"h_error": "...", "omega_error": "...", "correct_digits": n, "lambda2_estimate": "...",
///  "residual_term": "...", "rounding_term": "...", "extraction_rounding": "...",
///  "how": "..."} from estimate_period_error.
template <class T>
JsonValue error_estimate_fields(const Complex& complex, const std::vector<T>& sq_lengths,
                                const std::vector<std::vector<std::int64_t>>& dual_cochains,
                                const PeriodOptions& options, const PeriodResult<T>& result);

// ---- --certify ---------------------------------------------------------------------------------

/// A certified enclosure of the diagonal of Im Ω of the polyhedral surface (solve/certify.hpp,
/// proofs/error-bounds.md §4): exact squared lengths of `input` (exact_squared_lengths, pulled
/// back to `doubled` when non-null), double harmonic potentials from one double solve on the
/// (unflipped) complex, then interval arithmetic at `bits` bits. Returns
///   {"im_diagonal": [{"lower": "...", "upper": "..."}, ...], "bits": b, "statement": "...",
///    "seconds": "..."}
/// with endpoints printed to 25 significant digits rounded outward (lower down, upper up).
/// Throws what exact_squared_lengths and certify_im_period throw.
JsonValue certify_fields(const Surface& input, const DoubledSurface* doubled,
                         const std::vector<std::vector<std::int64_t>>& dual_cochains,
                         bool exact_input, int bits = 128);

/// x printed with `digits` significant digits, rounded down (round_up = false) or up: "d.ddde±X".
std::string directed_decimal(const Mpfr& x, int digits, bool round_up);

}  // namespace pm
