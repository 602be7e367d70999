// Tests for proofs/symplectic.md (and the Kronecker/wedge facts of proofs/intersection.md):
// greedy and seed generator systems, the integer symplectic reduction, the canonical basis.
#include <doctest/doctest.h>

#include <chrono>
#include <ctime>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <queue>

#include "test_surfaces.hpp"
#include "topology/generators.hpp"
#include "topology/symplectic.hpp"
#include "topology/walk.hpp"
#include "../test_support.hpp"

using namespace pm;
using namespace pm::test;

namespace {

/// Kronecker-dual closed cochains ζ of loops γ: closed, <ζ_k, γ_j> = δ_jk, and the wedge matrix
/// W_kl = ∫ ζ_k ∧ ζ_l equals C^{-T}, i.e. W Cᵀ = I (proofs/intersection.md, Corollary 5).
void check_kronecker_system(const Complex& c, const std::vector<Walk>& loops,
                            const std::vector<std::vector<std::int64_t>>& duals) {
  const size_t n = loops.size();
  REQUIRE(duals.size() == n);
  auto C = intersection_matrix(c, loops);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) CHECK(C(i, j) == -C(j, i));
  CHECK(abs(exact_determinant(C)) == 1);
  std::vector<std::vector<Rational>> W(n, std::vector<Rational>(n));
  for (size_t k = 0; k < n; ++k) {
    CHECK(is_closed_cochain(c, duals[k]));
    for (size_t j = 0; j < n; ++j) CHECK(evaluate_cochain(c, duals[k], loops[j]) == (j == k ? 1 : 0));
    for (size_t l = 0; l < n; ++l) W[k][l] = wedge_integral(c, duals[k], duals[l]);
  }
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      Rational s = 0;
      for (size_t k = 0; k < n; ++k) s += W[i][k] * Rational(C(j, k));  // (W Cᵀ)_ij
      CHECK(s == Rational(i == j ? 1 : 0));
    }
}

/// Everything promised about a canonical basis, each fact computed independently.
void check_canonical_basis(const Complex& c, const SymplecticBasis& B, int genus) {
  CHECK(B.genus == genus);
  REQUIRE((int)B.cycles.size() == 2 * genus);
  REQUIRE((int)B.dual_cochains.size() == 2 * genus);
  const IntMatrix J = symplectic_j(genus);
  CHECK(B.canonical);
  CHECK(same_matrix(B.intersection, J));
  for (const Walk& w : B.cycles) CHECK(is_closed_walk(c, w));
  CHECK(same_matrix(intersection_matrix(c, B.cycles), J));
  // Independent: wedge of the Poincaré duals, exact rationals.
  std::vector<std::vector<std::int64_t>> eta;
  for (const Walk& w : B.cycles) eta.push_back(poincare_dual_cochain(c, w));
  for (int i = 0; i < 2 * genus; ++i)
    for (int j = 0; j < 2 * genus; ++j) CHECK(wedge_integral(c, eta[i], eta[j]) == Rational(J(i, j)));
  check_kronecker_system(c, B.cycles, B.dual_cochains);
}

