// Tests of selectable precision end to end: the floating pipeline at every scalar, exact mode,
// --verify, the a-posteriori error estimate and the certified enclosure. proofs/error-bounds.md.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "forms/harmonic.hpp"
#include "generate/reference_surfaces.hpp"
#include "period/period_matrix.hpp"
#include "period/error_estimate.hpp"
#include "pipeline/precision_analysis.hpp"
#include "solve/certify.hpp"
#include "period/exact_periods.hpp"
#include "solve/exact.hpp"
#include "topology/symplectic.hpp"

using namespace pm;

namespace {

std::vector<double> edge_lengths(const Surface& s) {
  std::vector<double> l = s.squared_lengths_double();
  for (double& x : l) x = std::sqrt(x);
  return l;
}

std::vector<std::vector<std::int64_t>> dual_cochains(const Surface& s) {
  SymplecticBasis b = compute_symplectic_basis(s.complex, edge_lengths(s));
  REQUIRE(b.canonical);
  return b.dual_cochains;
}

std::vector<std::vector<long long>> as_long_long(const std::vector<std::vector<std::int64_t>>& c) {
  std::vector<std::vector<long long>> out(c.size());
  for (size_t k = 0; k < c.size(); ++k) out[k].assign(c[k].begin(), c[k].end());
  return out;
}

/// τ reduced to the standard fundamental domain of SL(2, Z) (|Re τ| ≤ 1/2, |τ| ≥ 1, and Re τ ≥ 0
/// on the boundary), with τ = x + i y carried as (x, y²) — exact for rationals.
template <class T>
void reduce_tau(T& x, T& y2) {
  for (int it = 0; it < 1000; ++it) {
    // shift x into (-1/2, 1/2]
    T shift = 0;
    while (x - shift > T(1) / 2) shift += 1;
    while (x - shift <= -T(1) / 2) shift -= 1;
    x -= shift;
    T n2 = x * x + y2;
    if (n2 < 1) {
      x = -x / n2;
      y2 = y2 / (n2 * n2);
    } else {
      break;
    }
  }
  if (x * x + y2 == 1 && x < 0) x = -x;  // τ ~ −1/τ on the unit circle
}

/// The genus-2 "L" translation surface of three unit squares A = [0,1]², B = A + 1, C = A + i:
/// row 0 is A, B glued cyclically, row 1 is C glued to itself; column 0 is A, C cyclically,
/// column 1 is B to itself. One vertex (cone angle 6π), 9 loop edges (6 sides of length 1,
/// 3 diagonals of squared length 2), 6 right isosceles triangles: χ = 1 − 9 + 6 = −2.
struct LSurface {
  Complex complex;
  std::vector<Rational> sq_lengths;
};

LSurface l_shaped_surface() {
  // Squares 0 = A, 1 = B, 2 = C; neighbours.
  const int right[3] = {1, 0, 2}, left[3] = {1, 0, 2}, above[3] = {2, 1, 0};
  (void)left;
  // Edges: bottom_X = X, left_X = 3 + X, diag_X = 6 + X (all loops at the one vertex).
  LSurface s;
  Complex& c = s.complex;
  c.num_vertices = 1;
  c.he_vertex.assign(18, 0);
  c.he_edge.resize(18);
  std::vector<int> sign(18);
  for (int X = 0; X < 3; ++X) {
    int t1 = 3 * (2 * X), t2 = 3 * (2 * X + 1);
    // T1 = (BL, BR, TR): bottom_X (+), right side = left_{right(X)} (+), diagonal TR→BL (−).
    c.he_edge[t1] = X, sign[t1] = 1;
    c.he_edge[t1 + 1] = 3 + right[X], sign[t1 + 1] = 1;
    c.he_edge[t1 + 2] = 6 + X, sign[t1 + 2] = -1;
    // T2 = (BL, TR, TL): diagonal (+), top = bottom_{above(X)} reversed (−), left_X downwards (−).
    c.he_edge[t2] = 6 + X, sign[t2] = 1;
    c.he_edge[t2 + 1] = above[X], sign[t2 + 1] = -1;
    c.he_edge[t2 + 2] = 3 + X, sign[t2 + 2] = -1;
  }
  c.edge_halfedge.assign(9, -1);
  std::vector<int> minus(9, -1);
  for (int h = 0; h < 18; ++h) (sign[h] > 0 ? c.edge_halfedge : minus)[c.he_edge[h]] = h;
  c.he_twin.resize(18);
  for (int e = 0; e < 9; ++e) {
    REQUIRE(c.edge_halfedge[e] >= 0);
    REQUIRE(minus[e] >= 0);
    c.he_twin[c.edge_halfedge[e]] = minus[e];
    c.he_twin[minus[e]] = c.edge_halfedge[e];
  }
  c.check_invariants();
  s.sq_lengths.assign(9, Rational(1));
  for (int X = 0; X < 3; ++X) s.sq_lengths[6 + X] = 2;
  return s;
}

RationalMatrix parse_rational_matrix(const std::vector<std::vector<std::string>>& r) {
  RationalMatrix m(static_cast<int>(r.size()), static_cast<int>(r.size()));
  for (int i = 0; i < m.rows; ++i)
    for (int j = 0; j < m.cols; ++j) m(i, j) = parse_exact_rational(r[i][j]);
  return m;
}

/// Leading principal minors all positive, exactly (Sylvester): H is positive definite.
bool positive_definite_exact(RationalMatrix a) {
  for (int k = 0; k < a.rows; ++k) {
    if (a(k, k) <= 0) return false;
    for (int i = k + 1; i < a.rows; ++i) {
      Rational f = a(i, k) / a(k, k);
      for (int j = k; j < a.cols; ++j) a(i, j) -= f * a(k, j);
    }
  }
  return true;
}

template <class T>
void set_precision_for() {
  if constexpr (std::is_same_v<T, Mpfr>) set_mpfr_precision_bits(128);
}

/// The matrix copied exactly into Mpfr numbers of the current (higher) precision.
PmMatrix<Mpfr> high(const PmMatrix<Mpfr>& m) {
  PmMatrix<Mpfr> out(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      Mpfr y;
      mpfr_set(y.backend().data(), m(i, j).backend().data(), MPFR_RNDN);
      out(i, j) = y;
    }
  return out;
}

/// Potentials of the double harmonic forms, each passed through `round` (to make them worse).
template <class Round>
std::vector<std::vector<double>> harmonic_potentials(const Surface& s,
                                                     const std::vector<std::vector<std::int64_t>>& cochains, Round round) {
  HarmonicForms<double> hf =
      harmonic_projection<double>(s.complex, compute_geometry<double>(s.complex, squared_lengths<double>(s)), cochains);
  std::vector<std::vector<double>> f(cochains.size(), std::vector<double>(s.complex.num_vertices));
  for (size_t k = 0; k < cochains.size(); ++k)
    for (int v = 0; v < s.complex.num_vertices; ++v) f[k][v] = round(hf.potentials(v, static_cast<Eigen::Index>(k)));
  return f;
}

CertifiedEnclosure certify_im_period_for_test(const Surface& s, const std::vector<std::vector<std::int64_t>>& cochains) {
  std::vector<Rational> sq = exact_lengths_for(s, true);
  auto unchanged = [](double x) { return x; };
  return certify_im_period(s.complex, sq, cochains, harmonic_potentials(s, cochains, unchanged), 128);
}

Mpfr width(const CertifiedInterval& i) { return i.upper - i.lower; }

}  // namespace

