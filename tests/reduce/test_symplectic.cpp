// Sp(2g, Z), its action and the Riemann form (proofs/compare.md §1).
#include <doctest/doctest.h>

#include "helpers.hpp"
#include "reduce/lattice.hpp"
#include "solve/scalar.hpp"

using namespace pm;
using namespace pm::test;

TEST_CASE("generators are symplectic, products and inverses are exact") {
  for (int g = 1; g <= 3; ++g) {
    CHECK(is_symplectic(symplectic_j(g)));
    CHECK(is_symplectic(quasi_inversion_transform(g)));
    for (std::uint32_t seed = 1; seed <= 5; ++seed) {
      IntMatrix M = random_symplectic(g, 12, seed + 100 * g);
      CHECK(is_symplectic(M));
      CHECK(multiply_exact(M, symplectic_inverse(M)) == IntMatrix::Identity(2 * g, 2 * g));
    }
  }
  IntMatrix bad = IntMatrix::Identity(4, 4);
  bad(0, 1) = 1;  // A = [[1,1],[0,1]] with D = I: not symplectic
  CHECK_FALSE(is_symplectic(bad));
  CHECK_FALSE(is_symplectic(IntMatrix::Identity(3, 3)));
}

TEST_CASE("overflow in exact products is an error, not a wrap-around") {
  IntMatrix a(1, 1), b(1, 1);
  a(0, 0) = std::int64_t(1) << 40;
  b(0, 0) = std::int64_t(1) << 40;
  CHECK_THROWS_AS(multiply_exact(a, b), Error);
}

