#include "reduce/modular.hpp"

#include "core/error.hpp"
#include "solve/scalar.hpp"
#include "reduce/siegel.hpp"

namespace pm {

namespace {

template <class T>
using C = ComplexScalar<T>;

template <class T>
C<T> mul(const C<T>& a, const C<T>& b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
template <class T>
C<T> div(const C<T>& a, const C<T>& b) {
  T d = b.re * b.re + b.im * b.im;
  return {(a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d};
}


// τ reduced to the fundamental domain, and q = e^{2πiτ}.
template <class T>
C<T> reduced_nome(const T& tau_re, const T& tau_im) {
  if (!(tau_im > 0)) throw Error(ErrorCode::usage, "j-invariant: Im τ must be positive");
  ComplexMatrix<T> w;
  w.re = RealMatrix<T>::Constant(1, 1, tau_re);
  w.im = RealMatrix<T>::Constant(1, 1, tau_im);
  SiegelResult<T> r = siegel_reduce<T>(w);
  const T two_pi = 2 * pi_s<T>();
  T modulus = exp_s(-two_pi * r.reduced.im(0, 0));
  T angle = two_pi * r.reduced.re(0, 0);
  return {modulus * cos_s(angle), modulus * sin_s(angle)};
}

// Σ_{n≥1} n^k qⁿ/(1 − qⁿ) until the terms' bound 2·coeff·n^k|q|ⁿ is below u/16.
template <class T>
C<T> lambert_sum(const C<T>& q, int k, const T& coeff) {
  const T qabs = sqrt_s(q.re * q.re + q.im * q.im);
  const T target = unit_roundoff<T>() / 16;
  C<T> sum{T(0), T(0)}, qn{T(1), T(0)};
  T qn_abs = 1;
  for (int n = 1; n <= 100000; ++n) {
    qn = mul(qn, q);
    qn_abs *= qabs;
    T nk = 1;
    for (int i = 0; i < k; ++i) nk *= n;
    C<T> term = div(qn, C<T>{T(1) - qn.re, -qn.im});
    sum.re += nk * term.re;
    sum.im += nk * term.im;
    if (2 * coeff * nk * qn_abs < target) return sum;
  }
  throw Error(ErrorCode::numerical_failure, "j-invariant: q-series did not converge");
}

template <class T>
C<T> eisenstein_e4(const C<T>& q) {
  C<T> s = lambert_sum(q, 3, T(240));
  return {T(1) + 240 * s.re, 240 * s.im};
}

}  // namespace

template <class T>
ComplexScalar<T> j_invariant(const T& tau_re, const T& tau_im) {
  C<T> q = reduced_nome(tau_re, tau_im);
  C<T> e4 = eisenstein_e4(q);
  // Δ = q ∏ (1 − qⁿ)^24.
  const T qabs = sqrt_s(q.re * q.re + q.im * q.im);
  C<T> prod{T(1), T(0)}, qn{T(1), T(0)};
  T qn_abs = 1;
  for (int n = 1;; ++n) {
    if (n > 100000) throw Error(ErrorCode::numerical_failure, "j-invariant: product did not converge");
    qn = mul(qn, q);
    qn_abs *= qabs;
    prod = mul(prod, C<T>{T(1) - qn.re, -qn.im});
    if (48 * qn_abs < unit_roundoff<T>() / 16) break;
  }
  C<T> p2 = mul(prod, prod), p4 = mul(p2, p2), p8 = mul(p4, p4), p16 = mul(p8, p8);
  C<T> p24 = mul(p16, p8);
  C<T> delta = mul(q, p24);
  C<T> e4_cubed = mul(mul(e4, e4), e4);
  return div(e4_cubed, delta);
}

template <class T>
ComplexScalar<T> j_invariant_eisenstein(const T& tau_re, const T& tau_im) {
  C<T> q = reduced_nome(tau_re, tau_im);
  C<T> e4 = eisenstein_e4(q);
  C<T> s6 = lambert_sum(q, 5, T(504));
  C<T> e6{T(1) - 504 * s6.re, -504 * s6.im};
  C<T> e4_cubed = mul(mul(e4, e4), e4);
  C<T> e6_sq = mul(e6, e6);
  C<T> num{1728 * e4_cubed.re, 1728 * e4_cubed.im};
  return div(num, C<T>{e4_cubed.re - e6_sq.re, e4_cubed.im - e6_sq.im});
}

#define PM_X(T)                                                        \
  template ComplexScalar<T> j_invariant<T>(const T&, const T&);        \
  template ComplexScalar<T> j_invariant_eisenstein<T>(const T&, const T&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
