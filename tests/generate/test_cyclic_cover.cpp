// Cyclic covers y^n = prod (x - e_k)^{a_k} of the sphere: proofs/reference-surfaces.md, "Cyclic
// covers of the sphere".
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "core/error.hpp"
#include "generate/reference_surfaces.hpp"
#include "sphere_points.hpp"
#include "surface_metrics.hpp"

using namespace pm;
using namespace pm::test;
namespace {
constexpr double pi = std::numbers::pi;
using C = std::complex<double>;

/// Every vertex's corners form one cycle under h -> twin(prev(h)) (the link is a circle).
bool vertex_links_are_cycles(const Complex& c) {
  std::vector<int> outgoing(c.num_vertices, 0), orbit(c.num_vertices, 0);
  std::vector<char> seen(c.num_halfedges(), 0);
  for (int h = 0; h < c.num_halfedges(); ++h) ++outgoing[c.tail(h)];
  for (int h = 0; h < c.num_halfedges(); ++h) {
    int v = c.tail(h);
    if (orbit[v]) continue;
    int g = h, len = 0;
    do {
      if (seen[g] || c.tail(g) != v) return false;
      seen[g] = 1;
      ++len;
      g = c.he_twin[Complex::prev(g)];
    } while (g != h && len <= c.num_halfedges());
    orbit[v] = len;
  }
  for (int v = 0; v < c.num_vertices; ++v)
    if (orbit[v] != outgoing[v]) return false;
  return true;
}
}  // namespace

TEST_CASE("cyclic cover: genus by Riemann-Hurwitz, closed, oriented, manifold, n V_base - (n - 1) B vertices") {
  struct Case {
    std::vector<SpherePoint> b;
    std::vector<int> a;
    int n, branch, genus;
  };
  std::vector<Case> cases = {
      {points({C(0, 0), C(1, 0)}), {}, 3, 3, 1},                        // y^3 = x (x - 1): inf added, a_inf = 1
      {roots_of_unity(3), {}, 3, 3, 1},                                 // y^3 = x^3 - 1: inf unbranched
      {roots_of_unity(4), {}, 4, 4, 3},                                 // Fermat quartic
      {points({C(0, 0), C(1, 0), C(-1, 0)}), {}, 4, 4, 3},              // y^4 = x (x^2 - 1): inf added
      {points({C(0, 0), C(1, 0)}), {1, 2}, 7, 3, 3},                    // Klein quartic: a_inf = 4
      {points({C(0, 0), C(1, 0)}, true), {1, 2, 4}, 7, 3, 3},          // the same with inf listed
      {points({C(0, 0), C(1, 0)}), {}, 5, 3, 2},                        // y^5 = x (x - 1)
      {points({C(0, 0), C(1, 0), C(2, 0), C(0, 1)}), {1, 2, 3, 4}, 5, 4, 4},  // sum 10 = 0: inf unbranched
      {points({C(0, 0), C(1, 0), C(3, 1), C(-1, 2)}), {1, 1, 2, 2}, 3, 4, 2},
      {roots_of_unity(6), {}, 2, 6, 2}};                                // n = 2: hyperelliptic
  for (const auto& cs : cases) {
    CyclicCurve curve = cyclic_curve(cs.b, cs.a, cs.n);
    REQUIRE((int)curve.points.size() == cs.branch);
    CHECK((cs.n - 1) * (cs.branch - 2) == 2 * cs.genus);  // Riemann-Hurwitz
    // 3 B + 12 coarse vertices: Fibonacci neighbourhoods; 100: the hexagon fans for n >= 3 (C7).
    for (auto [coarse, K] : {std::pair{3 * cs.branch + 12, 0}, std::pair{3 * cs.branch + 12, 1}, std::pair{100, 1}}) {
      Surface s = cyclic_sphere_cover(curve, coarse, K);
      CAPTURE(coarse);
      CAPTURE(cs.n);
      CAPTURE(cs.genus);
      CAPTURE(K);
      const Complex& c = s.complex;
      c.check_invariants();
      CHECK(every_halfedge_twinned(c));
      CHECK(vertex_links_are_cycles(c));
      for (int h = 0; h < c.num_halfedges(); ++h) REQUIRE(c.tail(c.he_twin[h]) == c.head(h));  // coherent orientation
      CHECK(connected_components(c).size() == 1);
      CHECK(genus(c, 0) == cs.genus);
      const long long base_faces = (2LL * coarse - 4) << (2 * K);
      CHECK(c.num_faces() == cs.n * base_faces);
      CHECK(c.num_vertices == cs.n * (base_faces / 2 + 2) - (cs.n - 1) * cs.branch);
      for (int f = 0; f < c.num_faces(); ++f) REQUIRE(face_area(c, s.edge_sq_lengths, f) > 0);
    }
  }
}

