// Tests of punch_holes (seed Section 6.3). Claims: proofs/doubling.md, "Punching holes".
#include <doctest/doctest.h>

#include <cmath>

#include "core/complex.hpp"
#include "core/error.hpp"
#include "doubling/doubling.hpp"
#include "doubling/punch.hpp"

using namespace pm;

namespace {

/// Planar n × n grid of unit squares split along the (0,0)-(1,1) diagonal; vertex (i,j) = j(n+1)+i,
/// input numbering shifted by 500 so that input and complex numbers differ.
Surface planar_grid(int n) {
  std::vector<std::array<int, 3>> faces;
  auto vid = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      faces.push_back({vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)});
      faces.push_back({vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)});
    }
  Surface s;
  s.complex = build_complex((n + 1) * (n + 1), faces);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.positions.push_back({double(i), double(j), 0.0});
  for (int v = 0; v < (n + 1) * (n + 1); ++v) s.input_vertex.push_back(500 + v);
  return s;
}

int input_id(int n, int i, int j) { return 500 + j * (n + 1) + i; }

/// Faces having a vertex at Euclidean distance < r from one of the centers (complex numbering).
int faces_within(const Surface& s, const std::vector<int>& centers, double r) {
  int count = 0;
  for (int f = 0; f < s.complex.num_faces(); ++f) {
    bool hit = false;
    for (int i = 0; i < 3; ++i)
      for (int c : centers) {
        const auto& p = s.positions[s.complex.he_vertex[3 * f + i]];
        const auto& q = s.positions[c];
        if (std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]) < r) hit = true;
      }
    count += hit;
  }
  return count;
}

void check_punched(const Surface& before, const Surface& after, int holes) {
  after.complex.check_invariants();
  CHECK(connected_components(after.complex).size() == 1);
  CHECK(boundary_loops(after.complex).size() == boundary_loops(before.complex).size() + holes);
  CHECK(after.complex.euler_characteristic() == before.complex.euler_characteristic() - holes);
  CHECK(!after.notes.empty());
}

}  // namespace

TEST_CASE("punching one and two small holes in a grid") {
  const int n = 12;
  Surface s = planar_grid(n);
  auto vid = [&](int i, int j) { return j * (n + 1) + i; };
  for (bool geodesic : {false, true}) {
    Surface one = punch_holes(s, {input_id(n, 5, 5)}, 0.5, geodesic);
    check_punched(s, one, 1);
    CHECK(one.complex.num_faces() == s.complex.num_faces() - 6);  // the star of an interior vertex
    DoubledSurface d1 = double_surface(one);
    CHECK(d1.double_genus == 1);
    // Radius 1.01: both distances see the center and its four axis neighbours (the diagonal
    // neighbours are at √2 along the edge and in space), so both remove the same faces.
    Surface wide = punch_holes(s, {input_id(n, 5, 5)}, 1.01, geodesic);
    check_punched(s, wide, 1);
    CHECK(wide.complex.num_faces() == s.complex.num_faces() - faces_within(s, {vid(5, 5)}, 1.01));
    Surface two = punch_holes(s, {input_id(n, 4, 4), input_id(n, 8, 8), input_id(n, 4, 4)}, 1.01, geodesic);
    check_punched(s, two, 2);
    CHECK(two.complex.num_faces() == s.complex.num_faces() - faces_within(s, {vid(4, 4), vid(8, 8)}, 1.01));
    CHECK(double_surface(two).double_genus == 2);
    // Input numbering is carried along.
    for (int v = 0; v < two.complex.num_vertices; ++v) CHECK(two.input_vertex[v] >= 500);
  }
}

TEST_CASE("holes that merge, reach the boundary, or bad arguments are usage errors") {
  const int n = 10;
  Surface s = planar_grid(n);
  auto code_of = [&](const std::vector<int>& centers, double r, bool geodesic) {
    try {
      punch_holes(s, centers, r, geodesic);
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::internal;
  };
  CHECK(code_of({input_id(n, 5, 5), input_id(n, 6, 5)}, 0.5, true) == ErrorCode::usage);
  CHECK(code_of({input_id(n, 5, 5), input_id(n, 7, 5)}, 0.5, false) == ErrorCode::usage);  // stars share a vertex
  CHECK(code_of({input_id(n, 1, 1)}, 1.01, true) == ErrorCode::usage);   // reaches the boundary
  CHECK(code_of({input_id(n, 1, 1)}, 0.5, true) == ErrorCode::usage);    // star touches the boundary
  CHECK(code_of({input_id(n, 5, 5)}, 0.0, true) == ErrorCode::usage);
  CHECK(code_of({input_id(n, 5, 5)}, NAN, true) == ErrorCode::usage);
  CHECK(code_of({3}, 0.5, true) == ErrorCode::usage);  // no input vertex 3
  try {
    punch_holes(s, {input_id(n, 5, 5), input_id(n, 6, 5)}, 0.5, true);
  } catch (const Error& e) {
    CHECK(e.element() == "vertex " + std::to_string(input_id(n, 6, 5)));
    CHECK(std::string(e.what()).find("merge") != std::string::npos);
  }
  Surface intrinsic;
  intrinsic.complex = s.complex;
  intrinsic.edge_sq_lengths = s.squared_lengths_double();
  CHECK_THROWS_AS(punch_holes(intrinsic, {input_id(n, 5, 5)}, 0.5, true), Error);
}

TEST_CASE("cleanup removes a face left hanging by a vertex") {
  // Move vertex w = (6,5) next to c = (4,5) in space: the Euclidean ball of radius 0.1 around c is
  // {c, w}; the stars of c and w meet at m = (5,5) only, leaving two single faces at m (two fans).
  // The cleanup must remove exactly one of them, which joins the two stars into one disk.
  const int n = 10;
  Surface s = planar_grid(n);
  const int c = 5 * 11 + 4, w = 5 * 11 + 6;
  s.positions[w] = {4.05, 5.0, 0.0};
  Surface r = punch_holes(s, {input_id(n, 4, 5)}, 0.1, false);
  check_punched(s, r, 1);
  CHECK(r.complex.num_faces() == s.complex.num_faces() - 12 - 1);
  CHECK(r.notes.back().find("and 1 more") != std::string::npos);
  // Geodesically w is two edges away: only the star of c goes, no cleanup.
  Surface g = punch_holes(s, {input_id(n, 4, 5)}, 0.1, true);
  check_punched(s, g, 1);
  CHECK(g.complex.num_faces() == s.complex.num_faces() - 6);
  (void)c;
}

TEST_CASE("a Euclidean ball with a far part is rejected") {
  const int n = 10;
  Surface s = planar_grid(n);
  s.positions[7 * 11 + 8] = {4.05, 5.0, 0.0};  // vertex (8,7) moved next to (4,5)
  CHECK_THROWS_AS(punch_holes(s, {input_id(n, 4, 5)}, 0.1, false), Error);
  Surface g = punch_holes(s, {input_id(n, 4, 5)}, 0.1, true);
  check_punched(s, g, 1);
}