/// The greedy loops by the textbook route, written independently of generators.cpp: Dijkstra with
/// a lazy priority queue of (distance, vertex) pairs over the half-edges in index order (parent
/// replaced only on a strictly shorter distance), Kruskal on the dual graph by decreasing loop
/// length (ties by edge index), loops = path(root, tail e) + e + path(head e, root).
std::vector<Walk> reference_greedy_loops(const Complex& c, const std::vector<double>& len, int root) {
  const int V = c.num_vertices, E = c.num_edges();
  std::vector<std::vector<int>> out(V);  // outgoing half-edges, increasing
  for (int h = 0; h < c.num_halfedges(); ++h) out[c.tail(h)].push_back(h);
  std::vector<double> dist(V, INFINITY);
  std::vector<int> parent(V, -1);
  std::vector<char> done(V, 0);
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> queue;
  dist[root] = 0;
  queue.emplace(0.0, root);
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (done[u]) continue;
    done[u] = 1;
    for (int h : out[u]) {
      if (done[c.head(h)]) continue;
      const double nd = d + len[c.he_edge[h]];
      if (nd < dist[c.head(h)]) {
        dist[c.head(h)] = nd;
        parent[c.head(h)] = h;
        queue.emplace(nd, c.head(h));
      }
    }
  }
  std::vector<char> in_tree(E, 0);
  for (int v = 0; v < V; ++v)
    if (parent[v] >= 0) in_tree[c.he_edge[parent[v]]] = 1;
  std::vector<std::pair<double, int>> order;
  for (int e = 0; e < E; ++e)
    if (!in_tree[e]) order.emplace_back(-(dist[c.edge_tail(e)] + len[e] + dist[c.edge_head(e)]), e);
  std::sort(order.begin(), order.end());
  std::vector<int> face_set(c.num_faces());
  std::iota(face_set.begin(), face_set.end(), 0);
  auto find = [&](int f) {
    while (face_set[f] != f) f = face_set[f];
    return f;
  };
  std::vector<char> generator(E, 0);
  for (auto [w, e] : order) {
    const int a = find(Complex::face(c.edge_halfedge[e])), b = find(Complex::face(c.he_twin[c.edge_halfedge[e]]));
    if (a == b) generator[e] = 1;
    else face_set[std::max(a, b)] = std::min(a, b);
  }
  auto path_from_root = [&](int v) {
    Walk p;
    for (; v != root; v = c.tail(parent[v])) p.push_back({c.he_edge[parent[v]], c.sign(parent[v])});
    std::reverse(p.begin(), p.end());
    return p;
  };
  std::vector<Walk> loops;
  for (int e = 0; e < E; ++e) {
    if (!generator[e]) continue;
    Walk loop = path_from_root(c.edge_tail(e));
    loop.push_back({e, 1});
    const Walk back = reversed_walk(path_from_root(c.edge_head(e)));
    loop.insert(loop.end(), back.begin(), back.end());
    loops.push_back(loop);
  }
  return loops;
}

}  // namespace

TEST_CASE("symplectic reduction over Z: Pᵀ C P = J for C = Qᵀ J Q, Q unimodular") {
  for (int g : {1, 2, 3}) {
    const int n = 2 * g;
    // Q = product of elementary unimodular matrices (fixed, deterministic).
    IntMatrix Q = IntMatrix::Identity(n, n);
    for (int t = 0; t < 3 * n; ++t) {
      int a = (5 * t + 1) % n, b = (3 * t + 2) % n;
      if (a == b) continue;
      std::int64_t q = (t % 5) - 2;
      for (int k = 0; k < n; ++k) Q(k, a) += q * Q(k, b);
    }
    REQUIRE(abs(exact_determinant(Q)) == 1);
    IntMatrix C = Q.transpose() * symplectic_j(g) * Q;
    IntMatrix P = symplectic_change_of_basis(C);
    CHECK(same_matrix(P.transpose() * C * P, symplectic_j(g)));
    CHECK(abs(exact_determinant(P)) == 1);
  }
  // Not unimodular (det 4) or singular: rejected.
  IntMatrix C2{{0, 2}, {-2, 0}};
  CHECK_THROWS_AS(symplectic_change_of_basis(C2), Error);
  IntMatrix C0{{0, 0}, {0, 0}};
  CHECK_THROWS_AS(symplectic_change_of_basis(C0), Error);
  IntMatrix notalt{{0, 1}, {1, 0}};
  CHECK_THROWS_AS(symplectic_change_of_basis(notalt), Error);
  // A pairing that needs Euclid (no partner with ±1 initially): <x, w1> = 2, <x, w2> = 3.
  IntMatrix C3{{0, 2, 3, 0}, {-2, 0, 0, 1}, {-3, 0, 0, 1}, {0, -1, -1, 0}};
  REQUIRE(abs(exact_determinant(C3)) == 1);
  IntMatrix P3 = symplectic_change_of_basis(C3);
  CHECK(same_matrix(P3.transpose() * C3 * P3, symplectic_j(2)));
}

