// Homology of hand-made complexes with known homology; generators; relabelling invariance.
// proofs/homology.md names these tests.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/complex.hpp"
#include "core/error.hpp"
#include "homology/homology.hpp"

using namespace pm;

namespace {

using Faces = std::vector<std::array<int, 3>>;
using Torsion = std::vector<ExactInteger>;

// A Δ-complex described side by side: side i of a face runs from corner i to corner i+1 along
// edge[i], in the edge's labelled direction when dir[i] = +1 and against it when -1.
struct DeltaFace {
  std::array<int, 3> v;
  std::array<int, 3> edge;
  std::array<int, 3> dir;
};
struct DeltaComplex {
  int num_vertices = 0;
  std::vector<std::array<int, 2>> edges;  // labelled (tail, head)
  std::vector<DeltaFace> faces;
};

// Builds the half-edge arrays by hand, plus the true half-edge signs (valid for loops too).
Complex to_complex(const DeltaComplex& d, std::vector<int>* signs) {
  Complex c;
  c.num_vertices = d.num_vertices;
  const int F = static_cast<int>(d.faces.size()), E = static_cast<int>(d.edges.size());
  c.he_vertex.resize(3 * F);
  c.he_edge.resize(3 * F);
  c.he_twin.assign(3 * F, -1);
  c.edge_halfedge.assign(E, -1);
  std::vector<std::vector<int>> uses(E);
  for (int f = 0; f < F; ++f)
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * f + i;
      const auto& df = d.faces[f];
      c.he_vertex[h] = df.v[i];
      c.he_edge[h] = df.edge[i];
      uses[df.edge[i]].push_back(h);
      // the labelled edge's endpoints must match the side's
      const auto [t, hd] = d.edges[df.edge[i]];
      const int from = df.v[i], to = df.v[(i + 1) % 3];
      REQUIRE(((df.dir[i] > 0 && from == t && to == hd) || (df.dir[i] < 0 && from == hd && to == t)));
    }
  auto dir_of = [&](int h) { return d.faces[h / 3].dir[h % 3]; };
  signs->assign(3 * F, 0);
  for (int e = 0; e < E; ++e) {
    REQUIRE(!uses[e].empty());
    REQUIRE(uses[e].size() <= 2);
    int canon = uses[e][0];
    for (int h : uses[e])
      if (dir_of(h) > 0) { canon = h; break; }
    c.edge_halfedge[e] = canon;
    for (int h : uses[e]) (*signs)[h] = dir_of(h) * dir_of(canon);
    if (uses[e].size() == 2) {
      c.he_twin[uses[e][0]] = uses[e][1];
      c.he_twin[uses[e][1]] = uses[e][0];
      if (dir_of(uses[e][0]) == dir_of(uses[e][1])) c.orientable = false;
    }
  }
  c.check_invariants();
  return c;
}

// Midpoint (1-to-4) subdivision of a Δ-complex: same space, and after two rounds no loops.
DeltaComplex subdivide(const DeltaComplex& d) {
  DeltaComplex s;
  const int V = d.num_vertices, E = static_cast<int>(d.edges.size());
  s.num_vertices = V + E;  // midpoint of edge e is vertex V + e
  for (int e = 0; e < E; ++e) {
    s.edges.push_back({d.edges[e][0], V + e});  // first half: 2e
    s.edges.push_back({V + e, d.edges[e][1]});  // second half: 2e+1
  }
  for (const auto& f : d.faces) {
    std::array<int, 3> m, to_mid_edge, to_mid_dir, from_mid_edge, from_mid_dir;
    for (int i = 0; i < 3; ++i) {
      m[i] = V + f.edge[i];
      if (f.dir[i] > 0) {
        to_mid_edge[i] = 2 * f.edge[i], to_mid_dir[i] = 1;
        from_mid_edge[i] = 2 * f.edge[i] + 1, from_mid_dir[i] = 1;
      } else {
        to_mid_edge[i] = 2 * f.edge[i] + 1, to_mid_dir[i] = -1;
        from_mid_edge[i] = 2 * f.edge[i], from_mid_dir[i] = -1;
      }
    }
    const int inner = static_cast<int>(s.edges.size());  // m0->m1, m1->m2, m2->m0
    for (int i = 0; i < 3; ++i) s.edges.push_back({m[i], m[(i + 1) % 3]});
    s.faces.push_back({{m[0], m[1], m[2]}, {inner, inner + 1, inner + 2}, {1, 1, 1}});
    for (int i = 0; i < 3; ++i) {  // corner triangle at v[i+1]: m_i -> v_{i+1} -> m_{i+1} -> m_i
      const int j = (i + 1) % 3;
      s.faces.push_back({{m[i], f.v[j], m[j]}, {from_mid_edge[i], to_mid_edge[j], inner + i},
                         {from_mid_dir[i], to_mid_dir[j], -1}});
    }
  }
  return s;
}

