#include "period/error_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <type_traits>

#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "forms/harmonic.hpp"
#include "forms/intrinsic_delaunay.hpp"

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

/// Potentials f with h − ω = δf on a spanning tree from vertex 0 (magnitudes only: they bound the
/// rounding of forming h = ω + f_head − f_tail).
template <class T>
std::vector<T> tree_potentials(const Complex& c, const PmMatrix<T>& forms, const PmMatrix<T>& omega, int k) {
  const int V = c.num_vertices, E = c.num_edges();
  std::vector<std::vector<int>> adj(V);
  for (int e = 0; e < E; ++e) {
    if (c.edge_tail(e) == c.edge_head(e)) continue;
    adj[c.edge_tail(e)].push_back(e);
    adj[c.edge_head(e)].push_back(e);
  }
  std::vector<T> f(V, T(0));
  std::vector<char> seen(V, 0);
  std::queue<int> q;
  q.push(0);
  seen[0] = 1;
  while (!q.empty()) {
    int u = q.front();
    q.pop();
    for (int e : adj[u]) {
      int t = c.edge_tail(e), h = c.edge_head(e);
      int v = t == u ? h : t;
      if (seen[v]) continue;
      seen[v] = 1;
      T d = forms(e, k) - omega(e, k);  // f(head) − f(tail)
      f[v] = t == u ? T(f[u] + d) : T(f[u] - d);
      q.push(v);
    }
  }
  return f;
}

/// Phase 1 (proofs/error-bounds.md §2): weight errors δw_e. Per face, for the corner opposite a
/// side of squared length a, |δcot| ≤ 5u (a+b+c)/(4A) + 10u |cot| (1 + (a+b+c)²/(16A²)).
template <class T>
std::vector<T> weight_errors(const Complex& c, const Geometry<T>& geo, const T& u) {
  std::vector<T> dw(c.num_edges(), T(0));
  for (int f = 0; f < c.num_faces(); ++f) {
    T s = 0;
    for (int i = 0; i < 3; ++i) s += geo.sq_length[c.he_edge[3 * f + i]];
    T fourA = 4 * geo.area[f];
    T shape = 1 + (s * s) / (fourA * fourA);
    for (int i = 0; i < 3; ++i) {
      int he = 3 * f + i;
      T dcot = 5 * u * s / fourA + 10 * u * abs_s(T(geo.cot[he])) * shape;
      dw[c.he_edge[he]] += dcot / 2;
    }
  }
  return dw;
}

/// Phase 2: per form k, the rounding ε_e of h_e = ω_e + f_head − f_tail (eps, E×2g) and the
/// vertex residual bound ‖r_k‖₂ (returned).
template <class T>
std::vector<T> residual_norms(const Complex& c, const Geometry<T>& geo, const std::vector<T>& dw,
                              const PmMatrix<T>& h, const PmMatrix<T>& omega, const T& u, PmMatrix<T>& eps) {
  const int V = c.num_vertices, E = c.num_edges(), n = static_cast<int>(h.cols());
  PmMatrix<T> div = weighted_divergence<T>(c, geo.weight, h);
  eps.resize(E, n);
  std::vector<T> rnorm(n, T(0));
  std::vector<int> degree(V, 0);
  for (int e = 0; e < E; ++e)
    if (c.edge_tail(e) != c.edge_head(e)) {
      ++degree[c.edge_tail(e)];
      ++degree[c.edge_head(e)];
    }
  for (int k = 0; k < n; ++k) {
    std::vector<T> f = tree_potentials<T>(c, h, omega, k);
    for (int e = 0; e < E; ++e)
      eps(e, k) = 2 * u * (abs_s(T(omega(e, k))) + abs_s(f[c.edge_tail(e)]) + abs_s(f[c.edge_head(e)]));
    std::vector<T> rho(V, T(0)), scale(V, T(0));
    for (int v = 0; v < V; ++v) rho[v] = abs_s(T(div(v, k)));
    for (int e = 0; e < E; ++e) {
      int a = c.edge_tail(e), b = c.edge_head(e);
      if (a == b) continue;
      T s = abs_s(T(geo.weight[e] * h(e, k)));
      T extra = abs_s(geo.weight[e]) * eps(e, k) + dw[e] * abs_s(T(h(e, k)));
      scale[a] += s;
      scale[b] += s;
      rho[a] += extra;
      rho[b] += extra;
    }
    T sum = 0;
    for (int v = 0; v < V; ++v) {
      T r = rho[v] + T(degree[v] + 2) * u * scale[v] * (1 + T(degree[v] + 2) * u);
      sum += r * r;
    }
    rnorm[k] = sqrt_s(sum);
  }
  return rnorm;
}

