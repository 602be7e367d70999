// Klein's j-invariant (proofs/siegel.md §4).
#include <doctest/doctest.h>

#include "helpers.hpp"
#include "reduce/modular.hpp"
#include "solve/scalar.hpp"

using namespace pm;
using namespace pm::test;

TEST_CASE("j at the special points: j(i) = 1728, j(e^{2πi/3}) = 0, j(i/√3) = 54000") {
  auto j_i = j_invariant<double>(0.0, 1.0);
  CHECK(j_i.re == doctest::Approx(1728).epsilon(1e-13));
  CHECK(std::abs(j_i.im) < 1e-9);
  auto j_rho = j_invariant<double>(-0.5, std::sqrt(3.0) / 2);
  CHECK(std::abs(j_rho.re) < 1e-9);
  CHECK(std::abs(j_rho.im) < 1e-9);
  // Torus of revolution R = 2, r = 1: τ = i r/√(R² − r²) = i/√3 (reference README).
  auto j_t = j_invariant<double>(0.0, 1.0 / std::sqrt(3.0));
  CHECK(j_t.re == doctest::Approx(54000).epsilon(1e-12));
  CHECK(std::abs(j_t.im) < 1e-7);
}

TEST_CASE("j at 256 bits") {
  set_mpfr_precision_bits(256);
  auto j_i = j_invariant<Mpfr>(Mpfr(0), Mpfr(1));
  CHECK(abs_s(j_i.re - 1728) < Mpfr("1e-68"));
  auto j_t = j_invariant<Mpfr>(Mpfr(0), 1 / sqrt_s(Mpfr(3)));
  CHECK(abs_s(j_t.re - 54000) < Mpfr("1e-66"));
  CHECK(abs_s(j_t.im) < Mpfr("1e-66"));
  auto j_rho = j_invariant<Mpfr>(Mpfr(-1) / 2, sqrt_s(Mpfr(3)) / 2);
  CHECK(abs_s(j_rho.re) < Mpfr("1e-66"));
  // Float128 too.
  auto j_q = j_invariant<Float128>(Float128(0), 1 / sqrt_s(Float128(3)));
  CHECK(abs_s(j_q.re - 54000) < Float128(1e-28));
}

TEST_CASE("j is SL(2,Z)-invariant and the two formulas agree") {
  const double taus[][2] = {{0.1, 1.3}, {-0.37, 0.95}, {0.41300463263389, 0.91072892432283}, {0.2, 2.5}};
  for (const auto& t : taus) {
    auto j0 = j_invariant<double>(t[0], t[1]);
    auto je = j_invariant_eisenstein<double>(t[0], t[1]);
    double mag = std::hypot(j0.re, j0.im);
    CHECK(std::hypot(j0.re - je.re, j0.im - je.im) < 1e-9 * (1 + mag));
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
      ComplexMatrix<double> w =
          apply_symplectic<double>(random_symplectic(1, 12, seed), scalar_tau<double>(t[0], t[1]));
      auto j1 = j_invariant<double>(w.re(0, 0), w.im(0, 0));
      CHECK(std::hypot(j1.re - j0.re, j1.im - j0.im) < 1e-8 * (1 + mag));
    }
  }
  CHECK_THROWS_AS(j_invariant<double>(0.0, -1.0), Error);
}

TEST_CASE("j of the genus-1 reference curves equals the exact value (shared data)" * doctest::skip(!have_reference())) {
  set_mpfr_precision_bits(160);
  int seen = 0;
  for (const ReferenceCurve& curve : read_reference_curves(reference_json_path())) {
    if (curve.genus != 1) continue;
    ++seen;
    CAPTURE(curve.name);
    const PeriodMatrixText& t = curve.riemann_matrix;
    ComplexMatrix<Mpfr> w = period_matrix_from_text<Mpfr>(t);
    auto j = j_invariant<Mpfr>(w.re(0, 0), w.im(0, 0));
    Mpfr exact = parse_scalar<Mpfr>(curve.j_invariant_exact);
    // 40-digit input: j is good to ~36 digits relative to max(1, |j|).
    CHECK(abs_s(j.re - exact) < Mpfr("1e-30") * (1 + abs_s(exact)));
    CHECK(abs_s(j.im) < Mpfr("1e-30") * (1 + abs_s(exact)));
  }
  CHECK(seen >= 2);
}