// The genus-g surface from a 4g-gon a1 b1 a1^-1 b1^-1 ..., coned from a centre vertex.
DeltaComplex polygon_surface(int g) {
  DeltaComplex d;
  d.num_vertices = 2;  // 0 = the corner class, 1 = centre
  const int n = 4 * g;
  for (int k = 0; k < 2 * g; ++k) d.edges.push_back({0, 0});  // sides (loops)
  for (int k = 0; k < n; ++k) d.edges.push_back({1, 0});      // spokes: centre -> corner k
  for (int k = 0; k < n; ++k) {
    const int block = k / 4, pos = k % 4;
    const int side = 2 * block + (pos % 2);
    const int dir = pos < 2 ? 1 : -1;
    const int spoke_k = 2 * g + k, spoke_next = 2 * g + (k + 1) % n;
    // triangle centre, corner k, corner k+1: sides spoke_k (+), side (dir), spoke_next (-)
    d.faces.push_back({{1, 0, 0}, {spoke_k, side, spoke_next}, {1, dir, -1}});
  }
  return d;
}

// Klein bottle: square, bottom a and top a in the same direction, left b up and right b down.
DeltaComplex klein_bottle() {
  // one vertex; edges a, b (loops), diagonal c; square P0 P1 P2 P3 (ccw) with the diagonal P0P2
  // sides: P0->P1 = a(+), P1->P2 = b(-), P2->P3 = a(-) ... with (0,y)~(1,1-y): right side upward
  // is b reversed where b runs up the left side: P3->P0 runs down the left side = b(-).
  DeltaComplex d;
  d.num_vertices = 1;
  d.edges = {{0, 0}, {0, 0}, {0, 0}};  // a, b, c (c = P0 -> P2)
  d.faces.push_back({{0, 0, 0}, {0, 1, 2}, {1, -1, -1}});  // P0 P1 P2: a, b^-1, c^-1
  d.faces.push_back({{0, 0, 0}, {2, 0, 1}, {1, -1, -1}});  // P0 P2 P3: c, a^-1, b^-1
  return d;
}

// RP^2 from two triangles with an edge used twice in the same direction: T1 = a a b^-1 (a
// Möbius band with boundary b), T2 = b c c^-1 (a disk bounding b).
DeltaComplex projective_plane_two_faces() {
  DeltaComplex d;
  d.num_vertices = 2;  // v = 0, cone point x = 1
  d.edges = {{0, 0}, {0, 0}, {0, 1}};  // a, b, c
  d.faces.push_back({{0, 0, 0}, {0, 0, 1}, {1, 1, -1}});
  d.faces.push_back({{0, 0, 1}, {1, 2, 2}, {1, 1, -1}});
  return d;
}

// Hatcher's RP^2: square with antipodal sides a b a b and the diagonal c (a loop).
DeltaComplex projective_plane_square() {
  DeltaComplex d;
  d.num_vertices = 2;                  // v = {P0, P2}, w = {P1, P3}
  d.edges = {{0, 1}, {1, 0}, {0, 0}};  // a: v->w, b: w->v, c: P0->P2
  d.faces.push_back({{0, 1, 0}, {0, 1, 2}, {1, 1, -1}});  // P0 P1 P2
  d.faces.push_back({{0, 0, 1}, {2, 0, 1}, {1, 1, 1}});   // P0 P2 P3
  return d;
}

// Möbius band: one triangle a a b^-1.
DeltaComplex mobius_one_face() {
  DeltaComplex d;
  d.num_vertices = 1;
  d.edges = {{0, 0}, {0, 0}};
  d.faces.push_back({{0, 0, 0}, {0, 0, 1}, {1, 1, -1}});
  return d;
}

