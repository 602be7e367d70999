// Equivalence test and basis-independent distance (proofs/compare.md).
#include <doctest/doctest.h>

#include "helpers.hpp"
#include "reduce/compare.hpp"
#include "reduce/siegel.hpp"

using namespace pm;
using namespace pm::test;

namespace {

// The returned transform really maps Ω1 (or its mirror) to Ω2: exact symplecticity, and
// M·Ω1 ≈ Ω2 entrywise and in the invariant distance.
template <class T>
void check_transform(const CompareResult<T>& c, const ComplexMatrix<T>& w1,
                     const ComplexMatrix<T>& w2, const T& tol) {
  REQUIRE(c.transform.rows() == 2 * w1.rows());
  CHECK(is_symplectic(c.transform));
  ComplexMatrix<T> src = c.mirror ? mirror_image(w1) : w1;
  ComplexMatrix<T> image = apply_symplectic<T>(c.transform, src);
  T scale = 1;
  for (int i = 0; i < w2.rows(); ++i)
    for (int j = 0; j < w2.rows(); ++j) scale = std::max(scale, abs_s(w2.im(i, j)));
  CHECK(max_abs_difference(image, w2) < tol * scale);
  CHECK(pair_distance(image, w2) < tol);
}

}  // namespace

TEST_CASE("pair distance: zero on equal matrices, symmetric, invariant under simultaneous M") {
  for (int g = 1; g <= 3; ++g) {
    ComplexMatrix<double> a = random_riemann_matrix<double>(g, 11 * g);
    ComplexMatrix<double> b = random_riemann_matrix<double>(g, 13 * g);
    CHECK(pair_distance(a, a) < 1e-14);
    double dab = pair_distance(a, b), dba = pair_distance(b, a);
    CHECK(dab > 0.01);
    CHECK(dab == doctest::Approx(dba).epsilon(1e-10));
    IntMatrix M = random_symplectic(g, 8, g);
    double dm = pair_distance(apply_symplectic<double>(M, a), apply_symplectic<double>(M, b));
    CHECK(dm == doctest::Approx(dab).epsilon(1e-8));
    // First order: ρ(Ω + εE, Ω) ≈ ε ‖Y^{-1/2} E Y^{-1/2}‖₂ — for Ω = iI and E = i·diag(1, 0..).
    ComplexMatrix<double> id{RealMatrix<double>::Zero(g, g), RealMatrix<double>::Identity(g, g)};
    ComplexMatrix<double> pert = id;
    pert.im(0, 0) += 1e-6;
    CHECK(pair_distance(pert, id) == doctest::Approx(1e-6).epsilon(1e-5));
  }
}

TEST_CASE("equivalent: random Sp(2g,Z) images of exact matrices (double)") {
  std::vector<ComplexMatrix<double>> inputs = {bolza_readme<double>(), scalar_tau<double>(0, 1),
                                               scalar_tau<double>(-0.5, std::sqrt(3.0) / 2),
                                               random_riemann_matrix<double>(3, 4)};
  for (std::size_t k = 0; k < inputs.size(); ++k)
    for (std::uint32_t seed = 1; seed <= 3; ++seed) {
      CAPTURE(k);
      CAPTURE(seed);
      const auto& w = inputs[k];
      IntMatrix M = random_symplectic(w.rows(), 10, seed + 17 * k);
      ComplexMatrix<double> v = apply_symplectic<double>(M, w);
      CompareResult<double> c = compare_period_matrices<double>(w, v, 1e-8);
      CHECK(c.equivalent);
      CHECK_FALSE(c.mirror);
      CHECK(c.distance < 1e-11);
      check_transform(c, w, v, 1e-9);
    }
}

TEST_CASE("reference curves: transformed copies are equivalent, different curves are not" * doctest::skip(!have_reference())) {
  auto refs = reference_matrices();
  std::vector<std::string> names;
  for (const auto& [name, text] : refs) names.push_back(name);
  for (const auto& name : names) {
    CAPTURE(name);
    ComplexMatrix<double> w = period_matrix_from_text<double>(refs.at(name));
    for (std::uint32_t seed = 1; seed <= 2; ++seed) {
      ComplexMatrix<double> v = apply_symplectic<double>(random_symplectic(w.rows(), 10, seed), w);
      CompareResult<double> c = compare_period_matrices<double>(w, v, 1e-8);
      CHECK(c.equivalent);
      CHECK(c.distance < 1e-11);
      check_transform(c, w, v, 1e-9);
    }
  }
  // Pairs of the same genus: equivalent exactly when the curves are isomorphic. In genus 1 the
  // j-invariant decides independently (y² = x³ − x and y² = x(x−1)(x−2) are isomorphic, x ↦ x+1).
  for (std::size_t a = 0; a < names.size(); ++a)
    for (std::size_t b = a + 1; b < names.size(); ++b) {
      ComplexMatrix<double> wa = period_matrix_from_text<double>(refs.at(names[a]));
      ComplexMatrix<double> wb = period_matrix_from_text<double>(refs.at(names[b]));
      if (wa.rows() != wb.rows()) continue;
      CAPTURE(names[a]);
      CAPTURE(names[b]);
      CompareResult<double> c = compare_period_matrices<double>(wa, wb, 1e-8);
      if (wa.rows() == 1) {
        REQUIRE(c.has_j);
        bool same_j = c.j_difference < 1e-6 * (1 + std::abs(c.j1.re));
        CHECK(c.equivalent == same_j);
      } else {
        CHECK_FALSE(c.equivalent);
        CHECK(c.distance > 1e-3);
      }
    }
}

