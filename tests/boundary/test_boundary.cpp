// Surfaces with boundary (by doubling) and reference surfaces with known period matrices.
// Proofs: proofs/doubling.md, proofs/reference-surfaces.md, proofs/real-curves.md.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <filesystem>
#include <string>
#include <vector>

#include <periodmatrix/periodmatrix.hpp>
#include "doubling/adapted_basis.hpp"
#include "doubling/doubling.hpp"
#include "forms/geometry.hpp"
#include "generate/reference_surfaces.hpp"
#include "mesh/load.hpp"
#include "period/period_matrix.hpp"
#include "doubling/real_basis.hpp"
#include "reduce/compare.hpp"
#include "topology/symplectic.hpp"
#include "../test_support.hpp"

namespace {

using namespace pm;

std::vector<double> lengths_of(const Surface& s) {
  std::vector<double> l = s.squared_lengths_double();
  for (double& x : l) x = std::sqrt(x);
  return l;
}

/// Ω of a closed surface in the greedy canonical basis (energy method).
PeriodMatrix<double> omega_closed(const Surface& s) {
  SymplecticBasis basis = compute_symplectic_basis(s.complex, lengths_of(s));
  auto r = compute_period_matrices<double>(s.complex, squared_lengths<double>(s), basis.dual_cochains);
  return r.method("energy").omega;
}

/// Ω of the double of a genus-0 open surface in the mirror-adapted basis (energy method).
PeriodResult<double> periods_of_double_genus0(const Surface& open) {
  DoubledSurface d = double_surface(open);
  SymplecticBasis basis = symplectic_basis_from_walks(d.surface.complex, adapted_cycles_genus0(d));
  REQUIRE(basis.canonical);
  std::vector<double> sq = pull_back_edge_values(d, squared_lengths<double>(open));
  return compute_period_matrices<double>(d.surface.complex, sq, basis.dual_cochains);
}

double max_abs(const PmMatrix<double>& m) { return m.size() ? m.cwiseAbs().maxCoeff() : 0.0; }

ComplexMatrix<double> as_complex(const PeriodMatrix<double>& o) { return {o.re, o.im}; }


ComplexMatrix<double> reference_matrix(const std::string& name) {
  for (const ReferenceCurve& c : read_reference_curves(std::string(PM_SHARED_DIR) + "/reference/riemann_matrices.json"))
    if (c.name == name) return period_matrix_from_text<double>(c.riemann_matrix);
  FAIL("no reference curve " << name);
  return {};
}

double distance_to(const PeriodMatrix<double>& omega, const ComplexMatrix<double>& ref) {
  CompareOptions options;
  options.search_radius = 0.5;
  CompareResult<double> c = compare_period_matrices<double>(as_complex(omega), ref, 0.05, options);
  REQUIRE_FALSE(c.distance_is_lower_bound);
  CHECK_FALSE(c.mirror);  // orientation conventions agree: the match preserves orientation
  return c.distance;
}

/// The Bolza branch points moved off ∞: a regular octahedron with a face centred at the pole,
/// stereographically projected (proofs/real-curves.md, "Reference curves": a rotation of the
/// octahedron {0, ±1, ±i, ∞}). Ordered so consecutive pairs are disjoint slits.
std::vector<std::complex<double>> bolza_branch_points() {
  const double a = std::sqrt(2.0 + std::sqrt(3.0)), pi = std::acos(-1.0);
  std::vector<std::complex<double>> e;
  for (int k = 0; k < 3; ++k) {
    e.push_back(std::polar(a, 2 * pi * k / 3));
    e.push_back(std::polar(1 / a, 2 * pi * k / 3 + pi / 3));
  }
  return e;
}

std::vector<std::complex<double>> sixth_roots() {
  const double pi = std::acos(-1.0);
  std::vector<std::complex<double>> e;
  for (int k = 0; k < 6; ++k) e.push_back(std::polar(1.0, pi * k / 3));
  return e;
}

}  // namespace

// ---- 1(a) the doubled annulus ----------------------------------------------------------------

