// periodmatrix: Klein's j-invariant of a genus-1 period τ (Im τ > 0) at working precision.
// Proofs: proofs/siegel.md, section 4.
#pragma once
#include "reduce/symplectic.hpp"

namespace pm {

template <class T>
struct ComplexScalar {
  T re, im;
};

/// j(τ) = 1728 g2³/(g2³ − 27 g3²) = E4(τ)³ / Δ(τ), Δ = q ∏_{n≥1} (1 − qⁿ)^24, q = e^{2πiτ}.
/// τ is first moved to the SL(2, Z) fundamental domain by siegel_reduce (so |q| ≤ e^{−π√3}), then
/// E4 = 1 + 240 Σ n³qⁿ/(1 − qⁿ) and the product are summed until the tail is below u/16 (u the
/// unit roundoff of T). The product form of Δ avoids the cancellation in E4³ − E6² for large
/// Im τ. Throws Error(usage) when Im τ ≤ 0.
template <class T>
ComplexScalar<T> j_invariant(const T& tau_re, const T& tau_im);

/// The same value through E4 and E6: 1728 E4³ / (E4³ − E6²), E6 = 1 − 504 Σ n⁵qⁿ/(1 − qⁿ).
/// An independent computation, used to cross-check j_invariant (it loses ~log10(1/(1728|q|))
/// digits to cancellation).
template <class T>
ComplexScalar<T> j_invariant_eisenstein(const T& tau_re, const T& tau_im);

}  // namespace pm
