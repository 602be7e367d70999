#include "pipeline/precision_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <type_traits>

#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "forms/harmonic.hpp"
#include "forms/intrinsic_delaunay.hpp"
#include "solve/certify.hpp"
#include "solve/exact.hpp"

namespace pm {

namespace {

JsonValue str(const std::string& s) { return JsonValue::make_string(s); }

/// Restores the MPFR default precision on scope exit.
class MpfrPrecisionScope {
 public:
  explicit MpfrPrecisionScope(int bits) : saved_(mpfr_precision_bits()) { set_mpfr_precision_bits(bits); }
  ~MpfrPrecisionScope() { set_mpfr_precision_bits(saved_); }
  MpfrPrecisionScope(const MpfrPrecisionScope&) = delete;
  MpfrPrecisionScope& operator=(const MpfrPrecisionScope&) = delete;

 private:
  int saved_;
};

/// x converted exactly to Mpfr at the current precision (which must hold T's bits).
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

JsonValue rational_matrix_json(const RationalMatrix& m) {
  JsonValue rows = JsonValue::make_array();
  for (int i = 0; i < m.rows; ++i) {
    JsonValue row = JsonValue::make_array();
    for (int j = 0; j < m.cols; ++j) row.push_back(str(m(i, j).str()));
    rows.push_back(std::move(row));
  }
  return rows;
}

template <class T>
JsonValue decimal_matrix_json(const PmMatrix<T>& m, int digits) {
  JsonValue rows = JsonValue::make_array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    JsonValue row = JsonValue::make_array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(str(to_decimal(m(i, j), digits)));
    rows.push_back(std::move(row));
  }
  return rows;
}

template <class T>
JsonValue omega_json(const PeriodMatrix<T>& o, int digits) {
  JsonValue j = JsonValue::make_object();
  j.set("re", decimal_matrix_json<T>(o.re, digits));
  j.set("im", decimal_matrix_json<T>(o.im, digits));
  return j;
}

JsonValue method_json(const PeriodMatrix<Mpfr>& o, int digits) {
  JsonValue j = JsonValue::make_object();
  j.set("period_matrix", omega_json<Mpfr>(o, digits));
  return j;
}

std::string digits_text(double d) {
  if (d >= 1e8) return "all";
  return to_decimal(std::floor(d * 10) / 10, 3);
}

}  // namespace

// ---- exact mode ------------------------------------------------------------------------------

std::vector<Rational> exact_lengths_for(const Surface& surface, bool exact_input) {
  // The weights are cheap next to the exact solve; computing them here first names a
  // not_rational / degenerate face in the input file's numbering (exact.hpp).
  (void)exact_cotan_weights(surface, exact_input);
  return exact_squared_lengths(surface, exact_input);
}

JsonValue exact_period_fields(const Complex& complex, const std::vector<Rational>& sq_lengths,
                              const std::vector<std::vector<std::int64_t>>& dual_cochains,
                              int digits) {
  if (digits < 1 || digits > 1200) throw Error(ErrorCode::usage, "digits must be 1..1200", std::to_string(digits));
  std::vector<std::vector<long long>> cochains(dual_cochains.size());
  for (size_t k = 0; k < dual_cochains.size(); ++k)
    cochains[k].assign(dual_cochains[k].begin(), dual_cochains[k].end());
  ExactPeriodData p = exact_periods(complex, sq_lengths, cochains);
  const int n = p.H.rows, g = n / 2;
  RationalMatrix J(n, n);
  for (int i = 0; i < g; ++i) {
    J(i, g + i) = 1;
    J(g + i, i) = -1;
  }
  const bool w_is_j = p.W == J;
  if (!w_is_j)
    throw Error(ErrorCode::bad_cycles,
                "the exact wedge matrix W of the harmonic forms is not J: the cochains are not dual "
                "to a symplectic basis");
  JsonValue exact = JsonValue::make_object();
  exact.set("H", rational_matrix_json(p.H));
  exact.set("W", rational_matrix_json(p.W));
  exact.set("S", rational_matrix_json(p.S));
  exact.set("W_equals_J", JsonValue::make_bool(w_is_j));
  const int bits = (digits * 333 + 99) / 100 + 64;
  MpfrPrecisionScope scope(std::min(bits, 4096));
  exact.set("evaluation_bits", JsonValue::make_number(mpfr_precision_bits()));
  if (g == 1) {
    ExactGenusOneTau tau = exact_genus_one_tau(p.H);
    JsonValue t = JsonValue::make_object();
    t.set("text", str(tau.text()));
    t.set("re", str(tau.re_decimal(digits)));
    t.set("im", str(tau.im_decimal(digits)));
    exact.set("tau", std::move(t));
  }
  exact.set("factor_nonzeros", JsonValue::make_number(static_cast<long long>(p.factor_nonzeros)));
  exact.set("max_entry_bits", JsonValue::make_number(static_cast<long long>(p.max_entry_bits)));
  JsonValue out = JsonValue::make_object();
  out.set("exact", std::move(exact));
  if (g == 0) return out;
  PmMatrix<Mpfr> H = to_mpfr(p.H);
  PeriodMatrix<Mpfr> energy = period_energy<Mpfr>(H);
  out.set("period_matrix", omega_json<Mpfr>(energy, digits));
  JsonValue methods = JsonValue::make_object();
  methods.set("energy", method_json(energy, digits));
  methods.set("gwy", method_json(period_gwy_closed_form<Mpfr>(H), digits));
  methods.set("gwy_reading2", method_json(period_gwy<Mpfr>(H, to_mpfr(J), GwyReading::renormalised), digits));
  out.set("methods", std::move(methods));
  return out;
}

