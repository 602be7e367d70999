// Tests for proofs/intersection.md: the left-push Poincaré dual, its sign convention, the exact
// wedge identity ∫ η_a ∧ η_b = a·b and the cohomological invariance of the wedge.
#include <doctest/doctest.h>

#include <numeric>

#include "test_surfaces.hpp"
#include "topology/generators.hpp"
#include "topology/walk.hpp"

using namespace pm;
using namespace pm::test;

namespace {

Walk torus_row(const Complex& c, int n, int j) {
  std::vector<int> v;
  for (int i = 0; i < n; ++i) v.push_back(i + n * j);
  return walk_through(c, v);
}
Walk torus_column(const Complex& c, int n, int m, int i) {
  std::vector<int> v;
  for (int j = 0; j < m; ++j) v.push_back(i + n * j);
  return walk_through(c, v);
}
Walk concat(Walk a, const Walk& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// Replaces step k (u -> v) of w by the other two sides of the face on its left: a homologous
/// walk (it differs by the boundary of that face).
Walk detour_left(const Complex& c, const Walk& w, size_t k) {
  int h = step_halfedge(c, w[k]);
  int p = Complex::prev(h), n = Complex::next(h);
  // ∂f = h + next + prev, so h ~ -(next + prev) + ... : h is homologous to reversed(prev), reversed(next).
  Walk out(w.begin(), w.begin() + k);
  out.push_back({c.he_edge[p], -c.sign(p)});
  out.push_back({c.he_edge[n], -c.sign(n)});
  out.insert(out.end(), w.begin() + k + 1, w.end());
  return out;
}

void check_wedge_equals_intersection(const Complex& c, const std::vector<Walk>& walks) {
  auto C = intersection_matrix(c, walks);
  std::vector<std::vector<std::int64_t>> eta;
  for (const Walk& w : walks) {
    eta.push_back(poincare_dual_cochain(c, w));
    CHECK(is_closed_cochain(c, eta.back()));
  }
  for (size_t i = 0; i < walks.size(); ++i)
    for (size_t j = 0; j < walks.size(); ++j) {
      CHECK(C(i, j) == -C(j, i));
      CHECK(wedge_integral(c, eta[i], eta[j]) == Rational(C(i, j)));
    }
}

}  // namespace

TEST_CASE("flat torus sign convention: horizontal · vertical = +1") {
  const int n = 5, m = 4;
  auto s = torus_grid(n, m);
  const Complex& c = s.complex;
  REQUIRE(c.euler_characteristic() == 0);
  Walk a = torus_row(c, n, 0), b = torus_column(c, n, m, 0);
  REQUIRE(is_closed_walk(c, a));
  REQUIRE(is_closed_walk(c, b));
  CHECK(intersection_number(c, a, b) == 1);
  CHECK(intersection_number(c, b, a) == -1);
  CHECK(intersection_number(c, a, a) == 0);
  CHECK(intersection_number(c, b, b) == 0);
  // Parallel copies, multiple visits of a vertex and shared edges.
  Walk a2 = torus_row(c, n, 2), b3 = torus_column(c, n, m, 3);
  CHECK(intersection_number(c, a2, b3) == 1);
  CHECK(intersection_number(c, a, a2) == 0);
  Walk aa = concat(a, a);  // visits every vertex twice, shares all its edges with a
  CHECK(intersection_number(c, aa, b) == 2);
  CHECK(intersection_number(c, b, aa) == -2);
  CHECK(intersection_number(c, aa, a) == 0);
  Walk ab = concat(a, b);  // a then b, both start at vertex 0: class a + b
  CHECK(intersection_number(c, ab, b) == 1);
  CHECK(intersection_number(c, ab, a) == -1);
  CHECK(intersection_number(c, ab, ab) == 0);
  check_wedge_equals_intersection(c, {a, b, a2, b3, aa, ab, reversed_walk(b)});
}

TEST_CASE("flat torus with τ = 1 + i: the diagonal cycle b' = a + b has a·b' = +1") {
  const int n = 5;
  auto s = torus_grid(n, n);
  const Complex& c = s.complex;
  std::vector<int> row, diagonal;
  for (int k = 0; k < n; ++k) {
    row.push_back(k);
    diagonal.push_back(k + n * k);  // along the triangulation's diagonals, direction 1 + i
  }
  Walk a = walk_through(c, row), d = walk_through(c, diagonal);
  CHECK(intersection_number(c, a, d) == 1);
  CHECK(intersection_number(c, d, a) == -1);
  auto C = intersection_matrix(c, {a, d});
  CHECK(same_matrix(C, IntMatrix{{0, 1}, {-1, 0}}));
  check_wedge_equals_intersection(c, {a, d});
}

TEST_CASE("intersection numbers are invariant under homologous deformation (face detours)") {
  const int n = 6, m = 5;
  auto s = torus_grid(n, m);
  const Complex& c = s.complex;
  Walk a = torus_row(c, n, 0), b = torus_column(c, n, m, 0);
  std::vector<Walk> probes{a, b, torus_row(c, n, 1), torus_column(c, n, m, 2), concat(a, b)};
  Walk w = concat(a, concat(b, b));
  for (int round = 0; round < 12; ++round) {
    Walk d = detour_left(c, w, (round * 5) % w.size());
    REQUIRE(is_closed_walk(c, d));
    for (const Walk& p : probes) {
      CHECK(intersection_number(c, d, p) == intersection_number(c, w, p));
      CHECK(intersection_number(c, p, d) == intersection_number(c, p, w));
    }
    w = d;
  }
  // Spurs (out along an edge and straight back: a full-turn sector at the tip and at the base).
  for (int round = 0; round < 6; ++round) {
    size_t k = (round * 7) % w.size();
    int v = c.tail(step_halfedge(c, w[k]));
    int h = c.he_twin[Complex::prev(step_halfedge(c, w[k]))];  // some other edge-end at v
    for (int t = 0; t < round; ++t) h = c.he_twin[Complex::prev(h)];
    REQUIRE(c.tail(h) == v);
    Walk spur(w.begin(), w.begin() + k);
    spur.push_back({c.he_edge[h], c.sign(h)});
    spur.push_back({c.he_edge[h], -c.sign(h)});
    spur.insert(spur.end(), w.begin() + k, w.end());
    REQUIRE(is_closed_walk(c, spur));
    for (const Walk& p : probes) {
      CHECK(intersection_number(c, spur, p) == intersection_number(c, w, p));
      CHECK(intersection_number(c, p, spur) == intersection_number(c, p, w));
    }
    CHECK(intersection_number(c, spur, spur) == 0);
    CHECK(intersection_number(c, spur, w) == 0);
    w = spur;
  }
  // The deformed walk crosses the probes' edges and shares vertices with them many times.
  check_wedge_equals_intersection(c, {w, a, b, torus_row(c, n, 3)});
}

TEST_CASE("one-vertex Δ-complex torus: loops, self-intersection, diagonal") {
  auto s = one_vertex_torus();
  const Complex& c = s.complex;
  REQUIRE(c.euler_characteristic() == 0);
  Walk a{{0, 1}}, b{{1, 1}}, d{{2, 1}};  // d = diagonal (0,0)->(1,1), homologous to a + b
  CHECK(intersection_number(c, a, b) == 1);
  CHECK(intersection_number(c, a, a) == 0);
  CHECK(intersection_number(c, d, a) == -1);
  CHECK(intersection_number(c, d, b) == 1);
  CHECK(intersection_number(c, d, d) == 0);
  Walk aab{{0, 1}, {0, 1}, {1, 1}};
  CHECK(intersection_number(c, aab, b) == 2);
  CHECK(intersection_number(c, aab, a) == -1);
  check_wedge_equals_intersection(c, {a, b, d, aab, reversed_walk(aab)});
}

TEST_CASE("genus-2 octagon Δ-complex: the side loops are a basis with unimodular intersection") {
  auto s = octagon_genus2();
  const Complex& c = s.complex;
  REQUIRE(c.euler_characteristic() == -2);
  std::vector<Walk> sides{{{8, 1}}, {{10, 1}}, {{9, 1}}, {{11, 1}}};  // a1, a2, b1, b2
  auto C = intersection_matrix(c, sides);
  // Each handle reads like the square torus (a east along the bottom side, b north along the next
  // side, then a⁻¹, b⁻¹), so a_i·b_i = +1 as on the flat torus; the two handles are orthogonal.
  CHECK(C(0, 2) == 1);
  CHECK(C(1, 3) == 1);
  CHECK(C(0, 1) == 0);
  CHECK(C(0, 3) == 0);
  CHECK(C(1, 2) == 0);
  CHECK(C(2, 3) == 0);
  check_wedge_equals_intersection(c, sides);
  // ∂(face 0) = spoke0 + a1 - spoke1 is null-homologous; spoke0 - spoke1 is homologous to -a1.
  Walk face_boundary{{0, 1}, {8, 1}, {1, -1}};
  Walk through_center{{0, 1}, {1, -1}};
  REQUIRE(is_closed_walk(c, face_boundary));
  REQUIRE(is_closed_walk(c, through_center));
  for (const Walk& w : sides) {
    CHECK(intersection_number(c, face_boundary, w) == 0);
    CHECK(intersection_number(c, through_center, w) == -intersection_number(c, sides[0], w));
    CHECK(intersection_number(c, w, through_center) == -intersection_number(c, w, sides[0]));
  }
}

TEST_CASE("wedge integral is a cohomology invariant: ∫ δφ ∧ y = 0 for closed y") {
  auto s = polycube_genus(2);
  const Complex& c = s.complex;
  REQUIRE(c.euler_characteristic() == -2);
  auto sys = greedy_generators(c, s.lengths, 0);
  std::uint64_t state = 12345;
  auto next = [&]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<std::int64_t>((state >> 33) % 21) - 10;
  };
  std::vector<std::int64_t> phi(c.num_vertices);
  for (auto& v : phi) v = next();
  std::vector<std::int64_t> dphi(c.num_edges());
  for (int e = 0; e < c.num_edges(); ++e) dphi[e] = phi[c.edge_head(e)] - phi[c.edge_tail(e)];
  REQUIRE(is_closed_cochain(c, dphi));
  for (const auto& y : sys.duals) {
    CHECK(wedge_integral(c, dphi, y) == 0);
    std::vector<std::int64_t> x = sys.duals[0];
    for (int e = 0; e < c.num_edges(); ++e) x[e] += dphi[e];
    CHECK(wedge_integral(c, x, y) == wedge_integral(c, sys.duals[0], y));
    CHECK(wedge_integral(c, y, y) == 0);
  }
}

