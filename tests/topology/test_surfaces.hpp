// Test complexes for lib/topology, built here so the tests need only pm_core: flat torus grids,
// voxel ("polycube") surfaces of genus g, the 1-vertex Δ-complex torus and the genus-2 octagon.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/complex.hpp"
#include "core/error.hpp"
#include "topology/walk.hpp"

namespace pm::test {

struct TestSurface {
  Complex complex;
  std::vector<std::array<double, 3>> positions;  // may be empty for abstract complexes
  std::vector<double> lengths;                   // [E]
};

inline std::vector<double> euclidean_lengths(const Complex& c, const std::vector<std::array<double, 3>>& p) {
  std::vector<double> len(c.num_edges());
  for (int e = 0; e < c.num_edges(); ++e) {
    auto a = p[c.edge_tail(e)], b = p[c.edge_head(e)];
    len[e] = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  }
  return len;
}

/// Deterministic length perturbation (breaks the ties of lattice lengths).
inline std::vector<double> perturbed(std::vector<double> len) {
  for (size_t e = 0; e < len.size(); ++e) len[e] *= 1.0 + 0.05 * double((e * 7919) % 13) / 13.0;
  return len;
}

/// Flat torus n×m: vertex (i, j) = i + n j at (i, j, 0), squares split along (i,j)-(i+1,j+1),
/// counter-clockwise in the (x, y) plane. Lengths: the flat metric of the universal cover.
inline TestSurface torus_grid(int n, int m) {
  std::vector<std::array<int, 3>> faces;
  auto id = [&](int i, int j) { return ((i % n + n) % n) + n * ((j % m + m) % m); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  TestSurface s;
  s.complex = build_complex(n * m, faces);
  s.lengths.resize(s.complex.num_edges());
  for (int e = 0; e < s.complex.num_edges(); ++e) {
    int a = s.complex.edge_tail(e), b = s.complex.edge_head(e);
    int di = std::abs(a % n - b % n), dj = std::abs(a / n - b / n);
    di = std::min(di, n - di);
    dj = std::min(dj, m - dj);
    s.lengths[e] = std::sqrt(double(di * di + dj * dj));
  }
  return s;
}

/// Boundary of the voxel slab [0, 2g+1] × [0, 3] × [0, 1] minus the g unit columns at
/// (2k+1, 1): a closed orientable surface of genus g, outward oriented. Each unit square face is
/// split into scale × scale squares, each square into two triangles.
inline TestSurface polycube_genus(int g, int scale = 1) {
  const int X = 2 * g + 1, Y = 3, Z = 1;
  auto filled = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= X || y >= Y || z >= Z) return false;
    return !(y == 1 && x % 2 == 1);
  };
  struct KeyHash {
    size_t operator()(const std::array<int, 3>& p) const {
      return (size_t(p[0]) * 73856093u) ^ (size_t(p[1]) * 19349663u) ^ (size_t(p[2]) * 83492791u);
    }
  };
  std::unordered_map<std::array<int, 3>, int, KeyHash> index;
  std::vector<std::array<double, 3>> pos;
  auto vid = [&](std::array<int, 3> p) {  // p in units of 1/scale; index by first occurrence
    auto [it, inserted] = index.emplace(p, static_cast<int>(pos.size()));
    if (inserted) pos.push_back({double(p[0]) / scale, double(p[1]) / scale, double(p[2]) / scale});
    return it->second;
  };
  std::vector<std::array<int, 3>> faces;
  for (int x = 0; x < X; ++x)
    for (int y = 0; y < Y; ++y)
      for (int z = 0; z < Z; ++z) {
        if (!filled(x, y, z)) continue;
        for (int d = 0; d < 3; ++d)
          for (int s = -1; s <= 1; s += 2) {
            std::array<int, 3> nb{x, y, z};
            nb[d] += s;
            if (filled(nb[0], nb[1], nb[2])) continue;
            int u = (d + 1) % 3, v = (d + 2) % 3;  // (u, v, d) right-handed
            std::array<int, 3> base{x * scale, y * scale, z * scale};
            if (s > 0) base[d] += scale;
            for (int i = 0; i < scale; ++i)
              for (int j = 0; j < scale; ++j) {
                std::array<int, 3> p0 = base;
                p0[u] += i;
                p0[v] += j;
                std::array<int, 3> p1 = p0, p2 = p0, p3 = p0;
                p1[u] += 1;
                p2[u] += 1;
                p2[v] += 1;
                p3[v] += 1;
                std::array<int, 4> q{vid(p0), vid(p1), vid(p2), vid(p3)};
                if (s < 0) std::swap(q[1], q[3]);
                faces.push_back({q[0], q[1], q[2]});
                faces.push_back({q[0], q[2], q[3]});
              }
          }
      }
  TestSurface t;
  t.complex = build_complex(static_cast<int>(pos.size()), faces);
  t.positions = pos;
  t.lengths = euclidean_lengths(t.complex, pos);
  return t;
}

