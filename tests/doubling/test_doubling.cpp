// Tests of the double (seed Algorithm 5), the mirror involution and the adapted genus-0 basis.
// Every claim checked here is stated and proved in proofs/doubling.md.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "core/complex.hpp"
#include "core/error.hpp"
#include "doubling/adapted_basis.hpp"
#include "doubling/doubling.hpp"
#include "topology/walk.hpp"

using namespace pm;

namespace {

/// A (possibly periodic) nx × ny grid of squares, each split by its (0,0)-(1,1) diagonal, with
/// some cells left out. Embedded in the plane, on a cylinder (periodic_x) or a torus (both).
Surface grid_surface(int nx, int ny, bool periodic_x, bool periodic_y,
                     const std::set<std::pair<int, int>>& skipped_cells = {}, std::int64_t input_offset = 0) {
  const int cols = periodic_x ? nx : nx + 1, rows = periodic_y ? ny : ny + 1;
  auto vid = [&](int i, int j) { return (j % rows) * cols + (i % cols); };
  std::vector<std::array<int, 3>> faces;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (skipped_cells.count({i, j})) continue;
      faces.push_back({vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)});
      faces.push_back({vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)});
    }
  Surface s;
  s.complex = build_complex(cols * rows, faces);
  const double pi = std::acos(-1.0);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      double u = 2 * pi * i / nx, v = 2 * pi * j / ny;
      if (periodic_x && periodic_y)
        s.positions.push_back({(3 + std::cos(v)) * std::cos(u), (3 + std::cos(v)) * std::sin(u), std::sin(v)});
      else if (periodic_x)
        s.positions.push_back({std::cos(u), std::sin(u), 0.5 * j});
      else
        s.positions.push_back({double(i), double(j), 0.0});
    }
  for (int v = 0; v < cols * rows; ++v) s.input_vertex.push_back(v + input_offset);
  for (int f = 0; f < (int)faces.size(); ++f) s.input_face.push_back(f);
  return s;
}

Surface fan_disk(int n) {  // center 0, rim 1..n
  std::vector<std::array<int, 3>> faces;
  for (int i = 0; i < n; ++i) faces.push_back({0, 1 + i, 1 + (i + 1) % n});
  Surface s;
  s.complex = build_complex(n + 1, faces);
  s.positions.push_back({0, 0, 0.3});
  for (int i = 0; i < n; ++i) {
    double t = 2 * std::acos(-1.0) * i / n;
    s.positions.push_back({std::cos(t), std::sin(t), 0});
  }
  return s;
}

std::vector<std::int64_t> face_boundary_chain(const Complex& c, int f) {
  std::vector<std::int64_t> chain(c.num_edges(), 0);
  for (int i = 0; i < 3; ++i) chain[c.he_edge[3 * f + i]] += c.sign(3 * f + i);
  return chain;
}

std::vector<std::int64_t> coboundary1(const Complex& c, const std::vector<std::int64_t>& w) {
  std::vector<std::int64_t> out(c.num_faces(), 0);
  for (int h = 0; h < c.num_halfedges(); ++h) out[h / 3] += c.sign(h) * w[c.he_edge[h]];
  return out;
}

std::vector<std::int64_t> coboundary0(const Complex& c, const std::vector<std::int64_t>& u) {
  std::vector<std::int64_t> out(c.num_edges());
  for (int e = 0; e < c.num_edges(); ++e) out[e] = u[c.edge_head(e)] - u[c.edge_tail(e)];
  return out;
}

std::int64_t pairing(const std::vector<std::int64_t>& w, const std::vector<std::int64_t>& chain) {
  std::int64_t s = 0;
  for (size_t e = 0; e < w.size(); ++e) s += w[e] * chain[e];
  return s;
}