TEST_CASE("Poincaré dual: <η_a, c> = a·c and η_a closed on polycube surfaces of genus 2 and 3") {
  for (int g : {2, 3}) {
    auto s = polycube_genus(g);
    const Complex& c = s.complex;
    REQUIRE(c.euler_characteristic() == 2 - 2 * g);
    auto sys = greedy_generators(c, perturbed(s.lengths), 0);
    REQUIRE((int)sys.loops.size() == 2 * g);
    check_wedge_equals_intersection(c, sys.loops);
    // The greedy loops share the root and tree paths (many common edges and vertices).
    auto C = intersection_matrix(c, sys.loops);
    for (size_t i = 0; i < sys.loops.size(); ++i) {
      auto eta = poincare_dual_cochain(c, sys.loops[i]);
      for (size_t j = 0; j < sys.loops.size(); ++j) CHECK(evaluate_cochain(c, eta, sys.loops[j]) == C(i, j));
    }
  }
}

TEST_CASE("intersection numbers are invariant under relabelling vertices and faces") {
  for (int g : {1, 2}) {
    TestSurface s = g == 1 ? torus_grid(5, 4) : polycube_genus(2);
    const Complex& c = s.complex;
    auto sys = greedy_generators(c, perturbed(s.lengths), 0, false);
    auto C = intersection_matrix(c, sys.loops);
    // Fixed permutations: vertices v -> (7 v + 3) mod V (7 coprime to V is checked), faces
    // reversed and corners rotated by f mod 3.
    const int V = c.num_vertices, F = c.num_faces();
    int mult = 7;
    while (std::gcd(mult, V) != 1) mult += 2;
    auto vmap = [&](int v) { return (mult * v + 3) % V; };
    std::vector<std::array<int, 3>> faces(F);
    for (int f = 0; f < F; ++f) {
      int r = f % 3;
      for (int i = 0; i < 3; ++i) faces[F - 1 - f][i] = vmap(c.he_vertex[3 * f + (i + r) % 3]);
    }
    Complex d = build_complex(V, faces);
    std::vector<Walk> mapped;
    for (const Walk& w : sys.loops) {
      auto vs = walk_vertices(c, w);
      vs.pop_back();
      for (int& v : vs) v = vmap(v);
      mapped.push_back(walk_through(d, vs));
    }
    CHECK(same_matrix(intersection_matrix(d, mapped), C));
  }
}

