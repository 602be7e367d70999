// Hyperelliptic covers: proofs/reference-surfaces.md, "Hyperelliptic covers".
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "core/error.hpp"
#include "generate/reference_surfaces.hpp"
#include "surface_metrics.hpp"

using namespace pm;
using namespace pm::test;
constexpr double pi = std::numbers::pi;

TEST_CASE("hyperelliptic cover: genus (#branch - 2) / 2, 4 pi at branch points, doubled area") {
  using C = std::complex<double>;
  std::vector<std::vector<C>> cases = {
      {C(-1, 0), C(-0.2, 0.1), C(0.3, -0.4), C(1, 0.2)},
      {C(-1, 0), C(-0.5, 0.3), C(0, -0.2), C(0.4, 0.5), C(0.7, -0.6), C(1.1, 0.1)},
      {C(-1, 0.5), C(-0.6, 0.5), C(-0.2, -0.5), C(0.2, -0.5), C(0.5, 0.6), C(0.9, 0.3), C(0.3, 0), C(0.7, -0.3)}};
  for (const auto& branch : cases)
    for (double grading : {1.0, 2.0}) {
      CAPTURE(branch.size());
      CAPTURE(grading);
      const int res = 10;
      Surface s = hyperelliptic_cover(branch, res, grading);
      const Complex& c = s.complex;
      c.check_invariants();
      CHECK(every_halfedge_twinned(c));
      CHECK(connected_components(c).size() == 1);
      const int g = (int(branch.size()) - 2) / 2;
      CHECK(genus(c, 0) == g);
      for (int f = 0; f < c.num_faces(); ++f) CHECK(face_area(c, s.edge_sq_lengths, f) > 0);
      // Four copies (2 sheets x 2 disks) of the regular N-gon inscribed in radius 3.
      const int N = std::max(16, (int)std::ceil(2 * pi * 3 * res));
      CHECK(total_area(c, s.edge_sq_lengths) == doctest::Approx(4 * N / 2.0 * 9 * std::sin(2 * pi / N)).epsilon(1e-11));
      // Angle sums: 4 pi at the branch points; at a rim vertex of one sheet, two N-gon corners
      // (top and mirror disk): 2 (pi - 2 pi / N); 2 pi elsewhere.
      int branch_vertices = 0, rim = 0;
      for (double a : angle_sums(c, s.edge_sq_lengths)) {
        if (std::fabs(a - 4 * pi) < 1e-9) ++branch_vertices;
        else if (std::fabs(a - (2 * pi - 4 * pi / N)) < 1e-9) ++rim;
        else CHECK(a == doctest::Approx(2 * pi).epsilon(1e-11));
      }
      CHECK(branch_vertices == (int)branch.size());
      CHECK(rim == 2 * N);
    }
}

TEST_CASE("hyperelliptic cover: deterministic, argument checks") {
  using C = std::complex<double>;
  std::vector<C> b = {C(-1, 0), C(-0.2, 0.1), C(0.3, -0.4), C(1, 0.2)};
  CHECK(same_surface_arrays(hyperelliptic_cover(b, 8, 1.5), hyperelliptic_cover(b, 8, 1.5)));
  CHECK_THROWS_AS(hyperelliptic_cover({C(0, 0), C(1, 0), C(2, 0)}, 8), Error);
  // Crossing slits.
  CHECK_THROWS_AS(hyperelliptic_cover({C(-1, 0), C(1, 0), C(0, -1), C(0, 1)}, 8), Error);
}
