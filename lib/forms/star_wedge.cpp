#include "forms/star_wedge.hpp"

#include <type_traits>
#include <vector>

#include "solve/scalar.hpp"
#include "solve/threads.hpp"

namespace pm {

namespace {

/// S for Mpfr in raw MPFR, on the face's closed coordinates (x0, x1) (proofs/star-wedge.md §2,
/// Corollary 2): faces in kFaceBlocks fixed blocks (at most), each block's K×K partial summed face
/// by face on one thread, the partials then added in block order: the bits do not depend on the
/// thread count. Per face: g = M' (x0, x1)_l, S_kl += (x_kᵀ g_l) / denom with M' = denom · G'.
constexpr int kFaceBlocks = 64;

Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic> star_wedge_matrix_mpfr(
    const Complex& complex, const Geometry<Mpfr>& geometry,
    const Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic>& forms, StarWedgeForm which) {
  const int K = static_cast<int>(forms.cols()), F = complex.num_faces();
  const int blocks = std::max(1, std::min(kFaceBlocks, F));
  const bool corrected = which == StarWedgeForm::corrected;
  std::vector<std::vector<Mpfr>> partial(blocks, std::vector<Mpfr>(static_cast<size_t>(K) * K, Mpfr(0)));
  parallel_for(blocks, resolved_threads(SolverOptions{}), [&](int b) {
    const int f0 = static_cast<int>(static_cast<long long>(F) * b / blocks);
    const int f1 = static_cast<int>(static_cast<long long>(F) * (b + 1) / blocks);
    std::vector<Mpfr>& S = partial[b];
    std::vector<Mpfr> gv(2 * static_cast<size_t>(K));
    Mpfr m00, m01, m11, t, inv;
    mpfr_ptr a = m00.backend().data(), c = m11.backend().data(), bb = m01.backend().data(), tp = t.backend().data();
    for (int f = f0; f < f1; ++f) {
      // Signs folded into M': with x_i = s_i h_i, xᵀ M' x' = hᵀ M'' h' for M''_ij = s_i s_j M'_ij, and
      // each rounded product or sum only changes sign (RNDN is symmetric), so the bits are those of
      // the signed values, without copying them.
      const int e0 = complex.he_edge[3 * f], e1 = complex.he_edge[3 * f + 1], e2 = complex.he_edge[3 * f + 2];
      mpfr_srcptr l0 = geometry.sq_length[e0].backend().data(), l1 = geometry.sq_length[e1].backend().data(),
                  l2 = geometry.sq_length[e2].backend().data();
      if (corrected) {  // M' = [[2 l1, l0 + l1 − l2], [., 2 l0]], denom 8A
        mpfr_mul_2ui(a, l1, 1, MPFR_RNDN);
        mpfr_mul_2ui(c, l0, 1, MPFR_RNDN);
        mpfr_add(bb, l0, l1, MPFR_RNDN);
        mpfr_sub(bb, bb, l2, MPFR_RNDN);
      } else {  // M' = [[2 l1 − 6 (l0 + l2), l0 + l1 − 7 l2], [., 2 l0 − 6 (l1 + l2)]], denom 24A
        mpfr_add(tp, l0, l2, MPFR_RNDN);
        mpfr_mul_si(tp, tp, -6, MPFR_RNDN);
        mpfr_mul_2ui(a, l1, 1, MPFR_RNDN);
        mpfr_add(a, a, tp, MPFR_RNDN);
        mpfr_add(tp, l1, l2, MPFR_RNDN);
        mpfr_mul_si(tp, tp, -6, MPFR_RNDN);
        mpfr_mul_2ui(c, l0, 1, MPFR_RNDN);
        mpfr_add(c, c, tp, MPFR_RNDN);
        mpfr_mul_si(tp, l2, -7, MPFR_RNDN);
        mpfr_add(bb, l0, l1, MPFR_RNDN);
        mpfr_add(bb, bb, tp, MPFR_RNDN);
      }
      if (complex.sign(3 * f) != complex.sign(3 * f + 1)) mpfr_neg(bb, bb, MPFR_RNDN);
      mpfr_mul_si(inv.backend().data(), geometry.area[f].backend().data(), corrected ? 8 : 24, MPFR_RNDN);
      mpfr_ui_div(inv.backend().data(), 1, inv.backend().data(), MPFR_RNDN);
      for (int k = 0; k < K; ++k) {
        mpfr_srcptr x0 = forms(e0, k).backend().data(), x1 = forms(e1, k).backend().data();
        mpfr_ptr g0 = gv[2 * k].backend().data(), g1 = gv[2 * k + 1].backend().data();
        mpfr_mul(g0, a, x0, MPFR_RNDN);
        mpfr_fma(g0, bb, x1, g0, MPFR_RNDN);
        mpfr_mul(g1, bb, x0, MPFR_RNDN);
        mpfr_fma(g1, c, x1, g1, MPFR_RNDN);
      }
      for (int k = 0; k < K; ++k)
        for (int m = k; m < K; ++m) {
          mpfr_mul(tp, forms(e0, k).backend().data(), gv[2 * m].backend().data(), MPFR_RNDN);
          mpfr_fma(tp, forms(e1, k).backend().data(), gv[2 * m + 1].backend().data(), tp, MPFR_RNDN);
          mpfr_ptr sk = S[static_cast<size_t>(k) * K + m].backend().data();
          mpfr_fma(sk, tp, inv.backend().data(), sk, MPFR_RNDN);
        }
    }
  });
  Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic> out =
      Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic>::Zero(K, K);
  for (int b = 0; b < blocks; ++b)
    for (int k = 0; k < K; ++k)
      for (int m = k; m < K; ++m) out(k, m) += partial[b][static_cast<size_t>(k) * K + m];
  for (int k = 0; k < K; ++k)
    for (int m = 0; m < k; ++m) out(k, m) = out(m, k);
  return out;
}

}  // namespace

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
std::array<std::array<T, 2>, 2> closed_star_wedge_form(const T& l0sq, const T& l1sq, const T& l2sq,
                                                        const T& area, StarWedgeForm which) {
  std::array<std::array<T, 2>, 2> G;
  if (which == StarWedgeForm::corrected) {
    const T denom = 8 * area;
    G[0][0] = T(2 * l1sq) / denom;
    G[1][1] = T(2 * l0sq) / denom;
    G[0][1] = T(l0sq + l1sq - l2sq) / denom;
  } else {
    const T denom = 24 * area;
    G[0][0] = T(2 * l1sq - 6 * (l0sq + l2sq)) / denom;
    G[1][1] = T(2 * l0sq - 6 * (l1sq + l2sq)) / denom;
    G[0][1] = T(l0sq + l1sq - 7 * l2sq) / denom;
  }
  G[1][0] = G[0][1];
  return G;
}

template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> star_wedge_matrix(
    const Complex& complex, const Geometry<T>& geometry,
    const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& forms, StarWedgeForm which) {
  using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  if constexpr (std::is_same_v<T, Mpfr>) return star_wedge_matrix_mpfr(complex, geometry, forms, which);
  const Eigen::Index K = forms.cols();
  Mat S = Mat::Zero(K, K);
  Mat vals(2, K);
  for (int f = 0; f < complex.num_faces(); ++f) {
    for (int i = 0; i < 2; ++i) {
      const int h = 3 * f + i;
      for (Eigen::Index k = 0; k < K; ++k) {
        T v = forms(complex.he_edge[h], k);
        vals(i, k) = complex.sign(h) > 0 ? v : T(-v);
      }
    }
    auto G = closed_star_wedge_form(geometry.sq_length[complex.he_edge[3 * f]],
                                    geometry.sq_length[complex.he_edge[3 * f + 1]],
                                    geometry.sq_length[complex.he_edge[3 * f + 2]], geometry.area[f], which);
    Mat Gm(2, 2);
    Gm << G[0][0], G[0][1], G[1][0], G[1][1];
    S += vals.transpose() * (Gm * vals);
  }
  return S;
}

#define PM_X(T)                                                                             \
  template std::array<std::array<T, 3>, 3> star_wedge_form<T>(const T&, const T&, const T&, \
                                                               const T&, StarWedgeForm);    \
  template std::array<std::array<T, 2>, 2> closed_star_wedge_form<T>(                       \
      const T&, const T&, const T&, const T&, StarWedgeForm);                               \
  template Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> star_wedge_matrix<T>(           \
      const Complex&, const Geometry<T>&,                                                   \
      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&, StarWedgeForm);
PM_INSTANTIATE_ALL_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