/// The minimal Δ-complex torus: one vertex, edges a (horizontal), b (vertical), c (diagonal),
/// two faces of the unit square (0,0),(1,0),(1,1) and (0,0),(1,1),(0,1).
inline TestSurface one_vertex_torus() {
  TestSurface s;
  Complex& c = s.complex;
  c.num_vertices = 1;
  c.he_vertex = {0, 0, 0, 0, 0, 0};
  c.he_edge = {0, 1, 2, 2, 0, 1};
  c.he_twin = {4, 5, 3, 2, 0, 1};
  c.edge_halfedge = {0, 1, 3};
  c.check_invariants();
  s.lengths = {1.0, 1.0, std::sqrt(2.0)};
  return s;
}

/// Regular octagon with side word a1 b1 a1⁻¹ b1⁻¹ a2 b2 a2⁻¹ b2⁻¹, fanned from the center O
/// (vertex 0); all corners are one vertex P (vertex 1). Edges 0..7 spokes O -> corner k,
/// 8 = a1, 9 = b1, 10 = a2, 11 = b2. Genus 2.
inline TestSurface octagon_genus2() {
  TestSurface s;
  Complex& c = s.complex;
  c.num_vertices = 2;
  c.he_vertex.resize(24);
  c.he_edge.resize(24);
  c.he_twin.resize(24);
  const int side_edge[8] = {8, 9, 8, 9, 10, 11, 10, 11};
  for (int k = 0; k < 8; ++k) {
    c.he_vertex[3 * k] = 0;
    c.he_vertex[3 * k + 1] = 1;
    c.he_vertex[3 * k + 2] = 1;
    c.he_edge[3 * k] = k;
    c.he_edge[3 * k + 2] = (k + 1) % 8;
    c.he_twin[3 * k + 2] = 3 * ((k + 1) % 8);
    c.he_twin[3 * ((k + 1) % 8)] = 3 * k + 2;
    c.he_edge[3 * k + 1] = side_edge[k];
  }
  for (int k : {0, 1, 4, 5}) {
    c.he_twin[3 * k + 1] = 3 * (k + 2) + 1;
    c.he_twin[3 * (k + 2) + 1] = 3 * k + 1;
  }
  c.edge_halfedge = {0, 3, 6, 9, 12, 15, 18, 21, 1, 4, 13, 16};
  c.check_invariants();
  // Regular octagon of circumradius 1: spokes 1, sides 2 sin(π/8).
  s.lengths.assign(12, 1.0);
  for (int e = 8; e < 12; ++e) s.lengths[e] = 2 * std::sin(M_PI / 8);
  return s;
}

/// The step from vertex u to vertex v (the first half-edge u -> v); throws when there is none.
inline WalkStep step_between(const Complex& c, int u, int v) {
  for (int h = 0; h < c.num_halfedges(); ++h)
    if (c.tail(h) == u && c.head(h) == v) return {c.he_edge[h], c.sign(h)};
  throw Error(ErrorCode::internal, "no edge between the vertices");
}

/// Closed walk through the listed vertices (first not repeated at the end).
inline Walk walk_through(const Complex& c, const std::vector<int>& vertices) {
  Walk w;
  for (size_t i = 0; i < vertices.size(); ++i) w.push_back(step_between(c, vertices[i], vertices[(i + 1) % vertices.size()]));
  return w;
}

/// Minimal OFF reader (triangles only) for the reference meshes.
inline bool read_off(const std::string& path, TestSurface& out) {
  std::ifstream in(path);
  if (!in) return false;
  std::string magic;
  in >> magic;
  if (magic != "OFF") return false;
  long nv, nf, ne;
  in >> nv >> nf >> ne;
  std::vector<std::array<double, 3>> p(nv);
  for (auto& q : p) in >> q[0] >> q[1] >> q[2];
  std::vector<std::array<int, 3>> faces(nf);
  for (auto& f : faces) {
    int k;
    in >> k >> f[0] >> f[1] >> f[2];
    if (k != 3) return false;
  }
  if (!in) return false;
  out.complex = build_complex(static_cast<int>(nv), faces);
  out.positions = p;
  out.lengths = euclidean_lengths(out.complex, p);
  return true;
}

}  // namespace pm::test
