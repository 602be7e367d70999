// Richardson extrapolation of period matrices. Proofs: proofs/extrapolation.md.
#include "extrapolate/extrapolate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "reduce/compare.hpp"

namespace pm {

template <class T>
T max_entry_difference(const ComplexMatrix<T>& a, const ComplexMatrix<T>& b) {
  if (a.rows() != b.rows()) throw Error(ErrorCode::usage, "period matrices of different sizes", std::to_string(a.rows()) + " and " + std::to_string(b.rows()));
  T m = 0;
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.rows(); ++j) {
      T dr = a.re(i, j) - b.re(i, j), di = a.im(i, j) - b.im(i, j);
      T d = sqrt_s(dr * dr + di * di);
      if (d > m) m = d;
    }
  return m;
}

namespace {

template <class T>
T max_abs(const ComplexMatrix<T>& a) {
  ComplexMatrix<T> z{RealMatrix<T>::Zero(a.rows(), a.rows()), RealMatrix<T>::Zero(a.rows(), a.rows())};
  return max_entry_difference(a, z);
}

/// h^p in T: exact repeated products for integer p, through double otherwise.
template <class T>
T power(const T& h, double p) {
  if (p == std::floor(p) && p >= 0 && p <= 64) {
    T r = 1;
    for (int k = 0; k < (int)p; ++k) r *= h;
    return r;
  }
  return T(std::pow(to_double(h), p));
}

/// Weights w (Σ w_j Ω_j) of the extrapolant of levels first..first+k with orders p_1..p_k:
/// w = V^{-T} e_1 for V_jl = h_j^{p_l} (p_0 = 0). Gaussian elimination with partial pivoting.
template <class T>
std::vector<T> weights(const std::vector<T>& h, int first, int k, const std::vector<double>& p) {
  const int n = k + 1;
  // Solve V^T w = e_1: (V^T)_{l j} = h_{first+j}^{p_l}.
  std::vector<std::vector<T>> a(n, std::vector<T>(n + 1, T(0)));
  for (int l = 0; l < n; ++l) {
    for (int j = 0; j < n; ++j) a[l][j] = l == 0 ? T(1) : power(h[first + j], p[l - 1]);
    a[l][n] = l == 0 ? T(1) : T(0);
  }
  for (int c = 0; c < n; ++c) {
    int piv = c;
    for (int r = c + 1; r < n; ++r)
      if (abs_s(a[r][c]) > abs_s(a[piv][c])) piv = r;
    std::swap(a[c], a[piv]);
    if (a[c][c] == 0) throw Error(ErrorCode::numerical_failure, "extrapolate: singular system (repeated face counts?)");
    for (int r = 0; r < n; ++r) {
      if (r == c) continue;
      T f = a[r][c] / a[c][c];
      for (int q = c; q <= n; ++q) a[r][q] -= f * a[c][q];
    }
  }
  std::vector<T> w(n);
  for (int j = 0; j < n; ++j) w[j] = a[j][n] / a[j][j];
  return w;
}

template <class T>
ComplexMatrix<T> combine(const std::vector<ComplexMatrix<T>>& v, int first, const std::vector<T>& w) {
  ComplexMatrix<T> out{RealMatrix<T>::Zero(v[0].rows(), v[0].rows()), RealMatrix<T>::Zero(v[0].rows(), v[0].rows())};
  for (size_t j = 0; j < w.size(); ++j) {
    out.re += w[j] * v[first + j].re;
    out.im += w[j] * v[first + j].im;
  }
  return out;
}

/// Order p of the leading term from three members x0, x1, x2 at h0 > h1 > h2: solves
/// |x0 − x1| / |x1 − x2| = (h0^p − h1^p) / (h1^p − h2^p) by bisection on p in (0, 40).
double observed_order(double d01, double d12, double h0, double h1, double h2) {
  if (d12 == 0) return std::numeric_limits<double>::infinity();
  double target = d01 / d12;
  auto ratio = [&](double p) { return (std::pow(h0, p) - std::pow(h1, p)) / (std::pow(h1, p) - std::pow(h2, p)); };
  double lo = 1e-6, hi = 40;
  if (target <= ratio(lo)) return 0;
  if (target >= ratio(hi)) return hi;
  for (int it = 0; it < 200; ++it) {
    double mid = 0.5 * (lo + hi);
    (ratio(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

template <class T>
ExtrapolationResult<T> extrapolate(const std::vector<ExtrapolationLevel<T>>& input, const ExtrapolationOptions& options) {
  const int n = (int)input.size();
  const bool given = !options.orders.empty();
  if (n < (given ? 2 : 3))
    throw Error(ErrorCode::usage, given ? "extrapolate needs at least 2 levels" : "extrapolate needs at least 3 levels to estimate orders");
  const int g = input[0].omega.rows();
  if (g < 1) throw Error(ErrorCode::usage, "extrapolate needs genus >= 1");
  for (int i = 0; i < n; ++i) {
    if (input[i].omega.rows() != g || input[i].omega.re.cols() != g)
      throw Error(ErrorCode::usage, "extrapolate: every level must have the same genus", input[i].input);
    if (input[i].faces <= 0 || (i > 0 && input[i].faces <= input[i - 1].faces))
      throw Error(ErrorCode::usage, "extrapolate: levels must be ordered coarse to fine (faces strictly increasing)", input[i].input);
  }
  for (size_t k = 0; k < options.orders.size(); ++k)
    if (!(options.orders[k] > 0) || (k > 0 && !(options.orders[k] > options.orders[k - 1])) || options.orders[k] > 64)
      throw Error(ErrorCode::usage, "extrapolate: orders must be increasing, in (0, 64]");

  ExtrapolationResult<T> out;
  out.levels.resize(n);
  // Bring every level into the finest basis, coarse members against their aligned finer neighbour.
  for (int i = n - 1; i >= 0; --i) {
    ExtrapolatedLevel<T>& L = out.levels[i];
    L.input = input[i].input;
    L.faces = input[i].faces;
    if (i == n - 1 && input[i].transform.size() == 0) {
      L.omega = input[i].omega;
      L.transform = IntMatrix::Identity(2 * g, 2 * g);
      continue;
    }
    if (input[i].transform.size() != 0) {
      if (input[i].transform.rows() != 2 * g || !is_symplectic(input[i].transform))
        throw Error(ErrorCode::usage, "extrapolate: a given transform is not in Sp(2g, Z)", input[i].input);
      L.transform = input[i].transform;
      L.omega = apply_symplectic<T>(L.transform, input[i].omega);
    } else {
      CompareOptions co;
      co.search_radius = 0.5;
      CompareResult<T> c = compare_period_matrices<T>(input[i].omega, out.levels[i + 1].omega, T(0.5), co);
      if (c.transform.size() == 0 || c.distance_is_lower_bound)
        throw Error(ErrorCode::usage, "extrapolate: consecutive levels are not the same surface (distance > 0.5)", input[i].input);
      if (c.mirror)
        throw Error(ErrorCode::usage, "extrapolate: consecutive levels have opposite orientations", input[i].input);
      L.transform = c.transform;
      L.transform_from_compare = true;
      L.omega = apply_symplectic<T>(L.transform, input[i].omega);
    }
    if (i < n - 1) L.distance_to_finer = pair_distance<T>(L.omega, out.levels[i + 1].omega);
  }

  std::vector<T> h(n);
  for (int i = 0; i < n; ++i) h[i] = sqrt_s(T(input[n - 1].faces) / T(input[i].faces));
  std::vector<ComplexMatrix<T>> raw;
  for (auto& L : out.levels) raw.push_back(L.omega);

  // Columns A[k][i]: extrapolant of levels i..i+k with the first k orders.
  const int terms = given ? std::min<int>((int)options.orders.size(), n - 1) : std::min(std::max(1, options.max_terms), n - 2);
  out.orders_estimated = !given;
  std::vector<std::vector<ComplexMatrix<T>>> A{raw};
  auto column_orders = [&](int k) {
    std::vector<double> obs;
    const auto& col = A[k];
    for (int i = 0; i + 2 < (int)col.size(); ++i)
      obs.push_back(observed_order(to_double(max_entry_difference(col[i], col[i + 1])),
                                   to_double(max_entry_difference(col[i + 1], col[i + 2])), to_double(h[i + k]),
                                   to_double(h[i + k + 1]), to_double(h[i + k + 2])));
    return obs;
  };
  for (int k = 1; k <= terms; ++k) {
    out.observed_orders.push_back(column_orders(k - 1));
    double p;
    if (given) {
      p = options.orders[k - 1];
    } else {
      const auto& obs = out.observed_orders.back();
      p = obs.back();
      if (!std::isfinite(p)) {
        out.warnings.push_back("column " + std::to_string(k - 1) + " is exact at the finest levels (no further terms)");
        break;
      }
      // Once two orders are known, an observed order within 3/4 of their step of the next term of their
      // arithmetic progression continues it (proofs/extrapolation.md, Assumption E3).
      double next = k >= 3 ? 2 * out.orders[k - 2] - out.orders[k - 3] : -1;
      double r = std::round(p);
      const bool continues = k >= 3 && std::fabs(p - next) <= 0.75 * (out.orders[k - 2] - out.orders[k - 3]);
      // Assumption E4: a further order that rests on one observation (its column has three members)
      // and breaks the progression is not used; the result keeps the orders before it.
      if (k >= 3 && !continues && obs.size() == 1) {
        out.notes.push_back("order " + std::to_string(p) + " of column " + std::to_string(k - 1) +
                            " rests on one observation and does not continue the progression of " +
                            std::to_string(out.orders[k - 3]) + ", " + std::to_string(out.orders[k - 2]) +
                            ": not used (proofs/extrapolation.md, E4)");
        break;
      }
      if (continues) p = next;
      else if (std::fabs(p - r) <= 0.25 && r >= 1) p = r;
      else out.warnings.push_back("estimated order " + std::to_string(p) + " is not near an integer");
      if (k > 1 && !(p > out.orders.back())) {
        out.warnings.push_back("estimated orders do not increase (" + std::to_string(p) + ")");
        break;
      }
    }
    out.orders.push_back(p);
    std::vector<ComplexMatrix<T>> col;
    for (int i = 0; i + k < n; ++i) col.push_back(combine(raw, i, weights(h, i, k, out.orders)));
    A.push_back(col);
  }
  const int m = (int)out.orders.size();
  if (m < (int)A.size() - 1) A.resize(m + 1);
  if ((int)A[m].size() >= 3 || m == 0) out.observed_orders.push_back(column_orders(m));
  for (int k = 0; k <= m; ++k) {
    const auto& col = A[k];
    out.column_changes.push_back(col.size() >= 2 ? max_entry_difference(col[col.size() - 1], col[col.size() - 2]) : T(0));
  }
  out.omega = A[m].back();
  auto w = m > 0 ? weights(h, n - 1 - m, m, out.orders) : std::vector<T>{T(1)};
  out.weight_sum = 0;
  for (auto& x : w) out.weight_sum += abs_s(x);

  // Error estimate: against one term fewer (finest window) and the window one level coarser.
  T est = 0;
  if (m >= 1) est = std::max(est, max_entry_difference(out.omega, A[m - 1].back()));
  if (A[m].size() >= 2) est = std::max(est, max_entry_difference(out.omega, A[m][A[m].size() - 2]));
  // Every level used (given orders, m = n - 1): no coarser window of column m; the change between
  // the two finest windows of column m - 1 stands in for it (proofs/extrapolation.md §4, E5).
  else if (m >= 1 && A[m - 1].size() >= 2)
    est = std::max(est, max_entry_difference(A[m - 1].back(), A[m - 1][A[m - 1].size() - 2]));
  if (m == 0) est = max_entry_difference(raw[n - 1], raw[n - 2]);
  const T rounding = T(1000) * unit_roundoff<T>() * max_abs(out.omega) * out.weight_sum;
  out.error_estimate = est + rounding;

  // Warnings: drifting orders, non-contracting extrapolants.
  // Drift: the finest observed order of a column is off the order used by more than 0.3, or the
  // observed orders move away from it towards the fine end (a coarse, pre-asymptotic member that
  // approaches it is expected).
  for (int k = 0; k < (int)out.observed_orders.size() && k < m; ++k) {
    const auto& obs = out.observed_orders[k];
    if (obs.empty() || !std::isfinite(obs.back())) continue;
    double last = std::fabs(obs.back() - out.orders[k]);
    bool away = obs.size() >= 2 && std::isfinite(obs[obs.size() - 2]) && last > 0.1 &&
                last > std::fabs(obs[obs.size() - 2] - out.orders[k]) + 0.05;
    if (last > 0.3 || away)
      out.warnings.push_back("observed order " + std::to_string(obs.back()) + " of column " + std::to_string(k) +
                             " drifts from the order used, " + std::to_string(out.orders[k]));
  }
  for (int k = 0; k <= m; ++k) {
    const auto& col = A[k];
    if (col.size() >= 3) {
      T last = max_entry_difference(col[col.size() - 1], col[col.size() - 2]);
      T before = max_entry_difference(col[col.size() - 2], col[col.size() - 3]);
      if (!(last < before) && before > 100 * rounding)
        out.warnings.push_back("extrapolants of column " + std::to_string(k) + " do not contract");
    }
  }
  if (m >= 1 && out.column_changes[m] > 0 && out.column_changes[m - 1] > 0 &&
      !(out.column_changes[m] < out.column_changes[m - 1]) && out.column_changes[m - 1] > 100 * rounding)
    out.warnings.push_back("the last column does not improve on the previous one");
  out.reliable = out.warnings.empty();
  // Unreliable data: the estimate is kept (it still measures the spread of the extrapolants) but
  // at least doubled, and the result says why (warnings).
  if (!out.reliable) out.error_estimate *= 2;
  return out;
}

#define PM_X(T)                                                                                                  \
  template ExtrapolationResult<T> extrapolate<T>(const std::vector<ExtrapolationLevel<T>>&, const ExtrapolationOptions&); \
  template T max_entry_difference<T>(const ComplexMatrix<T>&, const ComplexMatrix<T>&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
