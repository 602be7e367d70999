#include "solve/residual.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/error.hpp"
#include "solve/double_double.hpp"

namespace pm {

namespace {

template <class T>
constexpr bool is_mpfr = std::is_same_v<T, Mpfr>;

mpfr_prec_t working_precision() { return static_cast<mpfr_prec_t>(mpfr_precision_bits()); }

/// Makes every entry of v a number of precision `prec` (new Eigen entries take the default).
void ensure_precision(Eigen::Matrix<Mpfr, Eigen::Dynamic, 1>& v, mpfr_prec_t prec) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    mpfr_ptr p = v(i).backend().data();
    if (mpfr_get_prec(p) != prec) mpfr_prec_round(p, prec, MPFR_RNDN);
  }
}

}  // namespace

template <class T>
LaplacianOperator<T>::LaplacianOperator(const WeightedLaplacian<T>& L)
    : num_vertices_(L.num_vertices), pinned_(L.pinned), edges_(L.edges) {
  if (L.weights.size() != L.edges.size())
    throw Error(ErrorCode::usage, "WeightedLaplacian: weights and edges differ in length");
  if (num_vertices_ < 1 || pinned_ < 0 || pinned_ >= num_vertices_)
    throw Error(ErrorCode::usage, "WeightedLaplacian: pinned vertex out of range",
                ErrorElement::vertex(pinned_));
  std::vector<int> degree(num_vertices_, 0);
  std::vector<double> row_sum(num_vertices_, 0.0);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    auto [u, v] = edges_[e];
    if (u < 0 || v < 0 || u >= num_vertices_ || v >= num_vertices_ || u == v)
      throw Error(ErrorCode::usage, "WeightedLaplacian: bad edge", "edge " + std::to_string(e));
    ++degree[u];
    ++degree[v];
    double a = std::fabs(to_double(L.weights[e]));
    row_sum[u] += 2 * a;
    row_sum[v] += 2 * a;
  }
  for (int i = 0; i < num_vertices_; ++i) {
    if (degree[i] > max_degree_) max_degree_ = degree[i];
    if (i != pinned_ && row_sum[i] > norm_inf_) norm_inf_ = row_sum[i];
  }
  // CSR adjacency, each row's terms in edge order (a counting sort).
  row_start_.assign(num_vertices_ + 1, 0);
  for (int i = 0; i < num_vertices_; ++i) row_start_[i + 1] = row_start_[i] + degree[i];
  row_nbr_.resize(2 * edges_.size());
  row_edge_.resize(2 * edges_.size());
  {
    std::vector<int> next(row_start_.begin(), row_start_.end() - 1);
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      auto [u, v] = edges_[e];
      row_nbr_[next[u]] = v;
      row_edge_[next[u]++] = static_cast<int>(e);
      row_nbr_[next[v]] = u;
      row_edge_[next[v]++] = static_cast<int>(e);
    }
  }
  if constexpr (is_mpfr<T>) {
    mpfr_weights_ = CompactMpfrArray(edges_.size(), working_precision());
    weight_hi_.resize(edges_.size());
    weight_lo_.resize(edges_.size());
    mpfr_t t;
    mpfr_init2(t, working_precision());
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      mpfr_weights_.set(e, L.weights[e]);
      weight_hi_[e] = mpfr_get_d(mpfr_weights_.ptr(e), MPFR_RNDN);
      mpfr_sub_d(t, mpfr_weights_.ptr(e), weight_hi_[e], MPFR_RNDN);
      weight_lo_[e] = mpfr_get_d(t, MPFR_RNDN);
    }
    mpfr_clear(t);
  } else {
    weights_ = L.weights;
  }
}

template <class T>
std::vector<double> LaplacianOperator<T>::weights_double() const {
  if constexpr (is_mpfr<T>) return weight_hi_;  // the high parts are the weights rounded to double
  std::vector<double> w(edges_.size());
  for (std::size_t e = 0; e < edges_.size(); ++e) w[e] = to_double(weights_[e]);
  return w;
}

template <class T>
typename LaplacianOperator<T>::Vector LaplacianOperator<T>::diagonal() const {
  Vector d = Vector::Zero(num_vertices_);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    auto [u, v] = edges_[e];
    if constexpr (is_mpfr<T>) {
      mpfr_add(d(u).backend().data(), d(u).backend().data(), mpfr_weights_.ptr(e), MPFR_RNDN);
      mpfr_add(d(v).backend().data(), d(v).backend().data(), mpfr_weights_.ptr(e), MPFR_RNDN);
    } else {
      d(u) += weights_[e];
      d(v) += weights_[e];
    }
  }
  d(pinned_) = 1;
  return d;
}