TEST_CASE("greedy and seed systems: Kronecker duals, unimodular C, wedge matrix C^{-T}") {
  std::vector<std::pair<const char*, TestSurface>> cases;
  cases.emplace_back("torus 5x4", torus_grid(5, 4));
  cases.emplace_back("one-vertex torus", one_vertex_torus());
  cases.emplace_back("octagon genus 2", octagon_genus2());
  cases.emplace_back("polycube genus 2", polycube_genus(2));
  cases.emplace_back("polycube genus 3", polycube_genus(3));
  for (auto& [name, s] : cases) {
    CAPTURE(name);
    const Complex& c = s.complex;
    int g = (2 - c.euler_characteristic()) / 2;
    auto greedy = greedy_generators(c, perturbed(s.lengths), 0);
    auto seed = seed_generators(c, 0, 0);
    CHECK(greedy.genus == g);
    CHECK(seed.genus == g);
    for (const Walk& w : greedy.loops) CHECK(is_closed_walk(c, w));
    for (const Walk& w : seed.loops) CHECK(is_closed_walk(c, w));
    check_kronecker_system(c, greedy.loops, greedy.duals);
    check_kronecker_system(c, seed.loops, seed.duals);
    // Same lattice: M_ij = <ζ_i, γ'_j> is the change of basis, integer unimodular, and the
    // intersection matrices are congruent: C' = Mᵀ C M.
    const int n = 2 * g;
    IntMatrix M(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) M(i, j) = evaluate_cochain(c, greedy.duals[i], seed.loops[j]);
    CHECK(abs(exact_determinant(M)) == 1);
    CHECK(same_matrix(M.transpose() * intersection_matrix(c, greedy.loops) * M, intersection_matrix(c, seed.loops)));
    CHECK(seed_homology_basis(c) == seed.loops);
    CHECK(seed_cohomology_basis(c) == seed.duals);
  }
}

TEST_CASE("canonical basis on torus, Δ-complexes and polycube surfaces of genus 2 and 3") {
  {
    auto s = torus_grid(6, 5);
    check_canonical_basis(s.complex, compute_symplectic_basis(s.complex, s.lengths), 1);
    check_canonical_basis(s.complex, compute_symplectic_basis(s.complex, perturbed(s.lengths), {7}), 1);
  }
  {
    auto s = one_vertex_torus();
    check_canonical_basis(s.complex, compute_symplectic_basis(s.complex, s.lengths), 1);
  }
  {
    auto s = octagon_genus2();
    check_canonical_basis(s.complex, compute_symplectic_basis(s.complex, s.lengths), 2);
    check_canonical_basis(s.complex, compute_symplectic_basis(s.complex, s.lengths, {1}), 2);
  }
  for (int g : {2, 3}) {
    auto s = polycube_genus(g, 2);
    REQUIRE(s.complex.euler_characteristic() == 2 - 2 * g);
    check_canonical_basis(s.complex, compute_symplectic_basis(s.complex, s.lengths), g);
    check_canonical_basis(s.complex, compute_symplectic_basis(s.complex, perturbed(s.lengths), {5}), g);
  }
}

TEST_CASE("canonical basis is deterministic and a sphere has none") {
  auto s = polycube_genus(2);
  auto A = compute_symplectic_basis(s.complex, s.lengths);
  auto B = compute_symplectic_basis(s.complex, s.lengths);
  CHECK(A.cycles == B.cycles);
  CHECK(A.dual_cochains == B.dual_cochains);
  auto sphere = polycube_genus(0, 2);
  REQUIRE(sphere.complex.euler_characteristic() == 2);
  auto S = compute_symplectic_basis(sphere.complex, sphere.lengths);
  CHECK(S.genus == 0);
  CHECK(S.cycles.empty());
}

