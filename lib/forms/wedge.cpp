#include "forms/wedge.hpp"

#include "solve/scalar.hpp"

namespace pm {

template <class T>
T wedge_on_face(const T x[3], const T y[3]) {
  // Expansion of the 3x3 determinant along the row of ones.
  T det = (x[1] * y[2] - x[2] * y[1]) - (x[0] * y[2] - x[2] * y[0]) + (x[0] * y[1] - x[1] * y[0]);
  return det / 6;
}

template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> wedge_matrix(
    const Complex& complex, const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& forms) {
  const Eigen::Index K = forms.cols();
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> W =
      Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Zero(K, K);
  std::vector<T> vals(3 * static_cast<size_t>(K));
  for (int f = 0; f < complex.num_faces(); ++f) {
    for (int i = 0; i < 3; ++i) {
      int h = 3 * f + i;
      int s = complex.sign(h);
      for (Eigen::Index k = 0; k < K; ++k) {
        T v = forms(complex.he_edge[h], k);
        vals[3 * k + i] = s > 0 ? v : T(-v);
      }
    }
    for (Eigen::Index k = 0; k < K; ++k)
      for (Eigen::Index l = k + 1; l < K; ++l) W(k, l) += wedge_on_face(&vals[3 * k], &vals[3 * l]);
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
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