/// Everything proofs/doubling.md claims about the double of `input` (genus g, k loops).
DoubledSurface check_double(const Surface& input, int g, int k) {
  const Complex& c = input.complex;
  DoubledSurface d = double_surface(input);
  const Complex& dc = d.surface.complex;
  dc.check_invariants();
  CHECK(dc.orientable);
  const int V = c.num_vertices, E = c.num_edges(), F = c.num_faces();
  int Vb = 0, Eb = 0;
  std::vector<char> boundary_vertex(V, 0);
  for (int h = 0; h < c.num_halfedges(); ++h)
    if (c.he_twin[h] < 0) boundary_vertex[c.tail(h)] = 1, ++Eb;
  for (int v = 0; v < V; ++v) Vb += boundary_vertex[v];
  CHECK(dc.num_vertices == 2 * V - Vb);
  CHECK(dc.num_edges() == 2 * E - Eb);
  CHECK(dc.num_faces() == 2 * F);

  // Closed and oriented: every half-edge twinned with a reversed half-edge.
  for (int h = 0; h < dc.num_halfedges(); ++h) {
    REQUIRE(dc.he_twin[h] >= 0);
    CHECK(dc.tail(dc.he_twin[h]) == dc.head(h));
    CHECK(dc.head(dc.he_twin[h]) == dc.tail(h));
  }
  // Topology.
  CHECK(d.input_genus == g);
  CHECK(d.boundary_loops == k);
  CHECK((int)boundary_loops(c).size() == k);
  CHECK(d.double_genus == 2 * g + k - 1);
  CHECK(dc.euler_characteristic() == 2 * c.euler_characteristic());
  CHECK(dc.euler_characteristic() == 2 - 2 * (2 * g + k - 1));
  CHECK(connected_components(dc).size() == 1);

  // ι: involution on vertices, edges, faces, half-edges; fixes exactly the boundary.
  for (int v = 0; v < dc.num_vertices; ++v) {
    CHECK(d.vertex_involution[d.vertex_involution[v]] == v);
    CHECK(d.vertex_origin[d.vertex_involution[v]] == d.vertex_origin[v]);
    bool fixed = d.vertex_involution[v] == v;
    CHECK(fixed == bool(boundary_vertex[d.vertex_origin[v]]));
    if (!fixed) CHECK(d.vertex_sheet[v] != d.vertex_sheet[d.vertex_involution[v]]);
  }
  for (int e = 0; e < dc.num_edges(); ++e) {
    int m = d.edge_involution[e];
    CHECK(d.edge_involution[m] == e);
    CHECK(d.edge_involution_sign[m] * d.edge_involution_sign[e] == 1);
    CHECK(d.edge_origin[m] == d.edge_origin[e]);
    CHECK((m == e) == c.is_boundary_edge(d.edge_origin[e]));
    // ι maps the oriented edge e to sign·ι(e): endpoints map accordingly.
    int t = d.vertex_involution[dc.edge_tail(e)], hd = d.vertex_involution[dc.edge_head(e)];
    if (d.edge_involution_sign[e] > 0) {
      CHECK(dc.edge_tail(m) == t);
      CHECK(dc.edge_head(m) == hd);
    } else {
      CHECK(dc.edge_tail(m) == hd);
      CHECK(dc.edge_head(m) == t);
    }
    // Lengths: preserved by ι, equal to the origin edge's, and to a recomputation from positions.
    CHECK(d.surface.edge_sq_lengths[m] == d.surface.edge_sq_lengths[e]);
    CHECK(d.surface.edge_sq_lengths[e] == input.squared_lengths_double()[d.edge_origin[e]]);
    if (input.embedded()) {
      const auto& p = input.positions[d.vertex_origin[dc.edge_tail(e)]];
      const auto& q = input.positions[d.vertex_origin[dc.edge_head(e)]];
      double s = 0;
      for (int i = 0; i < 3; ++i) s += (p[i] - q[i]) * (p[i] - q[i]);
      CHECK(d.surface.edge_sq_lengths[e] == s);
    }
  }
  for (int f = 0; f < dc.num_faces(); ++f) {
    int m = d.face_involution[f];
    CHECK(d.face_involution[m] == f);
    CHECK(m != f);
    CHECK(d.face_sheet[m] != d.face_sheet[f]);
    CHECK(d.face_origin[m] == d.face_origin[f]);
    CHECK((d.face_sheet[f] == 0) == (f < F));
    // Orientation reversal: ι_*(∂f) = -∂(ι f).
    auto mirrored = mirror_chain(d, face_boundary_chain(dc, f));
    auto target = face_boundary_chain(dc, m);
    for (auto& x : target) x = -x;
    CHECK(mirrored == target);
  }
  for (int h = 0; h < dc.num_halfedges(); ++h) {
    int m = d.halfedge_involution[h];
    CHECK(d.halfedge_involution[m] == h);
    CHECK(dc.tail(m) == d.vertex_involution[dc.head(h)]);
    CHECK(dc.head(m) == d.vertex_involution[dc.tail(h)]);
    CHECK(dc.he_edge[m] == d.edge_involution[dc.he_edge[h]]);
    CHECK(dc.he_twin[m] == d.halfedge_involution[dc.he_twin[h]]);  // ι is a simplicial map
  }
  // Sheet 0 is the input, unchanged.
  for (int h = 0; h < c.num_halfedges(); ++h) {
    CHECK(dc.he_vertex[h] == c.he_vertex[h]);
    CHECK(dc.he_edge[h] == c.he_edge[h]);
    if (c.he_twin[h] >= 0) CHECK(dc.he_twin[h] == c.he_twin[h]);
  }
  for (int e = 0; e < E; ++e) CHECK(dc.edge_halfedge[e] == c.edge_halfedge[e]);

  // ι* on cochains: involution, adjoint of ι_*, commutes with δ0 and δ1.
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> value(-5, 5);
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<std::int64_t> w(dc.num_edges()), chain(dc.num_edges()), u(dc.num_vertices);
    for (auto& x : w) x = value(rng);
    for (auto& x : chain) x = value(rng);
    for (auto& x : u) x = value(rng);
    auto iw = pull_back_cochain(d, w);
    CHECK(pull_back_cochain(d, iw) == w);
    CHECK(pairing(iw, chain) == pairing(w, mirror_chain(d, chain)));
    CHECK(mirror_chain(d, mirror_chain(d, chain)) == chain);
    auto dw = coboundary1(dc, w), diw = coboundary1(dc, iw);
    for (int f = 0; f < dc.num_faces(); ++f) CHECK(diw[f] == -dw[d.face_involution[f]]);
    std::vector<std::int64_t> iu(dc.num_vertices);
    for (int v = 0; v < dc.num_vertices; ++v) iu[v] = u[d.vertex_involution[v]];
    CHECK(pull_back_cochain(d, coboundary0(dc, u)) == coboundary0(dc, iu));  // exact -> exact
    // Symmetric / antisymmetric parts (in double: exact halves of small integers).
    std::vector<double> wd(w.begin(), w.end());
    auto sym = symmetric_part(d, wd), anti = antisymmetric_part(d, wd);
    CHECK(pull_back_cochain(d, sym) == sym);
    auto ianti = pull_back_cochain(d, anti);
    for (size_t e = 0; e < wd.size(); ++e) {
      CHECK(ianti[e] == -anti[e]);
      CHECK(sym[e] + anti[e] == wd[e]);
    }
  }
  // Closed cochain -> closed cochain: ι* of a coboundary plus the symmetric parts of one face.
  // Mirror of a face walk is a closed walk with the mirrored vertices.
  for (int f = 0; f < dc.num_faces(); ++f) {
    Walk walk;
    for (int i = 0; i < 3; ++i) walk.push_back(WalkStep{dc.he_edge[3 * f + i], dc.sign(3 * f + i)});
    auto mw = mirror_walk(d, walk);
    CHECK(is_closed_walk(dc, mw));
    CHECK(walk_chain(dc, mw) == mirror_chain(d, walk_chain(dc, walk)));
    for (int i = 0; i < 3; ++i)
      CHECK(dc.tail(step_halfedge(dc, mw[i])) == d.vertex_involution[dc.tail(3 * f + i)]);
  }
  return d;
}