TEST_CASE("doubled annulus: tau = i log(r2/r1)/pi, second-order convergence, Re tau = 0 to rounding") {
  const double r1 = 0.5, r2 = 1.0, pi = std::acos(-1.0);
  const double exact = std::log(r2 / r1) / pi;
  std::vector<double> errors;
  for (int n_radial : {4, 8, 16}) {
    // Conformally square cells: angular step 2π/n_ang = radial log step log(r2/r1)/n_rad.
    int n_angular = static_cast<int>(std::lround(2 * pi * n_radial / std::log(r2 / r1)));
    PeriodResult<double> r = periods_of_double_genus0(planar_annulus(r1, r2, n_radial, n_angular));
    REQUIRE(r.genus == 1);
    const auto& omega = r.method("energy").omega;
    CHECK(std::fabs(omega.re(0, 0)) <= 1e-12);
    errors.push_back(std::fabs(omega.im(0, 0) - exact));
    // The basis-independent check: the same surface as τ = i log 2/π (compare, genus 1 via j too).
    ComplexMatrix<double> ref{PmMatrix<double>::Zero(1, 1), PmMatrix<double>::Constant(1, 1, exact)};
    CompareResult<double> c = compare_period_matrices<double>(as_complex(omega), ref, 0.05);
    REQUIRE_FALSE(c.distance_is_lower_bound);
    CHECK_FALSE(c.mirror);
    CHECK(c.distance <= 2 * errors.back() / exact + 1e-12);
  }
  MESSAGE("annulus errors " << errors[0] << " " << errors[1] << " " << errors[2]);
  // Order 2: halving h divides the error by ~4 (≥ 3 asserts an order above 1.5).
  CHECK(errors[0] / errors[1] >= 3.0);
  CHECK(errors[1] / errors[2] >= 3.0);
}

TEST_CASE("doubled annulus through analyze: the pipeline's adapted basis, Re tau = 0") {
  const double pi = std::acos(-1.0);
  Surface s = planar_annulus(0.25, 1.0, 8, static_cast<int>(std::lround(2 * pi * 8 / std::log(4.0))));
  Analysis j = analyze(s, AnalysisOptions{});
  CHECK(j.double_genus == 1);
  double re = j.omega()(0, 0).real();
  double im = j.omega()(0, 0).imag();
  CHECK(std::fabs(re) <= 1e-12);
  CHECK(std::fabs(im - std::log(4.0) / pi) <= 1e-2 * std::log(4.0) / pi);
}

// ---- 1(b) disks with holes -------------------------------------------------------------------

TEST_CASE("disk with 2 and 3 holes: Omega purely imaginary, symmetric, Im positive definite") {
  for (const std::vector<DiskHole>& holes :
       {std::vector<DiskHole>{{{-0.4, 0.0}, 0.2}, {{0.4, 0.1}, 0.15}},
        std::vector<DiskHole>{{{-0.45, 0.0}, 0.18}, {{0.4, 0.3}, 0.15}, {{0.2, -0.45}, 0.2}}}) {
    PeriodResult<double> r = periods_of_double_genus0(disk_with_holes(holes, 24));
    REQUIRE(r.genus == static_cast<int>(holes.size()));
    const auto& e = r.method("energy");
    CHECK(max_abs(e.omega.re) <= 1e-10);
    CHECK(max_abs(e.omega.im - e.omega.im.transpose()) <= 1e-12 * max_abs(e.omega.im));
    CHECK(e.diagnostics.lambda_min_im > 0);
  }
}

TEST_CASE("disk with one concentric hole is the annulus: tau -> i log(1/r)/pi") {
  const double r = 0.4, pi = std::acos(-1.0), exact = std::log(1 / r) / pi;
  std::vector<double> errors;
  for (int res : {10, 20, 40}) {
    PeriodResult<double> p = periods_of_double_genus0(disk_with_holes({{{0.0, 0.0}, r}}, res));
    const auto& o = p.method("energy").omega;
    CHECK(std::fabs(o.re(0, 0)) <= 1e-12);
    errors.push_back(std::fabs(o.im(0, 0) - exact));
  }
  MESSAGE("concentric disk errors " << errors[0] << " " << errors[1] << " " << errors[2]);
  CHECK(errors[1] < errors[0]);
  CHECK(errors[2] < errors[1]);
}

// ---- 1(c) genus ≥ 1 with boundary: the involution-adapted basis --------------------------------

