#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "../period/torus_fixtures.hpp"
#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "forms/harmonic.hpp"
#include "forms/intrinsic_delaunay.hpp"
#include "forms/star_wedge.hpp"
#include "forms/wedge.hpp"

using namespace pm;
using pm::test::Diagonals;

namespace {
template <class T>
T max_abs_diff(const DenseMatrixT<T>& A, const DenseMatrixT<T>& B) {
  T m = 0;
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols(); ++j)
      if (abs_s(T(A(i, j) - B(i, j))) > m) m = abs_s(T(A(i, j) - B(i, j)));
  return m;
}
// Q(τ) of proofs/flat-torus.md: H_aa = y + x²/y, H_ab = −x/y, H_bb = 1/y.
template <class T>
DenseMatrixT<T> flat_gram(const T& x, const T& y) {
  DenseMatrixT<T> Q(2, 2);
  Q << y + x * x / y, -x / y, -x / y, T(1) / y;
  return Q;
}
}  // namespace

TEST_CASE("geometry: the 3-4-5 triangle") {
  Complex c = build_complex(3, {{0, 1, 2}});
  // half-edges 0:(0→1) 1:(1→2) 2:(2→0); lengths 4, 3, 5 (right angle at vertex 1).
  std::vector<double> L(3);
  L[c.he_edge[0]] = 16;
  L[c.he_edge[1]] = 9;
  L[c.he_edge[2]] = 25;
  Geometry<double> g = compute_geometry(c, L);
  CHECK(g.area[0] == doctest::Approx(6).epsilon(1e-15));
  // Half-edge 2 (length 5) is opposite the right angle: cot = 0. Half-edge 0 (length 4) is
  // opposite the angle at vertex 2, with cot = 3/4; half-edge 1 (length 3): cot = 4/3.
  CHECK(std::abs(g.cot[2]) < 1e-15);
  CHECK(g.cot[0] == doctest::Approx(0.75).epsilon(1e-15));
  CHECK(g.cot[1] == doctest::Approx(4.0 / 3).epsilon(1e-15));
  CHECK(g.weight[c.he_edge[2]] == doctest::Approx(0).epsilon(1e-15));
}

TEST_CASE("geometry: degenerate and impossible triangles throw degenerate_face") {
  Complex c = build_complex(3, {{0, 1, 2}});
  CHECK_THROWS_AS(compute_geometry<double>(c, {1, 4, 9}), Error);  // 1 + 2 = 3: flat
  CHECK_THROWS_AS(compute_geometry<double>(c, {1, 1, 16}), Error); // inequality violated
  try {
    compute_geometry<double>(c, {1, 1, 16});
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::degenerate_face);
    CHECK(e.element() == "face 0");
  }
}

