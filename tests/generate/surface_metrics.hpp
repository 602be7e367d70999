// Test helpers for lib/generate: metric and topological facts computed independently of the
// generators, from the Complex arrays and squared lengths only.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/complex.hpp"
#include "generate/subdivide.hpp"

namespace pm::test {

inline bool every_halfedge_twinned(const Complex& c) {
  return std::all_of(c.he_twin.begin(), c.he_twin.end(), [](int t) { return t >= 0; });
}

/// Number of boundary loops: components of the graph of boundary edges (on a manifold every
/// boundary vertex has boundary degree 2, so components are loops).
inline int boundary_loop_count(const Complex& c) {
  std::vector<int> parent(c.num_vertices);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> on_boundary(c.num_vertices, 0);
  for (int h = 0; h < c.num_halfedges(); ++h)
    if (c.he_twin[h] < 0) {
      on_boundary[c.tail(h)] = on_boundary[c.head(h)] = 1;
      parent[find(c.tail(h))] = find(c.head(h));
    }
  int loops = 0;
  for (int v = 0; v < c.num_vertices; ++v) loops += on_boundary[v] && find(v) == v;
  return loops;
}

/// Genus of a connected orientable surface with the given number of boundary loops.
inline int genus(const Complex& c, int boundary_loops) { return (2 - c.euler_characteristic() - boundary_loops) / 2; }

/// Squared length of the edge of half-edge h.
inline double halfedge_sq_length(const Complex& c, const std::vector<double>& sq, int h) { return sq[c.he_edge[h]]; }

/// Area of face f from squared lengths: 16 A^2 = 4 a b - (a + b - c)^2 (a, b, c squared).
inline double face_area(const Complex& c, const std::vector<double>& sq, int f) {
  double a = sq[c.he_edge[3 * f]], b = sq[c.he_edge[3 * f + 1]], d = sq[c.he_edge[3 * f + 2]];
  double s16 = 4 * a * b - (a + b - d) * (a + b - d);
  return s16 > 0 ? std::sqrt(s16) / 4 : -1.0;
}

inline double total_area(const Complex& c, const std::vector<double>& sq) {
  double sum = 0;
  for (int f = 0; f < c.num_faces(); ++f) sum += face_area(c, sq, f);
  return sum;
}

/// Sum of the corner angles at every vertex: the library's law-of-cosines kernel.
inline std::vector<double> angle_sums(const Complex& c, const std::vector<double>& sq) { return vertex_angle_sums(c, sq); }

/// Smallest corner angle over all faces, in radians.
inline double min_angle(const Complex& c, const std::vector<double>& sq) {
  double smallest = 10;
  for (int f = 0; f < c.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      double opposite = sq[c.he_edge[3 * f + (k + 1) % 3]];
      double s1 = sq[c.he_edge[3 * f + k]], s2 = sq[c.he_edge[3 * f + (k + 2) % 3]];
      smallest = std::min(smallest, std::acos(std::clamp((s1 + s2 - opposite) / (2 * std::sqrt(s1 * s2)), -1.0, 1.0)));
    }
  return smallest;
}

/// Signed volume sum det(p0, p1, p2) / 6: positive for a closed surface oriented outward.
inline double signed_volume(const Surface& s) {
  const Complex& c = s.complex;
  double v = 0;
  for (int f = 0; f < c.num_faces(); ++f) {
    const auto &p = s.positions[c.he_vertex[3 * f]], &q = s.positions[c.he_vertex[3 * f + 1]],
               &r = s.positions[c.he_vertex[3 * f + 2]];
    v += p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) + p[2] * (q[0] * r[1] - q[1] * r[0]);
  }
  return v / 6;
}

inline bool same_surface_arrays(const Surface& x, const Surface& y) {
  return x.complex.num_vertices == y.complex.num_vertices && x.complex.he_vertex == y.complex.he_vertex &&
         x.complex.he_twin == y.complex.he_twin && x.complex.he_edge == y.complex.he_edge &&
         x.complex.edge_halfedge == y.complex.edge_halfedge && x.positions == y.positions &&
         x.edge_sq_lengths == y.edge_sq_lengths && x.edge_sq_length_text == y.edge_sq_length_text;
}

}  // namespace pm::test