template <class T>
void LaplacianOperator<T>::residual(const Vector& b, const Vector& x, Vector& r) const {
  // r_u = b_u - sum_{e = (u, v)} w_e (x_u - x_v) = b_u + sum_e w_e (x_v - x_u), row by row.
  if (r.size() != num_vertices_) r.resize(num_vertices_);
  if constexpr (is_mpfr<T>) {
    const mpfr_prec_t prec = mpfr_weights_.precision();
    ensure_precision(r, prec);
    mpfr_t t;
    mpfr_init2(t, prec);
    for (int u = 0; u < num_vertices_; ++u) {
      mpfr_ptr ru = r(u).backend().data();
      if (u == pinned_) {
        mpfr_set_zero(ru, 1);
        continue;
      }
      mpfr_srcptr xu = x(u).backend().data();
      mpfr_set(ru, b(u).backend().data(), MPFR_RNDN);
      for (int k = row_start_[u]; k < row_start_[u + 1]; ++k) {
        mpfr_sub(t, x(row_nbr_[k]).backend().data(), xu, MPFR_RNDN);
        mpfr_fma(ru, mpfr_weights_.ptr(row_edge_[k]), t, ru, MPFR_RNDN);
      }
    }
    mpfr_clear(t);
  } else {
    for (int u = 0; u < num_vertices_; ++u) {
      if (u == pinned_) {
        r(u) = 0;
        continue;
      }
      T acc = b(u);
      for (int k = row_start_[u]; k < row_start_[u + 1]; ++k)
        acc += weights_[row_edge_[k]] * (x(row_nbr_[k]) - x(u));
      r(u) = acc;
    }
  }
}

template <class T>
void LaplacianOperator<T>::residual(const CompactMpfrArray& b, const CompactMpfrArray& x,
                                    CompactMpfrArray& r) const {
  if constexpr (is_mpfr<T>) {
    const mpfr_prec_t prec = mpfr_weights_.precision();
    if (r.precision() != prec || r.size() != static_cast<std::size_t>(num_vertices_) ||
        x.size() != r.size() || b.size() != r.size())
      throw Error(ErrorCode::usage, "LaplacianOperator::residual: compact vectors of the wrong size or precision");
    mpfr_t t;
    mpfr_init2(t, prec);
    for (int u = 0; u < num_vertices_; ++u) {
      mpfr_ptr ru = r.ptr(u);
      if (u == pinned_) {
        mpfr_set_zero(ru, 1);
        continue;
      }
      mpfr_srcptr xu = x.ptr(u);
      mpfr_set(ru, b.ptr(u), MPFR_RNDN);
      for (int k = row_start_[u]; k < row_start_[u + 1]; ++k) {
        mpfr_sub(t, x.ptr(row_nbr_[k]), xu, MPFR_RNDN);
        mpfr_fma(ru, mpfr_weights_.ptr(row_edge_[k]), t, ru, MPFR_RNDN);
      }
    }
    mpfr_clear(t);
  } else {
    (void)b, (void)x, (void)r;
    throw Error(ErrorCode::usage, "compact MPFR residual on a non-MPFR operator");
  }
}

template <class T>
double LaplacianOperator<T>::residual_double_double(const double* r_hi, const double* r_lo, const double* d_hi,
                                                   const double* d_lo, double* s_hi, double* s_lo) const {
  if constexpr (!is_mpfr<T>) {
    (void)r_hi, (void)r_lo, (void)d_hi, (void)d_lo, (void)s_hi, (void)s_lo;
    throw Error(ErrorCode::usage, "double-double residual on a non-MPFR operator");
  } else {
    double norm = 0;
    for (int u = 0; u < num_vertices_; ++u) {
      if (u == pinned_) {
        s_hi[u] = s_lo[u] = 0;
        continue;
      }
      using dd::DD;
      const DD du{-d_hi[u], -d_lo[u]};
      DD acc{r_hi[u], r_lo[u]};
      for (int k = row_start_[u]; k < row_start_[u + 1]; ++k) {
        const int v = row_nbr_[k], e = row_edge_[k];
        const DD diff = dd::add(DD{d_hi[v], d_lo[v]}, du);
        acc = dd::add(acc, dd::mul(DD{weight_hi_[e], weight_lo_[e]}, diff));
      }
      s_hi[u] = acc.hi;
      s_lo[u] = acc.lo;
      norm = std::max(norm, std::fabs(acc.hi));
    }
    return norm;
  }
}

