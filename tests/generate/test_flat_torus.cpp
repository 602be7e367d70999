// Flat tori: proofs/reference-surfaces.md, "Flat tori".
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <map>
#include <numbers>

#include "core/error.hpp"
#include "generate/reference_surfaces.hpp"
#include "surface_metrics.hpp"

using namespace pm;
using namespace pm::test;

namespace {
void check_flat_closed_torus(const Surface& s, double tau_im) {
  const Complex& c = s.complex;
  c.check_invariants();
  CHECK(c.orientable);
  CHECK(every_halfedge_twinned(c));
  CHECK(c.euler_characteristic() == 0);
  CHECK(boundary_loop_count(c) == 0);
  REQUIRE(s.edge_sq_lengths.size() == (size_t)c.num_edges());
  REQUIRE(s.edge_sq_length_text.size() == (size_t)c.num_edges());
  for (int f = 0; f < c.num_faces(); ++f) CHECK(face_area(c, s.edge_sq_lengths, f) > 0);
  // Area of C / (Z + tau Z) is Im tau; the sum of F positive terms has roundoff ~ F eps.
  CHECK(std::fabs(total_area(c, s.edge_sq_lengths) - tau_im) <= 64 * c.num_faces() * 2.3e-16 * tau_im);
  // Flat: the angle sum is 2 pi at every vertex (roundoff of acos, ~deg * 1e-15).
  auto sums = angle_sums(c, s.edge_sq_lengths);
  for (double a : sums) CHECK(a == doctest::Approx(2 * std::numbers::pi).epsilon(1e-11));
}
}  // namespace

TEST_CASE("flat torus: counts, flatness, area Im tau, for every diagonal pattern, jitter and shear") {
  for (auto pattern : {DiagonalPattern::uniform, DiagonalPattern::alternating, DiagonalPattern::random})
    for (double jitter : {0.0, 0.1})
      for (int shear : {0, 2}) {
        FlatTorusOptions o;
        o.diagonals = pattern;
        o.jitter = jitter;
        o.shear = shear;
        o.seed = 7;
        Surface s = flat_torus(0.3, 1.1, 5, 4, o);
        CHECK(s.complex.num_vertices == 20);
        CHECK(s.complex.num_edges() == 60);
        CHECK(s.complex.num_faces() == 40);
        check_flat_closed_torus(s, 1.1);
      }
}

TEST_CASE("flat torus: exact rational squared lengths are the lattice vectors") {
  // tau = 1/2 + i, 2 x 2 grid: edges are 1/2 (|.|^2 = 1/4), tau/2 (5/16), 1/2 + tau/2 (13/16).
  Surface s = flat_torus("1/2", "1", 2, 2);
  check_flat_closed_torus(s, 1.0);
  std::map<std::string, int> count;
  for (auto& t : s.edge_sq_length_text) ++count[t];
  CHECK(count.size() == 3);
  CHECK(count["1/4"] == 4);
  CHECK(count["5/16"] == 4);
  CHECK(count["13/16"] == 4);
  // Shear 1: basis (1, tau + 1): vertical edges (tau + 1)/2 (|.|^2 = 13/16), diagonals
  // 1/2 + (tau + 1)/2 (|1 + 3/4... |^2 = (5/4)^2 + (1/2)^2 = 29/16).
  Surface sheared = flat_torus("0.5", "1", 2, 2, FlatTorusOptions{0.0, 1, DiagonalPattern::uniform, 1});
  std::map<std::string, int> count2;
  for (auto& t : sheared.edge_sq_length_text) ++count2[t];
  CHECK(count2["1/4"] == 4);
  CHECK(count2["13/16"] == 4);
  CHECK(count2["29/16"] == 4);
  // Double tau: the text is the exact binary rational of the double input.
  Surface d = flat_torus(0.5, 1.0, 2, 2);
  CHECK(d.edge_sq_length_text == s.edge_sq_length_text);
  CHECK(d.edge_sq_lengths == s.edge_sq_lengths);
}

TEST_CASE("one-vertex torus: 1 vertex, 3 loops, 2 triangles, cone angle 2 pi") {
  Surface s = one_vertex_torus("1/3", "5/4");
  CHECK(s.complex.num_vertices == 1);
  CHECK(s.complex.num_edges() == 3);
  CHECK(s.complex.num_faces() == 2);
  for (int e = 0; e < 3; ++e) CHECK(s.complex.edge_tail(e) == s.complex.edge_head(e));
  check_flat_closed_torus(s, 1.25);
  // Edges 1, tau, 1 + tau: |1|^2 = 1, |tau|^2 = 1/9 + 25/16 = 241/144, |1 + tau|^2 = 16/9 + 25/16 = 481/144.
  std::vector<std::string> texts = s.edge_sq_length_text;
  std::sort(texts.begin(), texts.end());
  CHECK(texts == std::vector<std::string>{"1", "241/144", "481/144"});
}

