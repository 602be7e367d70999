#include "reduce/lattice.hpp"

#include <algorithm>
#include <functional>
#include <string>

#include "core/error.hpp"
#include "homology/integer_matrix.hpp"
#include "solve/scalar.hpp"

namespace pm {

bool is_primitive_system(const IntMatrix& columns) {
  const int n = static_cast<int>(columns.rows()), k = static_cast<int>(columns.cols());
  if (k > n || k == 0) return k == 0;
  // gcd of all k×k minors (row subsets in lexicographic order).
  std::vector<int> rows(k);
  for (int i = 0; i < k; ++i) rows[i] = i;
  BigInt g = 0;
  for (;;) {
    IntMatrix sub(k, k);
    for (int i = 0; i < k; ++i) sub.row(i) = columns.row(rows[i]);
    BigInt d = abs(exact_determinant(sub));
    g = gcd(g, d);
    if (g == 1) return true;
    int i = k - 1;
    while (i >= 0 && rows[i] == n - k + i) --i;
    if (i < 0) break;
    ++rows[i];
    for (int j = i + 1; j < k; ++j) rows[j] = rows[j - 1] + 1;
  }
  return g == 1;
}

template <class T>
std::vector<IntVector> short_vectors(const RealMatrix<T>& G, const T& bound,
                                     std::size_t max_count) {
  const int n = static_cast<int>(G.rows());
  Eigen::LLT<RealMatrix<T>> llt(G);
  if (llt.info() != Eigen::Success)
    throw Error(ErrorCode::numerical_failure, "short_vectors: the form is not positive definite");
  RealMatrix<T> R = llt.matrixU();  // G = Rᵀ R
  for (int i = 0; i < n; ++i)
    if (!(R(i, i) > 0))
      throw Error(ErrorCode::numerical_failure, "short_vectors: the form is not positive definite");
  const T slack = T(1) + T(1) / T(1 << 20);
  const T budget0 = bound * slack;
  std::vector<IntVector> out;
  IntVector v = IntVector::Zero(n);
  std::vector<T> rem(n + 1);
  rem[n] = budget0;
  // Recursion over coordinates n-1 .. 0: Σ_i R_ii² (v_i - c_i)² ≤ budget, c_i = -Σ_{j>i} R_ij v_j / R_ii.
  std::function<void(int)> rec = [&](int i) {
    if (i < 0) {
      bool nonzero = false;
      for (int k = 0; k < n; ++k) nonzero = nonzero || v(k) != 0;
      if (!nonzero) return;
      T norm = 0;
      for (int a = 0; a < n; ++a) {
        if (v(a) == 0) continue;
        T row = 0;
        for (int b = 0; b < n; ++b)
          if (v(b) != 0) row += G(a, b) * T(static_cast<long long>(v(b)));
        norm += T(static_cast<long long>(v(a))) * row;
      }
      if (norm <= bound) {
        if (out.size() >= max_count)
          throw Error(ErrorCode::numerical_failure,
                      "short_vectors: more than " + std::to_string(max_count) +
                          " lattice vectors within the bound");
        out.push_back(v);
      }
      return;
    }
    T s = 0;
    for (int j = i + 1; j < n; ++j)
      if (v(j) != 0) s += R(i, j) * T(static_cast<long long>(v(j)));
    T center = -s / R(i, i);
    if (rem[i + 1] < 0) return;
    T radius = sqrt_s(rem[i + 1]) / R(i, i) * slack;
    T lo_t = center - radius, hi_t = center + radius;
    if (abs_s(lo_t) > T(1LL << 31) || abs_s(hi_t) > T(1LL << 31))
      throw Error(ErrorCode::numerical_failure, "short_vectors: coordinates beyond 2^31");
    std::int64_t lo = nearest_integer(lo_t) - 1, hi = nearest_integer(hi_t) + 1;
    for (std::int64_t x = lo; x <= hi; ++x) {
      T d = T(static_cast<long long>(x)) - center;
      T used = R(i, i) * R(i, i) * d * d;
      if (used > rem[i + 1]) continue;
      rem[i] = rem[i + 1] - used;
      v(i) = x;
      rec(i - 1);
    }
    v(i) = 0;
  };
  rec(n - 1);
  return out;
}

template <class T>
IntMatrix lll_reduce(const RealMatrix<T>& G0) {
  const int n = static_cast<int>(G0.rows());
  IntMatrix U = IntMatrix::Identity(n, n);
  if (n <= 1) return U;
  const T delta = T(99) / T(100);
  RealMatrix<T> G = G0;
  auto update_gram = [&]() { G = to_real<T>(U).transpose() * G0 * to_real<T>(U); };
  // Gram–Schmidt data from the Gram matrix: mu (strictly lower), Bn (squared GS norms).
  RealMatrix<T> mu(n, n);
  std::vector<T> Bn(n);
  auto gso = [&]() {
    RealMatrix<T> r = RealMatrix<T>::Zero(n, n);  // r_ij = <b_i, b*_j>
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < i; ++j) {
        T s = G(i, j);
        for (int k = 0; k < j; ++k) s -= mu(j, k) * r(i, k);
        r(i, j) = s;
        mu(i, j) = s / Bn[j];
      }
      T s = G(i, i);
      for (int k = 0; k < i; ++k) s -= mu(i, k) * r(i, k);
      Bn[i] = s;
      if (!(Bn[i] > 0))
        throw Error(ErrorCode::numerical_failure, "LLL: the form is not positive definite");
    }
  };
  gso();
  int k = 1, steps = 0;
  while (k < n) {
    if (++steps > 100000) throw Error(ErrorCode::numerical_failure, "LLL: iteration cap reached");
    for (int j = k - 1; j >= 0; --j) {
      std::int64_t q = nearest_integer(mu(k, j));
      if (q != 0) {
        for (int r = 0; r < n; ++r) {
          std::int64_t p;
          if (__builtin_mul_overflow(q, U(r, j), &p) || __builtin_sub_overflow(U(r, k), p, &U(r, k)))
            throw Error(ErrorCode::numerical_failure, "LLL: integer overflow");
        }
        update_gram();
        gso();
      }
    }
    if (Bn[k] < (delta - mu(k, k - 1) * mu(k, k - 1)) * Bn[k - 1]) {
      U.col(k).swap(U.col(k - 1));
      update_gram();
      gso();
      k = std::max(1, k - 1);
    } else {
      ++k;
    }
  }
  return U;
}