// n x m grid (vertex (i, j) = i + n j), periodic in i always and in j if `closed`.
Faces grid(int n, int m, bool closed) {
  Faces f;
  const int rows = closed ? m : m - 1;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < n; ++i) {
      auto v = [&](int a, int b) { return (a % n) + n * (b % m); };
      f.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      f.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
    }
  return f;
}

void check_boundary_of_boundary(const Complex& c, const std::vector<int>& signs) {
  const SparseIntMatrix d1 = boundary_matrix_1(c), d2 = boundary_matrix_2(c, signs);
  CHECK(d1.rows() == c.num_vertices);
  CHECK(d1.cols() == c.num_edges());
  CHECK(d2.rows() == c.num_edges());
  CHECK(d2.cols() == c.num_faces());
  for (int f = 0; f < c.num_faces(); ++f) {
    std::vector<std::int64_t> col(c.num_edges(), 0);
    for (std::int64_t k = d2.col_start(f); k < d2.col_start(f + 1); ++k) col[d2.row_index(k)] = d2.value(k);
    for (std::int64_t x : d1.multiply(col)) CHECK(x == 0);
  }
}

// Generators: b1 of them, cycles, and Z1 / (im d2 + span gens) has the order of the torsion.
void check_generators(const Complex& c, const std::vector<int>& signs, const HomologyGroups& h) {
  const auto gens = homology_generators_1(c, signs);
  REQUIRE((int)gens.size() == h.betti[1]);
  const SparseIntMatrix d1 = boundary_matrix_1(c), d2 = boundary_matrix_2(c, signs);
  for (const auto& z : gens) {
    REQUIRE((int)z.size() == c.num_edges());
    for (std::int64_t x : d1.multiply(z)) CHECK(x == 0);
  }
  if (c.num_edges() * (c.num_faces() + gens.size()) > 400000) return;
  DenseIntMatrix m(c.num_edges(), c.num_faces() + static_cast<int>(gens.size()));
  for (int f = 0; f < c.num_faces(); ++f)
    for (std::int64_t k = d2.col_start(f); k < d2.col_start(f + 1); ++k) m(d2.row_index(k), f) = d2.value(k);
  for (std::size_t g = 0; g < gens.size(); ++g)
    for (int e = 0; e < c.num_edges(); ++e) m(e, c.num_faces() + static_cast<int>(g)) = gens[g][e];
  CHECK(rank_over_rationals(m) == h.rank_boundary_2 + h.betti[1]);
  // Z1 is saturated and of the same rank, so tors(Z^E / L) = Z1 / L, which must be H1's torsion.
  const SmithForm s = dense_smith_form(m);
  ExactInteger order = 1, expected = 1;
  for (const auto& d : s.nontrivial_invariant_factors()) order *= d;
  for (const auto& d : h.torsion[1]) expected *= d;
  CHECK(order == expected);
}

// compute_homology takes rank d1 from a union-find pass (Theorem D1); the Smith form route must
// give the same rank, no invariant factor > 1, and hence the same Betti numbers and torsion.
void check_d1_routes_agree(const Complex& c, const std::vector<int>& signs, const HomologyGroups& h) {
  const SmithForm s1 = compute_smith_form(boundary_matrix_1(c));
  const SmithForm s2 = compute_smith_form(boundary_matrix_2(c, signs));
  CHECK(s1.rank() == c.num_vertices - count_components_of_1_skeleton(c));
  CHECK(s1.rank() == h.rank_boundary_1);
  CHECK(s1.nontrivial_invariant_factors().empty());
  CHECK(h.torsion[0] == s1.nontrivial_invariant_factors());
  const std::array<int, 3> betti_smith{c.num_vertices - s1.rank(), c.num_edges() - s1.rank() - s2.rank(),
                                       c.num_faces() - s2.rank()};
  CHECK(h.betti == betti_smith);
  CHECK(h.torsion[1] == s2.nontrivial_invariant_factors());
  // U d2 V = D with the transforms of the fill-free phase (zeroed closed blocks included)
  if (c.num_edges() <= 300 && c.num_faces() <= 300) {
    const SparseIntMatrix d2 = boundary_matrix_2(c, signs);
    CHECK(multiply(multiply(s2.materialize_U(), d2.to_dense()), s2.materialize_V()) == s2.materialize_D());
  }
  // a closed orientable connected complex leaves nothing to the phases with fill (Lemma E4)
  bool closed = true;
  for (int t : c.he_twin) closed = closed && t >= 0;
  if (closed && c.orientable && count_components_of_1_skeleton(c) == 1) {
    CHECK(s2.num_unit_pivots == c.num_faces() - 1);
    CHECK(s2.dense_block_rows == 0);
  }
}