// ---- --verify ---------------------------------------------------------------------------------

template <class T>
int verification_bits() {
  if constexpr (std::is_same_v<T, double>) return 106;
  else if constexpr (std::is_same_v<T, long double>) return 128;
  else if constexpr (std::is_same_v<T, Float128>) return 226;
  else return std::min(2 * mpfr_precision_bits(), 4096);
}

double agreeing_digits(const PmMatrix<Mpfr>& A, const PmMatrix<Mpfr>& B, const Mpfr& reference_scale) {
  Mpfr diff = 0;
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols(); ++j) {
      Mpfr d = abs_s(Mpfr(A(i, j) - B(i, j)));
      if (d > diff) diff = d;
    }
  if (diff == 0) return 1e9;
  return -boost::multiprecision::log10(Mpfr(diff / reference_scale)).convert_to<double>();
}

double agreeing_digits(const PmMatrix<Mpfr>& A, const PmMatrix<Mpfr>& B) {
  if (A.rows() != B.rows() || A.cols() != B.cols())
    throw Error(ErrorCode::internal, "agreeing_digits: shapes differ");
  Mpfr diff = 0, scale = 0;
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols(); ++j) {
      Mpfr d = abs_s(Mpfr(A(i, j) - B(i, j)));
      if (d > diff) diff = d;
      Mpfr b = abs_s(B(i, j));
      if (b > scale) scale = b;
    }
  if (diff == 0) return 1e9;
  if (scale == 0) return -boost::multiprecision::log10(diff).convert_to<double>();
  return -boost::multiprecision::log10(Mpfr(diff / scale)).convert_to<double>();
}

template <class T>
JsonValue verify_fields(const Surface& input, const DoubledSurface* doubled,
                        const std::vector<std::vector<std::int64_t>>& dual_cochains,
                        const PeriodOptions& options, const PeriodResult<T>& result) {
  const int bits2 = verification_bits<T>();
  auto t0 = std::chrono::steady_clock::now();
  MpfrPrecisionScope scope(bits2);
  std::vector<Mpfr> sq = squared_lengths<Mpfr>(input);
  if (doubled) sq = pull_back_edge_values(*doubled, sq);
  const Complex& complex = doubled ? doubled->surface.complex : input.complex;
  PeriodOptions po = options;
  po.keep_harmonic_forms = false;
  po.harmonic.estimate_condition = false;
  if (po.harmonic.solver.kind == SolverKind::cholmod) po.harmonic.solver.kind = SolverKind::automatic;
  po.harmonic.solver.tolerance = 0;  // the rounding level of the verification precision
  PeriodResult<Mpfr> hi = compute_period_matrices<Mpfr>(complex, sq, dual_cochains, po);
  JsonValue digits = JsonValue::make_object();
  double min_digits = 1e9;
  auto put = [&](const char* name, const PmMatrix<T>& a, const PmMatrix<Mpfr>& b, const Mpfr* scale = nullptr) {
    double d = scale && *scale > 0 ? agreeing_digits(exact_mpfr_matrix<T>(a), b, *scale)
                                   : agreeing_digits(exact_mpfr_matrix<T>(a), b);
    min_digits = std::min(min_digits, d);
    digits.set(name, str(digits_text(d)));
  };
  if (result.genus > 0) {
    put("H", result.H, hi.H);
    put("W", result.W, hi.W);
    // Re Ω and Im Ω relative to max |Ω₂| (Re Ω may vanish exactly, e.g. by symmetry).
    for (const char* m : {"energy", "gwy"}) {
      const PeriodMatrix<Mpfr>& o = hi.method(m).omega;
      Mpfr scale = std::max(max_abs_entry<Mpfr>(o.re), max_abs_entry<Mpfr>(o.im));
      put(std::string(m) == "energy" ? "energy_re" : "gwy_re", result.method(m).omega.re, o.re, &scale);
      put(std::string(m) == "energy" ? "energy_im" : "gwy_im", result.method(m).omega.im, o.im, &scale);
    }
  }
  JsonValue out = JsonValue::make_object();
  out.set("bits", JsonValue::make_number(mpfr_precision_bits()));
  out.set("solver", str(hi.solve.method));
  out.set("agreeing_digits", std::move(digits));
  out.set("min_agreeing_digits", str(digits_text(min_digits)));
  out.set("statement", str("digits = -log10(max|A - A2| / max|A2|), A2 recomputed from the same input at the "
                           "verification precision"));
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.set("seconds", str(to_decimal(secs, 3)));
  return out;
}