TEST_CASE_TEMPLATE("jittered flat torus: tau = 1/2 + i to c u_T cond at every precision", T, double, long double,
                   Float128, Mpfr) {
  set_precision_for<T>();
  FlatTorusOptions o;
  o.jitter = 0.1;
  o.seed = 7;
  Surface s = flat_torus("1/2", "1", 6, 5, o);
  auto cochains = dual_cochains(s);
  PeriodResult<T> r = compute_period_matrices<T>(s.complex, squared_lengths<T>(s), cochains);
  // The jittered mesh is still a triangulation of the flat torus, whose discrete harmonic forms
  // are the exact ds, dt (proofs/flat-torus.md): the only error is rounding.
  T x = r.method("energy").omega.re(0, 0), y = r.method("energy").omega.im(0, 0);
  T y2 = y * y;
  reduce_tau(x, y2);
  const T u = unit_roundoff<T>();
  const T bound = 100 * u * T(std::max(1.0, r.condition_estimate));
  MESSAGE(std::string(ScalarTraits<T>::name()) << ": Re tau = " << to_decimal(x, 8)
                                  << ", bound " << to_decimal(bound, 3));
  // Re τ = 1/2 lies on the boundary of the fundamental domain: compare modulo 1.
  T dx = std::min(abs_s(T(x - T(1) / 2)), abs_s(T(x + T(1) / 2)));
  CHECK(dx <= bound);
  CHECK(abs_s(T(sqrt_s(y2) - 1)) <= bound);
  if constexpr (std::is_same_v<T, Mpfr>) set_mpfr_precision_bits(128);
}