TEST_CASE("geometry: the raw-MPFR kernel gives the bits of the generic formulas, and names a degenerate face") {
  // compute_geometry<Mpfr> runs its own kernel; triangle_area<Mpfr> and the cot/weight formulas
  // written here with Boost numbers are the generic code: every number must agree bit for bit.
  set_mpfr_precision_bits(200);
  auto mesh = pm::test::torus_of_revolution<Mpfr>(9, 7, 2, 1, Diagonals::random, 0.2, 11);
  Geometry<Mpfr> g = compute_geometry<Mpfr>(mesh.complex, mesh.sq_lengths);
  const Complex& c = mesh.complex;
  std::vector<Mpfr> w(c.num_edges(), Mpfr(0));
  int mismatches = 0;
  for (int f = 0; f < c.num_faces(); ++f) {
    const Mpfr& l0 = mesh.sq_lengths[c.he_edge[3 * f]];
    const Mpfr& l1 = mesh.sq_lengths[c.he_edge[3 * f + 1]];
    const Mpfr& l2 = mesh.sq_lengths[c.he_edge[3 * f + 2]];
    const Mpfr A = triangle_area<Mpfr>(l0, l1, l2), four_a = 4 * A;
    const Mpfr cot[3] = {(l1 + l2 - l0) / four_a, (l2 + l0 - l1) / four_a, (l0 + l1 - l2) / four_a};
    if (g.area[f] != A) ++mismatches;
    for (int i = 0; i < 3; ++i)
      if (g.cot[3 * f + i] != cot[i]) ++mismatches;
  }
  for (int h = 0; h < 3 * c.num_faces(); ++h) w[c.he_edge[h]] += g.cot[h] / 2;
  for (int e = 0; e < c.num_edges(); ++e)
    if (g.weight[e] != w[e]) ++mismatches;
  CHECK(mismatches == 0);
  // A flat triangle among good ones is named by its face number.
  Complex two = build_complex(4, {{0, 1, 2}, {0, 2, 3}});
  std::vector<Mpfr> sq(two.num_edges(), Mpfr(1));
  for (int i = 0; i < 3; ++i) {  // face 1: sides 1, 2, 3 (squared 1, 4, 9): degenerate
    const Mpfr v[3] = {1, 4, 9};
    sq[two.he_edge[3 + i]] = v[i];
  }
  bool thrown = false;
  try {
    compute_geometry<Mpfr>(two, sq);
  } catch (const Error& e) {
    thrown = true;
    CHECK(e.code() == ErrorCode::degenerate_face);
    CHECK(e.element() == "face 1");
  }
  CHECK(thrown);
  set_mpfr_precision_bits(128);
}

TEST_CASE("star-wedge: the published form is negative definite, the corrected one is the cotan form on closed cochains") {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    // A random triangle from three random points.
    double p[3][2];
    for (auto& q : p)
      for (double& x : q) x = (rng() / 4294967296.0) * 2 - 1;
    double e[3][2];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 2; ++k) e[i][k] = p[(i + 1) % 3][k] - p[i][k];
    double l2[3];
    for (int i = 0; i < 3; ++i) l2[i] = e[i][0] * e[i][0] + e[i][1] * e[i][1];
    double A = triangle_area(l2[0], l2[1], l2[2]);
    if (A < 1e-3) continue;
    auto P = star_wedge_form<double>(l2[0], l2[1], l2[2], A, StarWedgeForm::published);
    Eigen::Matrix3d Pm;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Pm(i, j) = P[i][j];
    // Negative definite: all leading principal minors of −P positive.
    Eigen::Matrix3d N = -Pm;
    CHECK(N(0, 0) > 0);
    CHECK(N.topLeftCorner<2, 2>().determinant() > 0);
    CHECK(N.determinant() > 0);
    // Corrected form vs ½ Σ cot θ_i ω_i τ_i on closed cochains ω_i = g·e_i.
    auto G = star_wedge_form<double>(l2[0], l2[1], l2[2], A, StarWedgeForm::corrected);
    double cot[3];
    for (int i = 0; i < 3; ++i) cot[i] = (l2[(i + 1) % 3] + l2[(i + 2) % 3] - l2[i]) / (4 * A);
    double gx = rng() / 4294967296.0 - 0.5, gy = rng() / 4294967296.0 - 0.5;
    double hx = rng() / 4294967296.0 - 0.5, hy = rng() / 4294967296.0 - 0.5;
    double w[3], t[3];
    for (int i = 0; i < 3; ++i) {
      w[i] = gx * e[i][0] + gy * e[i][1];
      t[i] = hx * e[i][0] + hy * e[i][1];
    }
    double quad = 0, cotan = 0;
    for (int i = 0; i < 3; ++i) {
      cotan += 0.5 * cot[i] * w[i] * t[i];
      for (int j = 0; j < 3; ++j) quad += w[i] * G[i][j] * t[j];
    }
    double smooth = A * (gx * hx + gy * hy);  // ∫_f <g, h>
    // Rounding bound: nine terms of size <= lmax⁴ |g| |h| / A each.
    double lmax2 = std::max({l2[0], l2[1], l2[2]});
    double bound = 9 * 16 * 1.2e-16 * lmax2 * lmax2 * std::hypot(gx, gy) * std::hypot(hx, hy) / A;
    CHECK(std::abs(quad - smooth) <= bound);
    CHECK(std::abs(cotan - smooth) <= bound);
  }
}