TEST_CASE("user cycles: basis check, non-canonical C reported, duals Kronecker") {
  const int n = 5, m = 4;
  auto s = torus_grid(n, m);
  const Complex& c = s.complex;
  std::vector<int> row, col;
  for (int i = 0; i < n; ++i) row.push_back(i);
  for (int j = 0; j < m; ++j) col.push_back(n * j);
  Walk a = walk_through(c, row), b = walk_through(c, col);
  auto B = symplectic_basis_from_walks(c, {a, b});
  CHECK(B.canonical);
  check_canonical_basis(c, B, 1);
  auto R = symplectic_basis_from_walks(c, {b, a});
  CHECK_FALSE(R.canonical);
  CHECK(same_matrix(R.intersection, IntMatrix{{0, -1}, {1, 0}}));
  check_kronecker_system(c, R.cycles, R.dual_cochains);
  Walk ab = a;
  ab.insert(ab.end(), b.begin(), b.end());
  auto S = symplectic_basis_from_walks(c, {ab, b});  // (a + b, b): still a basis, C = J
  CHECK(S.canonical);
  check_kronecker_system(c, S.cycles, S.dual_cochains);
  Walk bb = b;
  bb.insert(bb.end(), b.begin(), b.end());
  auto code = [&](const std::vector<Walk>& ws) {
    try {
      symplectic_basis_from_walks(c, ws);
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::internal;
  };
  CHECK(code({a, bb}) == ErrorCode::bad_cycles);   // index 2 sublattice: det C = 4
  CHECK(code({a, a}) == ErrorCode::bad_cycles);    // det C = 0
  CHECK(code({a}) == ErrorCode::bad_cycles);       // wrong count
  CHECK(code({a, {{0, 1}}}) == ErrorCode::bad_cycles);  // not closed
  // Genus 2: the octagon side loops in the order a1, b1, a2, b2 (C not J, but a basis).
  auto o = octagon_genus2();
  auto Ob = symplectic_basis_from_walks(o.complex, {{{8, 1}}, {{9, 1}}, {{10, 1}}, {{11, 1}}});
  CHECK(abs(exact_determinant(Ob.intersection)) == 1);
  check_kronecker_system(o.complex, Ob.cycles, Ob.dual_cochains);
}

TEST_CASE("reference meshes: eight, elephant, kitten, fertility, botijo, seahorse, cheese" * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes"))) {
  const std::string dir = std::string(PM_SHARED_DIR) + "/meshes";
  for (auto [file, genus] : {std::pair<const char*, int>{"eight.off", 2}, {"elephant.off", 3}, {"kitten.nv40k.off", 1},
                             {"fertility.off", 4}, {"botijo.off", 5}, {"seahorse2_100K.off", 8}, {"cheese.off", 133}}) {
    TestSurface s;
    if (!read_off(dir + "/" + file, s)) {
      MESSAGE("skipping " << file << ": not readable by the local OFF reader");
      continue;
    }
    if ((2 - s.complex.euler_characteristic()) / 2 != genus) {
      MESSAGE("skipping " << file << ": unexpected Euler characteristic");
      continue;
    }
    auto t0 = std::chrono::steady_clock::now();
    SymplecticBasis B = compute_symplectic_basis(s.complex, s.lengths);
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    MESSAGE(std::string(file) << ": F = " << s.complex.num_faces() << ", genus " << B.genus << ", basis in " << ms << " ms");
    CHECK(B.genus == genus);
    if (genus <= 8) {
      check_canonical_basis(s.complex, B, genus);  // including the exact wedge checks
      auto seed = seed_generators(s.complex);
      check_kronecker_system(s.complex, seed.loops, seed.duals);
      continue;
    }
    CHECK(same_matrix(intersection_matrix(s.complex, B.cycles), symplectic_j(genus)));
    for (int k = 0; k < 2 * genus; ++k) {
      CHECK(is_closed_cochain(s.complex, B.dual_cochains[k]));
      for (int j = 0; j < 2 * genus; ++j) CHECK(evaluate_cochain(s.complex, B.dual_cochains[k], B.cycles[j]) == (j == k));
    }
  }
}

TEST_CASE("timing: ~1M-face genus-2 polycube surface") {
  auto s = polycube_genus(2, 100);  // unit faces split 100 x 100: 1,000,000 faces
  auto t0 = std::chrono::steady_clock::now();
  std::clock_t c0 = std::clock();
  SymplecticBasis B = compute_symplectic_basis(s.complex, s.lengths);
  double cpu_ms = 1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC;
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  size_t length = 0;
  for (const Walk& w : B.cycles) length += w.size();
  MESSAGE("polycube genus 2: F = " << s.complex.num_faces() << ", basis in " << ms << " ms wall, " << cpu_ms
                                   << " ms cpu, total cycle length " << length);
  CHECK(same_matrix(B.intersection, symplectic_j(2)));
}

TEST_CASE("greedy loops: the indexed-heap Dijkstra and Kruskal give the textbook lazy-queue loops, ties included") {
  std::vector<TestSurface> surfaces;
  surfaces.push_back(torus_grid(7, 6));
  surfaces.push_back(polycube_genus(2, 2));
  surfaces.push_back(polycube_genus(3, 1));
  for (const TestSurface& s : surfaces) {
    const std::vector<double> unit(s.complex.num_edges(), 1.0);  // many tied distances
    for (const auto* len : {&s.lengths, &unit})
      for (int root : {0, s.complex.num_vertices / 2}) {
        const GeneratorSystem sys = greedy_generators(s.complex, *len, root, false);
        CHECK(sys.loops == reference_greedy_loops(s.complex, *len, root));
      }
    // the topology route skips the dual cochains and nothing else
    const SymplecticBasis with = compute_symplectic_basis(s.complex, s.lengths);
    BasisOptions no_duals;
    no_duals.dual_cochains = false;
    const SymplecticBasis without = compute_symplectic_basis(s.complex, s.lengths, no_duals);
    CHECK(without.cycles == with.cycles);
    CHECK(same_matrix(without.intersection, with.intersection));
    CHECK(without.dual_cochains.empty());
    CHECK(with.dual_cochains.size() == with.cycles.size());
  }
}
