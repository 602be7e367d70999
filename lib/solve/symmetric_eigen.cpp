#include "solve/symmetric_eigen.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "core/error.hpp"
#include "solve/scalar.hpp"

namespace pm {

template <class T>
SymmetricEigen<T> symmetric_eigen(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& A0) {
  using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  const Eigen::Index n = A0.rows();
  Mat A = (A0 + A0.transpose()) / T(2);
  Mat V = Mat::Identity(n, n);
  const T u = unit_roundoff<T>();
  // Each rotation leaves off-diagonal rounding of order u·|A| behind, so "off <= u·scale" can be
  // out of reach at some precisions: stop at a small multiple 4n·u, or once the off-diagonal
  // mass is below 10^6·tol·scale and a sweep no longer reduces it (convergence is quadratic).
  const T tol = u * T(4 * (n + 1));
  T previous_off = -1;
  const int max_sweeps = 100 + 2 * ScalarTraits<T>::bits();
  for (int sweep = 0;; ++sweep) {
    T off = 0, scale = 0;
    for (Eigen::Index p = 0; p < n; ++p) {
      if (abs_s(T(A(p, p))) > scale) scale = abs_s(T(A(p, p)));
      for (Eigen::Index q = p + 1; q < n; ++q)
        if (abs_s(T(A(p, q))) > off) off = abs_s(T(A(p, q)));
    }
    if (off == 0 || off <= tol * scale) break;
    if (previous_off >= 0 && off >= previous_off && off <= T(1000000) * tol * scale) break;
    previous_off = off;
    // Convergence is usually quadratic, but on nearly paired spectra (−M² of the energy method
    // under a small perturbation) it was observed to be linear with ratio 1/2 per sweep, one bit
    // per sweep: allow 2 sweeps per bit of precision beyond the usual 100 (proofs/period-matrix.md
    // §7, test "jacobi: genus-3 Gram matrix at 512 bits (the Jacobi failure)"). A sweep of the
    // 2g×2g matrices here costs O(g³), so the cap costs nothing when it is not reached.
    if (sweep >= max_sweeps)
      throw Error(ErrorCode::numerical_failure,
                  "Jacobi eigensolver did not converge in " + std::to_string(max_sweeps) + " sweeps");
    for (Eigen::Index p = 0; p < n; ++p)
      for (Eigen::Index q = p + 1; q < n; ++q) {
        const T apq = A(p, q);
        if (apq == 0) continue;
        // Rotation annihilating A(p,q): t = tan φ, the smaller root of t² + 2θt − 1 = 0.
        const T theta = (A(q, q) - A(p, p)) / (2 * apq);
        T t = T(1) / (abs_s(theta) + sqrt_s(theta * theta + 1));
        if (theta < 0) t = -t;
        const T c = T(1) / sqrt_s(t * t + 1), s = t * c;
        for (Eigen::Index k = 0; k < n; ++k) {  // columns p, q
          const T akp = A(k, p), akq = A(k, q);
          A(k, p) = c * akp - s * akq;
          A(k, q) = s * akp + c * akq;
        }
        for (Eigen::Index k = 0; k < n; ++k) {  // rows p, q
          const T apk = A(p, k), aqk = A(q, k);
          A(p, k) = c * apk - s * aqk;
          A(q, k) = s * apk + c * aqk;
        }
        A(p, q) = 0;
        A(q, p) = 0;
        for (Eigen::Index k = 0; k < n; ++k) {
          const T vkp = V(k, p), vkq = V(k, q);
          V(k, p) = c * vkp - s * vkq;
          V(k, q) = s * vkp + c * vkq;
        }
      }
  }
  std::vector<Eigen::Index> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index i, Eigen::Index j) { return A(i, i) < A(j, j); });
  SymmetricEigen<T> r;
  r.values.resize(n);
  r.vectors.resize(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    r.values(k) = A(order[k], order[k]);
    r.vectors.col(k) = V.col(order[k]);
  }
  return r;
}

template <class T>
std::vector<T> symmetric_eigenvalues(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& A) {
  std::vector<T> out;
  if (A.rows() == 0) return out;
  SymmetricEigen<T> es = symmetric_eigen<T>(A);
  for (Eigen::Index i = 0; i < A.rows(); ++i) out.push_back(es.values(i));
  return out;
}

#define PM_X(T)                                                                                     \
  template SymmetricEigen<T> symmetric_eigen<T>(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&); \
  template std::vector<T> symmetric_eigenvalues<T>(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
