#include "forms/star_wedge.hpp"

#include <type_traits>
#include <vector>

#include "solve/scalar.hpp"
#include "solve/threads.hpp"

namespace pm {

namespace {

/// S for Mpfr in raw MPFR: faces in kFaceBlocks fixed blocks (at most), each block's K×K partial
/// summed face by face on one thread, the partials then added in block order: the bits do not
/// depend on the thread count. Per face: Gv = M vals (M = denom·G), S_kl += (vals_kᵀ Gv_l) / denom.
constexpr int kFaceBlocks = 64;

Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic> star_wedge_matrix_mpfr(
    const Complex& complex, const Geometry<Mpfr>& geometry,
    const Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic>& forms, StarWedgeForm which) {
  const int K = static_cast<int>(forms.cols()), F = complex.num_faces();
  const mpfr_prec_t prec = static_cast<mpfr_prec_t>(mpfr_precision_bits());
  const int blocks = std::max(1, std::min(kFaceBlocks, F));
  const bool corrected = which == StarWedgeForm::corrected;
  std::vector<std::vector<Mpfr>> partial(blocks, std::vector<Mpfr>(static_cast<size_t>(K) * K, Mpfr(0)));
  parallel_for(blocks, resolved_threads(SolverOptions{}), [&](int b) {
    const int f0 = static_cast<int>(static_cast<long long>(F) * b / blocks);
    const int f1 = static_cast<int>(static_cast<long long>(F) * (b + 1) / blocks);
    std::vector<Mpfr>& S = partial[b];
    std::vector<Mpfr> gv(3 * static_cast<size_t>(K));
    Mpfr M[3][3], t, inv;
    for (int f = f0; f < f1; ++f) {
      // Signs folded into M: with v_i = s_i h_i, (vᵀ G v')_f = hᵀ G' h' for G'_ij = s_i s_j G_ij, and each
      // rounded product or sum only changes sign (RNDN is symmetric), so the bits are those of the
      // signed values, without copying them.
      const Mpfr* l[3];
      mpfr_srcptr m_ptr[3][3];
      int sign[3], edge[3];
      for (int i = 0; i < 3; ++i) {
        const int h = 3 * f + i;
        edge[i] = complex.he_edge[h];
        sign[i] = complex.sign(h);
        l[i] = &geometry.sq_length[edge[i]];
      }
      // M is symmetric bit for bit (l_i + l_j = l_j + l_i exactly rounded; the sign s_i s_j is
      // symmetric), so only the upper triangle is computed (m[j][i] points to it): 3 additions and 3
      // subtractions fewer per face.
      for (int i = 0; i < 3; ++i) {
        m_ptr[i][i] = M[i][i].backend().data();
        mpfr_mul_si(M[i][i].backend().data(), l[i]->backend().data(), corrected ? 2 : -4, MPFR_RNDN);
        for (int j = i + 1; j < 3; ++j) {
          mpfr_ptr m = M[i][j].backend().data();
          const int k = 3 - i - j;
          mpfr_add(m, l[i]->backend().data(), l[j]->backend().data(), MPFR_RNDN);
          mpfr_sub(m, m, l[k]->backend().data(), MPFR_RNDN);
          if (sign[i] != sign[j]) mpfr_neg(m, m, MPFR_RNDN);
          m_ptr[i][j] = m_ptr[j][i] = m;
        }
      }
      mpfr_mul_si(inv.backend().data(), geometry.area[f].backend().data(), corrected ? 8 : 24, MPFR_RNDN);
      mpfr_ui_div(inv.backend().data(), 1, inv.backend().data(), MPFR_RNDN);
      auto h = [&](int k, int i) -> mpfr_srcptr { return forms(edge[i], k).backend().data(); };
      for (int k = 0; k < K; ++k)
        for (int i = 0; i < 3; ++i) {
          mpfr_ptr g = gv[3 * k + i].backend().data();  // = s_i (M v_k)_i
          mpfr_mul(g, m_ptr[i][0], h(k, 0), MPFR_RNDN);
          mpfr_fma(g, m_ptr[i][1], h(k, 1), g, MPFR_RNDN);
          mpfr_fma(g, m_ptr[i][2], h(k, 2), g, MPFR_RNDN);
        }
      for (int k = 0; k < K; ++k)
        for (int m = k; m < K; ++m) {
          mpfr_ptr tp = t.backend().data();
          mpfr_mul(tp, h(k, 0), gv[3 * m].backend().data(), MPFR_RNDN);
          mpfr_fma(tp, h(k, 1), gv[3 * m + 1].backend().data(), tp, MPFR_RNDN);
          mpfr_fma(tp, h(k, 2), gv[3 * m + 2].backend().data(), tp, MPFR_RNDN);
          mpfr_ptr sk = S[static_cast<size_t>(k) * K + m].backend().data();
          mpfr_fma(sk, tp, inv.backend().data(), sk, MPFR_RNDN);
        }
    }
    (void)prec;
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
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> star_wedge_matrix(
    const Complex& complex, const Geometry<T>& geometry,
    const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& forms, StarWedgeForm which) {
  using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  if constexpr (std::is_same_v<T, Mpfr>) return star_wedge_matrix_mpfr(complex, geometry, forms, which);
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