TEST_CASE("involution-adapted basis on a small genus-1 surface with 2 holes: Re Omega = K/2") {
  // A torus of revolution with two holes cut (faces removed around two far-apart vertices).
  Surface torus = torus_of_revolution(2.0, 1.0, 24, 12);
  std::vector<int> keep;
  auto near = [&](int f, std::array<double, 3> c) {
    for (int i = 0; i < 3; ++i) {
      auto p = torus.positions[torus.complex.tail(3 * f + i)];
      double d2 = 0;
      for (int k = 0; k < 3; ++k) d2 += (p[k] - c[k]) * (p[k] - c[k]);
      if (d2 < 0.5 * 0.5) return true;
    }
    return false;
  };
  for (int f = 0; f < torus.complex.num_faces(); ++f)
    if (!near(f, {3.0, 0.0, 0.0}) && !near(f, {-3.0, 0.0, 0.0})) keep.push_back(f);
  Surface open = restrict_to_faces(torus, keep);
  DoubledSurface d = double_surface(open);
  REQUIRE(d.input_genus == 1);
  REQUIRE(d.boundary_loops == 2);
  REQUIRE(d.double_genus == 3);
  RealSymplecticBasis rb = involution_adapted_basis(d, lengths_of(d.surface));
  const int G = d.double_genus;
  // ι_* is an involution reversing intersections: N² = I (checked independently of the normal form).
  const IntMatrix& N = rb.involution;
  for (int i = 0; i < 2 * G; ++i)
    for (int j = 0; j < 2 * G; ++j) {
      std::int64_t s = 0;
      for (int l = 0; l < 2 * G; ++l) s += N(i, l) * N(l, j);
      CHECK(s == (i == j ? 1 : 0));
    }
  CHECK(rank_mod2(rb.K) == 2 * d.input_genus);  // = G + 1 − k (proofs/real-curves.md, Theorem 3)
  std::vector<double> sq = pull_back_edge_values(d, squared_lengths<double>(open));
  auto r = compute_period_matrices<double>(d.surface.complex, sq, rb.basis.dual_cochains);
  const auto& omega = r.method("energy").omega;
  double defect = 0;
  for (int i = 0; i < G; ++i)
    for (int j = 0; j < G; ++j) defect = std::max(defect, std::fabs(2 * omega.re(i, j) - double(rb.K(i, j))));
  MESSAGE("genus-1, 2 holes: max |2 Re Omega - K| = " << defect);
  CHECK(defect <= 1e-10);
  CHECK(r.method("energy").diagnostics.lambda_min_im > 0);
}

TEST_CASE("involution-adapted basis agrees with the genus-0 adapted basis: K = 0 mod 2 and Re Omega = K/2") {
  Surface s = disk_with_holes({{{-0.4, 0.0}, 0.2}, {{0.4, 0.1}, 0.15}}, 16);
  DoubledSurface d = double_surface(s);
  RealSymplecticBasis rb = involution_adapted_basis(d, lengths_of(d.surface));
  CHECK(rank_mod2(rb.K) == 0);  // M-curve: rank 2g = 0
  std::vector<double> sq = pull_back_edge_values(d, squared_lengths<double>(s));
  auto r = compute_period_matrices<double>(d.surface.complex, sq, rb.basis.dual_cochains);
  const auto& omega = r.method("energy").omega;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) CHECK(std::fabs(2 * omega.re(i, j) - double(rb.K(i, j))) <= 1e-10);
  // Same surface as in the genus-0 adapted basis (two independent bases, one Sp(4,Z) class).
  PeriodResult<double> r0 = periods_of_double_genus0(s);
  CompareResult<double> c = compare_period_matrices<double>(as_complex(omega), as_complex(r0.method("energy").omega), 1e-9);
  CHECK(c.equivalent);
  CHECK_FALSE(c.mirror);
}

TEST_CASE("lion statue (genus 3, one boundary loop): double genus 6, Re Omega = K/2, rank_F2 K = 6" *
          doctest::test_suite("slow") * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes/lionstatue.obj"))) {
  const std::string path = std::string(PM_SHARED_DIR) + "/meshes/lionstatue.obj";
  auto t0 = std::chrono::steady_clock::now();
  std::vector<Surface> parts = load_surfaces(path);
  REQUIRE(parts.size() == 1);
  DoubledSurface d = double_surface(parts[0]);
  REQUIRE(d.input_genus == 3);
  REQUIRE(d.boundary_loops == 1);
  REQUIRE(d.double_genus == 6);
  RealSymplecticBasis rb = involution_adapted_basis(d, lengths_of(d.surface));
  CHECK(rank_mod2(rb.K) == 6);
  std::vector<double> sq = pull_back_edge_values(d, squared_lengths<double>(parts[0]));
  auto r = compute_period_matrices<double>(d.surface.complex, sq, rb.basis.dual_cochains);
  const auto& omega = r.method("energy").omega;
  double defect = 0;
  std::string k_text;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      defect = std::max(defect, std::fabs(2 * omega.re(i, j) - double(rb.K(i, j))));
      k_text += std::to_string(rb.K(i, j)) + (j < 5 ? " " : "; ");
    }
  }
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  MESSAGE("lion: K = [" << k_text << "] max |2 Re Omega - K| = " << defect << ", lambda_min Im = "
                        << r.method("energy").diagnostics.lambda_min_im << ", " << secs << " s");
  CHECK(defect <= 1e-8);
  CHECK(r.method("energy").diagnostics.lambda_min_im > 0);
}