TEST_CASE("mirror: −conj(Ω) of a generic Ω is mirror-equivalent, a real curve is plain equivalent") {
  for (int g = 1; g <= 3; ++g) {
    CAPTURE(g);
    ComplexMatrix<double> w = random_riemann_matrix<double>(g, 500 + g);
    ComplexMatrix<double> v =
        apply_symplectic<double>(random_symplectic(g, 8, 600 + g), mirror_image(w));
    CompareResult<double> c = compare_period_matrices<double>(w, v, 1e-8);
    CHECK(c.equivalent);
    CHECK(c.mirror);
    CHECK(c.direct_distance > 1e-3);
    CHECK(c.distance < 1e-11);
    check_transform(c, w, v, 1e-9);
  }
  // The Bolza curve is defined over R: its mirror image is the same oriented surface.
  ComplexMatrix<double> b = bolza_readme<double>();
  CompareResult<double> c = compare_period_matrices<double>(b, mirror_image(b), 1e-8);
  CHECK(c.equivalent);
  CHECK_FALSE(c.mirror);
  check_transform(c, b, mirror_image(b), 1e-9);
}

TEST_CASE("non-equivalent generic matrices: distance is positive and symmetric") {
  ComplexMatrix<double> a = random_riemann_matrix<double>(2, 901);
  ComplexMatrix<double> b = a;
  b.im(0, 0) += 0.01;  // a nearby but different surface
  CompareResult<double> c = compare_period_matrices<double>(a, b, 1e-8);
  CHECK_FALSE(c.equivalent);
  CHECK(c.distance > 1e-4);
  CompareResult<double> d = compare_period_matrices<double>(b, a, 1e-8);
  CHECK(d.distance == doctest::Approx(c.distance).epsilon(1e-8));
  // Basis independence: transforming either argument does not change the distance.
  ComplexMatrix<double> a2 = apply_symplectic<double>(random_symplectic(2, 10, 3), a);
  ComplexMatrix<double> b2 = apply_symplectic<double>(random_symplectic(2, 10, 4), b);
  CompareResult<double> e = compare_period_matrices<double>(a2, b2, 1e-8);
  CHECK(e.distance == doctest::Approx(c.distance).epsilon(1e-6));
}

TEST_CASE("MPFR 256 bits: equivalence to ~1e-70") {
  set_mpfr_precision_bits(256);
  ComplexMatrix<Mpfr> w = bolza_readme<Mpfr>();
  for (std::uint32_t seed = 1; seed <= 2; ++seed) {
    ComplexMatrix<Mpfr> v = apply_symplectic<Mpfr>(random_symplectic(2, 10, seed), w);
    CompareResult<Mpfr> c = compare_period_matrices<Mpfr>(w, v, Mpfr("1e-60"));
    CHECK(c.equivalent);
    CHECK(c.distance < Mpfr("1e-70"));
    check_transform(c, w, v, Mpfr("1e-65"));
  }
  if (have_reference()) {
    auto refs = reference_matrices();
    ComplexMatrix<Mpfr> k = period_matrix_from_text<Mpfr>(refs.at("g3_klein_quartic"));
    ComplexMatrix<Mpfr> v = apply_symplectic<Mpfr>(random_symplectic(3, 10, 8), k);
    CompareResult<Mpfr> c = compare_period_matrices<Mpfr>(k, v, Mpfr("1e-60"));
    CHECK(c.equivalent);
    CHECK(c.distance < Mpfr("1e-70"));
    // The 40-digit Sage text agrees with the README formula for Bolza to ~1e-39 only.
    ComplexMatrix<Mpfr> sage = period_matrix_from_text<Mpfr>(refs.at("g2_bolza"));
    CompareResult<Mpfr> s = compare_period_matrices<Mpfr>(sage, w, Mpfr("1e-30"));
    CHECK(s.equivalent);
    CHECK(s.distance < Mpfr("1e-37"));
    CHECK(s.distance > Mpfr("1e-70"));
  }
}

TEST_CASE("genera must agree, tolerance must be positive") {
  CHECK_THROWS_AS(compare_period_matrices<double>(bolza_readme<double>(), scalar_tau<double>(0, 1), 1e-8),
                  Error);
  CHECK_THROWS_AS(compare_period_matrices<double>(scalar_tau<double>(0, 1), scalar_tau<double>(0, 1), 0),
                  Error);
}