TEST_CASE("cancel_backtracks keeps the chain and closedness") {
  auto s = torus_grid(4, 4);
  const Complex& c = s.complex;
  Walk a = torus_row(c, 4, 0), b = torus_column(c, 4, 4, 0);
  Walk w = concat(concat(a, b), concat(reversed_walk(b), concat(reversed_walk(a), concat(a, b))));
  Walk r = cancel_backtracks(w);
  CHECK(is_closed_walk(c, r));
  CHECK(walk_chain(c, r) == walk_chain(c, w));
  CHECK(r.size() == a.size() + b.size());
  CHECK(cancel_backtracks(concat(a, reversed_walk(a))).empty());
}

TEST_CASE("walk helpers reject bad input") {
  auto s = torus_grid(4, 4);
  const Complex& c = s.complex;
  CHECK_FALSE(is_closed_walk(c, {}));
  CHECK_FALSE(is_closed_walk(c, {{0, 1}}));
  CHECK_FALSE(is_closed_walk(c, {{0, 2}}));
  CHECK_FALSE(is_closed_walk(c, {{c.num_edges(), 1}}));
  CHECK_THROWS_AS(poincare_dual_cochain(c, {{0, 1}}), Error);
  auto vs = walk_vertices(c, torus_row(c, 4, 1));
  CHECK(vs.front() == vs.back());
  CHECK(vs.size() == 5);
}

