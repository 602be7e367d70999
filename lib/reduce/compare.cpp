#include "reduce/compare.hpp"

#include <algorithm>
#include <functional>
#include <string>

#include "core/error.hpp"
#include "reduce/lattice.hpp"
#include "solve/scalar.hpp"
#include "reduce/siegel.hpp"

namespace pm {

template <class T>
T pair_distance(const ComplexMatrix<T>& omega, const ComplexMatrix<T>& omega_prime) {
  if (omega.rows() != omega_prime.rows())
    throw Error(ErrorCode::usage, "pair_distance: the genera differ");
  RealMatrix<T> Q = riemann_form(omega), Qp = riemann_form(omega_prime);
  Eigen::LLT<RealMatrix<T>> llt(Qp);
  if (llt.info() != Eigen::Success)
    throw Error(ErrorCode::numerical_failure, "pair_distance: Riemann form not positive definite");
  RealMatrix<T> L = llt.matrixL();
  RealMatrix<T> Z = L.template triangularView<Eigen::Lower>().solve(Q);  // L⁻¹Q
  RealMatrix<T> Zt = Z.transpose();                                        // Q L⁻ᵀ
  RealMatrix<T> C = L.template triangularView<Eigen::Lower>().solve(Zt);  // L⁻¹ Q L⁻ᵀ
  C = (C + C.transpose()) / T(2);
  std::vector<T> ev = symmetric_eigenvalues<T>(C);
  T lo = ev.front(), hi = ev.back();
  if (!(lo > 0)) throw Error(ErrorCode::numerical_failure, "pair_distance: non-positive eigenvalue");
  return std::max(log_s(hi), -log_s(lo));
}

template <class T>
std::vector<std::pair<IntMatrix, T>> find_symplectic_matches(const ComplexMatrix<T>& omega1,
                                                             const ComplexMatrix<T>& omega2,
                                                             const T& radius,
                                                             long long max_nodes,
                                                             long long* nodes_out) {
  const int g = omega1.rows(), n = 2 * g;
  if (omega2.rows() != g) throw Error(ErrorCode::usage, "the period matrices have different genera");
  const RealMatrix<T> Q1 = riemann_form(omega1), Q2 = riemann_form(omega2);
  const IntMatrix J = symplectic_j(g);
  const T eps = (exp_s(radius) - 1) * (T(1) + T(1) / 1024) + 1024 * unit_roundoff<T>();
  // The Lagrangian half (a-cycles 0..g-1 or b-cycles g..2g-1) whose target norms are smaller.
  T max_a = 0, max_b = 0;
  for (int i = 0; i < g; ++i) {
    max_a = std::max(max_a, Q2(i, i));
    max_b = std::max(max_b, Q2(g + i, g + i));
  }
  const bool use_a = !(max_b < max_a);
  std::vector<int> half, other;
  for (int i = 0; i < g; ++i) {
    half.push_back(use_a ? i : g + i);
    other.push_back(use_a ? g + i : i);
  }
  const std::vector<IntVector> pool = short_vectors<T>(Q1, (use_a ? max_a : max_b) * (1 + eps));
  std::vector<RealMatrix<T>> pool_q(pool.size());  // Q1 v
  std::vector<T> pool_norm(pool.size());
  for (std::size_t c = 0; c < pool.size(); ++c) {
    RealMatrix<T> vr = to_real<T>(IntMatrix(pool[c]));
    pool_q[c] = Q1 * vr;
    pool_norm[c] = (vr.transpose() * pool_q[c])(0, 0);
  }
  std::vector<std::vector<int>> candidates(g);
  for (int t = 0; t < g; ++t) {
    const T target = Q2(half[t], half[t]);
    for (std::size_t c = 0; c < pool.size(); ++c) {
      if (abs_s(pool_norm[c] - target) > eps * target) continue;
      if (t == 0) {  // one of ±P: the first image has its first nonzero entry positive
        int first = 0;
        while (first < n && pool[c](first) == 0) ++first;
        if (pool[c](first) < 0) continue;
      }
      candidates[t].push_back(static_cast<int>(c));
    }
  }
  std::vector<std::pair<IntMatrix, T>> found;
  std::vector<int> pick(g, -1);
  long long nodes = 0;
  auto pairing = [&](const IntVector& x, const IntVector& y) {  // xᵀ J y
    std::int64_t s = 0;
    for (int k = 0; k < g; ++k) s += x(k) * y(g + k) - x(g + k) * y(k);
    return s;
  };
  auto complete = [&]() {
    // Solve for the images of the other half: (Q1 p_s)ᵀ x = Q2(h_s, k), (p_sᵀ J) x = J(h_s, k).
    RealMatrix<T> sys(n, n), rhs(n, g);
    for (int s = 0; s < g; ++s) {
      const IntVector& p = pool[pick[s]];
      for (int k = 0; k < n; ++k) sys(s, k) = pool_q[pick[s]](k, 0);
      IntVector pj = (p.transpose() * J).transpose();
      for (int k = 0; k < n; ++k) sys(g + s, k) = T(static_cast<long long>(pj(k)));
      for (int t = 0; t < g; ++t) {
        rhs(s, t) = Q2(half[s], other[t]);
        rhs(g + s, t) = T(static_cast<long long>(J(half[s], other[t])));
      }
    }
    Eigen::FullPivLU<RealMatrix<T>> lu(sys);
    if (!lu.isInvertible()) return;
    RealMatrix<T> x = lu.solve(rhs);
    IntMatrix P(n, n);
    for (int s = 0; s < g; ++s) P.col(half[s]) = pool[pick[s]];
    for (int t = 0; t < g; ++t)
      for (int k = 0; k < n; ++k) {
        if (!(abs_s(x(k, t)) < T(1LL << 40))) return;
        P(k, other[t]) = nearest_integer(x(k, t));
      }
    if (!is_symplectic(P)) return;
    IntMatrix M = P.transpose();
    ComplexMatrix<T> image = apply_symplectic<T>(M, omega1);
    T rho = pair_distance(image, omega2);
    if (rho <= radius) found.emplace_back(M, rho);
  };
  std::function<void(int)> search = [&](int t) {
    if (t == g) {
      complete();
      return;
    }
    for (int c : candidates[t]) {
      if (++nodes > max_nodes)
        throw Error(ErrorCode::numerical_failure,
                    "equivalence search exceeded " + std::to_string(max_nodes) + " nodes");
      const IntVector& p = pool[c];
      bool ok = true;
      for (int s = 0; s < t && ok; ++s) {
        const IntVector& q = pool[pick[s]];
        if (pairing(q, p) != J(half[s], half[t])) ok = false;
        if (!ok) break;
        RealMatrix<T> pr = to_real<T>(IntMatrix(p));
        T ip = (pool_q[pick[s]].transpose() * pr)(0, 0);
        T target = Q2(half[s], half[t]);
        if (abs_s(ip - target) > eps * sqrt_s(Q2(half[s], half[s]) * Q2(half[t], half[t])))
          ok = false;
      }
      if (!ok) continue;
      pick[t] = c;
      search(t + 1);
    }
    pick[t] = -1;
  };
  search(0);
  if (nodes_out) *nodes_out += nodes;
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& a, const auto& b) { return a.second < b.second; });
  return found;
}