TEST_CASE("flat torus: deterministic, seed-dependent, argument checks") {
  FlatTorusOptions o{0.1, 42, DiagonalPattern::random, 0};
  CHECK(same_surface_arrays(flat_torus(0.1, 0.9, 6, 7, o), flat_torus(0.1, 0.9, 6, 7, o)));
  FlatTorusOptions other = o;
  other.seed = 43;
  CHECK(flat_torus(0.1, 0.9, 6, 7, o).edge_sq_lengths != flat_torus(0.1, 0.9, 6, 7, other).edge_sq_lengths);
  CHECK_THROWS_AS(flat_torus(0.0, -1.0, 2, 2), Error);
  CHECK_THROWS_AS(flat_torus(0.0, 1.0, 0, 2), Error);
  CHECK_THROWS_AS(flat_torus(0.0, 1.0, 2, 2, FlatTorusOptions{0.2}), Error);
  CHECK_THROWS_AS(flat_torus("1/0", "1", 2, 2), Error);
  CHECK_THROWS_AS(flat_torus("abc", "1", 2, 2), Error);
}

TEST_CASE("canonical_rational_text parses integers, fractions and decimals exactly") {
  CHECK(canonical_rational_text("0.5") == "1/2");
  CHECK(canonical_rational_text("-1.25e-1") == "-1/8");
  CHECK(canonical_rational_text("6/4") == "3/2");
  CHECK(canonical_rational_text("+7") == "7");
  CHECK(canonical_rational_text("2.5E2") == "250");
  CHECK(canonical_rational_text("-3/-6") == "1/2");
}

namespace {
using Cx = std::complex<double>;

/// Develops faces into the plane from the intrinsic lengths only: face `start` is laid out
/// counter-clockwise with its half-edge 0 along +x; then each step crosses the given local
/// half-edge index of the current face into its twin's face. Returns the developed positions of
/// the corners of the final face.
std::array<Cx, 3> develop(const Surface& s, int start, const std::vector<int>& crossings) {
  const Complex& c = s.complex;
  auto len2 = [&](int h) { return s.edge_sq_lengths[c.he_edge[h]]; };
  // Third corner Z left of X -> Y, given |XY|^2, |XZ|^2, |YZ|^2.
  auto apex = [](Cx X, Cx Y, double xz2, double yz2) {
    double xy = std::abs(Y - X), d = (xy * xy + xz2 - yz2) / (2 * xy), e = std::sqrt(std::max(0.0, xz2 - d * d));
    Cx u = (Y - X) / xy;
    return X + u * Cx(d, e);
  };
  int f = start;
  std::array<Cx, 3> corner;
  corner[0] = 0;
  corner[1] = std::sqrt(len2(3 * f));
  corner[2] = apex(corner[0], corner[1], len2(3 * f + 2), len2(3 * f + 1));
  for (int k : crossings) {
    int h = 3 * f + k, t = c.he_twin[h];
    Cx X = corner[(k + 1) % 3], Y = corner[k];  // t runs from head(h) to tail(h)
    f = t / 3;
    int j = t % 3;
    std::array<Cx, 3> next;
    next[j] = X;
    next[(j + 1) % 3] = Y;
    next[(j + 2) % 3] = apex(X, Y, len2(3 * f + (j + 2) % 3), len2(3 * f + (j + 1) % 3));
    corner = next;
  }
  return corner;
}
}  // namespace

TEST_CASE("flat torus: developing along a and b gives the translations 1 and tau + shear") {
  // Uniform diagonals: cell (i, j) has faces A = 2(jn + i) = (p00, p10, p11) and B = A + 1 =
  // (p00, p11, p01). a (row j = 0): A -1-> B of the next cell -0-> its A ...; b (column i = 0):
  // A -2-> B -1-> A of the cell above ... Developing A(0,0) once around a cycle returns it moved by
  // the holonomy, a translation (the metric is flat); a and b are the cycles of the header.
  for (int shear : {0, 1, -2})
    for (double jitter : {0.0, 0.1}) {
      const int n = 5, m = 3;
      const double tau_re = 0.3, tau_im = 0.8;
      FlatTorusOptions o;
      o.jitter = jitter;
      o.shear = shear;
      Surface s = flat_torus(tau_re, tau_im, n, m, o);
      std::vector<int> along_a, along_b;
      for (int i = 0; i < n; ++i) along_a.insert(along_a.end(), {1, 0});
      for (int j = 0; j < m; ++j) along_b.insert(along_b.end(), {2, 1});
      auto start = develop(s, 0, {});
      auto after_a = develop(s, 0, along_a), after_b = develop(s, 0, along_b);
      Cx ta = after_a[0] - start[0], tb = after_b[0] - start[0];
      for (int k = 1; k < 3; ++k) {
        CHECK(std::abs(after_a[k] - start[k] - ta) < 1e-12);  // a translation
        CHECK(std::abs(after_b[k] - start[k] - tb) < 1e-12);
      }
      CHECK(std::abs(ta) == doctest::Approx(1.0).epsilon(1e-12));
      Cx modulus = tb / ta;
      CHECK(modulus.real() == doctest::Approx(tau_re + shear).epsilon(1e-12));
      CHECK(modulus.imag() == doctest::Approx(tau_im).epsilon(1e-12));
    }
}
