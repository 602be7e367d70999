// MpfrPrecisionScope: exact bits, restored on exit (also on exceptions), independent per thread.
#include <doctest/doctest.h>

#include <Eigen/Dense>

#include <stdexcept>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "solve/scalar.hpp"
#include "solve/threads.hpp"

using namespace pm;

namespace {
int prec(const Mpfr& x) { return static_cast<int>(mpfr_get_prec(x.backend().data())); }

/// Precision of values made every way the numeric code makes them.
void check_all_values_have(int bits) {
  Mpfr one = 1, third = Mpfr(1) / 3, parsed = parse_scalar<Mpfr>("0.1");
  Mpfr half = from_double<Mpfr>(0.5), root = sqrt_s(third), e = exp_s(third);
  Eigen::Matrix<Mpfr, 3, 3> a;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) = Mpfr(1) / (i + j + 1);
  Eigen::Matrix<Mpfr, 3, 1> x = a.ldlt().solve(Eigen::Matrix<Mpfr, 3, 1>::Ones());
  CHECK(mpfr_precision_bits() == bits);
  CHECK(prec(one) == bits);
  CHECK(prec(third) == bits);
  CHECK(prec(parsed) == bits);
  CHECK(prec(half) == bits);
  CHECK(prec(root) == bits);
  CHECK(prec(e) == bits);
  CHECK(prec(x(1)) == bits);
  CHECK(prec(pi_s<Mpfr>()) == bits);
  CHECK(unit_roundoff<Mpfr>() == ldexp(Mpfr(1), -bits));
}
}  // namespace

TEST_CASE("MpfrPrecisionScope: new values have exactly the requested bits, restored after") {
  const int outer = mpfr_precision_bits();
  for (int bits : {24, 53, 100, 256, 4096}) {
    {
      MpfrPrecisionScope scope(bits);
      CHECK(scope.bits() == bits);
      check_all_values_have(bits);
      {
        const int other = bits < 4096 ? bits + 7 : bits - 7;
        MpfrPrecisionScope inner(other);
        check_all_values_have(other);
      }
      check_all_values_have(bits);
    }
    CHECK(mpfr_precision_bits() == outer);
  }
}

TEST_CASE("MpfrPrecisionScope: restored after an exception, and out-of-range bits are rejected") {
  const int outer = mpfr_precision_bits();
  try {
    MpfrPrecisionScope scope(256);
    CHECK(mpfr_precision_bits() == 256);
    throw std::runtime_error("unwind");
  } catch (const std::runtime_error&) {
  }
  CHECK(mpfr_precision_bits() == outer);
  for (int bad : {0, 23, 4097}) {
    try {
      MpfrPrecisionScope scope(bad);
      FAIL("expected unsupported_precision");
    } catch (const Error& e) {
      CHECK(e.code() == ErrorCode::unsupported_precision);
    }
    CHECK(mpfr_precision_bits() == outer);
  }
}

TEST_CASE("MpfrPrecisionScope: each thread keeps its own precision") {
  MpfrPrecisionScope scope(256);
  int seen_a = 0, seen_b = 0, after_a = 0;
  std::thread a([&] {
    MpfrPrecisionScope s(100);
    std::thread nested([&] {
      MpfrPrecisionScope t(4096);
      seen_b = prec(Mpfr(1) / 3);
    });
    nested.join();
    seen_a = prec(Mpfr(1) / 3);
    { MpfrPrecisionScope u(53); }
    after_a = mpfr_precision_bits();
  });
  a.join();
  CHECK(seen_a == 100);
  CHECK(seen_b == 4096);
  CHECK(after_a == 100);
  CHECK(prec(Mpfr(1) / 3) == 256);
}

TEST_CASE("MpfrPrecisionScope: parallel_for's workers compute at the caller's precision") {
  MpfrPrecisionScope scope(173);
  std::vector<int> seen(8, 0);
  parallel_for(8, 4, [&](int i) { seen[i] = prec(Mpfr(i + 1) / 3); });
  for (int bits : seen) CHECK(bits == 173);
}

TEST_CASE("sqrt_s(Rational): the exact square root, or not_rational where it is irrational") {
  CHECK(sqrt_s(Rational(9, 4)) == Rational(3, 2));
  CHECK(sqrt_s(Rational(0)) == 0);
  CHECK(abs_s(Rational(-2, 7)) == Rational(2, 7));
  CHECK(to_decimal(Rational(1, 3)) == "1/3");
  CHECK(to_decimal(Rational(1, 3), 5) == "3.3333e-01");
  for (const Rational& x : {Rational(2), Rational(3, 4), Rational(-1)}) {
    try {
      (void)sqrt_s(x, "test root");
      FAIL("expected not_rational");
    } catch (const Error& e) {
      CHECK(e.code() == ErrorCode::not_rational);
    }
  }
}
