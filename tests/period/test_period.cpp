#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "forms/wedge.hpp"
#include "period/period_matrix.hpp"
#include "solve/symmetric_eigen.hpp"
#include "solve/cholmod_solver.hpp"
#include "torus_fixtures.hpp"

using namespace pm;
using pm::test::Diagonals;

namespace {
template <class T>
T max_abs(const PmMatrix<T>& A) {
  T m = 0;
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols(); ++j)
      if (abs_s(T(A(i, j))) > m) m = abs_s(T(A(i, j)));
  return m;
}
double omega_distance(const PeriodMatrix<double>& a, const PeriodMatrix<double>& b) {
  return std::max(max_abs<double>(a.re - b.re), max_abs<double>(a.im - b.im));
}
double uniform(std::mt19937& rng) { return rng() / 4294967296.0 * 2 - 1; }
// A random point of the Siegel upper half space (Y = BBᵀ + I/2).
PeriodMatrix<double> random_siegel(int g, std::mt19937& rng) {
  Eigen::MatrixXd X(g, g), B(g, g);
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      X(i, j) = uniform(rng);
      B(i, j) = uniform(rng);
    }
  X = (X + X.transpose()).eval() / 2;
  return {X, B * B.transpose() + Eigen::MatrixXd::Identity(g, g) / 2};
}
Eigen::MatrixXd random_spd(int n, std::mt19937& rng) {
  Eigen::MatrixXd B(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) B(i, j) = uniform(rng);
  return B * B.transpose() + Eigen::MatrixXd::Identity(n, n) / 4;
}
double min_eigenvalue(const Eigen::MatrixXd& A) { return symmetric_eigen<double>(A).values(0); }
}  // namespace

TEST_CASE("flat tori: energy and both gwy readings give τ exactly (jitter, obtuse, negative weights)") {
  struct Case { double x, y, jitter; Diagonals d; int n, m; };
  for (Case c : {Case{0.3, 1.7, 0.0, Diagonals::main, 6, 5}, Case{-0.4, 0.8, 0.2, Diagonals::random, 7, 6},
                 Case{0.9, 0.5, 0.25, Diagonals::random, 5, 8}, Case{0.0, 1.0, 0.3, Diagonals::anti, 6, 6},
                 Case{0.3, 1.7, 0.3, Diagonals::random, 9, 4}}) {
    auto t = test::flat_torus<double>(c.n, c.m, c.x, c.y, c.jitter, c.d, 17);
    auto r = compute_period_matrices<double>(t.complex, t.sq_lengths, t.cochains);
    REQUIRE(r.genus == 1);
    for (const auto& m : r.methods) {
      INFO(m.name);
      CHECK(std::abs(m.omega.re(0, 0) - c.x) < 1e-13);
      CHECK(std::abs(m.omega.im(0, 0) - c.y) < 1e-13);
    }
    CHECK(r.w_minus_j < 1e-13);
    CHECK(r.star_wedge_defect < 1e-13);
    CHECK(r.s_squared_plus_identity < 1e-12);
    CHECK(r.bounds.width < 1e-12);  // H = Q(τ) is symplectic: the enclosure collapses
    if (c.x == 0.9) CHECK(r.negative_weights > 0);
    // The same with intrinsic Delaunay flips first.
    PeriodOptions opt;
    opt.intrinsic_delaunay = true;
    auto rd = compute_period_matrices<double>(t.complex, t.sq_lengths, t.cochains, opt);
    CHECK(rd.negative_weights == 0);
    CHECK(std::abs(rd.method("energy").omega.re(0, 0) - c.x) < 1e-13);
    CHECK(std::abs(rd.method("energy").omega.im(0, 0) - c.y) < 1e-13);
    // The same through the automatic solver's CHOLMOD branch (threshold below the mesh size).
    PeriodOptions big;
    big.harmonic.solver.cholmod_threshold = 10;
    auto rc = compute_period_matrices<double>(t.complex, t.sq_lengths, t.cochains, big);
    if (cholmod_available()) CHECK(rc.solve.method == "cholmod-supernodal");
    CHECK(std::abs(rc.method("energy").omega.re(0, 0) - c.x) < 1e-13);
    CHECK(std::abs(rc.method("energy").omega.im(0, 0) - c.y) < 1e-13);
  }
}

