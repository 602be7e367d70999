// Embedded reference surfaces: proofs/reference-surfaces.md.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "generate/reference_surfaces.hpp"
#include "surface_metrics.hpp"

using namespace pm;
using namespace pm::test;
constexpr double pi = std::numbers::pi;

TEST_CASE("torus of revolution: closed torus, outward, area and volume converge at second order") {
  const double R = 2, r = 1;
  double previous_area_error = 0, previous_volume_error = 0;
  for (int k : {1, 2, 4}) {
    Surface s = torus_of_revolution(R, r, 24 * k, 12 * k);
    const Complex& c = s.complex;
    c.check_invariants();
    CHECK(every_halfedge_twinned(c));
    CHECK(c.euler_characteristic() == 0);
    CHECK(genus(c, 0) == 1);
    double volume = signed_volume(s);
    CHECK(volume > 0);
    double area_error = std::fabs(total_area(c, s.squared_lengths_double()) - 4 * pi * pi * R * r);
    double volume_error = std::fabs(volume - 2 * pi * pi * R * r * r);
    if (k > 1) {
      // Inscribed polyhedra: errors O(h^2), so halving h divides them by ~4.
      CHECK(area_error < previous_area_error / 3);
      CHECK(volume_error < previous_volume_error / 3);
    }
    previous_area_error = area_error, previous_volume_error = volume_error;
  }
  CHECK(same_surface_arrays(torus_of_revolution(2, 1, 10, 6), torus_of_revolution(2, 1, 10, 6)));
  CHECK_THROWS_AS(torus_of_revolution(1, 2, 10, 10), Error);
}

TEST_CASE("genus_surface: closed, exact genus, outward, well-shaped, deterministic") {
  for (int g : {1, 2, 3})
    for (int res : {2, 3, 8}) {
      CAPTURE(g);
      CAPTURE(res);
      Surface s = genus_surface(g, res);
      const Complex& c = s.complex;
      c.check_invariants();
      CHECK(c.orientable);
      CHECK(every_halfedge_twinned(c));
      CHECK(c.euler_characteristic() == 2 - 2 * g);
      CHECK(genus(c, 0) == g);
      CHECK(connected_components(c).size() == 1);
      CHECK(signed_volume(s) > 0);
      auto sq = s.squared_lengths_double();
      for (int f = 0; f < c.num_faces(); ++f) CHECK(face_area(c, sq, f) > 0);
      if (res >= 8) CHECK(min_angle(c, sq) > 20 * pi / 180);
    }
  CHECK(same_surface_arrays(genus_surface(3, 5), genus_surface(3, 5)));
}

TEST_CASE("genus_surface: the enclosed volume converges at second order to the smooth slab's") {
  // Genus 1: D has area 4 - 4 (1 - pi/4) (1/2)^2 - pi/4 = 3 and outer perimeter 4 + pi. The
  // solid is the slab D x [-e, e] plus half-disks of radius e swept along the boundary (Pappus:
  // the centroid of a half-disk lies 4e/(3 pi) beyond its diameter): outward along the convex
  // outer curve (centroid path P + 2 pi 4e/(3 pi)), inward along the hole (radius 1/2 - 4e/(3 pi)).
  const double e = 0.25, half_disk = pi * e * e / 2;
  const double exact = 2 * e * 3 + half_disk * (4 + pi + 8 * e / 3) + half_disk * 2 * pi * (0.5 - 4 * e / (3 * pi));
  double previous_error = 0;
  for (int res : {8, 16, 32}) {
    double error = std::fabs(signed_volume(genus_surface(1, res)) - exact);
    if (res > 8) CHECK(error < previous_error / 3);
    previous_error = error;
  }
  CHECK(previous_error < 0.01 * exact);
}

TEST_CASE("default genus-2 surface is small") {
  Surface s = default_genus2_surface();
  CHECK(s.complex.num_faces() >= 2000);
  CHECK(s.complex.num_faces() <= 5000);
  CHECK(genus(s.complex, 0) == 2);
}

TEST_CASE("planar annulus: two boundary loops, counter-clockwise, area converges") {
  Surface s = planar_annulus(1.0, 3.0, 8, 64);
  const Complex& c = s.complex;
  c.check_invariants();
  CHECK(c.euler_characteristic() == 0);
  CHECK(boundary_loop_count(c) == 2);
  CHECK(genus(c, 2) == 0);
  for (int f = 0; f < c.num_faces(); ++f) {
    const auto &p = s.positions[c.he_vertex[3 * f]], &q = s.positions[c.he_vertex[3 * f + 1]],
               &r = s.positions[c.he_vertex[3 * f + 2]];
    CHECK((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]) > 0);
  }
  // Inscribed polygons: area = (n/2) sin(2 pi / n) (r2^2 - r1^2) exactly.
  double polygon = 64 / 2.0 * std::sin(2 * pi / 64) * (9.0 - 1.0);
  CHECK(total_area(c, s.squared_lengths_double()) == doctest::Approx(polygon).epsilon(1e-12));
}

