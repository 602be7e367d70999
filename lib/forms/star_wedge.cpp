#include "forms/star_wedge.hpp"

#include "solve/scalar.hpp"

namespace pm {

template <class T>
std::array<std::array<T, 3>, 3> star_wedge_form(const T& l0sq, const T& l1sq, const T& l2sq,
                                                 const T& area, StarWedgeForm which) {
  const T l[3] = {l0sq, l1sq, l2sq};
  std::array<std::array<T, 3>, 3> G;
  const bool corrected = which == StarWedgeForm::corrected;
  const T denom = corrected ? T(8 * area) : T(24 * area);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == j) {
        G[i][i] = (corrected ? T(2 * l[i]) : T(-4 * l[i])) / denom;
      } else {
        const int k = 3 - i - j;
        G[i][j] = (l[i] + l[j] - l[k]) / denom;
      }
    }
  return G;
}

template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> star_wedge_matrix(
    const Complex& complex, const Geometry<T>& geometry,
    const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& forms, StarWedgeForm which) {
  using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  const Eigen::Index K = forms.cols();
  Mat S = Mat::Zero(K, K);
  Mat vals(3, K);
  for (int f = 0; f < complex.num_faces(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * f + i;
      for (Eigen::Index k = 0; k < K; ++k) {
        T v = forms(complex.he_edge[h], k);
        vals(i, k) = complex.sign(h) > 0 ? v : T(-v);
      }
    }
    auto G = star_wedge_form(geometry.sq_length[complex.he_edge[3 * f]],
                             geometry.sq_length[complex.he_edge[3 * f + 1]],
                             geometry.sq_length[complex.he_edge[3 * f + 2]], geometry.area[f],
                             which);
    Mat Gm(3, 3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Gm(i, j) = G[i][j];
    S += vals.transpose() * (Gm * vals);
  }
  return S;
}

#define PM_X(T)                                                                             \
  template std::array<std::array<T, 3>, 3> star_wedge_form<T>(const T&, const T&, const T&, \
                                                               const T&, StarWedgeForm);    \
  template Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> star_wedge_matrix<T>(           \
      const Complex&, const Geometry<T>&,                                                   \
      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&, StarWedgeForm);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