// ---- a-posteriori error estimate --------------------------------------------------------------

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
  const int V = c.num_vertices, E = c.num_edges();
  const PmMatrix<T>& h = result.harmonic_forms;
  if (h.rows() != E || h.cols() != n) throw Error(ErrorCode::usage, "harmonic forms of the wrong shape");
  Geometry<T> geo = compute_geometry<T>(c, *sq);
  const T u = unit_roundoff<T>();

  // Weight errors δw_e (proofs/error-bounds.md §2): per face, for the corner opposite a side of
  // squared length a, |δcot| ≤ 5u (a+b+c)/(4A) + 10u |cot| (1 + (a+b+c)²/(16A²)).
  std::vector<T> dw(E, T(0));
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
  PmMatrix<T> omega = cochains_to_matrix<T>(*cochains, E);
  PmMatrix<T> div = weighted_divergence<T>(c, geo.weight, h);
  // Per form: the rounding ε_e of h_e = ω_e + f_head − f_tail, and the vertex residual bound.
  PmMatrix<T> eps(E, n);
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
  // ΔH_kl = ‖r_k‖‖r_l‖/λ₂ + rounding of forming h and H and of the weights.
  est.lambda2 = result.lambda_min;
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

  // Sensitivity of the energy method's Ω to H, by central differences at high precision.
  const int bits = ScalarTraits<T>::bits();
  const MethodResult<T>& energy = result.method("energy");
  est.omega_scale = std::max(max_abs_entry<T>(energy.omega.re), max_abs_entry<T>(energy.omega.im));
  {
    MpfrPrecisionScope scope(std::min(std::max(2 * bits, 160), 4096));
    PmMatrix<Mpfr> Hhi = exact_mpfr_matrix<T>(result.H);
    PeriodMatrix<Mpfr> base = period_energy<Mpfr>(Hhi);
    PmMatrix<Mpfr> reT = exact_mpfr_matrix<T>(energy.omega.re), imT = exact_mpfr_matrix<T>(energy.omega.im);
    Mpfr extraction = std::max(max_abs_entry<Mpfr>(PmMatrix<Mpfr>(reT - base.re)),
                               max_abs_entry<Mpfr>(PmMatrix<Mpfr>(imT - base.im)));
    est.omega_rounding = T(to_double(extraction));
    if (!(est.h_error < inf)) {
      est.omega_first_order = inf;
    } else {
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
        // keep the full exponent range (to_double would underflow below 1e-308)
        est.omega_first_order = first;
        est.omega_rounding = extraction;
      }
    }
  }
  est.omega_error = est.omega_first_order + est.omega_rounding;
  const int max_digits = static_cast<int>(std::floor(bits * 0.30102999566398120));
  if (!(est.omega_error < inf) || est.omega_scale == 0) {
    est.correct_digits = 0;
  } else if (est.omega_error == 0) {
    est.correct_digits = max_digits;
  } else {
    double d;
    if constexpr (std::is_same_v<T, Mpfr>)
      d = -boost::multiprecision::log10(Mpfr(est.omega_error / est.omega_scale)).convert_to<double>();
    else
      d = -std::log10(to_double(est.omega_error) / to_double(est.omega_scale));
    est.correct_digits = std::clamp(static_cast<int>(std::floor(d)), 0, max_digits);
  }
  return est;
}

template <class T>
JsonValue error_estimate_fields(const Complex& complex, const std::vector<T>& sq_lengths,
                                const std::vector<std::vector<std::int64_t>>& dual_cochains,
                                const PeriodOptions& options, const PeriodResult<T>& result) {
  ErrorEstimate<T> e = estimate_period_error<T>(complex, sq_lengths, dual_cochains, options, result);
  JsonValue j = JsonValue::make_object();
  j.set("h_error", str(to_decimal(e.h_error, 3)));
  j.set("omega_error", str(to_decimal(e.omega_error, 3)));
  j.set("correct_digits", JsonValue::make_number(static_cast<long long>(e.correct_digits)));
  j.set("residual_term", str(to_decimal(e.residual_term, 3)));
  j.set("rounding_term", str(to_decimal(e.rounding_term, 3)));
  j.set("extraction_rounding", str(to_decimal(e.omega_rounding, 3)));
  j.set("lambda2_estimate", str(to_decimal(e.lambda2, 4)));
  std::string how =
      "residual bound ||r_k|| ||r_l|| / lambda_2 (estimated) plus the rounding of weights, forms "
      "and H, propagated by the sensitivity of Omega to H";
  how += e.exhaustive_sensitivity ? " (all directions, first order)" : " (8 sampled directions x4, first order)";
  how += "; an estimate, not a proof: lambda_2 is estimated by inverse iteration (proofs/error-bounds.md)";
  j.set("how", str(how));
  return j;
}