TEST_CASE("disk_with_holes: planar domain of the right topology, tiling the polygon, Delaunay") {
  std::vector<DiskHole> holes = {{{-0.4, 0.1}, 0.25}, {{0.35, -0.2}, 0.2}, {{0.2, 0.55}, 0.12}};
  for (int k = 0; k <= 3; ++k) {
    std::vector<DiskHole> some(holes.begin(), holes.begin() + k);
    const int res = 24;
    Surface s = disk_with_holes(some, res);
    const Complex& c = s.complex;
    c.check_invariants();
    CHECK(c.euler_characteristic() == 1 - k);
    CHECK(boundary_loop_count(c) == k + 1);
    CHECK(genus(c, k + 1) == 0);
    CHECK(connected_components(c).size() == 1);
    // Counter-clockwise for +z, and the triangles tile the polygon: area = outer inscribed
    // polygon minus the hole polygons (n/2) r^2 sin(2 pi / n), n = max(min, ceil(2 pi r res)).
    double polygon = 0;
    auto poly = [&](double r, int minimum) {
      int n = std::max(minimum, (int)std::ceil(2 * pi * r * res));
      return n / 2.0 * r * r * std::sin(2 * pi / n);
    };
    polygon += poly(1.0, 16);
    for (auto& H : some) polygon -= poly(H.radius, 8);
    for (int f = 0; f < c.num_faces(); ++f) {
      const auto &p = s.positions[c.he_vertex[3 * f]], &q = s.positions[c.he_vertex[3 * f + 1]],
                 &r = s.positions[c.he_vertex[3 * f + 2]];
      CHECK((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]) > 0);
    }
    auto sq = s.squared_lengths_double();
    CHECK(total_area(c, sq) == doctest::Approx(polygon).epsilon(1e-12));
    // Delaunay: at every interior edge the two opposite angles sum to at most pi.
    auto opposite_angle = [&](int h) {
      double a = sq[c.he_edge[h]], b = sq[c.he_edge[Complex::next(h)]], d = sq[c.he_edge[Complex::prev(h)]];
      return std::acos((b + d - a) / (2 * std::sqrt(b * d)));
    };
    int violations = 0;
    for (int h = 0; h < c.num_halfedges(); ++h)
      if (c.he_twin[h] > h && opposite_angle(h) + opposite_angle(c.he_twin[h]) > pi + 1e-9) ++violations;
    CHECK(violations == 0);
    CHECK(min_angle(c, sq) > 15 * pi / 180);
  }
  CHECK(same_surface_arrays(disk_with_holes(holes, 16), disk_with_holes(holes, 16)));
  CHECK_THROWS_AS(disk_with_holes({{{0.9, 0.0}, 0.2}}, 16), Error);
  CHECK_THROWS_AS(disk_with_holes({{{0.0, 0.0}, 0.3}, {{0.35, 0.0}, 0.1}}, 16), Error);
}

namespace {
double orient3d(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
                const std::array<double, 3>& d) {
  double u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k) u[k] = b[k] - a[k], v[k] = c[k] - a[k], w[k] = d[k] - a[k];
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}
// Volumes below 1e-12 (coordinates are O(1)) count as zero: coplanar, so not a crossing here.
int sign(double x) { return (x > 1e-12) - (x < -1e-12); }

/// Number of (edge, face) pairs without a common vertex where the edge meets the face, among
/// non-coplanar pairs (coplanar faces of the top and bottom are a planar triangulation by
/// construction, checked by the positive planar areas). Two triangles of a surface intersect
/// only if an edge of one meets the other, so zero means embedded up to coplanar contacts.
int edge_face_crossings(const Surface& s) {
  const Complex& c = s.complex;
  const auto& p = s.positions;
  int crossings = 0;
  for (int e = 0; e < c.num_edges(); ++e) {
    int a = c.edge_tail(e), b = c.edge_head(e);
    for (int f = 0; f < c.num_faces(); ++f) {
      int x = c.he_vertex[3 * f], y = c.he_vertex[3 * f + 1], z = c.he_vertex[3 * f + 2];
      if (a == x || a == y || a == z || b == x || b == y || b == z) continue;
      int sa = sign(orient3d(p[x], p[y], p[z], p[a])), sb = sign(orient3d(p[x], p[y], p[z], p[b]));
      if (sa == sb) continue;  // both on one side, or coplanar
      int s1 = sign(orient3d(p[a], p[b], p[x], p[y])), s2 = sign(orient3d(p[a], p[b], p[y], p[z])),
          s3 = sign(orient3d(p[a], p[b], p[z], p[x]));
      bool all_nonneg = s1 >= 0 && s2 >= 0 && s3 >= 0, all_nonpos = s1 <= 0 && s2 <= 0 && s3 <= 0;
      if ((all_nonneg || all_nonpos) && !(s1 == 0 && s2 == 0 && s3 == 0)) ++crossings;
    }
  }
  return crossings;
}
}  // namespace

TEST_CASE("genus_surface and torus of revolution are embedded (no edge crosses a face)") {
  CHECK(edge_face_crossings(genus_surface(1, 3)) == 0);
  CHECK(edge_face_crossings(genus_surface(2, 3)) == 0);
  CHECK(edge_face_crossings(genus_surface(3, 2)) == 0);
  CHECK(edge_face_crossings(torus_of_revolution(2, 1, 16, 8)) == 0);
  // The test can fail: a torus of revolution with R < r would self-intersect; here a surface
  // with a face pushed through another.
  Surface broken = genus_surface(1, 3);
  broken.positions[0][2] = -1.0;  // a top vertex pushed through the bottom
  CHECK(edge_face_crossings(broken) > 0);
}