TEST_CASE_TEMPLATE("flat torus τ at every precision", T, double, long double, Float128, Mpfr) {
  if constexpr (std::is_same_v<T, Mpfr>) set_mpfr_precision_bits(128);
  const T x = parse_scalar<T>("-0.4"), y = parse_scalar<T>("0.8");
  auto t = test::flat_torus<T>(6, 5, x, y, 0.2, Diagonals::random, 9);
  auto r = compute_period_matrices<T>(t.complex, t.sq_lengths, t.cochains);
  // Unit roundoff times a modest condition factor (the pinned Laplacian's κ here is ~10²).
  const T tol = T(1e5) * unit_roundoff<T>();
  for (const auto& m : r.methods) {
    INFO(m.name);
    CHECK(abs_s(T(m.omega.re(0, 0) - x)) < tol);
    CHECK(abs_s(T(m.omega.im(0, 0) - y)) < tol);
  }
  CHECK(r.w_minus_j < tol);
}

TEST_CASE("Qn is symmetric positive definite and symplectic, Qn = H for symplectic H, Q(Ω) round trip") {
  std::mt19937 rng(42);
  for (int g : {1, 2, 3}) {
    Eigen::MatrixXd J = standard_symplectic<double>(g);
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::MatrixXd H = random_spd(2 * g, rng);
      Eigen::MatrixXd Q = symplectic_gram<double>(H);
      double s = max_abs<double>(H);
      CHECK(max_abs<double>(Q - Q.transpose()) < 1e-13 * s);
      CHECK(min_eigenvalue(Q) > 0);
      CHECK(max_abs<double>(Q * J * Q - J) < 1e-11 * s * s);
      // Geometric mean characterisation: Qn H⁻¹ Qn = Jᵀ H⁻¹ J (Riccati equation of A # B).
      Eigen::MatrixXd Hinv = H.inverse();
      CHECK(max_abs<double>(Q * Hinv * Q - J.transpose() * Hinv * J) < 1e-10 * max_abs<double>(Hinv) * s);
      // Ω from Qn is symmetric with Y > 0, and Q(Ω) = Qn.
      PeriodMatrix<double> om = period_energy<double>(H);
      CHECK(max_abs<double>(om.re - om.re.transpose()) < 1e-11 * s);
      CHECK(max_abs<double>(om.im - om.im.transpose()) < 1e-11 * s);
      CHECK(min_eigenvalue(om.im) > 0);
      CHECK(max_abs<double>(gram_of_period_matrix<double>(om) - Q) < 1e-10 * s);
      // A symplectic Gram matrix is its own Qn, and gives back its Ω.
      PeriodMatrix<double> w = random_siegel(g, rng);
      Eigen::MatrixXd Qw = gram_of_period_matrix<double>(w);
      CHECK(max_abs<double>(Qw * J * Qw - J) < 1e-12 * max_abs<double>(Qw) * max_abs<double>(Qw));
      CHECK(max_abs<double>(symplectic_gram<double>(Qw) - Qw) < 1e-11 * max_abs<double>(Qw));
      CHECK(omega_distance(period_energy<double>(Qw), w) < 1e-10 * max_abs<double>(Qw));
      // gwy reading 1: general code == closed formula; genus 1 closed form == general energy.
      CHECK(omega_distance(period_gwy<double>(H, J, GwyReading::normalised),
                           period_gwy_closed_form<double>(H)) < 1e-12 * s);
      if (g == 1) CHECK(omega_distance(period_energy_genus1<double>(H), om) < 1e-13 * s);
    }
  }
}