TEST_CASE("exact mode: flat tori give tau = 1/2 + i exactly") {
  for (Surface s : {flat_torus("1/2", "1", 3, 2), one_vertex_torus("1/2", "1")}) {
    std::vector<Rational> sq = exact_lengths_for(s, true);
    ExactPeriodResult j = exact_period_data(s.complex, sq, dual_cochains(s), 40);
    const ExactPeriods& ex = j.exact;
    CHECK(ex.W_equals_J);
    RationalMatrix H = parse_rational_matrix(ex.H);
    REQUIRE(H.rows == 2);
    CHECK(H(0, 1) == H(1, 0));
    Rational x = -H(0, 1) / H(1, 1), y2 = (H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0)) / (H(1, 1) * H(1, 1));
    // The closed form agrees with the text printed.
    ExactGenusOneTau tau = exact_genus_one_tau(H);
    REQUIRE(ex.has_tau);
    CHECK(ex.tau_text == tau.text());
    CHECK(tau.re == x);
    CHECK(tau.im_squared == y2);
    reduce_tau(x, y2);
    CHECK(x == Rational(1, 2));
    CHECK(y2 == Rational(1));
    // The 40-digit energy Ω is τ in the same basis.
    set_mpfr_precision_bits(256);
    auto close = [](const std::string& a, const std::string& b) {
      return abs_s(Mpfr(parse_scalar<Mpfr>(a) - parse_scalar<Mpfr>(b))) <= Mpfr("1e-39");
    };
    REQUIRE(j.methods.size() == 3);
    CHECK(close(to_decimal(j.methods[0].re(0, 0), 40), tau.re_decimal(40)));
    CHECK(close(to_decimal(j.methods[0].im(0, 0), 40), tau.im_decimal(40)));
    set_mpfr_precision_bits(128);
    MESSAGE("tau = " << tau.text());
  }
}

TEST_CASE("exact mode: genus-2 L surface of three unit squares has W = J and SPD H") {
  LSurface L = l_shaped_surface();
  CHECK(L.complex.euler_characteristic() == -2);
  SymplecticBasis b = compute_symplectic_basis(L.complex, std::vector<double>(9, 1.0));
  REQUIRE(b.canonical);
  ExactPeriodData p = exact_periods(L.complex, L.sq_lengths,
                                    as_long_long(b.dual_cochains));
  RationalMatrix J(4, 4);
  for (int i = 0; i < 2; ++i) J(i, 2 + i) = 1, J(2 + i, i) = -1;
  CHECK(p.W == J);
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) CHECK(p.H(i, k) == p.H(k, i));
  CHECK(positive_definite_exact(p.H));
  // Ω of the energy method from the exact H at 200 bits is symmetric to the rounding level.
  set_mpfr_precision_bits(200);
  PeriodMatrix<Mpfr> om = period_energy<Mpfr>(to_mpfr(p.H));
  Mpfr asym = 0;
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k) {
      asym = std::max(asym, Mpfr(abs_s(Mpfr(om.re(i, k) - om.re(k, i)))));
      asym = std::max(asym, Mpfr(abs_s(Mpfr(om.im(i, k) - om.im(k, i)))));
    }
  CHECK(asym < Mpfr("1e-55"));
  // The pipeline's exact stage gives the same Ω (40 digits) and names W = J.
  ExactPeriodResult j = exact_period_data(L.complex, L.sq_lengths, b.dual_cochains, 40);
  CHECK(j.exact.W_equals_J);
  REQUIRE(j.methods.size() == 3);
  CHECK(to_decimal(j.methods[0].im(0, 0), 40) == to_decimal(om.im(0, 0), 40));
  MESSAGE("L surface: Omega = [[" << to_decimal(om.re(0, 0), 12) << " + i " << to_decimal(om.im(0, 0), 12) << ", "
                                  << to_decimal(om.re(0, 1), 12) << " + i " << to_decimal(om.im(0, 1), 12) << "], ...]");
  set_mpfr_precision_bits(128);
}

