// Convergence to known limits and extrapolation on generated surfaces: proofs/extrapolation.md,
// proofs/reference-surfaces.md ("Hyperelliptic covers on the sphere").
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>

#include "json/json.hpp"
#include <periodmatrix/periodmatrix.hpp>
#include "extrapolate/extrapolate.hpp"
#include "generate/reference_surfaces.hpp"
#include "generate/subdivide.hpp"
#include "period/period_matrix.hpp"
#include "reduce/compare.hpp"
#include "topology/symplectic.hpp"
#include "period_helpers.hpp"

using namespace pm;
using namespace pm::test;

namespace {
constexpr double pi = std::numbers::pi;

ComplexMatrix<double> tau_matrix(std::complex<double> tau) {
  ComplexMatrix<double> m{RealMatrix<double>(1, 1), RealMatrix<double>(1, 1)};
  m.re(0, 0) = tau.real();
  m.im(0, 0) = tau.imag();
  return m;
}

/// |entries| error of `omega` against the exact matrix brought into omega's basis.
double entry_error(const ComplexMatrix<double>& omega, const ComplexMatrix<double>& exact) {
  CompareOptions co;
  co.search_radius = 0.5;
  auto c = compare_period_matrices<double>(exact, omega, 0.5, co);
  REQUIRE(c.transform.size() > 0);
  auto e = apply_symplectic<double>(c.transform, exact);
  double m = 0;
  for (int i = 0; i < e.rows(); ++i)
    for (int j = 0; j < e.rows(); ++j) m = std::max(m, std::hypot(e.re(i, j) - omega.re(i, j), e.im(i, j) - omega.im(i, j)));
  return m;
}

/// Complete elliptic integral K(m) = pi / (2 AGM(1, sqrt(1 - m))).
double elliptic_k(double m) {
  double a = 1, b = std::sqrt(1 - m);
  for (int i = 0; i < 40; ++i) {
    double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return pi / (2 * a);
}

/// tau of y^2 = x (x - 1) (x - lambda), 0 < lambda < 1: i K(1 - lambda) / K(lambda).
std::complex<double> legendre_tau(double lambda) { return {0, elliptic_k(1 - lambda) / elliptic_k(lambda)}; }

}  // namespace

TEST_CASE("sphere cover, genus 1: converges to the AGM modulus at order >= 1.9 (clustered points, inf)") {
  // y^2 = x (x - 1) (x - 0.3): branch points 0, 1, 0.3, inf.
  // Four clustered real points e1 < e2 < e3 < e4: the curve is y^2 = x (x - 1) (x - lambda) with
  // lambda = T(e2), T the Mobius map e1, e3, e4 -> 0, 1, inf.
  const double e1 = 0, e2 = 0.05, e3 = 0.1, e4 = 3;
  const double lam2 = (e2 - e1) * (e4 - e3) / ((e4 - e2) * (e3 - e1));
  struct Case {
    std::vector<SpherePoint> b;
    double lambda;
  };
  std::vector<Case> cases = {{{{{0, 0}}, {{1, 0}}, {{0.3, 0}}}, 0.3},
                             {{{{e1, 0}}, {{e2, 0}}, {{e3, 0}}, {{e4, 0}}}, lam2}};
  for (const auto& cs : cases) {
    CAPTURE(cs.lambda);
    const auto exact = tau_matrix(legendre_tau(cs.lambda));
    std::vector<double> err;
    std::vector<long long> faces;
    for (int K = 1; K <= 3; ++K) {
      Surface s = hyperelliptic_sphere_cover(cs.b, 40, K);
      faces.push_back(s.complex.num_faces());
      err.push_back(distance(omega_of(s), exact));
    }
    CAPTURE(err[0]);
    CAPTURE(err[1]);
    CAPTURE(err[2]);
    CHECK(rate(err[0], err[1], faces[0], faces[1]) >= 1.9);
    CHECK(rate(err[1], err[2], faces[1], faces[2]) >= 1.9);
    CHECK(err[2] < 1e-5);
  }
}

TEST_CASE("sphere cover, genus 2: the Bolza curve (inf a branch point) at order >= 1.9 against Sage") {
  const std::string path = std::string(PM_SHARED_DIR) + "/reference/riemann_matrices.json";
  if (!std::filesystem::exists(path)) {
    MESSAGE("skipped: " << path << " is absent");
    return;
  }
  ComplexMatrix<double> ref;
  for (const ReferenceCurve& c : read_reference_curves(path))
    if (c.name == "g2_bolza") ref = period_matrix_from_text<double>(c.riemann_matrix);
  REQUIRE(ref.re.rows() == 2);
  std::vector<SpherePoint> b = {{{0, 0}}, {{1, 0}}, {{-1, 0}}, {{0, 1}}, {{0, -1}}};  // inf added
  std::vector<double> err;
  std::vector<long long> faces;
  for (int K = 1; K <= 3; ++K) {
    Surface s = hyperelliptic_sphere_cover(b, 40, K);
    faces.push_back(s.complex.num_faces());
    err.push_back(distance(omega_of(s), ref));
  }
  CAPTURE(err[0]);
  CAPTURE(err[1]);
  CAPTURE(err[2]);
  CHECK(rate(err[1], err[2], faces[1], faces[2]) >= 1.9);
  CHECK(err[2] < 1e-4);
}

TEST_CASE("sphere covers, genus 2: a nested family's limit is 100x closer to Sage than its finest level, the estimate covers the error") {
  // y^2 = x^6 - 1 (sixth roots of unity: branch points whose chart frame is inexact, §8 S5) on 295
  // coarse vertices, K = 0..3 (1172 .. 75008 faces), orders 2, 3, 4 given; the Bolza curve on the
  // same sizes, orders estimated (2, 3). Measured factors 700 and 200. proofs/extrapolation.md, bench/RESULTS.md
  // "Higher-genus limits to 1e-10" (the same families to 1.2M faces reach 2e-11).
  const std::string path = std::string(PM_SHARED_DIR) + "/reference/riemann_matrices.json";
  if (!std::filesystem::exists(path)) {
    MESSAGE("skipped: " << path << " is absent");
    return;
  }
  struct Case {
    std::string name;
    std::vector<SpherePoint> b;
    int coarse;
    std::vector<double> orders;
  };
  std::vector<SpherePoint> x6;
  for (int k = 0; k < 6; ++k) x6.push_back({std::polar(1.0, pi * k / 3)});
  const std::vector<Case> cases = {{"g2_x6_minus_1", x6, 295, {2, 3, 4}},
                                   {"g2_bolza", {{{0, 0}}, {{1, 0}}, {{-1, 0}}, {{0, 1}}, {{0, -1}}}, 295, {}}};
  const auto curves = read_reference_curves(path);
  for (const Case& cs : cases) {
    CAPTURE(cs.name);
    ComplexMatrix<double> ref;
    for (const ReferenceCurve& c : curves)
      if (c.name == cs.name) ref = period_matrix_from_text<double>(c.riemann_matrix);
    REQUIRE(ref.re.rows() == 2);
    std::vector<ExtrapolationLevel<double>> levels;
    for (int K = 0; K <= 3; ++K) {
      Surface s = hyperelliptic_sphere_cover(cs.b, cs.coarse, K);
      levels.push_back({"K" + std::to_string(K), s.complex.num_faces(), omega_of(s), IntMatrix()});
    }
    ExtrapolationOptions o;
    o.orders = cs.orders;
    ExtrapolationResult<double> x = extrapolate(levels, o);
    const double raw = entry_error(levels.back().omega, ref), extrapolated = entry_error(x.omega, ref);
    CAPTURE(raw);
    CAPTURE(extrapolated);
    CAPTURE(x.error_estimate);
    CHECK(extrapolated < 0.01 * raw);
    CHECK(x.error_estimate >= extrapolated);
    CHECK(x.reliable);
    if (cs.orders.empty()) CHECK(x.orders == std::vector<double>{2, 3});
  }
}

TEST_CASE("extrapolation: tori of revolution to their exact modulus, the estimate covers the error") {
  // Levels 8x4 .. 64x32 (<= 4096 faces), R/r = 2 and 3, and a Mobius-inverted image (R/r = 2).
  struct Case {
    double R, r;
    bool invert;
  };
  for (Case cs : {Case{2, 1, false}, Case{3, 1, false}, Case{2, 1, true}}) {
    CAPTURE(cs.R);
    CAPTURE(cs.invert);
    std::vector<ExtrapolationLevel<double>> levels;
    for (int k = 0; k < 4; ++k) {
      Surface s = torus_of_revolution(cs.R, cs.r, 8 << k, 4 << k);
      if (cs.invert) s = mobius_invert(s, {2.5, 0.5, 1.5});
      levels.push_back({"torus", s.complex.num_faces(), omega_of(s), IntMatrix()});
    }
    const auto exact = tau_matrix({0, cs.r / std::sqrt(cs.R * cs.R - cs.r * cs.r)});
    ExtrapolationResult<double> x = extrapolate(levels);
    const double raw = entry_error(levels.back().omega, exact), extrapolated = entry_error(x.omega, exact);
    CAPTURE(raw);
    CAPTURE(extrapolated);
    CAPTURE(x.error_estimate);
    CHECK(std::fabs(x.observed_orders[0].back() - 2) < 0.1);
    CHECK(extrapolated < 0.01 * raw);
    CHECK(x.error_estimate >= extrapolated);
  }
}

TEST_CASE("midpoint subdivision keeps the polyhedral metric: flat tori stay exact, areas and angles kept") {
  Surface t = flat_torus(0.3, 1.1, 3, 4, {0.1, 7, DiagonalPattern::random});
  Surface s = midpoint_subdivide(midpoint_subdivide(t));
  CHECK(s.complex.num_faces() == 16 * t.complex.num_faces());
  // V' = V + E per step, E' = 2 E + 3 F.
  const int V1 = t.complex.num_vertices + t.complex.num_edges(), E1 = 2 * t.complex.num_edges() + 3 * t.complex.num_faces();
  CHECK(s.complex.num_vertices == V1 + E1);
  s.complex.check_invariants();
  auto o = omega_of(s);
  CHECK(o.re(0, 0) == doctest::Approx(0.3).epsilon(1e-12));
  CHECK(o.im(0, 0) == doctest::Approx(1.1).epsilon(1e-12));
  // A curved embedded surface: the subdivided mesh is the same polyhedron, whose own Omega the
  // finer cotan forms approach; the change is smaller than the distance to the smooth torus.
  Surface g = torus_of_revolution(2, 1, 12, 6);
  Surface g1 = midpoint_subdivide(g);
  double d = distance(omega_of(g), omega_of(g1));
  CHECK(d > 0);
  CHECK(d < distance(omega_of(g), tau_matrix({0, 1 / std::sqrt(3.0)})));
}

namespace {
/// The same surface given by its edge lengths only (no positions).
Surface intrinsic_copy(const Surface& s) {
  Surface t;
  t.complex = s.complex;
  t.edge_sq_lengths = s.squared_lengths_double();
  t.input_vertex = s.input_vertex;
  t.input_face = s.input_face;
  return t;
}
}  // namespace

TEST_CASE("graded subdivision: midpoint subdivision where no cone exceeds 2 pi, the polyhedral metric kept, cones graded by mu") {
  // No vertex above 2 pi (flat torus): bit for bit midpoint subdivision.
  Surface t = flat_torus(0.3, 1.1, 3, 4, {0.1, 7, DiagonalPattern::random});
  Surface a = graded_subdivide(t), b = midpoint_subdivide(t);
  CHECK(a.positions == b.positions);
  CHECK(a.complex.he_vertex == b.complex.he_vertex);
  CHECK(graded_split_ratio(2 * pi) == 0.5);
  CHECK(graded_split_ratio(3 * pi) == doctest::Approx(std::exp2(-1.5)));
  CHECK(graded_split_ratio(20 * pi) == 0.25);
  // The embedded genus-2 slab has saddle vertices above 2 pi: embedded and intrinsic gradings
  // give the same lengths (the metric is kept: new vertices lie on flat edges), old vertices keep
  // their angle sums, new ones have 2 pi.
  Surface g = genus_surface(2, 4);
  const std::vector<double> theta = vertex_angle_sums(g);
  int cones = 0, cone = -1;
  for (int v = 0; v < g.complex.num_vertices; ++v)
    if (theta[v] > 2 * pi * (1 + 1e-6)) ++cones, cone = (cone < 0 || theta[v] > theta[cone]) ? v : cone;
  REQUIRE(cones > 0);
  Surface ge = graded_subdivide(graded_subdivide(g));
  Surface gi = graded_subdivide(graded_subdivide(intrinsic_copy(g)));
  const std::vector<double> le = ge.squared_lengths_double(), li = gi.squared_lengths_double();
  REQUIRE(le.size() == li.size());
  for (std::size_t e = 0; e < le.size(); ++e) CHECK(li[e] == doctest::Approx(le[e]).epsilon(1e-9));
  const std::vector<double> theta2 = vertex_angle_sums(gi);
  for (int v = 0; v < g.complex.num_vertices; ++v) CHECK(theta2[v] == doctest::Approx(theta[v]).epsilon(1e-9));
  for (int v = g.complex.num_vertices; v < gi.complex.num_vertices; ++v) CHECK(theta2[v] == doctest::Approx(2 * pi).epsilon(1e-9));
  // Next to the largest cone, an edge to a regular (new) vertex is split at mu from the cone.
  Surface g1 = graded_subdivide(g);
  Surface g2 = graded_subdivide(g1);
  const double mu = graded_split_ratio(theta[cone]);
  CHECK(mu < 0.5);
  const Complex& c1 = g1.complex;
  int checked = 0;
  for (int e = 0; e < c1.num_edges(); ++e) {
    const int u = c1.edge_tail(e), w = c1.edge_head(e);
    if ((u != cone && w != cone) || std::max(u, w) < g.complex.num_vertices) continue;
    // new vertex V1 + e of g2 divides the edge (cone, new vertex) in mu : 1 - mu
    const auto& p = g1.positions[u == cone ? u : w];
    const auto& q = g1.positions[u == cone ? w : u];
    const auto& m = g2.positions[c1.num_vertices + e];
    const double full = std::sqrt(std::pow(q[0] - p[0], 2) + std::pow(q[1] - p[1], 2) + std::pow(q[2] - p[2], 2));
    const double part = std::sqrt(std::pow(m[0] - p[0], 2) + std::pow(m[1] - p[1], 2) + std::pow(m[2] - p[2], 2));
    CHECK(part / full == doctest::Approx(mu).epsilon(1e-9));
    ++checked;
  }
  CHECK(checked >= 3);
}

TEST_CASE("graded subdivision: the certified enclosures of Im Omega are nested and narrow faster than under midpoint subdivision") {
  // A genus-2 slab whose saddle cones exceed 2 pi: rigorous enclosures of diag Im Omega of the
  // polyhedral surface at K = 0, 1, 2 graded levels lie inside each other, and at K = 2 the
  // graded mesh (same face count) encloses the entries with the largest width at K = 0 at least
  // as tightly as the midpoint one.
  Surface g = genus_surface(2, 4);
  AnalysisOptions o;
  o.certify = true;
  o.error_estimate = false;
  auto widths = [&](const Surface& s) {
    Analysis a = analyze(s, o);
    REQUIRE(a.certificate);
    std::vector<std::pair<double, double>> iv;
    for (const auto& [lo, hi] : a.certificate->im_diagonal) iv.push_back({std::stod(lo), std::stod(hi)});
    return iv;
  };
  const auto k0 = widths(g), k1 = widths(graded_subdivide(g));
  const Surface graded2 = graded_subdivide(graded_subdivide(g));
  const auto k2 = widths(graded2), m2 = widths(midpoint_subdivide(midpoint_subdivide(g)));
  REQUIRE(k0.size() == 2);
  double graded_sum = 0, midpoint_sum = 0;
  for (std::size_t i = 0; i < k0.size(); ++i) {
    CHECK(k1[i].first >= k0[i].first);
    CHECK(k1[i].second <= k0[i].second);
    CHECK(k2[i].first >= k1[i].first);
    CHECK(k2[i].second <= k1[i].second);
    graded_sum += k2[i].second - k2[i].first;
    midpoint_sum += m2[i].second - m2[i].first;
  }
  MESSAGE("K = 2 total width: graded " << graded_sum << ", midpoint " << midpoint_sum);
  CHECK(graded_sum <= midpoint_sum);
}
