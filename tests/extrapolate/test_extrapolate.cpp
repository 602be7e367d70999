// Richardson extrapolation of period matrices: proofs/extrapolation.md.
#include <doctest/doctest.h>

#include <cmath>

#include "core/error.hpp"
#include "extrapolate/extrapolate.hpp"

using namespace pm;

namespace {

ComplexMatrix<double> cm(double a, double b, double c, double d, double e, double f) {
  ComplexMatrix<double> m{RealMatrix<double>(2, 2), RealMatrix<double>(2, 2)};
  m.re << a, b, b, c;
  m.im << d, e, e, f;
  return m;
}

ComplexMatrix<double> add(const ComplexMatrix<double>& x, const ComplexMatrix<double>& y, double s) {
  return {x.re + s * y.re, x.im + s * y.im};
}

double max_diff(const ComplexMatrix<double>& a, const ComplexMatrix<double>& b) {
  double m = 0;
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.rows(); ++j) m = std::max(m, std::hypot(a.re(i, j) - b.re(i, j), a.im(i, j) - b.im(i, j)));
  return m;
}

/// Elementary symplectic matrices [[I, S], [0, I]] and [[I, 0], [S, I]] (S symmetric integer).
IntMatrix upper(int s00, int s01, int s11) {
  IntMatrix m = IntMatrix::Identity(4, 4);
  m(0, 2) = s00, m(0, 3) = s01, m(1, 2) = s01, m(1, 3) = s11;
  return m;
}
IntMatrix lower(int s00, int s01, int s11) {
  IntMatrix m = IntMatrix::Identity(4, 4);
  m(2, 0) = s00, m(2, 1) = s01, m(3, 0) = s01, m(3, 1) = s11;
  return m;
}

// A generic point of Siegel space (no automorphisms, so the basis transforms are unique up to -I).
const ComplexMatrix<double> kLimit = cm(0.21, -0.13, 0.37, 1.1, 0.23, 0.8);
const ComplexMatrix<double> kC1 = cm(0.3, -0.1, 0.2, 0.4, 0.1, -0.3);
const ComplexMatrix<double> kC2 = cm(-0.5, 0.2, 0.1, 0.2, -0.3, 0.6);
const ComplexMatrix<double> kC3 = cm(0.7, 0.4, -0.2, -0.6, 0.5, 0.3);

/// Omega(h) = limit + c1 (s h)^p1 + c2 (s h)^p2 + c3 (s h)^p3 at faces 100 * 4^i, h = (F_last / F)^(1/2).
std::vector<ExtrapolationLevel<double>> synthetic(int n, double p1, double p2, double p3, double s,
                                                  std::vector<long long> faces = {}) {
  if (faces.empty())
    for (int i = 0; i < n; ++i) faces.push_back(100LL << (2 * i));
  std::vector<ExtrapolationLevel<double>> v;
  for (int i = 0; i < n; ++i) {
    double h = std::sqrt(double(faces.back()) / double(faces[i]));
    ComplexMatrix<double> o = add(add(add(kLimit, kC1, std::pow(s * h, p1)), kC2, std::pow(s * h, p2)), kC3, std::pow(s * h, p3));
    v.push_back({"level" + std::to_string(i), faces[i], o, IntMatrix()});
  }
  return v;
}

}  // namespace

TEST_CASE("extrapolate: an exact h^2, h^4, h^6 expansion is removed, in any bases, orders estimated") {
  auto levels = synthetic(5, 2, 4, 6, 0.05);
  // Each coarser level in its own symplectic basis: Omega_i' = P_i . Omega_i.
  std::vector<IntMatrix> P = {upper(1, 0, -1) * lower(0, 1, 0), lower(1, 1, 2), upper(0, 1, 0), lower(-1, 0, 1) * upper(2, 0, 0)};
  for (int i = 0; i < 4; ++i) levels[i].omega = apply_symplectic<double>(P[i], levels[i].omega);
  ExtrapolationResult<double> r = extrapolate(levels);
  CHECK(r.orders_estimated);
  REQUIRE(r.orders.size() == 3);
  CHECK(r.orders[0] == 2.0);
  CHECK(r.orders[1] == 4.0);
  CHECK(r.orders[2] == 6.0);
  CHECK(r.reliable);
  CHECK(max_diff(r.omega, kLimit) < 1e-12);
  CHECK(r.error_estimate >= max_diff(r.omega, kLimit));
  for (int i = 0; i < 4; ++i) {
    // The transform found undoes P_i (up to the sign -I, which acts trivially).
    IntMatrix MP = r.levels[i].transform * P[i];
    CHECK((MP == IntMatrix::Identity(4, 4) || MP == -IntMatrix::Identity(4, 4)));
    CHECK(r.levels[i].transform_from_compare);
  }
  // Observed orders of column 0 tend to 2 (exactly 2 is only reached as the h^4 term vanishes).
  CHECK(std::fabs(r.observed_orders[0].back() - 2) < 0.05);
}