TEST_CASE("exact mode: a face with irrational area is named") {
  Surface s = torus_of_revolution(2, 1, 6, 4);
  try {
    exact_lengths_for(s, false);
    FAIL("expected not_rational");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::not_rational);
    CHECK(e.element().rfind("face ", 0) == 0);
  }
}

TEST_CASE("verify: double on a torus of revolution agrees with 106 bits to >= 13 digits") {
  Surface s = torus_of_revolution(2, 1, 16, 10);
  auto cochains = dual_cochains(s);
  PeriodOptions po;
  po.estimate_inputs = true;
  PeriodResult<double> r = compute_period_matrices<double>(s.complex, squared_lengths<double>(s), cochains, po);
  Verification v = verify_periods<double>(s, nullptr, cochains, po, r);
  CHECK(v.bits >= 106);  // Boost rounds up to whole decimal digits
  REQUIRE(v.agreeing_digits.size() == 6);
  for (const auto& [name, d] : v.agreeing_digits) CHECK_MESSAGE(d >= 13, name);
  // The a-posteriori estimate at double does not claim more than the verification shows.
  ErrorEstimate<double> e = estimate_period_error<double>(r);
  auto digits = [&](const std::string& key) {
    for (const auto& [name, d] : v.agreeing_digits)
      if (name == key) return std::min(d, 99.0);
    FAIL("no " << key);
    return 0.0;
  };
  double actual = std::min(digits("energy_re"), digits("energy_im"));
  MESSAGE("double: estimated correct digits " << e.correct_digits << ", measured " << actual);
  CHECK(e.correct_digits <= actual + 1);
  CHECK(e.correct_digits >= 8);
}

TEST_CASE("error estimate: 128-bit digits claimed are confirmed by 256 bits") {
  Surface s = torus_of_revolution(2, 1, 12, 8);
  auto cochains = dual_cochains(s);
  PeriodOptions po;
  po.estimate_inputs = true;
  set_mpfr_precision_bits(128);
  PeriodResult<Mpfr> r128 = compute_period_matrices<Mpfr>(s.complex, squared_lengths<Mpfr>(s), cochains, po);
  ErrorEstimate<Mpfr> e = estimate_period_error<Mpfr>(r128);
  set_mpfr_precision_bits(256);
  PmMatrix<Mpfr> re128 = high(r128.method("energy").omega.re), im128 = high(r128.method("energy").omega.im);
  PeriodResult<Mpfr> r256 = compute_period_matrices<Mpfr>(s.complex, squared_lengths<Mpfr>(s), cochains);
  double actual = std::min(agreeing_digits(re128, r256.method("energy").omega.re),
                           agreeing_digits(im128, r256.method("energy").omega.im));
  MESSAGE("128 bits: estimated " << e.correct_digits << " digits; measured agreement with 256 bits: " << actual);
  CHECK(e.correct_digits <= actual + 1);
  CHECK(e.correct_digits >= 20);
  set_mpfr_precision_bits(128);
}

