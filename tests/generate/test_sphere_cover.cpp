// Hyperelliptic covers on the sphere: proofs/reference-surfaces.md, "Hyperelliptic covers on the
// sphere".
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

}  // namespace

TEST_CASE("sphere cover: genus from the branch points (inf added or listed), nested counts") {
  struct Case {
    std::vector<SpherePoint> b;
    int genus;
  };
  std::vector<Case> cases = {
      {points({C(0, 0), C(1, 0), C(2, 0)}), 1},                                  // inf added
      {points({C(0, 0), C(1, 0), C(0.3, 0.8)}, true), 1},                       // inf listed
      {points({C(1, 0), C(-1, 0), C(0, 1), C(0, -1)}), 1},
      {points({C(0, 0), C(1, 0), C(2, 0), C(3, 0), C(5, 0)}), 2},               // clustered, inf added
      {points({C(1, 0), C(0.5, 0.866), C(-0.5, 0.866), C(-1, 0), C(-0.5, -0.866), C(0.5, -0.866)}), 2},
      {points({C(0, 0), C(1, 0), C(2, 1), C(-1, 3), C(4, -2), C(0.5, 0.5), C(-3, -1)}), 3}};
  for (const auto& cs : cases) {
    const int B = 2 * cs.genus + 2;
    for (int K = 0; K <= 1; ++K) {
      const int coarse = 3 * B + 12;
      Surface s = hyperelliptic_sphere_cover(cs.b, coarse, K);
      CAPTURE(cs.genus);
      CAPTURE(K);
      const Complex& c = s.complex;
      c.check_invariants();
      CHECK(every_halfedge_twinned(c));
      CHECK(connected_components(c).size() == 1);
      CHECK(genus(c, 0) == cs.genus);
      // F = 2 (2 V0 - 4) 4^K; a branched double cover has V = 2 V_base - B.
      const long long base_faces = (2LL * coarse - 4) << (2 * K);
      CHECK(c.num_faces() == 2 * base_faces);
      CHECK(c.num_vertices == 2 * (base_faces / 2 + 2) - B);
      for (int f = 0; f < c.num_faces(); ++f) CHECK(face_area(c, s.edge_sq_lengths, f) > 0);
    }
  }
}

TEST_CASE("sphere cover: the metric is smooth (angle sums -> 2 pi at second order, branch points too)") {
  // A 4 pi cone point would keep a defect of 2 pi; a smooth metric has defects K dA = O(h^2).
  for (const auto& b : {points({C(0, 0), C(1, 0), C(2, 0), C(3, 0), C(5, 0)}),
                        points({C(1, 0), C(-1, 0), C(0, 1), C(0, -1), C(0, 0)})}) {
    double d1 = max_angle_defect(hyperelliptic_sphere_cover(b, 30, 1));
    double d2 = max_angle_defect(hyperelliptic_sphere_cover(b, 30, 2));
    double d3 = max_angle_defect(hyperelliptic_sphere_cover(b, 30, 3));
    CAPTURE(d1);
    CAPTURE(d2);
    CAPTURE(d3);
    CHECK(d1 < 0.5);
    CHECK(d2 < 0.35 * d1);
    CHECK(d3 < 0.35 * d2);
  }
}

TEST_CASE("sphere cover: total area converges at second order, the family is nested") {
  auto b = points({C(0, 0), C(1, 0), C(2, 0), C(3, 0), C(5, 0)});
  std::vector<double> area;
  for (int K = 0; K <= 3; ++K) {
    Surface s = hyperelliptic_sphere_cover(b, 30, K);
    area.push_back(total_area(s.complex, s.edge_sq_lengths));
  }
  double d1 = std::fabs(area[1] - area[0]), d2 = std::fabs(area[2] - area[1]), d3 = std::fabs(area[3] - area[2]);
  CAPTURE(d1);
  CAPTURE(d2);
  CAPTURE(d3);
  CHECK(d2 < 0.4 * d1);
  CHECK(d3 < 0.35 * d2);
}

TEST_CASE("sphere cover: plan within 20% of the target, deterministic, argument checks") {
  for (long long target : {200LL, 1000LL, 5000LL, 40000LL, 123456LL, 300000LL, 1000000LL}) {
    BranchedCoverPlan p = plan_branched_cover(6, target);
    CAPTURE(target);
    CHECK(std::fabs(double(p.faces) / double(target) - 1) <= 0.2);
    CHECK(p.faces == 2LL * (2 * p.coarse_vertices - 4) * (1LL << (2 * p.subdivisions)));
  }
  auto b = points({C(0, 0), C(1, 0), C(2, 0)});
  CHECK(same_surface_arrays(hyperelliptic_sphere_cover(b, 2000LL), hyperelliptic_sphere_cover(b, 2000LL)));
  CHECK(hyperelliptic_sphere_cover(b, 2000LL).complex.num_faces() ==
        plan_branched_cover(4, 2000).faces);
  CHECK_THROWS_AS(hyperelliptic_sphere_cover(points({C(0, 0), C(1, 0)}), 30, 0), Error);          // genus 0
  CHECK_THROWS_AS(hyperelliptic_sphere_cover(points({C(0, 0), C(1, 0), C(1, 0)}), 30, 0), Error); // repeated
  CHECK_THROWS_AS(hyperelliptic_sphere_cover(points({C(0, 0), C(1, 0), C(2, 0), C(3, 0)}, true), 30, 0), Error);
  auto two_inf = points({C(0, 0), C(1, 0), C(2, 0)}, true);
  two_inf.push_back({{0, 0}, true});
  CHECK_THROWS_AS(hyperelliptic_sphere_cover(two_inf, 30, 0), Error);
  CHECK_THROWS_AS(hyperelliptic_sphere_cover(b, 30, 11), Error);
  CHECK_THROWS_AS(plan_branched_cover(4, 10), Error);
}