HomologyGroups check_all(const Complex& c, const std::vector<int>& signs) {
  check_boundary_of_boundary(c, signs);
  const HomologyGroups h = compute_homology(c, signs);
  check_d1_routes_agree(c, signs, h);
  CHECK(h.betti[0] - h.betti[1] + h.betti[2] == c.euler_characteristic());
  CHECK(h.torsion[2].empty());
  check_generators(c, signs, h);
  return h;
}

HomologyGroups check_all(const Complex& c) { return check_all(c, halfedge_signs(c)); }

void expect(const HomologyGroups& h, std::array<int, 3> betti, Torsion t1 = {}) {
  CHECK(h.betti == betti);
  CHECK(h.torsion[0].empty());
  CHECK(h.torsion[1] == t1);
}

}  // namespace

TEST_CASE("homology: spheres (tetrahedron, octahedron)") {
  expect(check_all(build_complex(4, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}})), {1, 0, 1});
  Faces oct = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  expect(check_all(build_complex(6, oct)), {1, 0, 1});
}

TEST_CASE("homology: tori (3x3 grid, 7-vertex Möbius-Kantor/Császár torus)") {
  expect(check_all(build_complex(9, grid(3, 3, true))), {1, 2, 1});
  Faces csaszar;
  for (int i = 0; i < 7; ++i) {
    csaszar.push_back({i, (i + 1) % 7, (i + 3) % 7});
    csaszar.push_back({i, (i + 3) % 7, (i + 2) % 7});
  }
  const Complex c = build_complex(7, csaszar);
  CHECK(c.num_edges() == 21);  // the complete graph K7
  expect(check_all(c), {1, 2, 1});
}

TEST_CASE("homology: genus 2 and 3 from a 4g-gon, and their subdivisions") {
  for (int g = 1; g <= 3; ++g) {
    CAPTURE(g);
    DeltaComplex d = polygon_surface(g);
    for (int round = 0; round <= 2; ++round) {
      std::vector<int> signs;
      const Complex c = to_complex(d, &signs);
      CHECK(c.orientable);
      expect(check_all(c, signs), {1, 2 * g, 1});
      if (round > 0) expect(check_all(c), {1, 2 * g, 1});  // default signs
      d = subdivide(d);
    }
  }
}

TEST_CASE("homology: Klein bottle H1 = Z + Z/2, H2 = 0") {
  DeltaComplex d = klein_bottle();
  for (int round = 0; round <= 2; ++round) {
    std::vector<int> signs;
    const Complex c = to_complex(d, &signs);
    CHECK(!c.orientable);
    expect(check_all(c, signs), {1, 1, 0}, {2});
    if (round == 2) {
      CHECK(signs == halfedge_signs(c));  // no loops left: vertices determine the signs
      expect(check_all(c), {1, 1, 0}, {2});
    }
    d = subdivide(d);
  }
}

TEST_CASE("homology: projective plane H1 = Z/2, H2 = 0 (two Δ-complexes, 6-vertex RP^2)") {
  {
    std::vector<int> signs;
    const Complex c = to_complex(projective_plane_two_faces(), &signs);
    const SparseIntMatrix d2 = boundary_matrix_2(c, signs);
    CHECK(d2.at(0, 0) == 2);  // a used twice in the same direction by face 0
    expect(check_all(c, signs), {1, 0, 0}, {2});
  }
  for (DeltaComplex d : {projective_plane_two_faces(), projective_plane_square()}) {
    for (int round = 0; round <= 2; ++round) {
      std::vector<int> signs;
      const Complex c = to_complex(d, &signs);
      CHECK(!c.orientable);
      expect(check_all(c, signs), {1, 0, 0}, {2});
      d = subdivide(d);
    }
  }
  // Hatcher's square: its parallel twins are not loops, so the default signs are right.
  {
    std::vector<int> signs;
    const Complex c = to_complex(projective_plane_square(), &signs);
    CHECK(signs == halfedge_signs(c));
    expect(check_all(c), {1, 0, 0}, {2});
  }
  Faces rp2 = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1},
               {1, 2, 4}, {2, 3, 5}, {3, 4, 1}, {4, 5, 2}, {5, 1, 3}};
  const Complex c = build_complex(6, rp2, true);
  CHECK(!c.orientable);
  CHECK(c.num_edges() == 15);
  expect(check_all(c), {1, 0, 0}, {2});
}