TEST_CASE("surfaces that are not closed, orientable and connected are rejected with their code") {
  auto s = torus_grid(4, 4);
  std::vector<std::array<int, 3>> faces;
  for (int f = 1; f < s.complex.num_faces(); ++f)
    faces.push_back({s.complex.he_vertex[3 * f], s.complex.he_vertex[3 * f + 1], s.complex.he_vertex[3 * f + 2]});
  Complex open = build_complex(s.complex.num_vertices, faces);
  auto code = [](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::internal;
  };
  CHECK(code([&] { greedy_generators(open, std::vector<double>(open.num_edges(), 1.0)); }) == ErrorCode::open_surface);
  Complex flipped = s.complex;
  flipped.orientable = false;
  CHECK(code([&] { intersection_matrix(flipped, {}); }) == ErrorCode::non_orientable);
  // Two disjoint tori.
  auto t = torus_grid(3, 3);
  std::vector<std::array<int, 3>> two;
  for (int f = 0; f < t.complex.num_faces(); ++f) {
    std::array<int, 3> a{t.complex.he_vertex[3 * f], t.complex.he_vertex[3 * f + 1], t.complex.he_vertex[3 * f + 2]};
    two.push_back(a);
    two.push_back({a[0] + 9, a[1] + 9, a[2] + 9});
  }
  Complex disjoint = build_complex(18, two);
  CHECK(code([&] { seed_generators(disjoint); }) == ErrorCode::usage);
  CHECK(code([&] { greedy_generators(s.complex, s.lengths, 99); }) == ErrorCode::usage);
  std::vector<double> bad = s.lengths;
  bad[3] = 0;
  CHECK(code([&] { greedy_generators(s.complex, bad); }) == ErrorCode::invalid_length);
}