/// Phase 3: ΔH_kl = ‖r_k‖‖r_l‖/λ₂ + rounding of forming h and H and of the weights; fills the
/// residual, rounding and h_error terms of `est`.
template <class T>
PmMatrix<T> gram_error(const Complex& c, const Geometry<T>& geo, const std::vector<T>& dw, const PmMatrix<T>& h,
                       const PmMatrix<T>& eps, const std::vector<T>& rnorm, const T& u, ErrorEstimate<T>& est) {
  const int E = c.num_edges(), n = static_cast<int>(h.cols());
  PmMatrix<T> dH(n, n);
  T inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k)
    for (int l = k; l < n; ++l) {
      T rounding = 0;
      for (int e = 0; e < E; ++e) {
        T w = abs_s(geo.weight[e]);
        T hk = abs_s(T(h(e, k))), hl = abs_s(T(h(e, l)));
        rounding += w * (eps(e, k) * hl + hk * eps(e, l) + eps(e, k) * eps(e, l)) +
                    (T(E + 2) * u * w + dw[e]) * hk * hl;
      }
      T residual = est.lambda2 > 0 ? T(rnorm[k] * rnorm[l] / T(est.lambda2)) : inf;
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
ErrorEstimate<T> estimate_period_error(const Complex& input_complex, const std::vector<T>& input_sq,
                                       const std::vector<std::vector<std::int64_t>>& input_cochains,
                                       const PeriodOptions& options, const PeriodResult<T>& result) {
  ErrorEstimate<T> est;
  const int n = static_cast<int>(result.H.rows());
  if (n == 0) return est;
  if (result.harmonic_forms.rows() == 0)
    throw Error(ErrorCode::usage, "the error estimate needs the harmonic forms (PeriodOptions::keep_harmonic_forms)");
  // The complex the forms live on: the flipped one with intrinsic Delaunay.
  IntrinsicDelaunayResult<T> flipped;
  const Complex* cx = &input_complex;
  const std::vector<T>* sq = &input_sq;
  const std::vector<std::vector<std::int64_t>>* cochains = &input_cochains;
  if (options.intrinsic_delaunay) {
    flipped = intrinsic_delaunay<T>(input_complex, input_sq, input_cochains);
    cx = &flipped.complex;
    sq = &flipped.sq_lengths;
    cochains = &flipped.cochains;
  }
  const Complex& c = *cx;
  const PmMatrix<T>& h = result.harmonic_forms;
  if (h.rows() != c.num_edges() || h.cols() != n) throw Error(ErrorCode::usage, "harmonic forms of the wrong shape");
  Geometry<T> geo = compute_geometry<T>(c, *sq);
  const T u = unit_roundoff<T>();
  std::vector<T> dw = weight_errors<T>(c, geo, u);
  PmMatrix<T> eps;
  std::vector<T> rnorm = residual_norms<T>(c, geo, dw, h, cochains_to_matrix<T>(*cochains, c.num_edges()), u, eps);
  est.lambda2 = result.lambda_min;
  PmMatrix<T> dH = gram_error<T>(c, geo, dw, h, eps, rnorm, u, est);
  propagate_to_omega<T>(result, dH, est);
  est.omega_error = est.omega_first_order + est.omega_rounding;
  est.correct_digits = correct_digits_of<T>(est);
  return est;
}

#define PM_X(T)                                                                                   \
  template ErrorEstimate<T> estimate_period_error<T>(                                             \
      const Complex&, const std::vector<T>&, const std::vector<std::vector<std::int64_t>>&,       \
      const PeriodOptions&, const PeriodResult<T>&);                                              \
  template Mpfr exact_mpfr<T>(const T&);                                                          \
  template PmMatrix<Mpfr> exact_mpfr_matrix<T>(const PmMatrix<T>&);                               \
  template T max_abs_entry<T>(const PmMatrix<T>&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