// ---- 1(d) the Stanford bunny: 5 holes, genus-4 double ------------------------------------------

TEST_CASE("stanford bunny (genus 0, 5 holes): genus-4 double, Re Omega = 0, Im positive definite" *
          doctest::test_suite("slow") * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes/stanford-bunny.obj"))) {
  const std::string path = std::string(PM_SHARED_DIR) + "/meshes/stanford-bunny.obj";
  std::vector<Surface> parts = load_surfaces(path);
  REQUIRE(parts.size() == 1);
  PeriodResult<double> r = periods_of_double_genus0(parts[0]);
  REQUIRE(r.genus == 4);
  const auto& e = r.method("energy");
  MESSAGE("bunny: max |Re Omega| = " << max_abs(e.omega.re) << ", lambda_min Im = " << e.diagnostics.lambda_min_im);
  CHECK(max_abs(e.omega.re) <= 1e-10);
  CHECK(e.diagnostics.lambda_min_im > 0);
}

// ---- 2. reference surfaces through compare -----------------------------------------------------

TEST_CASE("regular octagon -> Bolza curve (g2_bolza): exact to rounding at every refinement and grading" * doctest::skip(pm::test::absent(PM_SHARED_DIR))) {
  ComplexMatrix<double> bolza = reference_matrix("g2_bolza");
  // The triangulations are invariant under the rotation by pi/4, whose only fixed point in Siegel
  // space is the Bolza matrix: the discrete Omega equals it exactly (proofs/real-curves.md,
  // Theorem 4), so the distance is rounding only, at every size.
  for (int r : {0, 1, 3, 4})
    for (double grading : {1.0, 3.0}) {
      double d = distance_to(omega_closed(regular_octagon_surface(r, grading)), bolza);
      INFO("refinement " << r << ", grading " << grading << ": distance " << d);
      CHECK(d <= 1e-12);
    }
}

TEST_CASE("hyperelliptic covers: y^2 = x^6 - 1 and the Bolza curve (branch points moved off infinity)" * doctest::skip(pm::test::absent(PM_SHARED_DIR))) {
  for (auto [name, points] : {std::pair{std::string("g2_x6_minus_1"), sixth_roots()},
                              std::pair{std::string("g2_bolza"), bolza_branch_points()}}) {
    ComplexMatrix<double> ref = reference_matrix(name);
    double coarse = distance_to(omega_closed(hyperelliptic_cover(points, 8)), ref);
    double fine = distance_to(omega_closed(hyperelliptic_cover(points, 16)), ref);
    MESSAGE(name << ": distance " << coarse << " (resolution 8), " << fine << " (16)");
    CHECK(fine < coarse);
  }
}

TEST_CASE("genus-1 hyperelliptic cover y^2 = x^4 - 1 is y^2 = x^3 - x (j = 1728), through j" * doctest::skip(pm::test::absent(PM_SHARED_DIR))) {
  ComplexMatrix<double> ref = reference_matrix("g1_x3_minus_x");
  std::vector<std::complex<double>> pts{{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  std::vector<double> jd;
  for (int res : {8, 16}) {
    PeriodMatrix<double> o = omega_closed(hyperelliptic_cover(pts, res));
    CompareOptions options;
    options.search_radius = 0.5;
    CompareResult<double> c = compare_period_matrices<double>(as_complex(o), ref, 0.05, options);
    REQUIRE(c.has_j);
    jd.push_back(c.j_difference / 1728.0);
    CHECK_FALSE(c.mirror);
  }
  MESSAGE("y^2 = x^4 - 1: relative |j - 1728| " << jd[0] << ", " << jd[1]);
  CHECK(jd[1] < jd[0]);
}