TEST_CASE("cyclic cover: n = 2 with exponents 1 is the hyperelliptic cover, bit for bit") {
  for (const auto& b : {points({C(0, 0), C(1, 0), C(2, 0)}), points({C(0, 0), C(1, 0), C(-1, 0), C(0, 1), C(0, -1)}, true),
                        roots_of_unity(6)}) {
    for (int K = 0; K <= 2; ++K)
      CHECK(same_surface_arrays(cyclic_sphere_cover(cyclic_curve(b, {}, 2), 40, K), hyperelliptic_sphere_cover(b, 40, K)));
    std::vector<int> ones(b.size(), 1), threes(b.size(), 3);  // 3 = 1 mod 2
    CHECK(same_surface_arrays(cyclic_sphere_cover(cyclic_curve(b, ones, 2), 3000LL), hyperelliptic_sphere_cover(b, 3000LL)));
    CHECK(same_surface_arrays(cyclic_sphere_cover(cyclic_curve(b, threes, 2), 30, 1), hyperelliptic_sphere_cover(b, 30, 1)));
  }
}

TEST_CASE("cyclic cover: the metric is smooth (angle sums -> 2 pi at second order, branch points of angle 2 pi n too)") {
  // The pull-back of the round metric has cone angle 2 pi n at a branch point; g has none, and
  // the vertex defects are K dA = O(h^2).
  struct Case {
    std::vector<SpherePoint> b;
    std::vector<int> a;
    int n;
  };
  for (const Case& cs : {Case{roots_of_unity(4), {}, 4}, Case{points({C(0, 0), C(1, 0)}), {1, 2}, 7},
                         Case{points({C(0, 0), C(1, 0), C(3, 1), C(-1, 2)}), {1, 1, 2, 2}, 3}}) {
    // Levels 2..4 of 30 coarse vertices (the coarsest levels are pre-asymptotic); second order
    // would be a ratio 1/4, first order 1/2, a cone point a constant 2 pi (n - 1).
    CyclicCurve curve = cyclic_curve(cs.b, cs.a, cs.n);
    double d2 = max_angle_defect(cyclic_sphere_cover(curve, 30, 2));
    double d3 = max_angle_defect(cyclic_sphere_cover(curve, 30, 3));
    double d4 = max_angle_defect(cyclic_sphere_cover(curve, 30, 4));
    CAPTURE(cs.n);
    CAPTURE(d2);
    CAPTURE(d3);
    CAPTURE(d4);
    CHECK(d2 < 0.1);
    CHECK(d3 < 0.4 * d2);
    CHECK(d4 < 0.4 * d3);
  }
}

