#include "forms/harmonic.hpp"

#include <algorithm>
#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <string>
#include <type_traits>

#include "core/error.hpp"
#include "solve/compact_mpfr.hpp"
#include "solve/double_factor.hpp"
#include "solve/scalar.hpp"
#include "solve/threads.hpp"

namespace pm {

namespace {
template <class T>
constexpr bool is_mpfr = std::is_same_v<T, Mpfr>;

// Threads of this file's MPFR column loops (set for the duration of harmonic_projection; 1 for
// direct calls of the kernels from elsewhere unless PM_THREADS says otherwise).
thread_local int harmonic_thread_count = 0;
int harmonic_threads() {
  if (harmonic_thread_count > 0) return harmonic_thread_count;
  return resolved_threads(SolverOptions{});
}
struct HarmonicThreadScope {
  int previous;
  explicit HarmonicThreadScope(int n) : previous(harmonic_thread_count) { harmonic_thread_count = n; }
  ~HarmonicThreadScope() { harmonic_thread_count = previous; }
};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

template <class T>
WeightedLaplacian<T> make_laplacian(const Complex& complex, const Geometry<T>& geometry,
                                    int pinned) {
  WeightedLaplacian<T> L;
  L.num_vertices = complex.num_vertices;
  L.pinned = pinned;
  const int E = complex.num_edges();
  std::vector<int> kept;  // the edges that are not loops
  kept.reserve(E);
  for (int e = 0; e < E; ++e)
    if (complex.edge_tail(e) != complex.edge_head(e)) kept.push_back(e);
  L.edges.reserve(kept.size());
  for (int e : kept) L.edges.push_back({complex.edge_tail(e), complex.edge_head(e)});
  if constexpr (is_mpfr<T>)
    if (static_cast<int>(kept.size()) == E) {  // no loops: every weight, copied in parallel
      L.weights = make_mpfr_vector(static_cast<std::size_t>(E), harmonic_threads(), &geometry.weight);
      return L;
    }
  L.weights.reserve(kept.size());
  for (int e : kept) L.weights.push_back(geometry.weight[e]);
  return L;
}

template <class T>
DenseMatrixT<T> cochains_to_matrix(const std::vector<std::vector<std::int64_t>>& cochains,
                                   int num_edges) {
  DenseMatrixT<T> m(num_edges, static_cast<Eigen::Index>(cochains.size()));
  for (size_t k = 0; k < cochains.size(); ++k) {
    if (static_cast<int>(cochains[k].size()) != num_edges)
      throw Error(ErrorCode::usage, "cochain has the wrong number of edges",
                  "cochain " + std::to_string(k));
    for (int e = 0; e < num_edges; ++e)
      m(e, static_cast<Eigen::Index>(k)) = T(static_cast<long long>(cochains[k][e]));
  }
  return m;
}

template <class T>
DenseMatrixT<T> weighted_divergence(const Complex& complex, const std::vector<T>& weights,
                                    const DenseMatrixT<T>& forms) {
  DenseMatrixT<T> d = DenseMatrixT<T>::Zero(complex.num_vertices, forms.cols());
  if constexpr (is_mpfr<T>) {
    // Raw MPFR in place, one scratch number per column; columns in parallel (each column's sums
    // run in edge order on one thread: the bits do not depend on the thread count).
    const mpfr_prec_t prec = static_cast<mpfr_prec_t>(mpfr_precision_bits());
    parallel_for(static_cast<int>(forms.cols()), harmonic_threads(), [&](int k) {
      mpfr_t t;
      mpfr_init2(t, prec);
      for (int e = 0; e < complex.num_edges(); ++e) {
        const int u = complex.edge_tail(e), v = complex.edge_head(e);
        if (u == v) continue;
        mpfr_mul(t, weights[e].backend().data(), forms(e, k).backend().data(), MPFR_RNDN);
        mpfr_add(d(v, k).backend().data(), d(v, k).backend().data(), t, MPFR_RNDN);
        mpfr_sub(d(u, k).backend().data(), d(u, k).backend().data(), t, MPFR_RNDN);
      }
      mpfr_clear(t);
    });
    return d;
  }
  for (int e = 0; e < complex.num_edges(); ++e) {
    int u = complex.edge_tail(e), v = complex.edge_head(e);
    if (u == v) continue;
    for (Eigen::Index k = 0; k < forms.cols(); ++k) {
      T flow = weights[e] * forms(e, k);
      d(v, k) += flow;
      d(u, k) -= flow;
    }
  }
  return d;
}

template <class T>
DenseMatrixT<T> energy_matrix(const std::vector<T>& weights, const DenseMatrixT<T>& forms) {
  const Eigen::Index K = forms.cols();
  DenseMatrixT<T> H = DenseMatrixT<T>::Zero(K, K);
  if constexpr (is_mpfr<T>) {
    // Edges in at most 64 fixed blocks; in a block t_k = w_e h_k(e), P_kl += t_k h_l(e) (fma, k <= l),
    // e in order; the partials then added in block order: balanced over the threads, and the bits
    // do not depend on the thread count.
    const mpfr_prec_t prec = static_cast<mpfr_prec_t>(mpfr_precision_bits());
    const int E = static_cast<int>(forms.rows()), blocks = std::max(1, std::min(64, E));
    std::vector<CompactMpfrArray> partial(blocks);
    parallel_for(blocks, harmonic_threads(), [&](int b) {
      CompactMpfrArray P(static_cast<std::size_t>(K * K), prec), t(static_cast<std::size_t>(K), prec);
      const int e0 = static_cast<int>(static_cast<long long>(E) * b / blocks);
      const int e1 = static_cast<int>(static_cast<long long>(E) * (b + 1) / blocks);
      for (int e = e0; e < e1; ++e) {
        for (Eigen::Index k = 0; k < K; ++k)
          mpfr_mul(t.ptr(k), weights[e].backend().data(), forms(e, k).backend().data(), MPFR_RNDN);
        for (Eigen::Index k = 0; k < K; ++k)
          for (Eigen::Index l = k; l < K; ++l) {
            mpfr_ptr p = P.ptr(static_cast<std::size_t>(k * K + l));
            mpfr_fma(p, t.ptr(k), forms(e, l).backend().data(), p, MPFR_RNDN);
          }
      }
      partial[b] = std::move(P);
    });
    for (int b = 0; b < blocks; ++b)
      for (Eigen::Index k = 0; k < K; ++k)
        for (Eigen::Index l = k; l < K; ++l)
          mpfr_add(H(k, l).backend().data(), H(k, l).backend().data(), partial[b].ptr(static_cast<std::size_t>(k * K + l)),
                   MPFR_RNDN);
  } else {
    for (Eigen::Index e = 0; e < forms.rows(); ++e)
      for (Eigen::Index k = 0; k < K; ++k) {
        T wk = weights[e] * forms(e, k);
        for (Eigen::Index l = k; l < K; ++l) H(k, l) += wk * forms(e, l);
      }
  }
  for (Eigen::Index k = 0; k < K; ++k)
    for (Eigen::Index l = 0; l < k; ++l) H(k, l) = H(l, k);
  return H;
}

// The Lanczos estimates of the extreme eigenvalues of the pinned Laplacian A, in double (a
// diagnostic: double accuracy is ample). λmax: `steps` Lanczos steps with A (products only); the
// largest Ritz value is a lower estimate. λmin: `solves` Lanczos steps with A⁻¹ through the double
// factor (one solve each); 1/(largest Ritz value of A⁻¹) is an upper estimate. Deterministic start
// vectors, full reorthogonalisation (the bases are a few vectors).
namespace {

using VecD = Eigen::VectorXd;

double largest_ritz_value(const std::function<void(const VecD&, VecD&)>& apply, VecD q, int steps,
                          int pinned) {
  const Eigen::Index n = q.size();
  q(pinned) = 0;
  double nq = q.norm();
  if (!(nq > 0) || steps < 1) return 0;
  q /= nq;
  std::vector<VecD> basis{q};
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(steps, steps);
  int k = 0;
  VecD w(n);
  for (; k < steps; ++k) {
    apply(basis[k], w);
    w(pinned) = 0;
    T(k, k) = basis[k].dot(w);
    for (int pass = 0; pass < 2; ++pass)
      for (const VecD& b : basis) w -= b.dot(w) * b;
    const double beta = w.norm();
    if (k + 1 == steps || !(beta > 1e-14 * std::abs(T(k, k)))) {
      ++k;
      break;
    }
    T(k, k + 1) = T(k + 1, k) = beta;
    basis.push_back(w / beta);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(T.topLeftCorner(k, k), Eigen::EigenvaluesOnly);
  return es.eigenvalues().maxCoeff();
}

}  // namespace

template <class T>
static void estimate_condition(const WeightedLaplacian<double>& L, SpdSolver<T>& solver,
                               const HarmonicOptions& options, HarmonicForms<T>& out) {
  const int n = L.num_vertices;
  if (n < 2) return;
  const std::vector<double>& w = L.weights;
  auto apply_L = [&](const VecD& x, VecD& y) {
    y.setZero(n);
    for (std::size_t e = 0; e < L.edges.size(); ++e) {
      const int u = L.edges[e][0], v = L.edges[e][1];
      const double flow = w[e] * (x(u) - x(v));
      y(u) += flow;
      y(v) -= flow;
    }
  };
  VecD x0(n), z0(n);
  for (int i = 0; i < n; ++i) x0(i) = double((i * 7919) % 1009 + 1) / 1009 - 0.5;
  for (int i = 0; i < n; ++i) z0(i) = 1 + double(i % 13) / 100;
  const double lmax = largest_ritz_value(apply_L, x0, options.condition_iterations, L.pinned);
  double lmin = 0;
  if (const DoubleLaplacianFactor* f = solver.double_factor()) {
    auto apply_inverse = [&](const VecD& x, VecD& y) {
      y = x;
      f->solve(y);
    };
    const double theta = largest_ritz_value(apply_inverse, z0, options.condition_solves, L.pinned);
    if (theta > 0) lmin = 1 / theta;
  } else {
    // A factorization over T only: inverse iteration with its solves (small meshes).
    DenseMatrixT<T> z(n, 1);
    for (int i = 0; i < n; ++i) z(i, 0) = T(z0(i));
    z(L.pinned, 0) = 0;
    for (int it = 0; it < options.condition_solves; ++it) {
      T s = 0;
      for (int i = 0; i < n; ++i) s += z(i, 0) * z(i, 0);
      z /= sqrt_s(s);
      DenseMatrixT<T> y = solver.solve(z);
      T q = 0;
      for (int i = 0; i < n; ++i)
        if (i != L.pinned) q += z(i, 0) * y(i, 0);
      if (q > 0) lmin = to_double(T(T(1) / q));
      z = y;
      z(L.pinned, 0) = 0;
    }
  }
  out.lambda_max = lmax;
  out.lambda_min = lmin;
  out.condition_estimate = lmin > 0 ? lmax / lmin : 0;
}

namespace {

/// The right-hand sides −δ0ᵀWω_k (V×K) straight from the integer cochains, in raw MPFR, columns in
/// parallel: the same bits as −weighted_divergence(cochains_to_matrix(ω)) (each product w_e ω_e is
/// correctly rounded either way, and RNDN commutes with negation), without the E×K matrix.
DenseMatrixT<Mpfr> negative_divergence_of_cochains(const Complex& complex, const std::vector<Mpfr>& weights,
                                                   const std::vector<std::vector<std::int64_t>>& cochains) {
  const int K = static_cast<int>(cochains.size());
  DenseMatrixT<Mpfr> d = DenseMatrixT<Mpfr>::Zero(complex.num_vertices, K);
  const mpfr_prec_t prec = static_cast<mpfr_prec_t>(mpfr_precision_bits());
  parallel_for(K, harmonic_threads(), [&](int k) {
    mpfr_t t;
    mpfr_init2(t, prec);
    for (int e = 0; e < complex.num_edges(); ++e) {
      const int u = complex.edge_tail(e), v = complex.edge_head(e);
      // A zero term changes nothing (±0 added to a number, or to +0 in RNDN): the cochains live on
      // the few edges that cross their cycles.
      if (u == v || cochains[k][e] == 0) continue;
      mpfr_mul_si(t, weights[e].backend().data(), static_cast<long>(cochains[k][e]), MPFR_RNDN);
      mpfr_sub(d(v, k).backend().data(), d(v, k).backend().data(), t, MPFR_RNDN);
      mpfr_add(d(u, k).backend().data(), d(u, k).backend().data(), t, MPFR_RNDN);
    }
    mpfr_clear(t);
  });
  return d;
}

}  // namespace

template <class T>
HarmonicForms<T> harmonic_projection(const Complex& complex, const Geometry<T>& geometry,
                                     const std::vector<std::vector<std::int64_t>>& cochains,
                                     const HarmonicOptions& options) {
  const int E = complex.num_edges(), V = complex.num_vertices;
  HarmonicForms<T> out;
  HarmonicThreadScope thread_scope(resolved_threads(options.solver));
  const Eigen::Index K = static_cast<Eigen::Index>(cochains.size());
  for (Eigen::Index k = 0; k < K; ++k)
    if (static_cast<int>(cochains[k].size()) != E)
      throw Error(ErrorCode::usage, "cochain has the wrong number of edges", "cochain " + std::to_string(k));
  out.residual.assign(K, T(0));
  out.residual_in_u = Eigen::MatrixXd::Zero(V, K);
  if (K == 0 || V == 0) {
    out.forms = cochains_to_matrix<T>(cochains, E);
    out.potentials = DenseMatrixT<T>::Zero(V, K);
    return out;
  }
  auto stage = [&](const char* name, Clock::time_point t0) {
    const double s = seconds_since(t0);
    if (options.progress) options.progress(name, s);
    return s;
  };
  // Memory order (the MPFR data are the bulk at millions of faces): the T weights of L live only
  // until the factorization (the solver keeps its own copy; the condition estimate needs doubles),
  // the right-hand sides only until the solve, and the E×K forms are built after the solver is gone.
  WeightedLaplacian<double> Ld;
  auto t0 = Clock::now();
  auto solver = make_spd_solver<T>(options.solver, V);
  {
    WeightedLaplacian<T> L = make_laplacian(complex, geometry, 0);
    solver->factor(L);
    Ld.num_vertices = L.num_vertices;
    Ld.pinned = L.pinned;
    Ld.weights.resize(L.weights.size());
    for (std::size_t e = 0; e < L.weights.size(); ++e) Ld.weights[e] = to_double(L.weights[e]);
    Ld.edges = std::move(L.edges);
  }
  stage("factor", t0);
  t0 = Clock::now();
  {
    DenseMatrixT<T> rhs;
    if constexpr (is_mpfr<T>)
      rhs = negative_divergence_of_cochains(complex, geometry.weight, cochains);
    else
      rhs = -weighted_divergence<T>(complex, geometry.weight, cochains_to_matrix<T>(cochains, E));
    out.potentials = solver->solve(rhs);
  }
  stage("solves", t0);
  out.solve = solver->report();  // before the condition estimate's extra solves
  if (options.estimate_condition) {
    t0 = Clock::now();
    estimate_condition(Ld, *solver, options, out);
    out.condition_seconds = stage("condition", t0);
  }
  solver.reset();
  Ld = WeightedLaplacian<double>{};
  if constexpr (is_mpfr<T>) {
    // h_k = ω_k + δ0 f_k and its harmonicity residual, column by column in raw MPFR (compact
    // per-column scratch instead of V×K matrices of Boost numbers).
    const mpfr_prec_t prec = static_cast<mpfr_prec_t>(mpfr_precision_bits());
    out.forms.resize(E, K);
    parallel_for(static_cast<int>(K), harmonic_threads(), [&](int k) {
      mpfr_t t;
      mpfr_init2(t, prec);
      for (int e = 0; e < E; ++e) {
        const int u = complex.edge_tail(e), v = complex.edge_head(e);
        mpfr_ptr h = out.forms(e, k).backend().data();
        if (cochains[k][e] == 0) {  // fl(t) directly: the same bits as fl(fl(t) + 0)
          mpfr_sub(h, out.potentials(v, k).backend().data(), out.potentials(u, k).backend().data(), MPFR_RNDN);
          continue;
        }
        mpfr_sub(t, out.potentials(v, k).backend().data(), out.potentials(u, k).backend().data(), MPFR_RNDN);
        mpfr_add_si(h, t, static_cast<long>(cochains[k][e]), MPFR_RNDN);  // = fl(ω + t), ω exact
      }
      // The residual in T; the scale it is measured against (Σ |w_e h_e| at each vertex) in double,
      // which is ample for a normaliser.
      CompactMpfrArray div(V, prec);
      std::vector<double> scale(V, 0.0);
      for (int e = 0; e < E; ++e) {
        const int u = complex.edge_tail(e), v = complex.edge_head(e);
        if (u == v) continue;
        mpfr_mul(t, geometry.weight[e].backend().data(), out.forms(e, k).backend().data(), MPFR_RNDN);
        mpfr_add(div.ptr(v), div.ptr(v), t, MPFR_RNDN);
        mpfr_sub(div.ptr(u), div.ptr(u), t, MPFR_RNDN);
        const double a = std::fabs(mpfr_get_d(t, MPFR_RNDN));
        scale[u] += a;
        scale[v] += a;
      }
      const long bits = static_cast<long>(ScalarTraits<T>::bits());  // u = 2^-bits
      for (int u = 0; u < V; ++u) {
        mpfr_mul_2si(t, div.ptr(u), bits, MPFR_RNDN);  // exact
        out.residual_in_u(u, k) = std::fabs(mpfr_get_d(t, MPFR_RNDA));
      }
      int num = 0;
      for (int u = 1; u < V; ++u)
        if (mpfr_cmpabs(div.ptr(u), div.ptr(num)) > 0) num = u;
      const double d = *std::max_element(scale.begin(), scale.end());
      T n = div.get(num);
      n = abs_s(n);
      out.residual[k] = d > 0 ? T(n / T(d)) : n;
      mpfr_clear(t);
    });
    for (Eigen::Index k = 0; k < K; ++k)
      if (out.residual[k] > out.max_residual) out.max_residual = out.residual[k];
  } else {
    out.forms = cochains_to_matrix<T>(cochains, E);
    for (int e = 0; e < E; ++e) {
      int u = complex.edge_tail(e), v = complex.edge_head(e);
      for (Eigen::Index k = 0; k < K; ++k)
        out.forms(e, k) += out.potentials(v, k) - out.potentials(u, k);
    }
    // Harmonicity residual relative to the size of the terms that cancel at each vertex.
    DenseMatrixT<T> div = weighted_divergence<T>(complex, geometry.weight, out.forms);
    DenseMatrixT<T> scale = DenseMatrixT<T>::Zero(V, K);
    for (int e = 0; e < E; ++e) {
      int u = complex.edge_tail(e), v = complex.edge_head(e);
      if (u == v) continue;
      for (Eigen::Index k = 0; k < K; ++k) {
        T t = abs_s(T(geometry.weight[e] * out.forms(e, k)));
        scale(u, k) += t;
        scale(v, k) += t;
      }
    }
    const T inverse_u = T(1) / unit_roundoff<T>();  // a power of two: exact
    for (Eigen::Index k = 0; k < K; ++k)
      for (int u = 0; u < V; ++u) out.residual_in_u(u, k) = std::fabs(to_double(T(div(u, k) * inverse_u)));
    for (Eigen::Index k = 0; k < K; ++k) {
      T num = 0, den = 0;
      for (int u = 0; u < V; ++u) {
        if (abs_s(T(div(u, k))) > num) num = abs_s(T(div(u, k)));
        if (scale(u, k) > den) den = scale(u, k);
      }
      out.residual[k] = den > 0 ? num / den : num;
      if (out.residual[k] > out.max_residual) out.max_residual = out.residual[k];
    }
  }
  return out;
}

#define PM_X(T)                                                                               \
  template WeightedLaplacian<T> make_laplacian<T>(const Complex&, const Geometry<T>&, int);   \
  template DenseMatrixT<T> cochains_to_matrix<T>(const std::vector<std::vector<std::int64_t>>&, \
                                                 int);                                        \
  template DenseMatrixT<T> weighted_divergence<T>(const Complex&, const std::vector<T>&,      \
                                                  const DenseMatrixT<T>&);                    \
  template DenseMatrixT<T> energy_matrix<T>(const std::vector<T>&, const DenseMatrixT<T>&);   \
  template HarmonicForms<T> harmonic_projection<T>(                                           \
      const Complex&, const Geometry<T>&, const std::vector<std::vector<std::int64_t>>&,      \
      const HarmonicOptions&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
