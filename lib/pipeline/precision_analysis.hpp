// periodmatrix: the precision-related stages of the pipeline — exact mode (`--precision exact`),
// the cross-precision check (`--verify`) and the certified enclosure of Im Ω (`--certify`,
// solve/certify.hpp). Each returns a typed value of api/analysis.hpp; the a-posteriori error
// estimate lives in period/error_estimate.hpp. Conventions: period/period_matrix.hpp (cycles
// a_1..a_g, b_1..b_g, J = [[0, I], [−I, 0]], Ω = X + iY). Proofs: proofs/error-bounds.md,
// proofs/precision.md.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "api/analysis.hpp"
#include "core/complex.hpp"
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

/// Exact period data and the three methods' Ω evaluated from the exact H.
struct ExactPeriodResult {
  ExactPeriods exact;
  /// energy, gwy (closed form), gwy_reading2, at exact.evaluation_bits; empty for genus 0.
  std::vector<PeriodMatrix<Mpfr>> methods;
};

/// Exact period data of a closed connected orientable complex for the 2g integer cochains
/// Kronecker dual to a symplectic basis: H, W, S as exact rationals, and Ω of every method
/// evaluated in MPFR at b = ceil(3.33 digits) + 64 bits from the exactly rounded H (the MPFR
/// default precision is unchanged afterwards; the matrices hold b bits). Genus 1's τ is also
/// given in closed form (proofs/precision.md §5), with `digits` significant digits.
/// Throws what exact_periods throws (not_rational, bad_cycles, numerical_failure),
/// Error(bad_cycles) when the exact wedge matrix W is not J, Error(usage) for digits ∉ 1..1200.
ExactPeriodResult exact_period_data(const Complex& complex, const std::vector<Rational>& sq_lengths,
                                    const std::vector<std::vector<std::int64_t>>& dual_cochains,
                                    int digits = 40);

// ---- --verify: the same computation at twice the bits -----------------------------------------

/// The bits of the verification run for scalar T: double → 106, long double → 128, float128 →
/// 226, MPFR at b bits → min(2b, 4096).
template <class T>
int verification_bits();

/// Recomputes everything at verification_bits<T>() in MPFR from the same exact input (squared
/// lengths recomputed from `input` at the higher precision, pulled back to the double when
/// `doubled` is non-null; the same cochains and options). agreeing_digits holds "H", "W",
/// "energy_re", "energy_im", "gwy_re", "gwy_im" (in this order) with
/// d = −log10(max|A − A₂| / max|A₂|) (1e9 when A = A₂ exactly); for Re Ω and Im Ω the
/// denominator is max |Ω₂| over real and imaginary parts together. `result` is what
/// compute_period_matrices<T>(complex, squared_lengths<T>(input) [pulled back], dual_cochains,
/// options) returned. The MPFR default precision is unchanged afterwards.
template <class T>
Verification verify_periods(const Surface& input, const DoubledSurface* doubled,
                            const std::vector<std::vector<std::int64_t>>& dual_cochains,
                            const PeriodOptions& options, const PeriodResult<T>& result);

/// Normwise agreeing digits −log10(max|A − B| / max|B|), evaluated in MPFR at the current
/// precision; +infinity (returned as 1e9) when A == B.
double agreeing_digits(const PmMatrix<Mpfr>& A, const PmMatrix<Mpfr>& B);
/// −log10(max|A − B| / reference_scale): digits relative to a given scale (for Re Ω and Im Ω,
/// the scale is max |Ω| over both, since Re Ω may vanish).
double agreeing_digits(const PmMatrix<Mpfr>& A, const PmMatrix<Mpfr>& B, const Mpfr& reference_scale);

// ---- --certify ---------------------------------------------------------------------------------

/// A certified enclosure of the diagonal of Im Ω of the polyhedral surface (solve/certify.hpp,
/// proofs/error-bounds.md §4): exact squared lengths of `input` (exact_squared_lengths, pulled
/// back to `doubled` when non-null), double harmonic potentials from one double solve on the
/// (unflipped) complex, then interval arithmetic at `bits` bits. Endpoints are printed to 25
/// significant digits rounded outward (lower down, upper up).
/// Throws what exact_squared_lengths and certify_im_period throw.
Certificate certify_periods(const Surface& input, const DoubledSurface* doubled,
                            const std::vector<std::vector<std::int64_t>>& dual_cochains,
                            bool exact_input, int bits = 128);

/// x printed with `digits` significant digits, rounded down (round_up = false) or up: "d.ddde±X".
std::string directed_decimal(const Mpfr& x, int digits, bool round_up);

}  // namespace pm