template <class T>
IntMatrix minkowski_reduce(const RealMatrix<T>& G, int max_exact_dimension) {
  const int n = static_cast<int>(G.rows());
  IntMatrix U0 = lll_reduce<T>(G);
  if (n <= 1 || n > max_exact_dimension) return U0;
  RealMatrix<T> G1 = to_real<T>(U0).transpose() * G * to_real<T>(U0);
  auto norm_of = [&](const IntVector& v) {
    RealMatrix<T> vr = to_real<T>(IntMatrix(v));
    return T((vr.transpose() * G1 * vr)(0, 0));
  };
  T bound = 0;
  for (int i = 0; i < n; ++i) bound = std::max(bound, G1(i, i));
  std::vector<IntVector> pool = short_vectors<T>(G1, bound);
  IntMatrix chosen(n, 0);
  for (int k = 0; k < n; ++k) {
    for (int attempt = 0;; ++attempt) {
      int best = -1;
      T best_norm = 0;
      for (std::size_t c = 0; c < pool.size(); ++c) {
        const IntVector& v = pool[c];
        int first = 0;
        while (first < n && v(first) == 0) ++first;
        if (first == n || v(first) < 0) continue;  // one of ±v
        T nv = norm_of(v);
        if (best >= 0 && !(nv < best_norm)) continue;
        IntMatrix trial(n, k + 1);
        trial.leftCols(k) = chosen;
        trial.col(k) = v;
        if (!is_primitive_system(trial)) continue;
        best = static_cast<int>(c);
        best_norm = nv;
      }
      if (best >= 0) {
        IntMatrix next(n, k + 1);
        next.leftCols(k) = chosen;
        next.col(k) = pool[best];
        chosen = next;
        break;
      }
      if (attempt > 40) throw Error(ErrorCode::numerical_failure, "Minkowski reduction failed");
      bound *= 2;
      pool = short_vectors<T>(G1, bound);
    }
  }
  // Sign convention y_{k,k+1} ≥ 0.
  for (int k = 0; k + 1 < n; ++k) {
    RealMatrix<T> cr = to_real<T>(chosen);
    RealMatrix<T> Y = cr.transpose() * G1 * cr;
    if (Y(k, k + 1) < 0) chosen.col(k + 1) = -chosen.col(k + 1);
  }
  BigInt det = exact_determinant(chosen);
  if (det != 1 && det != -1)
    throw Error(ErrorCode::internal, "Minkowski reduction produced a non-unimodular basis");
  return multiply_exact(U0, chosen);
}

#define PM_X(T)                                                                          \
  template std::vector<IntVector> short_vectors<T>(const RealMatrix<T>&, const T&,       \
                                                   std::size_t);                         \
  template IntMatrix lll_reduce<T>(const RealMatrix<T>&);                                \
  template IntMatrix minkowski_reduce<T>(const RealMatrix<T>&, int);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