/// a_i·c by the left-push dual of the boundary loop L_i (proofs/doubling.md, "Adapted basis"):
/// η_i(e) = [tail ∈ L_i] − [head ∈ L_i] on interior edges of sheet 0, 0 elsewhere.
std::int64_t boundary_loop_intersection(const DoubledSurface& d, const std::vector<int>& loop,
                                        const std::vector<std::int64_t>& chain) {
  const Complex& dc = d.surface.complex;
  std::set<int> on_loop(loop.begin(), loop.end());
  std::int64_t s = 0;
  for (int e = 0; e < dc.num_edges(); ++e) {
    if (d.edge_sheet[e] != 0 || d.edge_involution[e] == e) continue;
    s += chain[e] * ((int)on_loop.count(dc.edge_tail(e)) - (int)on_loop.count(dc.edge_head(e)));
  }
  return s;
}

void check_adapted_basis(const Surface& input, const DoubledSurface& d) {
  const Complex& dc = d.surface.complex;
  const int k = d.boundary_loops, n = k - 1;
  auto walks = adapted_cycles_genus0(d);
  REQUIRE((int)walks.size() == 2 * n);
  auto loops = boundary_loops(input.complex);
  for (int i = 0; i < 2 * n; ++i) {
    REQUIRE(is_closed_walk(dc, walks[i]));
    auto chain = walk_chain(dc, walks[i]);
    auto mirrored = mirror_chain(d, chain);
    if (i < n) {
      CHECK(mirrored == chain);  // ι_* a = a
      CHECK((int)walks[i].size() == (int)loops[i].size());
      for (size_t j = 0; j < walks[i].size(); ++j)
        CHECK(dc.tail(step_halfedge(dc, walks[i][j])) == loops[i][j]);
    } else {
      for (auto& x : mirrored) x = -x;
      CHECK(mirrored == chain);  // ι_* b = -b
    }
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      std::int64_t x = boundary_loop_intersection(d, loops[i], walk_chain(dc, walks[j]));
      CHECK(x == (j == n + i ? 1 : 0));  // a_i·a_j = 0, a_i·b_j = δ_ij
    }
}

}  // namespace