template <class T>
CompareResult<T> compare_period_matrices(const ComplexMatrix<T>& omega1,
                                         const ComplexMatrix<T>& omega2, const T& tol,
                                         const CompareOptions& options) {
  check_riemann_matrix(omega1);
  check_riemann_matrix(omega2);
  if (omega1.rows() != omega2.rows())
    throw Error(ErrorCode::usage, "the period matrices have different genera",
                "g = " + std::to_string(omega1.rows()) + " and " + std::to_string(omega2.rows()));
  if (!(tol > 0)) throw Error(ErrorCode::usage, "the tolerance must be positive");
  const int g = omega1.rows();
  const T radius = std::max(tol, T(options.search_radius));
  CompareResult<T> res;
  res.genus = g;
  SiegelResult<T> s1 = siegel_reduce(omega1);
  SiegelResult<T> s1m = siegel_reduce(mirror_image(omega1));
  SiegelResult<T> s2 = siegel_reduce(omega2);
  const IntMatrix back = symplectic_inverse(s2.transform);
  auto direct = find_symplectic_matches<T>(s1.reduced, s2.reduced, radius, options.max_nodes,
                                           &res.nodes);
  auto mirrored = find_symplectic_matches<T>(s1m.reduced, s2.reduced, radius, options.max_nodes,
                                             &res.nodes);
  auto total = [&](const IntMatrix& m, const IntMatrix& first) {
    IntMatrix t = multiply_exact(back, multiply_exact(m, first));
    if (!is_symplectic(t)) throw Error(ErrorCode::internal, "composed transform is not symplectic");
    return t;
  };
  res.direct_lower_bound = direct.empty();
  res.direct_distance = direct.empty() ? radius : direct.front().second;
  res.mirror_lower_bound = mirrored.empty();
  res.mirror_distance = mirrored.empty() ? radius : mirrored.front().second;
  const bool direct_ok = !direct.empty() && direct.front().second <= tol;
  const bool mirror_ok = !mirrored.empty() && mirrored.front().second <= tol;
  if (direct_ok || !mirror_ok) {
    res.equivalent = direct_ok;
    res.mirror = false;
    if (!direct.empty()) res.transform = total(direct.front().first, s1.transform);
    res.distance = res.direct_distance;
    res.distance_is_lower_bound = res.direct_lower_bound;
  } else {
    res.equivalent = true;
    res.mirror = true;
    res.transform = total(mirrored.front().first, s1m.transform);
    res.distance = res.mirror_distance;
    res.distance_is_lower_bound = false;
  }
  if (g == 1) {
    res.has_j = true;
    res.j1 = j_invariant<T>(omega1.re(0, 0), omega1.im(0, 0));
    res.j2 = j_invariant<T>(omega2.re(0, 0), omega2.im(0, 0));
    T dr = res.j1.re - res.j2.re, di = res.j1.im - res.j2.im, mi = -res.j1.im - res.j2.im;
    res.j_difference = sqrt_s(dr * dr + di * di);
    res.mirror_j_difference = sqrt_s(dr * dr + mi * mi);
  }
  return res;
}