TEST_CASE("closed coordinates: the wedge and star-wedge kernels equal the 3x3 forms on closed cochains, exactly") {
  // Closed cochains h = integer class + dφ (φ random rationals) on a torus grid: wedge_matrix's
  // (x0 y1 − x1 y0)/2 equals the sum of wedge_on_face (eq. 16) exactly (Lemma 1), and the closed
  // star-wedge form G' equals PᵀGP exactly for both forms (Corollary 2), with any positive A.
  auto t = test::torus_of_revolution<double>(6, 5, 2, 1, Diagonals::random, 0.0, 4);
  const Complex& c = t.complex;
  std::mt19937 rng(8);
  DenseMatrixT<Rational> forms(c.num_edges(), 3);
  std::vector<Rational> phi(c.num_vertices);
  for (int k = 0; k < 3; ++k) {
    for (auto& p : phi) p = Rational(static_cast<int>(rng() % 201) - 100, 1 + static_cast<int>(rng() % 37));
    for (int e = 0; e < c.num_edges(); ++e)
      forms(e, k) = Rational(k < 2 ? t.cochains[k][e] : 0) + phi[c.edge_head(e)] - phi[c.edge_tail(e)];
  }
  DenseMatrixT<Rational> W3 = DenseMatrixT<Rational>::Zero(3, 3);
  for (int f = 0; f < c.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) {
        Rational x[3], y[3];
        for (int i = 0; i < 3; ++i) {
          x[i] = c.sign(3 * f + i) * forms(c.he_edge[3 * f + i], k);
          y[i] = c.sign(3 * f + i) * forms(c.he_edge[3 * f + i], l);
        }
        W3(k, l) += wedge_on_face(x, y);
      }
  CHECK(wedge_matrix<Rational>(c, forms) == W3);
  CHECK(W3.topLeftCorner(2, 2) == standard_symplectic<Rational>(1));
  for (int trial = 0; trial < 20; ++trial) {
    Rational l[3], A(1 + static_cast<int>(rng() % 50), 7);
    for (auto& x : l) x = Rational(1 + static_cast<int>(rng() % 300), 1 + static_cast<int>(rng() % 11));
    for (StarWedgeForm which : {StarWedgeForm::corrected, StarWedgeForm::published}) {
      auto G = star_wedge_form<Rational>(l[0], l[1], l[2], A, which);
      auto Gc = closed_star_wedge_form<Rational>(l[0], l[1], l[2], A, which);
      const int P[3][2] = {{1, 0}, {0, 1}, {-1, -1}};
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
          Rational v = 0;
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) v += P[i][a] * G[i][j] * P[j][b];
          CHECK(Gc[a][b] == v);
        }
    }
  }
}

TEST_CASE("closed coordinates: star_wedge_matrix in double and 256-bit MPFR equals the 3x3 sum on harmonic forms") {
  for (int bits : {53, 256}) {
    auto check = [&](auto zero) {
      using T = decltype(zero);
      auto t = test::torus_of_revolution<T>(12, 8, 3, 1, Diagonals::random, 0.1, 6);
      Geometry<T> g = compute_geometry<T>(t.complex, t.sq_lengths);
      auto hf = harmonic_projection<T>(t.complex, g, t.cochains);
      for (StarWedgeForm which : {StarWedgeForm::corrected, StarWedgeForm::published}) {
        DenseMatrixT<T> S3 = DenseMatrixT<T>::Zero(2, 2);
        for (int f = 0; f < t.complex.num_faces(); ++f) {
          const int* he = &t.complex.he_edge[3 * f];
          auto G = star_wedge_form<T>(g.sq_length[he[0]], g.sq_length[he[1]], g.sq_length[he[2]], g.area[f], which);
          for (int k = 0; k < 2; ++k)
            for (int m = 0; m < 2; ++m)
              for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                  S3(k, m) += t.complex.sign(3 * f + i) * hf.forms(he[i], k) * G[i][j] * t.complex.sign(3 * f + j) *
                              hf.forms(he[j], m);
        }
        DenseMatrixT<T> S = star_wedge_matrix<T>(t.complex, g, hf.forms, which);
        const double tol = bits == 53 ? 1e-12 : 1e-70;
        CHECK(to_double(T(max_abs_diff<T>(S, S3) / S3.cwiseAbs().maxCoeff())) < tol);
      }
    };
    if (bits == 53) {
      check(0.0);
    } else {
      set_mpfr_precision_bits(256);
      check(Mpfr(0));
      set_mpfr_precision_bits(128);
    }
  }
}