TEST_CASE("covariance: energy Ω(M⁻ᵀHM⁻¹) = M·Ω(H) for random Sp(2g,Z) M") {
  std::mt19937 rng(7);
  for (int g : {2, 3}) {
    for (int trial = 0; trial < 6; ++trial) {
      IntMatrix M = random_symplectic(g, 6, 100 * g + trial);
      REQUIRE(is_symplectic(M));
      Eigen::MatrixXd H = random_spd(2 * g, rng);
      PeriodMatrix<double> om = period_energy<double>(H);
      PeriodMatrix<double> moved = period_energy<double>(transform_gram<double>(M, H));
      PeriodMatrix<double> acted = apply_symplectic<double>(M, om);
      double scale = std::max(max_abs<double>(moved.re), max_abs<double>(moved.im));
      CHECK(omega_distance(moved, acted) < 1e-9 * scale);
      // The diagnostic over the fixed test set is rounding-sized for energy.
      auto res = evaluate_method<double>("energy", H, standard_symplectic<double>(g));
      CHECK(res.diagnostics.covariance_defect < 1e-10);
      // energy_identity_defect = max_j |x_jᵀ H x_j − Y_jj| / Y_jj, x_j = (e_j, X e_j). Since
      // x_jᵀ Q(Ω) x_j = Y_jj exactly, it equals max_j |x_jᵀ (H − Qn) x_j| / Y_jj: computed here
      // that second way. It vanishes for a symplectic H (H = Qn) and not for this random H.
      Eigen::MatrixXd D = H - symplectic_gram<double>(H);
      double expected = 0;
      for (int j = 0; j < g; ++j) {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * g);
        x(j) = 1;
        x.tail(g) = res.omega.re.col(j);
        expected = std::max(expected, std::abs(x.dot(D * x)) / res.omega.im(j, j));
      }
      CHECK(expected > 1e-6);
      CHECK(std::abs(res.diagnostics.energy_identity_defect - expected) < 1e-10 * (1 + expected));
      PeriodMatrix<double> w = random_siegel(g, rng);
      Eigen::MatrixXd Qw = gram_of_period_matrix<double>(w);
      auto sym = evaluate_method<double>("energy", Qw, standard_symplectic<double>(g));
      CHECK(sym.diagnostics.energy_identity_defect < 1e-11 * max_abs<double>(Qw));
    }
  }
}

TEST_CASE("bounds: H ≥ Q(Ω) implies H_bb⁻¹ ≤ Y_energy ≤ Schur and the true Y is enclosed") {
  std::mt19937 rng(3);
  for (int g : {1, 2, 3}) {
    for (int trial = 0; trial < 5; ++trial) {
      PeriodMatrix<double> w = random_siegel(g, rng);
      Eigen::MatrixXd P = random_spd(2 * g, rng) / 10;
      Eigen::MatrixXd H = gram_of_period_matrix<double>(w) + P;  // H ≥ Q(Ω) as for a mesh
      PeriodBounds<double> b = period_bounds<double>(H);
      PeriodMatrix<double> e = period_energy<double>(H);
      Eigen::MatrixXd Y = (e.im + e.im.transpose()) / 2;
      double s = max_abs<double>(H);
      CHECK(min_eigenvalue(Y - b.lower) >= -1e-12 * s);
      CHECK(min_eigenvalue(b.upper - Y) >= -1e-12 * s);
      CHECK(min_eigenvalue(w.im - b.lower) >= -1e-12 * s);
      CHECK(min_eigenvalue(b.upper - w.im) >= -1e-12 * s);
      CHECK(b.width >= 0);
    }
  }
}