template <class T>
ComplexMatrix<T> period_matrix_from_text(const PeriodMatrixText& text) {
  const int g = text.genus();
  ComplexMatrix<T> m;
  m.re.resize(g, g);
  m.im.resize(g, g);
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      m.re(i, j) = parse_scalar<T>(text.re[i][j]);
      m.im(i, j) = parse_scalar<T>(text.im[i][j]);
    }
  return m;
}

template <class T>
CompareResult<T> compare_period_matrix_text(const PeriodMatrixText& a, const PeriodMatrixText& b,
                                            const std::string& tol,
                                            const CompareOptions& options) {
  return compare_period_matrices<T>(period_matrix_from_text<T>(a), period_matrix_from_text<T>(b),
                                    parse_scalar<T>(tol), options);
}

#define PM_X(T)                                                                              \
  template T pair_distance<T>(const ComplexMatrix<T>&, const ComplexMatrix<T>&);             \
  template std::vector<std::pair<IntMatrix, T>> find_symplectic_matches<T>(                  \
      const ComplexMatrix<T>&, const ComplexMatrix<T>&, const T&, long long, long long*);    \
  template CompareResult<T> compare_period_matrices<T>(                                      \
      const ComplexMatrix<T>&, const ComplexMatrix<T>&, const T&, const CompareOptions&);    \
  template ComplexMatrix<T> period_matrix_from_text<T>(const PeriodMatrixText&);             \
  template CompareResult<T> compare_period_matrix_text<T>(                                   \
      const PeriodMatrixText&, const PeriodMatrixText&, const std::string&,                  \
      const CompareOptions&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