TEST_CASE("the action: generators do what they say, and it is a left action") {
  ComplexMatrix<double> w = random_riemann_matrix<double>(3, 7);
  // Quasi-inversion maps Ω_11 to -1/Ω_11.
  ComplexMatrix<double> v = apply_symplectic<double>(quasi_inversion_transform(3), w);
  double a = w.re(0, 0), b = w.im(0, 0), d = a * a + b * b;
  CHECK(v.re(0, 0) == doctest::Approx(-a / d).epsilon(1e-13));
  CHECK(v.im(0, 0) == doctest::Approx(b / d).epsilon(1e-13));
  // Shift by S adds S.
  IntMatrix S = IntMatrix::Zero(3, 3);
  S(0, 2) = S(2, 0) = 2;
  ComplexMatrix<double> s = apply_symplectic<double>(shift_transform(S), w);
  CHECK(s.re(0, 2) == doctest::Approx(w.re(0, 2) + 2));
  // Basis change gives UᵀΩU.
  IntMatrix U = IntMatrix::Identity(3, 3);
  U(1, 2) = -1;
  ComplexMatrix<double> u = apply_symplectic<double>(basis_change_transform(U), w);
  RealMatrix<double> Ur = to_real<double>(U);
  CHECK((u.re - Ur.transpose() * w.re * Ur).cwiseAbs().maxCoeff() < 1e-13);
  CHECK((u.im - Ur.transpose() * w.im * Ur).cwiseAbs().maxCoeff() < 1e-13);
  // (M1 M2)·Ω = M1·(M2·Ω).
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    IntMatrix M1 = random_symplectic(3, 6, seed), M2 = random_symplectic(3, 6, seed + 50);
    ComplexMatrix<double> lhs = apply_symplectic<double>(multiply_exact(M1, M2), w);
    ComplexMatrix<double> rhs = apply_symplectic<double>(M1, apply_symplectic<double>(M2, w));
    CHECK(max_abs_difference(lhs, rhs) < 1e-9 * (1 + lhs.im.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("Riemann form: Q(M·Ω) = M Q(Ω) Mᵀ and Q is positive definite") {
  for (int g = 1; g <= 3; ++g)
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
      ComplexMatrix<double> w = random_riemann_matrix<double>(g, seed);
      IntMatrix M = random_symplectic(g, 8, seed + 10);
      RealMatrix<double> Mr = to_real<double>(M);
      RealMatrix<double> lhs = riemann_form(apply_symplectic<double>(M, w));
      RealMatrix<double> rhs = Mr * riemann_form(w) * Mr.transpose();
      CHECK((lhs - rhs).cwiseAbs().maxCoeff() < 1e-9 * (1 + rhs.cwiseAbs().maxCoeff()));
      Eigen::LLT<RealMatrix<double>> llt(riemann_form(w));
      CHECK(llt.info() == Eigen::Success);
    }
}

TEST_CASE("the action at MPFR 256 bits agrees with double and is symmetric") {
  set_mpfr_precision_bits(256);
  ComplexMatrix<Mpfr> w = bolza_readme<Mpfr>();
  IntMatrix M = random_symplectic(2, 10, 3);
  ComplexMatrix<Mpfr> v = apply_symplectic<Mpfr>(M, w);
  ComplexMatrix<double> vd = apply_symplectic<double>(M, bolza_readme<double>());
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) CHECK(to_double(v.re(i, j)) == doctest::Approx(vd.re(i, j)));
  // Back to the start: M⁻¹·(M·Ω) = Ω to 256-bit accuracy.
  ComplexMatrix<Mpfr> back = apply_symplectic<Mpfr>(symplectic_inverse(M), v);
  CHECK(max_abs_difference(back, w) < Mpfr("1e-70"));
}

TEST_CASE("lattice: LLL and Minkowski reduction give unimodular transforms, minima are invariant") {
  for (int g = 2; g <= 4; ++g)
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
      ComplexMatrix<double> w = random_riemann_matrix<double>(g, seed * 31);
      RealMatrix<double> Y = w.im;
      IntMatrix U = minkowski_reduce<double>(Y);
      CHECK(abs(exact_determinant(U)) == 1);
      RealMatrix<double> Yr = to_real<double>(U).transpose() * Y * to_real<double>(U);
      // Another basis of the same lattice reduces to the same diagonal (successive minima).
      IntMatrix upper = IntMatrix::Identity(g, g), lower = IntMatrix::Identity(g, g);
      for (int k = 0; k + 1 < g; ++k) upper(k, k + 1) = 3;
      lower(g - 1, 0) = 1;
      IntMatrix V = multiply_exact(upper, lower);
      REQUIRE(abs(exact_determinant(V)) == 1);
      RealMatrix<double> Y2 = to_real<double>(V).transpose() * Y * to_real<double>(V);
      IntMatrix U2 = minkowski_reduce<double>(Y2);
      RealMatrix<double> Yr2 = to_real<double>(U2).transpose() * Y2 * to_real<double>(U2);
      // In double the two computations differ by roundoff amplified by |V|⁴|U|⁴ (~1e6 here);
      // at 256 bits the diagonals (the successive minima, g ≤ 4) agree to 1e-60.
      for (int k = 0; k < g; ++k) CHECK(Yr(k, k) == doctest::Approx(Yr2(k, k)).epsilon(1e-9));
      set_mpfr_precision_bits(256);
      RealMatrix<Mpfr> Ym = Y.cast<Mpfr>();
      RealMatrix<Mpfr> Ym2 = to_real<Mpfr>(V).transpose() * Ym * to_real<Mpfr>(V);
      IntMatrix Um = minkowski_reduce<Mpfr>(Ym), Um2 = minkowski_reduce<Mpfr>(Ym2);
      RealMatrix<Mpfr> Ymr = to_real<Mpfr>(Um).transpose() * Ym * to_real<Mpfr>(Um);
      RealMatrix<Mpfr> Ymr2 = to_real<Mpfr>(Um2).transpose() * Ym2 * to_real<Mpfr>(Um2);
      for (int k = 0; k < g; ++k) CHECK(abs_s(Ymr(k, k) - Ymr2(k, k)) < Mpfr("1e-60"));
      // The first minimum equals the shortest vector found by brute-force enumeration.
      auto sv = short_vectors<double>(Y, Yr(0, 0) * (1 + 1e-9));
      double shortest = 1e300;
      for (const auto& v : sv) {
        RealMatrix<double> vr = to_real<double>(IntMatrix(v));
        shortest = std::min(shortest, (vr.transpose() * Y * vr)(0, 0));
      }
      CHECK(shortest == doctest::Approx(Yr(0, 0)).epsilon(1e-12));
      IntMatrix L = lll_reduce<double>(Y2);
      CHECK(abs(exact_determinant(L)) == 1);
    }
}

TEST_CASE("is_primitive_system") {
  IntMatrix a(3, 1);
  a << 2, 4, 6;
  CHECK_FALSE(is_primitive_system(a));
  a << 2, 3, 0;
  CHECK(is_primitive_system(a));
  IntMatrix b(3, 2);
  b << 1, 0, 0, 2, 0, 0;
  CHECK_FALSE(is_primitive_system(b));
  b << 1, 0, 0, 1, 0, 5;
  CHECK(is_primitive_system(b));
}