TEST_CASE("homology: surfaces with boundary (Möbius strip, annulus, disk)") {
  {
    std::vector<int> signs;
    const Complex c = to_complex(mobius_one_face(), &signs);
    expect(check_all(c, signs), {1, 1, 0});
  }
  const Complex mobius = build_complex(5, {{0, 1, 2}, {1, 2, 3}, {2, 3, 4}, {3, 4, 0}, {4, 0, 1}}, true);
  CHECK(!mobius.orientable);
  expect(check_all(mobius), {1, 1, 0});
  expect(check_all(build_complex(12, grid(4, 3, false))), {1, 1, 0});  // annulus
  expect(check_all(build_complex(3, {{0, 1, 2}})), {1, 0, 0});         // disk
  expect(check_all(build_complex(7, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 6}, {0, 6, 1}})), {1, 0, 0});
}

TEST_CASE("homology: several components add up") {
  Faces f = grid(3, 3, true);                                       // torus on 0..8
  for (auto t : Faces{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}})  // sphere on 9..12
    f.push_back({t[0] + 9, t[1] + 9, t[2] + 9});
  f.push_back({13, 14, 15});  // disk
  const Complex c = build_complex(17, f);  // plus an isolated vertex 16
  expect(check_all(c), {4, 2, 2});
}

TEST_CASE("homology: invariant under vertex relabelling and face reordering") {
  std::mt19937_64 rng(12345);
  Faces base = grid(5, 4, true);
  Faces rp2 = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1},
               {1, 2, 4}, {2, 3, 5}, {3, 4, 1}, {4, 5, 2}, {5, 1, 3}};
  for (auto [faces, nv, nonorientable] : {std::tuple{base, 20, false}, std::tuple{rp2, 6, true}}) {
    const HomologyGroups ref = compute_homology(build_complex(nv, faces, nonorientable));
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<int> perm(nv);
      for (int i = 0; i < nv; ++i) perm[i] = i;
      for (int i = nv - 1; i > 0; --i) std::swap(perm[i], perm[rng() % (i + 1)]);
      Faces g;
      for (auto t : faces) g.push_back({perm[t[0]], perm[t[1]], perm[t[2]]});
      for (int i = (int)g.size() - 1; i > 0; --i) std::swap(g[i], g[rng() % (i + 1)]);
      const HomologyGroups h = check_all(build_complex(nv, g, nonorientable));
      CHECK(h.betti == ref.betti);
      CHECK(h.torsion == ref.torsion);
    }
  }
}

TEST_CASE("homology: explicit signs are validated") {
  const Complex c = build_complex(3, {{0, 1, 2}});
  CHECK_THROWS_AS(boundary_matrix_2(c, {1, 1}), Error);
  CHECK_THROWS_AS(boundary_matrix_2(c, {1, 1, -1}), Error);  // contradicts the vertices
  CHECK_THROWS_AS(boundary_matrix_2(c, {1, 1, 0}), Error);
}

TEST_CASE("homology: timing on a large torus (informational)") {
  const int n = 317;  // 2 n^2 ~ 200k faces
  const Complex c = build_complex(n * n, grid(n, n, true));
  auto t0 = std::chrono::steady_clock::now();
  const HomologyGroups h = compute_homology(c);
  auto t1 = std::chrono::steady_clock::now();
  const auto gens = homology_generators_1(c);
  auto t2 = std::chrono::steady_clock::now();
  expect(h, {1, 2, 1});
  CHECK(gens.size() == 2);
  const SparseIntMatrix d1 = boundary_matrix_1(c);
  for (const auto& z : gens)
    for (std::int64_t x : d1.multiply(z)) CHECK(x == 0);
  MESSAGE("torus with " << c.num_faces() << " faces: homology "
                        << std::chrono::duration<double>(t1 - t0).count() << " s, H1 generators "
                        << std::chrono::duration<double>(t2 - t1).count() << " s");
}