TEST_CASE("condition estimate: Lanczos lambda_min is an upper estimate of the pinned Laplacian's smallest eigenvalue, lambda_max a lower one") {
  // proofs/error-bounds.md §1 "Which λ2": Ritz values of compressions interlace. Against the dense
  // eigenvalues of the pinned Laplacian, with the default 2 solves and 12 products.
  for (int bump : {0, 1}) {
    auto t = test::torus_of_revolution<double>(14, 9, 2.5, 1, bump ? Diagonals::random : Diagonals::main, 0.15 * bump, 2);
    Geometry<double> g = compute_geometry(t.complex, t.sq_lengths);
    auto hf = harmonic_projection(t.complex, g, t.cochains);
    WeightedLaplacian<double> L = make_laplacian(t.complex, g, 0);
    const int n = L.num_vertices;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t e = 0; e < L.edges.size(); ++e) {
      const int u = L.edges[e][0], v = L.edges[e][1];
      A(u, u) += L.weights[e];
      A(v, v) += L.weights[e];
      A(u, v) -= L.weights[e];
      A(v, u) -= L.weights[e];
    }
    Eigen::MatrixXd P(n - 1, n - 1);
    for (int i = 0, r = 0; i < n; ++i) {
      if (i == L.pinned) continue;
      for (int j = 0, c = 0; j < n; ++j)
        if (j != L.pinned) P(r, c++) = A(i, j);
      ++r;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(P, Eigen::EigenvaluesOnly);
    const double mu1 = es.eigenvalues()(0), top = es.eigenvalues()(n - 2);
    MESSAGE("lambda_min " << hf.lambda_min << " vs " << mu1 << ", lambda_max " << hf.lambda_max << " vs " << top);
    CHECK(hf.lambda_min >= mu1 * (1 - 1e-12));
    CHECK(hf.lambda_min <= mu1 * (1 + 1e-3));
    CHECK(hf.lambda_max <= top * (1 + 1e-12));
    CHECK(hf.lambda_max >= 0.5 * top);
    CHECK(hf.condition_estimate == doctest::Approx(hf.lambda_max / hf.lambda_min));
  }
}

TEST_CASE("star-wedge: the 3-4-5 worked example of proofs/star-wedge.md") {
  // l0² = 16, l1² = 9, l2² = 25, A = 6; closed cochain of g = (1, 0) on e0=(4,0), e1=(0,3), e2=(-4,-3).
  auto P = star_wedge_form<double>(16, 9, 25, 6, StarWedgeForm::published);
  auto G = star_wedge_form<double>(16, 9, 25, 6, StarWedgeForm::corrected);
  double w[3] = {4, 0, -4};
  double ep = 0, ec = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      ep += w[i] * P[i][j] * w[j];
      ec += w[i] * G[i][j] * w[j];
    }
  CHECK(ec == doctest::Approx(6.0).epsilon(1e-14));          // = A |g|²
  CHECK(ep == doctest::Approx(-76.0 / 3.0).epsilon(1e-14));  // published: negative
}

