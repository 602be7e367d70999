#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "period/period_matrix.hpp"
#include "solve/scalar.hpp"

using namespace pm;

// Regression (issue 8, "the Jacobi failure"): the energy Gram matrix H (6×6) of the genus-3
// surface `periodmatrix generate genus --genus 3 --resolution 17` (15,912 faces), dumped at 256
// bits. The error estimate evaluates the energy method on it at 2·256 bits, where the cyclic
// Jacobi method on −M² = (H^{1/2} J H^{1/2})ᵀ(H^{1/2} J H^{1/2}), whose spectrum is paired,
// converged only linearly (the off-diagonal mass halved per sweep) and ran out of its 100 sweeps
// with `numerical_failure: Jacobi eigensolver did not converge` (proofs/period-matrix.md §7).
TEST_CASE("jacobi: genus-3 Gram matrix at 512 bits (the Jacobi failure)") {
  std::ifstream in(std::string(PM_TEST_DATA_DIR) + "/period/genus3_jacobi_H.txt");
  REQUIRE(in.good());
  MpfrPrecisionScope scope(512);
  PmMatrix<Mpfr> H(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) {
      std::string text;
      REQUIRE(static_cast<bool>(in >> text));
      H(i, k) = Mpfr(text);
    }
  H = ((H + H.transpose()) / 2).eval();
  PeriodMatrix<Mpfr> omega;
  REQUIRE_NOTHROW(omega = period_energy<Mpfr>(H));
  // Ω symmetric with Im Ω > 0, and Qn = symplectic_gram(H) satisfies Qn J Qn = J.
  PmMatrix<Mpfr> Q = symplectic_gram<Mpfr>(H);
  PmMatrix<Mpfr> J = PmMatrix<Mpfr>::Zero(6, 6);
  for (int i = 0; i < 3; ++i) { J(i, 3 + i) = 1; J(3 + i, i) = -1; }
  Mpfr defect = 0, sym = 0;
  PmMatrix<Mpfr> R = Q * J * Q - J;
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) defect = std::max(defect, Mpfr(abs_s(Mpfr(R(i, k)))));
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      sym = std::max(sym, Mpfr(abs_s(Mpfr(omega.re(i, k) - omega.re(k, i))) + abs_s(Mpfr(omega.im(i, k) - omega.im(k, i)))));
  CHECK(defect.convert_to<double>() < 1e-140);
  CHECK(sym.convert_to<double>() < 1e-140);
  for (int i = 0; i < 3; ++i) CHECK(omega.im(i, i) > 0);
  // The sensitivity directions of the error estimate: H ± step (E_ij + E_ji).
  Mpfr step = 1;
  for (int i = 0; i < mpfr_precision_bits() / 3; ++i) step /= 2;
  for (int i = 0; i < 6; ++i)
    for (int k = i; k < 6; ++k)
      for (int sign : {1, -1}) {
        PmMatrix<Mpfr> D = PmMatrix<Mpfr>::Zero(6, 6);
        D(i, k) = 1;
        D(k, i) = 1;
        CAPTURE(i); CAPTURE(k); CAPTURE(sign);
        CHECK_NOTHROW(period_energy<Mpfr>(PmMatrix<Mpfr>(H + Mpfr(sign) * step * D)));
      }
}
