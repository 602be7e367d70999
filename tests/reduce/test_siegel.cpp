// Siegel reduction (proofs/siegel.md).
#include <doctest/doctest.h>

#include "helpers.hpp"
#include "reduce/lattice.hpp"
#include "reduce/siegel.hpp"

using namespace pm;
using namespace pm::test;

namespace {

template <class T>
void check_reduction(const ComplexMatrix<T>& omega, const T& tol) {
  SiegelResult<T> r = siegel_reduce(omega);
  CHECK(is_symplectic(r.transform));
  // The contract: reduced == apply_symplectic(transform, Ω), bitwise.
  ComplexMatrix<T> again = apply_symplectic<T>(r.transform, omega);
  CHECK(again.re == r.reduced.re);
  CHECK(again.im == r.reduced.im);
  CHECK(is_siegel_reduced(r.reduced, tol));
}

}  // namespace

TEST_CASE("Siegel reduction of randomly transformed matrices satisfies the reduced conditions") {
  std::vector<ComplexMatrix<double>> inputs = {bolza_readme<double>(),
                                               scalar_tau<double>(0, 1),
                                               scalar_tau<double>(-0.5, std::sqrt(3.0) / 2)};
  for (int g = 1; g <= 4; ++g)
    for (std::uint32_t seed = 1; seed <= 3; ++seed)
      inputs.push_back(random_riemann_matrix<double>(g, 1000 * g + seed));
  int k = 0;
  for (const auto& w : inputs) {
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
      CAPTURE(k);
      CAPTURE(seed);
      IntMatrix M = random_symplectic(w.rows(), 10, 77 * seed + k);
      check_reduction(apply_symplectic<double>(M, w), 1e-9);
    }
    ++k;
  }
}

TEST_CASE("Siegel reduction of the reference matrices (shared data)" * doctest::skip(!have_reference())) {
  set_mpfr_precision_bits(256);
  for (const auto& [name, text] : reference_matrices()) {
    CAPTURE(name);
    ComplexMatrix<double> w = period_matrix_from_text<double>(text);
    check_reduction(w, 1e-9);
    for (std::uint32_t seed = 1; seed <= 3; ++seed)
      check_reduction(apply_symplectic<double>(random_symplectic(w.rows(), 12, seed), w), 1e-9);
    ComplexMatrix<Mpfr> wm = period_matrix_from_text<Mpfr>(text);
    check_reduction(apply_symplectic<Mpfr>(random_symplectic(w.rows(), 12, 5), wm),
                    Mpfr("1e-60"));
  }
}

TEST_CASE("genus 1: reduction lands in the SL(2,Z) fundamental domain, exactly at 256 bits") {
  set_mpfr_precision_bits(256);
  // τ = (3 + 7i)/(...) style: M·i for a random M reduces back to i.
  ComplexMatrix<Mpfr> i_tau = scalar_tau<Mpfr>(Mpfr(0), Mpfr(1));
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    ComplexMatrix<Mpfr> w = apply_symplectic<Mpfr>(random_symplectic(1, 15, seed), i_tau);
    SiegelResult<Mpfr> r = siegel_reduce(w);
    CHECK(abs_s(r.reduced.re(0, 0)) < Mpfr("1e-70"));
    CHECK(abs_s(r.reduced.im(0, 0) - 1) < Mpfr("1e-70"));
  }
}

TEST_CASE("Siegel reduction rejects non-Riemann matrices and non-convergence is an error") {
  ComplexMatrix<double> w = bolza_readme<double>();
  w.im(0, 0) = -1;
  CHECK_THROWS_AS(siegel_reduce(w), Error);
  ComplexMatrix<double> v = random_riemann_matrix<double>(3, 5);
  v.re(0, 1) += 0.25;  // not symmetric
  CHECK_THROWS_AS(siegel_reduce(v), Error);
  SiegelOptions opt;
  opt.max_iterations = 1;
  ComplexMatrix<double> far = apply_symplectic<double>(random_symplectic(2, 30, 9), bolza_readme<double>());
  SiegelResult<double> r = siegel_reduce(far);
  if (r.iterations > 1) CHECK_THROWS_AS(siegel_reduce(far, opt), Error);
}

TEST_CASE("the eigenvalues of Im Ω are not invariants (proofs/siegel.md §5)") {
  // Two period matrices of the Bolza curve: the README's exact one and its image under the
  // basis change U = [[1, 1], [0, 1]] (Ω ↦ UᵀΩU).
  ComplexMatrix<double> w = bolza_readme<double>();
  IntMatrix U = IntMatrix::Identity(2, 2);
  U(0, 1) = 1;
  ComplexMatrix<double> v = apply_symplectic<double>(basis_change_transform(U), w);
  std::vector<double> ew = symmetric_eigenvalues<double>(w.im);
  std::vector<double> ev = symmetric_eigenvalues<double>(v.im);
  // Im Ω = (√2/2) I has the double eigenvalue √2/2; Uᵀ(√2/2)U = (√2/2)[[1,1],[1,2]] has
  // eigenvalues (√2/2)(3 ∓ √5)/2.
  const double s = std::sqrt(2.0) / 2;
  CHECK(ew[0] == doctest::Approx(s));
  CHECK(ew[1] == doctest::Approx(s));
  CHECK(ev[0] == doctest::Approx(s * (3 - std::sqrt(5.0)) / 2));
  CHECK(ev[1] == doctest::Approx(s * (3 + std::sqrt(5.0)) / 2));
  // Yet the two are the same surface: distance 0 and the reduced forms agree up to the search.
  CompareResult<double> c = compare_period_matrices<double>(w, v, 1e-10);
  CHECK(c.equivalent);
  CHECK(c.distance < 1e-13);
  // det Y is not invariant under quasi-inversion either (it changes by |Ω_11|^-2).
  ComplexMatrix<double> q = apply_symplectic<double>(quasi_inversion_transform(2), w);
  CHECK(std::abs(q.im.determinant() - w.im.determinant()) > 0.1);
}

TEST_CASE("the reference Bolza matrix and the README's exact formula have different Im spectra" * doctest::skip(!have_reference())) {
  auto refs = reference_matrices();
  ComplexMatrix<double> sage = period_matrix_from_text<double>(refs.at("g2_bolza"));
  ComplexMatrix<double> readme = bolza_readme<double>();
  std::vector<double> es = symmetric_eigenvalues<double>(sage.im);
  std::vector<double> er = symmetric_eigenvalues<double>(readme.im);
  CHECK(std::abs(es[0] - er[0]) > 0.1);  // 0.4714 vs 0.7071
  CompareResult<double> c = compare_period_matrices<double>(sage, readme, 1e-10);
  CHECK(c.equivalent);
  CHECK(c.distance < 1e-12);
}
