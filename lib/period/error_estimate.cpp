#include "period/error_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "forms/harmonic.hpp"

namespace pm {

template <class T>
Mpfr exact_mpfr(const T& x) {
  if constexpr (std::is_same_v<T, Mpfr>) {
    Mpfr y;  // current precision
    mpfr_set(y.backend().data(), x.backend().data(), MPFR_RNDN);
    return y;
  } else if constexpr (std::is_same_v<T, Float128>) {
    // 113 bits = three doubles exactly (each remainder is exact in float128).
    Float128 r = x;
    Mpfr y = 0;
    for (int i = 0; i < 3; ++i) {
      double d = r.convert_to<double>();
      y += Mpfr(d);
      r -= Float128(d);
    }
    return y;
  } else {
    return Mpfr(x);
  }
}

template <class T>
PmMatrix<Mpfr> exact_mpfr_matrix(const PmMatrix<T>& m) {
  PmMatrix<Mpfr> out(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = exact_mpfr<T>(m(i, j));
  return out;
}

template <class T>
T max_abs_entry(const PmMatrix<T>& m) {
  T s = 0;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (abs_s(T(m(i, j))) > s) s = abs_s(T(m(i, j)));
  return s;
}

namespace {

/// Relative safety factor of the double evaluation (proofs/error-bounds.md §2b): every bound below is
/// built from nonnegative doubles by +, ×, ÷, √ with at most 2^31 roundings on any path, so the exact
/// value is at most (1 + 2^-53)^(2^31) < 1 + 2^-21 times the computed one; 1 + 2^-19 also absorbs the
/// rounding of the multiplication by the factor itself.
constexpr double kDoubleSafety = 1 + 0x1p-19;

/// |x| in double (to nearest; one rounding, covered by kDoubleSafety).
template <class T>
double abs_double(const T& x) {
  return std::fabs(to_double(x));
}

}  // namespace

template <class T>
std::vector<double> weight_errors_in_u(const Complex& c, const Geometry<T>& geo) {
  // Phase 1 (§2): per face, for the corner opposite a side of squared length a,
  // |δcot|/u ≤ 5 (a+b+c)/(4A) + 10 |cot| (1 + (a+b+c)²/(16A²)); δw_e = ½ Σ |δcot|.
  const int E = c.num_edges(), F = c.num_faces();
  if (static_cast<int>(geo.sq_length.size()) != E || static_cast<int>(geo.area.size()) != F ||
      static_cast<int>(geo.cot.size()) != 3 * F)
    throw Error(ErrorCode::usage, "weight_errors_in_u: geometry and complex disagree");
  std::vector<double> dw(E, 0.0);
  for (int f = 0; f < F; ++f) {
    double s = 0;
    for (int i = 0; i < 3; ++i) s += abs_double(geo.sq_length[c.he_edge[3 * f + i]]);
    const double fourA = 4 * abs_double(geo.area[f]);
    const double shape = 1 + (s * s) / (fourA * fourA);
    for (int i = 0; i < 3; ++i) {
      const int he = 3 * f + i;
      dw[c.he_edge[he]] += (5 * s / fourA + 10 * abs_double(geo.cot[he]) * shape) / 2;
    }
  }
  return dw;
}

template <class T>
GramRoundingInU gram_rounding_in_u(const Complex& c, const std::vector<T>& weights, const std::vector<double>& dw,
                                   const HarmonicForms<T>& hf, const std::vector<std::vector<std::int64_t>>& cochains) {
  const int V = c.num_vertices, E = c.num_edges(), n = static_cast<int>(hf.forms.cols());
  if (hf.forms.rows() != E || hf.potentials.rows() != V || hf.residual_in_u.rows() != V ||
      static_cast<int>(cochains.size()) != n || static_cast<int>(weights.size()) != E ||
      static_cast<int>(dw.size()) != E)
    throw Error(ErrorCode::usage, "gram_rounding_in_u: sizes of the complex, weights and forms disagree");
  // u in double; it underflows to 0 only above ~1070 bits, where it multiplies second-order terms only.
  const double u = to_double(unit_roundoff<T>());
  std::vector<double> w(E);
  for (int e = 0; e < E; ++e) w[e] = abs_double(weights[e]);
  std::vector<int> degree(V, 0);
  for (int e = 0; e < E; ++e)
    if (c.edge_tail(e) != c.edge_head(e)) {
      ++degree[c.edge_tail(e)];
      ++degree[c.edge_head(e)];
    }
  // Phase 2: ε_e/u = 2(|ω_e| + |f_tail| + |f_head|) bounds the rounding of forming h = ω + f_head − f_tail
  // (f: the computed potentials), and the vertex residual bound ‖r_k‖₂/u.
  Eigen::MatrixXd h(E, n), eps(E, n);
  GramRoundingInU out;
  out.residual_norm.assign(n, 0.0);
  std::vector<double> f(V), rho(V), scale(V);
  for (int k = 0; k < n; ++k) {
    for (int v = 0; v < V; ++v) f[v] = abs_double(hf.potentials(v, k));
    for (int e = 0; e < E; ++e) {
      h(e, k) = abs_double(hf.forms(e, k));
      eps(e, k) = 2 * (std::fabs(static_cast<double>(cochains[k][e])) + f[c.edge_tail(e)] + f[c.edge_head(e)]);
    }
    for (int v = 0; v < V; ++v) {
      rho[v] = hf.residual_in_u(v, k);
      scale[v] = 0;
    }
    for (int e = 0; e < E; ++e) {
      const int a = c.edge_tail(e), b = c.edge_head(e);
      if (a == b) continue;
      const double t = w[e] * h(e, k), extra = w[e] * eps(e, k) + dw[e] * h(e, k);
      scale[a] += t;
      scale[b] += t;
      rho[a] += extra;
      rho[b] += extra;
    }
    double sum = 0;
    for (int v = 0; v < V; ++v) {
      const double d = degree[v] + 2;
      const double r = rho[v] + d * scale[v] * (1 + d * u);
      sum += r * r;
    }
    out.residual_norm[k] = kDoubleSafety * std::sqrt(sum);
  }
  // Phase 3 (rounding part of ΔH): Σ_e |w|(ε_k|h_l| + |h_k|ε_l + ε_kε_l) + ((E+2)u|w| + δw)|h_k||h_l|, / u.
  out.rounding = Eigen::MatrixXd::Zero(n, n);
  const double sum_bound = static_cast<double>(E) + 2;
  for (int k = 0; k < n; ++k)
    for (int l = k; l < n; ++l) {
      double r = 0;
      for (int e = 0; e < E; ++e)
        r += w[e] * (eps(e, k) * h(e, l) + h(e, k) * eps(e, l) + u * eps(e, k) * eps(e, l)) +
             (sum_bound * w[e] + dw[e]) * h(e, k) * h(e, l);
      out.rounding(k, l) = out.rounding(l, k) = kDoubleSafety * r;
    }
  return out;
}

namespace {

/// Phase 3: ΔH_kl = ‖r_k‖‖r_l‖/λ₂ + rounding of forming h and H and of the weights, back in T (×u², ×u);
/// fills the residual, rounding and h_error terms of `est`.
template <class T>
PmMatrix<T> gram_error(const GramRoundingInU& g, ErrorEstimate<T>& est) {
  const int n = static_cast<int>(g.rounding.rows());
  const T u = unit_roundoff<T>();
  PmMatrix<T> dH(n, n);
  const T inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k)
    for (int l = k; l < n; ++l) {
      T residual = est.lambda2 > 0
                       ? T(T(kDoubleSafety * g.residual_norm[k] * g.residual_norm[l] / est.lambda2) * u * u)
                       : inf;
      T rounding = T(g.rounding(k, l)) * u;
      dH(k, l) = dH(l, k) = residual + rounding;
      if (residual > est.residual_term) est.residual_term = residual;
      if (rounding > est.rounding_term) est.rounding_term = rounding;
      if (dH(k, l) > est.h_error) est.h_error = dH(k, l);
    }
  return dH;
}

/// Phase 4: the sensitivity of the energy method's Ω to H, by central differences at high
/// precision; fills omega_scale, omega_rounding, omega_first_order and exhaustive_sensitivity.
template <class T>
void propagate_to_omega(const PeriodResult<T>& result, const PmMatrix<T>& dH, ErrorEstimate<T>& est) {
  const int n = static_cast<int>(result.H.rows());
  const int bits = ScalarTraits<T>::bits();
  const T inf = std::numeric_limits<double>::infinity();
  const MethodResult<T>& energy = result.method("energy");
  est.omega_scale = std::max(max_abs_entry<T>(energy.omega.re), max_abs_entry<T>(energy.omega.im));
  MpfrPrecisionScope scope(std::min(std::max(2 * bits, 160), 4096));
  PmMatrix<Mpfr> Hhi = exact_mpfr_matrix<T>(result.H);
  PeriodMatrix<Mpfr> base = period_energy<Mpfr>(Hhi);
  PmMatrix<Mpfr> reT = exact_mpfr_matrix<T>(energy.omega.re), imT = exact_mpfr_matrix<T>(energy.omega.im);
  Mpfr extraction = std::max(max_abs_entry<Mpfr>(PmMatrix<Mpfr>(reT - base.re)),
                             max_abs_entry<Mpfr>(PmMatrix<Mpfr>(imT - base.im)));
  est.omega_rounding = T(to_double(extraction));
  if (!(est.h_error < inf)) {
    est.omega_first_order = inf;
    return;
  }
  Mpfr step = max_abs_entry<Mpfr>(Hhi);
  for (int i = 0; i < mpfr_precision_bits() / 3; ++i) step /= 2;
  const int g = n / 2;
  PmMatrix<Mpfr> bound_re = PmMatrix<Mpfr>::Zero(g, g), bound_im = PmMatrix<Mpfr>::Zero(g, g);
  auto directional = [&](const PmMatrix<Mpfr>& D, const Mpfr& weight) {
    PeriodMatrix<Mpfr> plus = period_energy<Mpfr>(PmMatrix<Mpfr>(Hhi + step * D));
    PeriodMatrix<Mpfr> minus = period_energy<Mpfr>(PmMatrix<Mpfr>(Hhi - step * D));
    for (int i = 0; i < g; ++i)
      for (int j = 0; j < g; ++j) {
        bound_re(i, j) += abs_s(Mpfr((plus.re(i, j) - minus.re(i, j)) / (2 * step))) * weight;
        bound_im(i, j) += abs_s(Mpfr((plus.im(i, j) - minus.im(i, j)) / (2 * step))) * weight;
      }
  };
  est.exhaustive_sensitivity = n <= 16;
  if (est.exhaustive_sensitivity) {
    // |dΩ| ≤ Σ_{k≤l} |∂Ω/∂H_kl| ΔH_kl for a symmetric perturbation with |dH_kl| ≤ ΔH_kl.
    for (int k = 0; k < n; ++k)
      for (int l = k; l < n; ++l) {
        PmMatrix<Mpfr> D = PmMatrix<Mpfr>::Zero(n, n);
        D(k, l) = 1;
        D(l, k) = 1;
        directional(D, exact_mpfr<T>(dH(k, l)));
      }
  } else {
    // Sampled: 8 fixed ±1 sign patterns scaled by ΔH, the largest response times 4.
    unsigned state = 12345u;
    PmMatrix<Mpfr> worst_re = bound_re, worst_im = bound_im;
    for (int s = 0; s < 8; ++s) {
      PmMatrix<Mpfr> D(n, n);
      for (int k = 0; k < n; ++k)
        for (int l = k; l < n; ++l) {
          state = state * 1103515245u + 12345u;
          Mpfr sign = (state >> 16) & 1 ? 1 : -1;
          D(k, l) = D(l, k) = sign * exact_mpfr<T>(dH(k, l));
        }
      bound_re.setZero();
      bound_im.setZero();
      directional(D, Mpfr(4));
      for (int i = 0; i < g; ++i)
        for (int j = 0; j < g; ++j) {
          if (bound_re(i, j) > worst_re(i, j)) worst_re(i, j) = bound_re(i, j);
          if (bound_im(i, j) > worst_im(i, j)) worst_im(i, j) = bound_im(i, j);
        }
    }
    bound_re = worst_re;
    bound_im = worst_im;
  }
  Mpfr first = std::max(max_abs_entry<Mpfr>(bound_re), max_abs_entry<Mpfr>(bound_im));
  est.omega_first_order = T(to_double(first));
  if constexpr (std::is_same_v<T, Mpfr>) {
    // keep the full exponent range (to_double would underflow below 1e-308); the values are
    // carried back at the caller's precision.
    est.omega_first_order = first;
    est.omega_rounding = extraction;
  }
}

/// floor(−log10(omega_error / omega_scale)) clamped to [0, bits·log10 2].
template <class T>
int correct_digits_of(const ErrorEstimate<T>& est) {
  const T inf = std::numeric_limits<double>::infinity();
  const int max_digits = static_cast<int>(std::floor(ScalarTraits<T>::bits() * 0.30102999566398120));
  if (!(est.omega_error < inf) || est.omega_scale == 0) return 0;
  if (est.omega_error == 0) return max_digits;
  double d;
  if constexpr (std::is_same_v<T, Mpfr>)
    d = -boost::multiprecision::log10(Mpfr(est.omega_error / est.omega_scale)).convert_to<double>();
  else
    d = -std::log10(to_double(est.omega_error) / to_double(est.omega_scale));
  return std::clamp(static_cast<int>(std::floor(d)), 0, max_digits);
}

}  // namespace

template <class T>
ErrorEstimate<T> estimate_period_error(const PeriodResult<T>& result) {
  ErrorEstimate<T> est;
  const int n = static_cast<int>(result.H.rows());
  if (n == 0) return est;
  if (!result.gram_rounding)
    throw Error(ErrorCode::usage, "the error estimate needs PeriodOptions::estimate_inputs");
  if (result.gram_rounding->rounding.rows() != n)
    throw Error(ErrorCode::usage, "the error estimate's inputs have the wrong shape");
  est.lambda2 = result.lambda_min;
  PmMatrix<T> dH = gram_error<T>(*result.gram_rounding, est);
  propagate_to_omega<T>(result, dH, est);
  est.omega_error = est.omega_first_order + est.omega_rounding;
  est.correct_digits = correct_digits_of<T>(est);
  return est;
}

#define PM_X(T)                                                                                   \
  template ErrorEstimate<T> estimate_period_error<T>(const PeriodResult<T>&);                    \
  template std::vector<double> weight_errors_in_u<T>(const Complex&, const Geometry<T>&);            \
  template GramRoundingInU gram_rounding_in_u<T>(const Complex&, const std::vector<T>&,               \
                                                 const std::vector<double>&, const HarmonicForms<T>&, \
                                                 const std::vector<std::vector<std::int64_t>>&);      \
  template Mpfr exact_mpfr<T>(const T&);                                                          \
  template PmMatrix<Mpfr> exact_mpfr_matrix<T>(const PmMatrix<T>&);                               \
  template T max_abs_entry<T>(const PmMatrix<T>&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
