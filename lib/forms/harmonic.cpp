#include "forms/harmonic.hpp"

#include <string>

#include "core/error.hpp"
#include "solve/scalar.hpp"

namespace pm {

template <class T>
WeightedLaplacian<T> make_laplacian(const Complex& complex, const Geometry<T>& geometry,
                                    int pinned) {
  WeightedLaplacian<T> L;
  L.num_vertices = complex.num_vertices;
  L.pinned = pinned;
  for (int e = 0; e < complex.num_edges(); ++e) {
    int u = complex.edge_tail(e), v = complex.edge_head(e);
    if (u == v) continue;
    L.edges.push_back({u, v});
    L.weights.push_back(geometry.weight[e]);
  }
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
  for (Eigen::Index e = 0; e < forms.rows(); ++e)
    for (Eigen::Index k = 0; k < K; ++k) {
      T wk = weights[e] * forms(e, k);
      for (Eigen::Index l = k; l < K; ++l) H(k, l) += wk * forms(e, l);
    }
  for (Eigen::Index k = 0; k < K; ++k)
    for (Eigen::Index l = 0; l < k; ++l) H(k, l) = H(l, k);
  return H;
}

// Power iteration for λmax of the pinned Laplacian and inverse iteration (with the factor) for
// λmin; deterministic start vectors. Rayleigh quotients are lower/upper estimates respectively.
template <class T>
static void estimate_condition(const WeightedLaplacian<T>& L, SpdSolver<T>& solver, int iters,
                               HarmonicForms<T>& out) {
  const int n = L.num_vertices;
  if (n < 2) return;
  auto normalize = [&](DenseMatrixT<T>& x) {
    x(L.pinned, 0) = 0;
    T s = 0;
    for (int i = 0; i < n; ++i) s += x(i, 0) * x(i, 0);
    s = sqrt_s(s);
    if (s > 0) x /= s;
  };
  auto dot = [&](const DenseMatrixT<T>& a, const DenseMatrixT<T>& b) {
    T s = 0;
    for (int i = 0; i < n; ++i)
      if (i != L.pinned) s += a(i, 0) * b(i, 0);
    return s;
  };
  DenseMatrixT<T> x(n, 1);
  for (int i = 0; i < n; ++i) x(i, 0) = T((i * 7919) % 1009 + 1) / 1009 - T(1) / 2;
  normalize(x);
  T lmax = 0;
  for (int it = 0; it < iters; ++it) {
    DenseMatrixT<T> y = L.apply(x);
    y(L.pinned, 0) = 0;
    lmax = dot(x, y);
    x = y;
    normalize(x);
  }
  DenseMatrixT<T> z(n, 1);
  for (int i = 0; i < n; ++i) z(i, 0) = T(1) + T(i % 13) / 100;
  normalize(z);
  T lmin = 0;
  for (int it = 0; it < iters; ++it) {
    DenseMatrixT<T> y = solver.solve(z);
    T q = dot(z, y);  // ≈ 1/λmin
    if (q > 0) lmin = T(1) / q;
    z = y;
    normalize(z);
  }
  out.lambda_max = to_double(lmax);
  out.lambda_min = to_double(lmin);
  out.condition_estimate = out.lambda_min > 0 ? out.lambda_max / out.lambda_min : 0;
}

template <class T>
HarmonicForms<T> harmonic_projection(const Complex& complex, const Geometry<T>& geometry,
                                     const std::vector<std::vector<std::int64_t>>& cochains,
                                     const HarmonicOptions& options) {
  const int E = complex.num_edges(), V = complex.num_vertices;
  HarmonicForms<T> out;
  DenseMatrixT<T> omega = cochains_to_matrix<T>(cochains, E);
  const Eigen::Index K = omega.cols();
  out.residual.assign(K, T(0));
  if (K == 0 || V == 0) {
    out.forms = omega;
    out.potentials = DenseMatrixT<T>::Zero(V, K);
    return out;
  }
  WeightedLaplacian<T> L = make_laplacian(complex, geometry, 0);
  auto solver = make_spd_solver<T>(options.solver, V);
  solver->factor(L);
  DenseMatrixT<T> rhs = -weighted_divergence<T>(complex, geometry.weight, omega);
  out.potentials = solver->solve(rhs);
  out.forms = omega;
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
  for (Eigen::Index k = 0; k < K; ++k) {
    T num = 0, den = 0;
    for (int u = 0; u < V; ++u) {
      if (abs_s(T(div(u, k))) > num) num = abs_s(T(div(u, k)));
      if (scale(u, k) > den) den = scale(u, k);
    }
    out.residual[k] = den > 0 ? num / den : num;
    if (out.residual[k] > out.max_residual) out.max_residual = out.residual[k];
  }
  out.solve = solver->report();  // before the condition estimate's extra solves
  if (options.estimate_condition)
    estimate_condition(L, *solver, options.condition_iterations, out);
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