TEST_CASE("error estimate: the rounding terms in units of u are the same at double and 256 bits") {
  // The terms of proofs/error-bounds.md §2 divided by u depend on the weights, forms and potentials
  // only (equal at both precisions to ~1e-15), except the second-order ones (below u): evaluated in
  // double from a double run and from a 256-bit run, they must agree to ~1e-12.
  Surface s = torus_of_revolution(2, 1, 12, 8);
  auto cochains = dual_cochains(s);
  PeriodOptions po;
  po.estimate_inputs = true;
  PeriodResult<double> rd = compute_period_matrices<double>(s.complex, squared_lengths<double>(s), cochains, po);
  set_mpfr_precision_bits(256);
  PeriodResult<Mpfr> rm = compute_period_matrices<Mpfr>(s.complex, squared_lengths<Mpfr>(s), cochains, po);
  REQUIRE(rd.gram_rounding);
  REQUIRE(rm.gram_rounding);
  const Eigen::MatrixXd& a = rd.gram_rounding->rounding;
  const Eigen::MatrixXd& b = rm.gram_rounding->rounding;
  REQUIRE(a.rows() == 2);
  CHECK(a.minCoeff() > 0);
  CHECK((a - b).cwiseAbs().maxCoeff() <= 1e-12 * b.cwiseAbs().maxCoeff());
  // Back in T: the rounding term is that matrix times u = 2^-256.
  ErrorEstimate<Mpfr> e = estimate_period_error<Mpfr>(rm);
  Mpfr expected = Mpfr(b.maxCoeff()) * unit_roundoff<Mpfr>();
  CHECK(abs_s(Mpfr(e.rounding_term - expected)) <= expected * 1e-15);
  set_mpfr_precision_bits(128);
}

TEST_CASE("harmonic stage: residual_in_u is the divergence of the forms scaled by 2^bits") {
  Surface s = torus_of_revolution(2, 1, 10, 7);
  auto cochains = dual_cochains(s);
  set_mpfr_precision_bits(200);
  Geometry<Mpfr> geo = compute_geometry<Mpfr>(s.complex, squared_lengths<Mpfr>(s));
  HarmonicForms<Mpfr> hf = harmonic_projection<Mpfr>(s.complex, geo, cochains);
  DenseMatrixT<Mpfr> div = weighted_divergence<Mpfr>(s.complex, geo.weight, hf.forms);
  REQUIRE(hf.residual_in_u.rows() == div.rows());
  REQUIRE(hf.residual_in_u.cols() == div.cols());
  double worst = 0, largest = 0;
  for (Eigen::Index v = 0; v < div.rows(); ++v)
    for (Eigen::Index k = 0; k < div.cols(); ++k) {
      // |div| · 2^200 in MPFR (exact), then compared with the stored double.
      Mpfr scaled = abs_s(Mpfr(div(v, k))) / unit_roundoff<Mpfr>();
      const double d = scaled.convert_to<double>();
      worst = std::max(worst, std::abs(hf.residual_in_u(v, k) - d) / std::max(d, 1e-300));
      largest = std::max(largest, d);
      CHECK(hf.residual_in_u(v, k) >= d * (1 - 1e-15));  // rounded up
    }
  CHECK(worst <= 1e-15);
  CHECK(largest > 0);  // the residual is not zero (it is rounding), so the comparison means something
  set_mpfr_precision_bits(128);
}