TEST_CASE("extrapolate: given orders on non-geometric face counts are exact for that expansion") {
  auto levels = synthetic(4, 2, 4, 6, 0.0, {1000, 1700, 3100, 5000});
  for (int i = 0; i < 4; ++i) {  // only h^2 and h^4 terms
    double h = std::sqrt(5000.0 / levels[i].faces);
    levels[i].omega = add(add(kLimit, kC1, std::pow(0.1 * h, 2)), kC2, std::pow(0.1 * h, 4));
  }
  ExtrapolationOptions o;
  o.orders = {2, 4};
  ExtrapolationResult<double> r = extrapolate(levels, o);
  CHECK(!r.orders_estimated);
  CHECK(max_diff(r.omega, kLimit) < 1e-13);
  // Dropping the h^4 term leaves an error the estimate must cover.
  o.orders = {2};
  ExtrapolationResult<double> r1 = extrapolate(levels, o);
  CHECK(max_diff(r1.omega, kLimit) > 1e-6);
  CHECK(r1.error_estimate >= max_diff(r1.omega, kLimit));
}

TEST_CASE("extrapolate: data that do not fit the assumed expansion are flagged, the estimate stays above the error") {
  SUBCASE("half-integer leading order") {
    auto levels = synthetic(5, 1.5, 3, 4.5, 0.05);
    ExtrapolationResult<double> r = extrapolate(levels);
    CHECK(!r.reliable);
    CHECK(r.error_estimate >= max_diff(r.omega, kLimit));
  }
  SUBCASE("orders given wrongly") {
    auto levels = synthetic(5, 1, 2, 3, 0.05);
    ExtrapolationOptions o;
    o.orders = {2, 4, 6};
    ExtrapolationResult<double> r = extrapolate(levels, o);
    CHECK(!r.reliable);
    CHECK(r.error_estimate >= max_diff(r.omega, kLimit));
  }
}

TEST_CASE("extrapolate: argument checks") {
  auto levels = synthetic(4, 2, 4, 6, 0.05);
  CHECK_THROWS_AS(extrapolate(std::vector<ExtrapolationLevel<double>>(levels.begin(), levels.begin() + 2)), Error);
  auto swapped = levels;
  std::swap(swapped[1], swapped[2]);
  CHECK_THROWS_AS(extrapolate(swapped), Error);
  auto other = levels;
  other[0].omega = cm(0.1, 0.0, 0.2, 2.5, 0.3, 0.7);  // a different surface
  CHECK_THROWS_AS(extrapolate(other), Error);
  ExtrapolationOptions bad;
  bad.orders = {4, 2};
  CHECK_THROWS_AS(extrapolate(levels, bad), Error);
}

TEST_CASE("extrapolate: an order resting on one observation that breaks the progression is not used (E4)") {
  // h^2, h^3 and a small h^6 term on five levels: after 2, 3 the progression predicts 4, the
  // single observation of column 2 says about 6: that order is not used, the result keeps 2, 3,
  // and its estimate still covers the error the h^6 term leaves.
  auto levels = synthetic(5, 2, 3, 6, 0.05);
  ExtrapolationResult<double> r = extrapolate(levels);
  REQUIRE(r.orders.size() == 2);
  CHECK(r.orders[0] == 2.0);
  CHECK(r.orders[1] == 3.0);
  CHECK(r.notes.size() == 1);
  CHECK(r.error_estimate >= max_diff(r.omega, kLimit));
  // A third order that continues the progression (2, 4, 6) is used.
  ExtrapolationResult<double> r6 = extrapolate(synthetic(5, 2, 4, 6, 0.05));
  REQUIRE(r6.orders.size() == 3);
  CHECK(r6.orders[2] == 6.0);
  CHECK(r6.notes.empty());
  CHECK(max_diff(r6.omega, kLimit) < 1e-12);
}

TEST_CASE("extrapolate: when the given orders use every level, the estimate still has a coarser window (E5)") {
  // True orders 2, 4.2, 6 on four levels, orders 2, 4, 6 given: the final extrapolant uses all four
  // levels, so its column has no coarser window. The change against one term fewer alone (the
  // estimate before E5) is half the error here and the data are not flagged; the spread of the
  // previous column's two windows covers it.
  auto levels = synthetic(4, 2, 4.2, 6, 0.03);
  ExtrapolationOptions o;
  o.orders = {2, 4, 6};
  ExtrapolationResult<double> r = extrapolate(levels, o);
  o.orders = {2, 4};
  ExtrapolationResult<double> fewer = extrapolate(std::vector<ExtrapolationLevel<double>>(levels.begin() + 1, levels.end()), o);
  const double err = max_diff(r.omega, kLimit), one_term_fewer = max_diff(r.omega, fewer.omega);
  CAPTURE(err);
  CAPTURE(one_term_fewer);
  CAPTURE(r.error_estimate);
  REQUIRE(r.orders.size() == 3);
  CHECK(r.reliable);
  CHECK(one_term_fewer < err);
  CHECK(r.error_estimate >= err);
}