TEST_CASE("torus of revolution: convergence of order 2 to i r/sqrt(R²−r²), bounds, scaling, flips") {
  const double R = 2, r = 1, exact = r / std::sqrt(R * R - r * r);
  double err[2];
  int k = 0;
  for (int m : {10, 20}) {
    auto t = test::torus_of_revolution<double>(2 * m, m, R, r);
    auto res = compute_period_matrices<double>(t.complex, t.sq_lengths, t.cochains);
    const auto& en = res.method("energy");
    err[k++] = std::abs(en.omega.im(0, 0) - exact);
    CHECK(en.diagnostics.bounds_lower_margin >= -1e-12);
    CHECK(en.diagnostics.bounds_upper_margin >= -1e-12);
    CHECK(res.max_harmonic_residual < 1e-12);
    CHECK(res.w_minus_j < 1e-12);
    CHECK(res.star_wedge_defect < 1e-12);
    MESSAGE("m = " << m << ": energy error " << err[k - 1] << " (Re " << en.omega.re(0, 0) << ")" << ", gwy error "
                   << std::abs(res.method("gwy").omega.im(0, 0) - exact) << ", width " << res.bounds.width);
  }
  double order = std::log2(err[0] / err[1]);
  MESSAGE("observed order " << order);
  CHECK(order >= 1.8);
  CHECK(order <= 2.2);

  // Scaling invariance and intrinsic Delaunay on a jittered (non-Delaunay) embedding.
  auto t = test::torus_of_revolution<double>(24, 12, R, r, Diagonals::random, 0.3, 5);
  auto base = compute_period_matrices<double>(t.complex, t.sq_lengths, t.cochains);
  for (double s : {1e-3, 1e3}) {
    std::vector<double> L = t.sq_lengths;
    for (double& l : L) l *= s * s;
    auto sc = compute_period_matrices<double>(t.complex, L, t.cochains);
    for (size_t i = 0; i < base.methods.size(); ++i)
      CHECK(omega_distance(sc.methods[i].omega, base.methods[i].omega) < 1e-12);
  }
  PeriodOptions opt;
  opt.intrinsic_delaunay = true;
  auto fl = compute_period_matrices<double>(t.complex, t.sq_lengths, t.cochains, opt);
  CHECK(base.negative_weights_input > 0);
  CHECK(fl.flips > 0);
  CHECK(fl.negative_weights == 0);
  double e0 = std::abs(base.method("energy").omega.im(0, 0) - exact);
  double e1 = std::abs(fl.method("energy").omega.im(0, 0) - exact);
  MESSAGE("jittered torus: plain cotan error " << e0 << ", intrinsic Delaunay error " << e1);
  CHECK(base.method("energy").omega.im(0, 0) != fl.method("energy").omega.im(0, 0));
  // Both are discretisation errors of a coarse (24×12) mesh whose vertices moved by up to 30% of an
  // edge: measured 0.0128 (plain) and 0.0135 (flipped); the bound allows half as much again, so a
  // change of either method at the percent level fails here.
  CHECK(e0 < 0.02);
  CHECK(e1 < 0.02);
}

TEST_CASE("genus 0 gives empty results, wrong cochains are rejected") {
  Complex tet = build_complex(4, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  std::vector<double> L(tet.num_edges(), 1.0);
  auto r = compute_period_matrices<double>(tet, L, {});
  CHECK(r.genus == 0);
  CHECK(r.H.rows() == 0);
  CHECK(r.methods.empty());

  auto t = test::flat_torus<double>(5, 5, 0.1, 1.0, 0.0, Diagonals::main, 1);
  std::vector<std::vector<std::int64_t>> swapped = {t.cochains[1], t.cochains[0]};  // W = −J
  try {
    compute_period_matrices<double>(t.complex, t.sq_lengths, swapped);
    CHECK(false);
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::bad_cycles);
  }
  auto open = t.cochains;
  open[0][0] += 1;  // no longer closed
  CHECK_THROWS_AS(compute_period_matrices<double>(t.complex, t.sq_lengths, open), Error);
}