TEST_CASE("refinement and a direct MPFR factorization agree at 128 bits") {
  Surface s = torus_of_revolution(2, 1, 10, 7);
  auto cochains = dual_cochains(s);
  set_mpfr_precision_bits(128);
  PeriodOptions a, b;
  a.harmonic.solver.kind = SolverKind::refine;
  b.harmonic.solver.kind = SolverKind::direct;
  PeriodResult<Mpfr> ra = compute_period_matrices<Mpfr>(s.complex, squared_lengths<Mpfr>(s), cochains, a);
  PeriodResult<Mpfr> rb = compute_period_matrices<Mpfr>(s.complex, squared_lengths<Mpfr>(s), cochains, b);
  CHECK(ra.solve.method != rb.solve.method);
  // Relative to max |Ω|: Re Ω = 0 for the torus of revolution's symmetric basis would make a
  // normwise comparison of Re Ω alone compare rounding noise.
  Mpfr scale = std::max(abs_s(rb.method("energy").omega.re(0, 0)), abs_s(rb.method("energy").omega.im(0, 0)));
  double d = std::min(agreeing_digits(ra.method("energy").omega.re, rb.method("energy").omega.re, scale),
                      agreeing_digits(ra.method("energy").omega.im, rb.method("energy").omega.im, scale));
  set_mpfr_precision_bits(256);
  PeriodResult<Mpfr> ref = compute_period_matrices<Mpfr>(s.complex, squared_lengths<Mpfr>(s), cochains, a);
  double da = agreeing_digits(high(ra.method("energy").omega.im), ref.method("energy").omega.im);
  double db = agreeing_digits(high(rb.method("energy").omega.im), ref.method("energy").omega.im);
  PeriodResult<Mpfr> ref_direct = compute_period_matrices<Mpfr>(s.complex, squared_lengths<Mpfr>(s), cochains, b);
  double da2 = agreeing_digits(high(ra.method("energy").omega.im), ref_direct.method("energy").omega.im);
  double db2 = agreeing_digits(high(rb.method("energy").omega.im), ref_direct.method("energy").omega.im);
  MESSAGE("vs 256-bit direct: refine " << da2 << ", direct " << db2 << " digits; 256-bit refine vs direct "
                                       << agreeing_digits(ref.method("energy").omega.im, ref_direct.method("energy").omega.im)
                                       << "; refinement steps " << ra.solve.iterations << ", note: " << ra.solve.note);
  set_mpfr_precision_bits(128);
  MESSAGE(ra.solve.method << " vs " << rb.solve.method << ": " << d << " digits; vs 256-bit refinement: "
                          << da << " and " << db << " digits");
  // Both solvers reach the 128-bit answer (checked against 256 bits), and agree with each other
  // to the claimed digits relative to max |Ω|. (Re Ω ≈ 6e-21 here: the ~1e-19 seen earlier was
  // the difference relative to Re Ω itself, 3e-40 absolute, below the 128-bit rounding of |Ω|.)
  CHECK(da >= 35);
  CHECK(db >= 35);
  CHECK(d >= 35);
}

TEST_CASE("certify: exact flat torus enclosure contains Im tau and is tight") {
  Surface s = flat_torus("1/2", "1", 3, 2);
  auto cochains = dual_cochains(s);
  CertifiedEnclosure enc = certify_im_period_for_test(s, cochains);
  REQUIRE(enc.im_diagonal.size() == 1);
  std::vector<Rational> sq = exact_lengths_for(s, true);
  ExactPeriodData p = exact_periods(s.complex, sq, as_long_long(cochains));
  ExactGenusOneTau tau = exact_genus_one_tau(p.H);
  set_mpfr_precision_bits(256);
  Mpfr im = sqrt_s(Mpfr(tau.im_squared.convert_to<Mpfr>()));
  MESSAGE("certified [" << to_decimal(enc.im_diagonal[0].lower, 30) << ", " << to_decimal(enc.im_diagonal[0].upper, 30)
                        << "], Im tau = " << to_decimal(im, 30));
  CHECK(enc.im_diagonal[0].lower <= im);
  CHECK(im <= enc.im_diagonal[0].upper);
  CHECK(enc.im_diagonal[0].upper - enc.im_diagonal[0].lower < Mpfr("1e-25"));
  set_mpfr_precision_bits(128);
}

TEST_CASE("certify: torus of revolution enclosure contains the energy Y and the floating bounds") {
  Surface s = torus_of_revolution(2, 1, 12, 8);
  auto cochains = dual_cochains(s);
  Certificate j = certify_periods(s, nullptr, cochains, false, 128);
  REQUIRE(j.im_diagonal.size() == 1);
  set_mpfr_precision_bits(128);
  PeriodResult<Mpfr> r = compute_period_matrices<Mpfr>(s.complex, squared_lengths<Mpfr>(s), cochains);
  Mpfr lower = parse_scalar<Mpfr>(j.im_diagonal[0].first);
  Mpfr upper = parse_scalar<Mpfr>(j.im_diagonal[0].second);
  const Mpfr& y = r.method("energy").omega.im(0, 0);
  CHECK(lower <= y);
  CHECK(y <= upper);
  // The certified interval is the floating Loewner enclosure up to rounding (tiny next to its width).
  Mpfr slack = (upper - lower) * Mpfr("1e-6");
  CHECK(abs_s(Mpfr(lower - r.bounds.lower(0, 0))) <= slack);
  CHECK(abs_s(Mpfr(upper - r.bounds.upper(0, 0))) <= slack);
}