// ---- --certify ---------------------------------------------------------------------------------

std::string directed_decimal(const Mpfr& x, int digits, bool round_up) {
  if (x == 0) return "0";
  mpfr_exp_t exp = 0;
  char* text = mpfr_get_str(nullptr, &exp, 10, static_cast<std::size_t>(digits), x.backend().data(),
                            round_up ? MPFR_RNDU : MPFR_RNDD);
  std::string m = text;
  mpfr_free_str(text);
  std::string sign;
  if (!m.empty() && m[0] == '-') {
    sign = "-";
    m.erase(0, 1);
  }
  // m = d1 d2 ... with value 0.d1d2... × 10^exp = d1.d2... × 10^(exp-1)
  std::string out = sign + m.substr(0, 1);
  if (m.size() > 1) out += "." + m.substr(1);
  if (exp - 1 != 0) out += "e" + std::to_string(static_cast<long>(exp - 1));
  return out;
}

JsonValue certify_fields(const Surface& input, const DoubledSurface* doubled,
                         const std::vector<std::vector<std::int64_t>>& dual_cochains,
                         bool exact_input, int bits) {
  auto t0 = std::chrono::steady_clock::now();
  std::vector<Rational> sq = exact_squared_lengths(input, exact_input);
  std::vector<double> sqd = squared_lengths<double>(input);
  if (doubled) {
    sq = pull_back_edge_values(*doubled, sq);
    sqd = pull_back_edge_values(*doubled, sqd);
  }
  const Complex& complex = doubled ? doubled->surface.complex : input.complex;
  // Any potentials give a valid enclosure; the double harmonic ones make it tight.
  HarmonicOptions ho;
  ho.estimate_condition = false;
  HarmonicForms<double> hf = harmonic_projection<double>(complex, compute_geometry<double>(complex, sqd), dual_cochains, ho);
  std::vector<std::vector<double>> f(dual_cochains.size(), std::vector<double>(complex.num_vertices));
  for (size_t k = 0; k < dual_cochains.size(); ++k)
    for (int v = 0; v < complex.num_vertices; ++v) f[k][v] = hf.potentials(v, static_cast<Eigen::Index>(k));
  CertifiedEnclosure enc = certify_im_period(complex, sq, dual_cochains, f, bits);
  JsonValue diag = JsonValue::make_array();
  for (const auto& iv : enc.im_diagonal) {
    JsonValue o = JsonValue::make_object();
    o.set("lower", str(directed_decimal(iv.lower, 25, false)));
    o.set("upper", str(directed_decimal(iv.upper, 25, true)));
    diag.push_back(std::move(o));
  }
  JsonValue j = JsonValue::make_object();
  j.set("im_diagonal", std::move(diag));
  j.set("bits", JsonValue::make_number(static_cast<long long>(enc.bits)));
  j.set("statement",
        str("for the exact input metric: ((Ht_bb)^-1)_jj <= (Im Omega_poly)_jj <= (Ht_aa - Ht_ab Ht_bb^-1 Ht_ba)_jj, "
            "Ht the Gram matrix of exactly closed cochains h_k + delta f_k with the given periods, every "
            "step in outward-rounded interval arithmetic (proofs/error-bounds.md section 4)"));
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  j.set("seconds", str(to_decimal(secs, 3)));
  return j;
}

#define PM_X(T)                                                                                   \
  template int verification_bits<T>();                                                            \
  template JsonValue verify_fields<T>(const Surface&, const DoubledSurface*,                      \
                                      const std::vector<std::vector<std::int64_t>>&,              \
                                      const PeriodOptions&, const PeriodResult<T>&);              \
  template ErrorEstimate<T> estimate_period_error<T>(                                             \
      const Complex&, const std::vector<T>&, const std::vector<std::vector<std::int64_t>>&,       \
      const PeriodOptions&, const PeriodResult<T>&);                                              \
  template JsonValue error_estimate_fields<T>(const Complex&, const std::vector<T>&,              \
                                              const std::vector<std::vector<std::int64_t>>&,      \
                                              const PeriodOptions&, const PeriodResult<T>&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
