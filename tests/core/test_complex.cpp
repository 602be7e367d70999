#include <doctest/doctest.h>

#include "core/complex.hpp"
#include "core/error.hpp"

using namespace pm;

TEST_CASE("build_complex: tetrahedron is a closed sphere") {
  std::vector<std::array<int, 3>> f = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  Complex c = build_complex(4, f);
  c.check_invariants();
  CHECK(c.num_edges() == 6);
  CHECK(c.euler_characteristic() == 2);
  for (int h = 0; h < c.num_halfedges(); ++h) CHECK(c.he_twin[h] >= 0);
  CHECK(connected_components(c).size() == 1);
}

TEST_CASE("build_complex: a single triangle has three boundary edges") {
  Complex c = build_complex(3, {{0, 1, 2}});
  c.check_invariants();
  CHECK(c.num_edges() == 3);
  for (int e = 0; e < 3; ++e) CHECK(c.is_boundary_edge(e));
}

TEST_CASE("build_complex rejects an edge of three faces") {
  CHECK_THROWS_AS(build_complex(5, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}), Error);
}

TEST_CASE("connected components and restriction") {
  Complex c = build_complex(6, {{0, 1, 2}, {3, 4, 5}});
  auto comps = connected_components(c);
  REQUIRE(comps.size() == 2);
  Surface s;
  s.complex = c;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}};
  s.input_vertex = {0, 1, 2, 3, 4, 5};
  Surface r = restrict_to_faces(s, comps[1]);
  r.complex.check_invariants();
  CHECK(r.complex.num_vertices == 3);
  CHECK(r.input_vertex[0] == 3);
  auto l = r.squared_lengths_double();
  CHECK(l.size() == 3);
}