TEST_CASE("cyclic cover: total area converges at second order, nested plan, deterministic") {
  CyclicCurve fermat = cyclic_curve(roots_of_unity(4), {}, 4);
  std::vector<double> area;
  for (int K = 1; K <= 4; ++K) {
    Surface s = cyclic_sphere_cover(fermat, 30, K);
    area.push_back(total_area(s.complex, s.edge_sq_lengths));
  }
  double d1 = std::fabs(area[1] - area[0]), d2 = std::fabs(area[2] - area[1]), d3 = std::fabs(area[3] - area[2]);
  CAPTURE(d1);
  CAPTURE(d2);
  CAPTURE(d3);
  CHECK(d2 < 0.3 * d1);
  CHECK(d3 < 0.3 * d2);
  for (long long target : {5000LL, 40000LL, 300000LL}) {
    BranchedCoverPlan p = plan_branched_cover(3, target, 2, 7);
    CAPTURE(target);
    CHECK(std::fabs(double(p.faces) / double(target) - 1) <= 0.2);
    CHECK(p.faces == 7LL * (2 * p.coarse_vertices - 4) * 16);
  }
  CHECK(same_surface_arrays(cyclic_sphere_cover(fermat, 5000LL), cyclic_sphere_cover(fermat, 5000LL)));
  CHECK(cyclic_sphere_cover(fermat, 5000LL).complex.num_faces() == plan_branched_cover(4, 5000, 0, 4).faces);
}

TEST_CASE("cyclic cover: argument checks name the offending point") {
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto b01 = points({C(0, 0), C(1, 0)});
  // gcd(2, 4) = 2 at the point 1: not fully ramified.
  std::string m = message([&] { cyclic_curve(points({C(0, 0), C(1, 0), C(2, 0)}), {1, 2, 1}, 4); });
  CHECK(m.find("1,0") != std::string::npos);
  // y^6 = x (x - 1): a_inf = 4, gcd(4, 6) = 2.
  m = message([&] { cyclic_curve(b01, {}, 6); });
  CHECK(m.find("inf") != std::string::npos);
  // exponent 0 mod n is not a branch point.
  CHECK_THROWS_AS(cyclic_curve(b01, {1, 3}, 3), Error);
  // duplicates, too few points, genus 0, inf twice, inf listed where it is unbranched.
  m = message([&] { cyclic_curve(points({C(0, 0), C(1, 0), C(0, 0)}), {}, 3); });
  CHECK(m.find("distinct") != std::string::npos);
  CHECK(m.find("0,0") != std::string::npos);
  CHECK_THROWS_AS(cyclic_curve(points({C(0, 0)}), {}, 3), Error);
  CHECK_THROWS_AS(cyclic_curve(points({C(0, 0), C(1, 0)}), {1, 1}, 2), Error);  // y^2 = x (x - 1): genus 0
  auto two_inf = points({C(0, 0), C(1, 0)}, true);
  two_inf.push_back({{0, 0}, true});
  CHECK_THROWS_AS(cyclic_curve(two_inf, {}, 3), Error);
  CHECK_THROWS_AS(cyclic_curve(points({C(1, 0), C(-1, 0), C(0, 1), C(0, -1)}, true), {}, 4), Error);
  CHECK_THROWS_AS(cyclic_curve(points({C(0, 0), C(1, 0)}, true), {1, 2, 3}, 7), Error);  // inf must be 4
  CHECK_THROWS_AS(cyclic_curve(b01, {1, 2, 3}, 7), Error);                                  // count
  CHECK_THROWS_AS(cyclic_curve(b01, {}, 1), Error);
  CHECK_THROWS_AS(cyclic_curve(b01, {}, 65), Error);
  CHECK_THROWS_AS(plan_branched_cover(3, 100, 0, 7), Error);
  // A cluster the coarse mesh cannot resolve: a usage error, not a crash or a wrong mesh.
  auto clustered = points({C(0, 0), C(1e-3, 0), C(1, 0), C(-1, 0), C(0, 1), C(0, -1), C(2, 2)});
  m = message([&] { cyclic_sphere_cover(cyclic_curve(clustered, {}, 3), 30, 0); });
  CHECK(m.find("--faces") != std::string::npos);
}