TEST_CASE("certify: genus-2 enclosure contains the 512-bit discrete energy Y and Loewner bounds") {
  // H ⪯ H̃ (the discrete harmonic forms minimise the cotan energy among closed cochains with their
  // periods), so (H̃_bb⁻¹)_jj ≤ (H_bb⁻¹)_jj ≤ Y_energy,jj ≤ Schur(H)_jj ≤ Schur(H̃)_jj
  // (proofs/bounds.md, proofs/error-bounds.md §4): the Arb enclosure must contain the independently
  // computed 512-bit values, and its slack over them is only the double potentials' error.
  Surface s = genus_surface(2, 6);
  auto cochains = dual_cochains(s);
  auto unchanged = [](double x) { return x; };
  CertifiedEnclosure enc = certify_im_period(s.complex, exact_squared_lengths(s, false), cochains,
                                             harmonic_potentials(s, cochains, unchanged), 128);
  REQUIRE(enc.im_diagonal.size() == 2);
  CHECK(enc.bits == 128);
  MpfrPrecisionScope scope(512);
  PeriodResult<Mpfr> r = compute_period_matrices<Mpfr>(s.complex, squared_lengths<Mpfr>(s), cochains);
  for (int j = 0; j < 2; ++j) {
    const CertifiedInterval& c = enc.im_diagonal[j];
    const Mpfr& y = r.method("energy").omega.im(j, j);
    MESSAGE("Y_" << j << j << " in [" << to_decimal(c.lower, 30) << ", " << to_decimal(c.upper, 30) << "], energy "
                 << to_decimal(y, 30));
    CHECK(c.lower <= r.bounds.lower(j, j));
    CHECK(r.bounds.lower(j, j) <= y);
    CHECK(y <= r.bounds.upper(j, j));
    CHECK(r.bounds.upper(j, j) <= c.upper);
    CHECK(r.bounds.lower(j, j) - c.lower < width(c) * Mpfr("1e-12"));
    CHECK(c.upper - r.bounds.upper(j, j) < width(c) * Mpfr("1e-12"));
  }
  // The Gram balls contain the 512-bit discrete H only from above on the diagonal (H ⪯ H̃).
  for (int k = 0; k < 4; ++k) CHECK(r.H(k, k) <= enc.gram[k][k].upper);
}

TEST_CASE("certify: flat torus widths shrink as the potentials get more accurate, all contain Im tau = 1") {
  // On a flat torus Y_poly = Im τ exactly and the Loewner gap is quadratic in the potentials' error:
  // f = 0 (the integer cochains themselves), f rounded to float, f at double.
  Surface s = flat_torus("1/2", "1", 24, 16);
  auto cochains = dual_cochains(s);
  std::vector<Rational> sq = exact_lengths_for(s, true);
  auto zero = [](double) { return 0.0; };
  auto to_float = [](double x) { return static_cast<double>(static_cast<float>(x)); };
  auto same = [](double x) { return x; };
  CertifiedEnclosure e0 = certify_im_period(s.complex, sq, cochains, harmonic_potentials(s, cochains, zero), 128);
  CertifiedEnclosure e1 = certify_im_period(s.complex, sq, cochains, harmonic_potentials(s, cochains, to_float), 128);
  CertifiedEnclosure e2 = certify_im_period(s.complex, sq, cochains, harmonic_potentials(s, cochains, same), 128);
  MpfrPrecisionScope scope(128);
  const Mpfr one = 1;
  for (const CertifiedEnclosure* e : {&e0, &e1, &e2}) {
    REQUIRE(e->im_diagonal.size() == 1);
    CHECK(e->im_diagonal[0].lower <= one);
    CHECK(one <= e->im_diagonal[0].upper);
  }
  const Mpfr w0 = width(e0.im_diagonal[0]), w1 = width(e1.im_diagonal[0]), w2 = width(e2.im_diagonal[0]);
  MESSAGE("widths: f = 0 " << to_decimal(w0, 4) << ", float " << to_decimal(w1, 4) << ", double " << to_decimal(w2, 4));
  CHECK(w1 < w0 * Mpfr("1e-6"));
  CHECK(w2 < w1 * Mpfr("1e-6"));
}
