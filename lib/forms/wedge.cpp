#include "forms/wedge.hpp"

#include <type_traits>
#include <vector>

#include "solve/scalar.hpp"
#include "solve/threads.hpp"

namespace pm {

namespace {

/// W for Mpfr in raw MPFR: per face and pair one exactly rounded x0 y1 − x1 y0 (mpfr_fmms; Lemma 1),
/// faces in fixed blocks reduced in block order (bits independent of the thread count), the
/// division by 2 once at the end.
Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic> wedge_matrix_mpfr(
    const Complex& complex, const Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic>& forms) {
  const int K = static_cast<int>(forms.cols()), F = complex.num_faces();
  const int blocks = std::max(1, std::min(64, F));
  std::vector<std::vector<Mpfr>> partial(blocks, std::vector<Mpfr>(static_cast<size_t>(K) * K, Mpfr(0)));
  parallel_for(blocks, resolved_threads(SolverOptions{}), [&](int b) {
    const int f0 = static_cast<int>(static_cast<long long>(F) * b / blocks);
    const int f1 = static_cast<int>(static_cast<long long>(F) * (b + 1) / blocks);
    std::vector<Mpfr>& W = partial[b];
    Mpfr det;
    for (int f = f0; f < f1; ++f) {
      // With x_i = s_i h_i: x0 y1 − x1 y0 = s0 s1 (h0 h'1 − h1 h'0), and mpfr_fmms rounds once, so
      // subtracting the unsigned minor when s0 != s1 gives the signed one's bits (no copies).
      const int e0 = complex.he_edge[3 * f], e1 = complex.he_edge[3 * f + 1];
      const bool flip = complex.sign(3 * f) != complex.sign(3 * f + 1);
      for (int k = 0; k < K; ++k)
        for (int l = k + 1; l < K; ++l) {
          mpfr_ptr d = det.backend().data();
          mpfr_fmms(d, forms(e0, k).backend().data(), forms(e1, l).backend().data(), forms(e1, k).backend().data(),
                    forms(e0, l).backend().data(), MPFR_RNDN);
          mpfr_ptr w = W[static_cast<size_t>(k) * K + l].backend().data();
          if (flip)
            mpfr_sub(w, w, d, MPFR_RNDN);
          else
            mpfr_add(w, w, d, MPFR_RNDN);
        }
    }
  });
  Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic> out =
      Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic>::Zero(K, K);
  for (int b = 0; b < blocks; ++b)
    for (int k = 0; k < K; ++k)
      for (int l = k + 1; l < K; ++l) out(k, l) += partial[b][static_cast<size_t>(k) * K + l];
  for (int k = 0; k < K; ++k)
    for (int l = k + 1; l < K; ++l) {
      out(k, l) /= 2;
      out(l, k) = -out(k, l);
    }
  return out;
}

}  // namespace

template <class T>
T wedge_on_face(const T x[3], const T y[3]) {
  // Expansion of the 3x3 determinant along the row of ones.
  T det = (x[1] * y[2] - x[2] * y[1]) - (x[0] * y[2] - x[2] * y[0]) + (x[0] * y[1] - x[1] * y[0]);
  return det / 6;
}

template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> wedge_matrix(
    const Complex& complex, const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& forms) {
  if constexpr (std::is_same_v<T, Mpfr>) return wedge_matrix_mpfr(complex, forms);
  const Eigen::Index K = forms.cols();
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> W =
      Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Zero(K, K);
  // Lemma 1 (proofs/star-wedge.md §1): on closed cochains the face's value is (x0 y1 − x1 y0) / 2.
  std::vector<T> vals(2 * static_cast<size_t>(K));
  for (int f = 0; f < complex.num_faces(); ++f) {
    for (int i = 0; i < 2; ++i) {
      const int h = 3 * f + i;
      for (Eigen::Index k = 0; k < K; ++k) {
        const T& v = forms(complex.he_edge[h], k);
        vals[2 * k + i] = complex.sign(h) > 0 ? v : T(-v);
      }
    }
    for (Eigen::Index k = 0; k < K; ++k)
      for (Eigen::Index l = k + 1; l < K; ++l)
        W(k, l) += (vals[2 * k] * vals[2 * l + 1] - vals[2 * k + 1] * vals[2 * l]) / 2;
  }
  for (Eigen::Index k = 0; k < K; ++k)
    for (Eigen::Index l = 0; l < k; ++l) W(k, l) = -W(l, k);
  return W;
}

template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> standard_symplectic(int g) {
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> J =
      Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Zero(2 * g, 2 * g);
  for (int i = 0; i < g; ++i) {
    J(i, g + i) = 1;
    J(g + i, i) = -1;
  }
  return J;
}

#define PM_X(T)                                                                       \
  template T wedge_on_face<T>(const T[3], const T[3]);                                \
  template Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> wedge_matrix<T>(          \
      const Complex&, const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&);       \
  template Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> standard_symplectic<T>(int);
PM_INSTANTIATE_ALL_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