TEST_CASE("double of a single triangle: a sphere made of two twin faces") {
  Surface s;
  s.complex = build_complex(3, {{0, 1, 2}});
  s.edge_sq_lengths = {1, 2, 3};
  s.edge_sq_length_text = {"1", "2", "3"};
  DoubledSurface d = check_double(s, 0, 1);
  const Complex& dc = d.surface.complex;
  CHECK(dc.num_vertices == 3);
  CHECK(dc.num_edges() == 3);
  CHECK(dc.num_faces() == 2);
  CHECK(d.double_genus == 0);
  std::multiset<int> f0{dc.he_vertex[0], dc.he_vertex[1], dc.he_vertex[2]};
  std::multiset<int> f1{dc.he_vertex[3], dc.he_vertex[4], dc.he_vertex[5]};
  CHECK(f0 == f1);  // the twin face on the same three vertices
  CHECK(d.surface.edge_sq_length_text == s.edge_sq_length_text);
  CHECK(adapted_cycles_genus0(d).empty());
}

TEST_CASE("double of a fan disk is a sphere") {
  Surface s = fan_disk(7);
  DoubledSurface d = check_double(s, 0, 1);
  CHECK(d.surface.complex.num_vertices == 9);
}

TEST_CASE("double of a strip of width one (multi-edges) is a sphere") {
  Surface s = grid_surface(4, 1, false, false);
  DoubledSurface d = check_double(s, 0, 1);
  // Every interior edge joins two boundary vertices: it and its mirror form a double edge.
  const Complex& dc = d.surface.complex;
  int doubled = 0;
  for (int e = 0; e < dc.num_edges(); ++e) {
    int m = d.edge_involution[e];
    if (m != e && dc.edge_tail(m) == dc.edge_tail(e) && dc.edge_head(m) == dc.edge_head(e)) ++doubled;
  }
  CHECK(doubled == 2 * (s.complex.num_edges() - 10));  // 10 boundary edges on a 4×1 strip
}

TEST_CASE("annuli: double is a torus, adapted basis") {
  SUBCASE("width one, all vertices on the boundary") {
    Surface s = grid_surface(5, 1, true, false);
    DoubledSurface d = check_double(s, 0, 2);
    check_adapted_basis(s, d);
  }
  SUBCASE("width three") {
    Surface s = grid_surface(6, 3, true, false);
    DoubledSurface d = check_double(s, 0, 2);
    check_adapted_basis(s, d);
  }
}