template <class T>
void LaplacianOperator<T>::apply(const Vector& x, Vector& y) const {
  // y = -(0 - L x): the residual loop with b = 0, negated.
  Vector zero = Vector::Zero(num_vertices_);
  residual(zero, x, y);
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if constexpr (is_mpfr<T>)
      mpfr_neg(y(i).backend().data(), y(i).backend().data(), MPFR_RNDN);
    else
      y(i) = -y(i);
  }
}

template <class T>
std::size_t LaplacianOperator<T>::weight_bytes() const {
  if constexpr (is_mpfr<T>)
    return mpfr_weights_.bytes();
  else
    return weights_.size() * sizeof(T);
}

template <class T>
T norm_inf(const Eigen::Matrix<T, Eigen::Dynamic, 1>& v) {
  if constexpr (is_mpfr<T>) {
    Eigen::Index best = -1;
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (best < 0 || mpfr_cmpabs(v(i).backend().data(), v(best).backend().data()) > 0) best = i;
    if (best < 0) return T(0);
    return abs_s(v(best));
  } else {
    T m = 0;
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      T a = abs_s(v(i));
      if (a > m) m = a;
    }
    return m;
  }
}

template <class T>
long scale_to_double(const Eigen::Matrix<T, Eigen::Dynamic, 1>& v, Eigen::VectorXd& out) {
  out.resize(v.size());
  T m = norm_inf(v);
  if (m == 0) {
    out.setZero();
    return 0;
  }
  long k = 0;
  if constexpr (is_mpfr<T>) {
    k = mpfr_get_exp(m.backend().data());  // m = f 2^k with f in [1/2, 1)
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      long e = 0;
      double f = mpfr_get_d_2exp(&e, v(i).backend().data(), MPFR_RNDN);
      out(i) = std::ldexp(f, static_cast<int>(e - k));
    }
  } else {
    using std::frexp;
    using std::ldexp;
    int ki = 0;
    frexp(m, &ki);
    k = ki;
    for (Eigen::Index i = 0; i < v.size(); ++i)
      out(i) = to_double(T(ldexp(v(i), static_cast<int>(-k))));
  }
  return k;
}

template <class T>
void add_scaled_double(Eigen::Matrix<T, Eigen::Dynamic, 1>& x, const Eigen::VectorXd& d, long k) {
  if constexpr (is_mpfr<T>) {
    const mpfr_prec_t prec = working_precision();
    ensure_precision(x, prec);
    mpfr_t t;
    mpfr_init2(t, prec < 53 ? 53 : prec);
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      mpfr_set_d(t, d(i), MPFR_RNDN);
      mpfr_mul_2si(t, t, k, MPFR_RNDN);
      mpfr_add(x(i).backend().data(), x(i).backend().data(), t, MPFR_RNDN);
    }
    mpfr_clear(t);
  } else {
    using std::ldexp;
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x(i) += T(ldexp(T(d(i)), static_cast<int>(k)));
  }
}

template <class T>
ConvergenceTest<T>::ConvergenceTest(const LaplacianOperator<T>& op, double tol)
    : tolerance(tol),
      backward_threshold(unit_roundoff<T>() * T(2 * (op.max_degree() + 2))),
      norm_L(T(op.norm_inf())) {}

template <class T>
bool ConvergenceTest<T>::converged(const T& norm_r, const T& norm_b, const T& norm_x) const {
  if (norm_r == 0) return true;
  if (tolerance > 0) return norm_r <= T(tolerance) * norm_b;
  return norm_r <= backward_threshold * (norm_L * norm_x + norm_b);
}

template <class T>
T ConvergenceTest<T>::target(const T& norm_b, const T& norm_x) const {
  if (tolerance > 0) return T(tolerance) * norm_b;
  return backward_threshold * (norm_L * norm_x + norm_b);
}

template <class T>
std::string ConvergenceTest<T>::describe() const {
  if (tolerance > 0) return "||r||/||b|| <= " + to_decimal(tolerance, 3);
  return "||r||/(||L|| ||x|| + ||b||) <= " + to_decimal(to_double(backward_threshold), 3);
}

#define PM_X(T)                                                                              \
  template class LaplacianOperator<T>;                                                       \
  template struct ConvergenceTest<T>;                                                        \
  template T norm_inf<T>(const Eigen::Matrix<T, Eigen::Dynamic, 1>&);                        \
  template long scale_to_double<T>(const Eigen::Matrix<T, Eigen::Dynamic, 1>&,              \
                                   Eigen::VectorXd&);                                        \
  template void add_scaled_double<T>(Eigen::Matrix<T, Eigen::Dynamic, 1>&,                  \
                                     const Eigen::VectorXd&, long);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
