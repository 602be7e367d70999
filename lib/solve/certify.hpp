// periodmatrix: a certified enclosure of Im Ω of the polyhedral surface (`--certify`).
//
// Any integer-period closed cochains h̃_k = ω_k + δf_k (f arbitrary, here the double potentials of
// a floating harmonic solve) have energy Gram matrix H̃ ⪰ Q(Ω_poly) (Dirichlet principle,
// proofs/bounds.md), so
//     (H̃_bb)⁻¹ ⪯ Y_poly ⪯ H̃_aa − H̃_ab H̃_bb⁻¹ H̃_ba          (Loewner order),
// and in particular the diagonal entries Y_jj lie between the diagonal entries of the two sides.
// Every step is done in Arb's ball arithmetic (Debian libflint-arb-dev): exact rational squared
// lengths → exact 16A² and b + c − a → balls around 1/(4A) and the cotan weights → around h̃ (f_k
// are doubles, ω_k integers: exact balls) → around H̃ → H̃_bb⁻¹ by arb_mat_spd_inv (which also proves
// H̃_bb positive definite) and the Schur complement by ball matrix products. Every operation's
// output ball contains the exact result, so the result is a mathematical statement about the exact
// input (proofs/error-bounds.md §4); rounding only widens the balls. Indices: blocks a = 0..g−1,
// b = g..2g−1 of the dual cochains (W = J).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/complex.hpp"
#include "solve/scalar.hpp"

namespace pm {

/// A closed interval [lower, upper] of reals, endpoints as MPFR numbers (rounded outward from Arb's ball).
struct CertifiedInterval {
  Mpfr lower, upper;
};

struct CertifiedEnclosure {
  int genus = 0;
  int bits = 0;                                ///< precision of the interval endpoints (Arb uses 32 more)
  std::vector<CertifiedInterval> im_diagonal;  ///< [g] Y_jj ∈ [lower, upper]
  /// [2g][2g] enclosure of the Gram matrix H̃ of the closed cochains actually used.
  std::vector<std::vector<CertifiedInterval>> gram;
};

/// The certified enclosure for a closed connected orientable complex. sq_lengths [E] are the
/// exact squared lengths (exact_squared_lengths, solve/exact.hpp); dual_cochains [2g][E] integer
/// closed cochains with wedge matrix J; potentials [2g][V] any doubles (the better they
/// approximate the harmonic potentials, the tighter the result). Throws Error(degenerate_face,
/// face k) when 16A² ≤ 0, Error(usage) on size mismatch, Error(numerical_failure) when the ball
/// Cholesky factorization cannot prove H̃_bb positive definite (precision too low: raise bits).
CertifiedEnclosure certify_im_period(const Complex& complex, const std::vector<Rational>& sq_lengths,
                                     const std::vector<std::vector<std::int64_t>>& dual_cochains,
                                     const std::vector<std::vector<double>>& potentials, int bits = 128);

}  // namespace pm