TEST_CASE("disks with 2 and 3 holes: double genus 2 and 3, adapted basis") {
  Surface two = grid_surface(6, 6, false, false, {{1, 1}, {4, 3}}, 100);
  DoubledSurface d2 = check_double(two, 0, 3);
  CHECK(d2.double_genus == 2);
  check_adapted_basis(two, d2);
  Surface three = grid_surface(6, 6, false, false, {{1, 1}, {1, 4}, {4, 2}});
  DoubledSurface d3 = check_double(three, 0, 4);
  CHECK(d3.double_genus == 3);
  check_adapted_basis(three, d3);
}

TEST_CASE("torus with one hole: double genus 2") {
  Surface s = grid_surface(4, 4, true, true, {{1, 2}});
  DoubledSurface d = check_double(s, 1, 1);
  CHECK(d.double_genus == 2);
  CHECK_THROWS_AS(adapted_cycles_genus0(d), Error);
}

TEST_CASE("torus with two holes: double genus 3") {
  Surface s = grid_surface(5, 5, true, true, {{0, 0}, {2, 3}});
  check_double(s, 1, 2);
}

TEST_CASE("boundary loops: orientation, start and order") {
  Surface s = grid_surface(6, 6, false, false, {{4, 3}, {1, 1}});
  const Complex& c = s.complex;
  auto loops = boundary_loops(c);
  REQUIRE(loops.size() == 3);
  for (size_t i = 0; i < loops.size(); ++i) {
    const auto& loop = loops[i];
    CHECK(*std::min_element(loop.begin(), loop.end()) == loop.front());
    if (i > 0) CHECK(loops[i - 1].front() < loop.front());
    for (size_t j = 0; j < loop.size(); ++j) {  // each step is a boundary half-edge (surface on the left)
      int u = loop[j], v = loop[(j + 1) % loop.size()];
      bool found = false;
      for (int h = 0; h < c.num_halfedges(); ++h)
        if (c.he_twin[h] < 0 && c.tail(h) == u && c.head(h) == v) found = true;
      CHECK(found);
    }
  }
  CHECK(loops[0].size() == 24);  // the outer square, counter-clockwise
  CHECK(loops[0][1] == 1);
  CHECK(loops[1].size() == 4);
  CHECK(boundary_loops(build_complex(4, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}})).empty());
}

TEST_CASE("pinched boundaries are rejected, naming the input vertex") {
  SUBCASE("two triangles sharing one vertex") {
    Surface s;
    s.complex = build_complex(5, {{0, 1, 2}, {0, 3, 4}});
    s.edge_sq_lengths.assign(s.complex.num_edges(), 1.0);
    s.input_vertex = {10, 11, 12, 13, 14};
    try {
      double_surface(s);
      FAIL("no error");
    } catch (const Error& e) {
      CHECK(e.code() == ErrorCode::boundary_not_simple);
      CHECK(e.element() == "vertex 10");
    }
  }
  SUBCASE("two holes touching at a corner (bow tie)") {
    Surface s = grid_surface(4, 4, false, false, {{1, 1}, {2, 2}}, 1000);
    try {
      double_surface(s);
      FAIL("no error");
    } catch (const Error& e) {
      CHECK(e.code() == ErrorCode::boundary_not_simple);
      CHECK(e.element() == "vertex " + std::to_string(1000 + 2 * 5 + 2));
    }
    CHECK_THROWS_AS(boundary_loops(s.complex), Error);
  }
}

TEST_CASE("closed input is a usage error") {
  Surface s = grid_surface(4, 4, true, true);
  try {
    double_surface(s);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::usage);
  }
}

TEST_CASE("pull_back_edge_values carries exact input data to the double") {
  Surface s = grid_surface(3, 2, false, false);
  DoubledSurface d = double_surface(s);
  std::vector<std::string> text;
  for (int e = 0; e < s.complex.num_edges(); ++e) text.push_back("e" + std::to_string(e));
  auto pulled = pull_back_edge_values(d, text);
  for (int e = 0; e < d.surface.complex.num_edges(); ++e) CHECK(pulled[e] == text[d.edge_origin[e]]);
}
