// The regular octagon surface: proofs/reference-surfaces.md, "Regular octagon".
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "generate/reference_surfaces.hpp"
#include "surface_metrics.hpp"

using namespace pm;
using namespace pm::test;
constexpr double pi = std::numbers::pi;

TEST_CASE("octagon refinement 0: V = 2, E = 12, F = 8, chi = -2") {
  Surface s = regular_octagon_surface(0);
  CHECK(s.complex.num_vertices == 2);
  CHECK(s.complex.num_edges() == 12);
  CHECK(s.complex.num_faces() == 8);
  CHECK(s.complex.euler_characteristic() == -2);
}

TEST_CASE("octagon: closed genus 2, one cone point of angle 6 pi, flat elsewhere, area 2 sqrt 2") {
  for (int refinement : {0, 1, 3})
    for (double grading : {1.0, 2.0, 3.0}) {
      CAPTURE(refinement);
      CAPTURE(grading);
      Surface s = regular_octagon_surface(refinement, grading);
      const Complex& c = s.complex;
      c.check_invariants();
      CHECK(every_halfedge_twinned(c));
      CHECK(genus(c, 0) == 2);
      CHECK(c.num_faces() == 8 << (2 * refinement));
      for (int f = 0; f < c.num_faces(); ++f) CHECK(face_area(c, s.edge_sq_lengths, f) > 0);
      CHECK(total_area(c, s.edge_sq_lengths) == doctest::Approx(2 * std::sqrt(2.0)).epsilon(1e-12));
      auto sums = angle_sums(c, s.edge_sq_lengths);
      int cones = 0;
      for (double a : sums) {
        if (std::fabs(a - 6 * pi) < 1e-9) ++cones;
        else CHECK(a == doctest::Approx(2 * pi).epsilon(1e-11));
      }
      CHECK(cones == 1);
    }
}

TEST_CASE("octagon grading shortens the edges at the cone point, deterministic") {
  auto shortest_at_cone = [](const Surface& s) {
    auto sums = angle_sums(s.complex, s.edge_sq_lengths);
    int cone = int(std::max_element(sums.begin(), sums.end()) - sums.begin());
    double shortest = 1e9;
    for (int e = 0; e < s.complex.num_edges(); ++e)
      if (s.complex.edge_tail(e) == cone || s.complex.edge_head(e) == cone)
        shortest = std::min(shortest, s.edge_sq_lengths[e]);
    return std::sqrt(shortest);
  };
  double uniform = shortest_at_cone(regular_octagon_surface(3, 1.0));
  double graded = shortest_at_cone(regular_octagon_surface(3, 2.0));
  // Grading 2 maps distance d < R to d^2 / R, with d = side / 8 < R = 0.45 side.
  double side = 2 * std::sin(pi / 8);
  CHECK(uniform == doctest::Approx(side / 8).epsilon(1e-12));
  CHECK(graded == doctest::Approx((side / 8) * (side / 8) / (0.45 * side)).epsilon(1e-12));
  CHECK(same_surface_arrays(regular_octagon_surface(2, 2.5), regular_octagon_surface(2, 2.5)));
}