TEST_CASE("flat torus: harmonic forms are du, dv, W = J, corrected star-wedge = H = Q(τ)") {
  struct Case { double x, y, jitter; Diagonals d; };
  for (Case cs : {Case{0.3, 1.7, 0.0, Diagonals::main}, Case{-0.4, 0.8, 0.2, Diagonals::random},
                  Case{0.9, 0.5, 0.25, Diagonals::random}, Case{0.0, 1.0, 0.3, Diagonals::anti}}) {
    auto t = test::flat_torus<double>(7, 5, cs.x, cs.y, cs.jitter, cs.d, 11);
    Geometry<double> g = compute_geometry(t.complex, t.sq_lengths);
    auto hf = harmonic_projection(t.complex, g, t.cochains);
    CHECK(hf.max_residual < 1e-13);
    for (int e = 0; e < t.complex.num_edges(); ++e) {
      CHECK(std::abs(hf.forms(e, 0) - t.du[e]) < 1e-13);
      CHECK(std::abs(hf.forms(e, 1) - t.dv[e]) < 1e-13);
    }
    auto W = wedge_matrix(t.complex, hf.forms);
    CHECK(max_abs_diff<double>(W, standard_symplectic<double>(1)) < 1e-13);
    auto H = energy_matrix(g.weight, hf.forms);
    auto S = star_wedge_matrix(t.complex, g, hf.forms, StarWedgeForm::corrected);
    CHECK(max_abs_diff<double>(S, H) < 1e-13 * H.cwiseAbs().maxCoeff());
    CHECK(max_abs_diff<double>(H, flat_gram(cs.x, cs.y)) < 1e-12);
    auto Sp = star_wedge_matrix(t.complex, g, hf.forms, StarWedgeForm::published);
    CHECK(Sp(0, 0) < 0);
    CHECK(Sp(1, 1) < 0);
    if (cs.x == 0.9) CHECK(g.negative_weights > 0);  // the test covers negative weights
  }
}

TEST_CASE("intrinsic Delaunay: non-negative weights, closed cochains, flat metric kept") {
  auto t = test::flat_torus<double>(6, 6, 0.9, 0.5, 0.25, Diagonals::random, 3);
  Geometry<double> g0 = compute_geometry(t.complex, t.sq_lengths);
  REQUIRE(g0.negative_weights > 0);
  auto r = intrinsic_delaunay(t.complex, t.sq_lengths, t.cochains);
  r.complex.check_invariants();
  CHECK(r.flips > 0);
  Geometry<double> g = compute_geometry(r.complex, r.sq_lengths);
  for (double w : g.weight) CHECK(w >= -1e-14);
  for (int f = 0; f < r.complex.num_faces(); ++f)
    for (const auto& w : r.cochains) {
      std::int64_t s = 0;
      for (int i = 0; i < 3; ++i) s += r.complex.sign(3 * f + i) * w[r.complex.he_edge[3 * f + i]];
      CHECK(s == 0);
    }
  auto hf = harmonic_projection(r.complex, g, r.cochains);
  auto H = energy_matrix(g.weight, hf.forms);
  CHECK(max_abs_diff<double>(H, flat_gram(0.9, 0.5)) < 1e-12);
  CHECK(max_abs_diff<double>(wedge_matrix(r.complex, hf.forms), standard_symplectic<double>(1)) < 1e-13);
}

TEST_CASE_TEMPLATE("flat torus at every precision: W = J and H = Q(τ)", T, double, long double,
                   Float128, Mpfr) {
  if constexpr (std::is_same_v<T, Mpfr>) set_mpfr_precision_bits(128);
  const T x = parse_scalar<T>("0.3"), y = parse_scalar<T>("1.7");
  auto t = test::flat_torus<T>(6, 5, x, y, 0.2, Diagonals::random, 4);
  Geometry<T> g = compute_geometry(t.complex, t.sq_lengths);
  auto hf = harmonic_projection(t.complex, g, t.cochains);
  const T tol = T(1000) * unit_roundoff<T>();
  CHECK(max_abs_diff<T>(wedge_matrix(t.complex, hf.forms), standard_symplectic<T>(1)) < tol);
  CHECK(max_abs_diff<T>(energy_matrix(g.weight, hf.forms), flat_gram(x, y)) < T(100) * tol);
}
