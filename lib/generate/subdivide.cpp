// Midpoint subdivision. Proof: proofs/extrapolation.md, "Midpoint subdivision".
#include "generate/subdivide.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace pm {

Surface midpoint_subdivide(const Surface& s) {
  const Complex& c = s.complex;
  const int F = c.num_faces(), V = c.num_vertices, E = c.num_edges();
  if (!c.orientable) throw Error(ErrorCode::non_orientable, "midpoint_subdivide needs an oriented surface");
  if (12LL * F > (1LL << 30)) throw Error(ErrorCode::usage, "midpoint_subdivide: the result would be too large");
  Complex n;
  n.num_vertices = V + E;
  n.he_vertex.assign(12 * F, -1);
  n.he_twin.assign(12 * F, -1);
  auto corner_he = [](int f, int corner, int k) { return 3 * (4 * f + corner) + k; };
  auto center_he = [](int f, int k) { return 3 * (4 * f + 3) + k; };
  // First half of old half-edge h = 3f + i (tail -> midpoint): corner i, slot 0.
  // Second half (midpoint -> head): corner i + 1, slot 2.
  auto first_half = [&](int h) { return corner_he(h / 3, h % 3, 0); };
  auto second_half = [&](int h) { return corner_he(h / 3, (h % 3 + 1) % 3, 2); };
  for (int f = 0; f < F; ++f) {
    int v[3], m[3];
    for (int i = 0; i < 3; ++i) v[i] = c.he_vertex[3 * f + i], m[i] = V + c.he_edge[3 * f + i];
    for (int i = 0; i < 3; ++i) {
      int prev = (i + 2) % 3;
      n.he_vertex[corner_he(f, i, 0)] = v[i];
      n.he_vertex[corner_he(f, i, 1)] = m[i];
      n.he_vertex[corner_he(f, i, 2)] = m[prev];
      n.he_vertex[center_he(f, i)] = m[i];
      // Corner i's midsegment m_i -> m_prev twins the middle face's m_prev -> m_i (slot prev).
      n.he_twin[corner_he(f, i, 1)] = center_he(f, prev);
      n.he_twin[center_he(f, prev)] = corner_he(f, i, 1);
    }
    for (int i = 0; i < 3; ++i) {
      int h = 3 * f + i, t = c.he_twin[h];
      if (t < 0) continue;
      n.he_twin[first_half(h)] = second_half(t);
      n.he_twin[second_half(h)] = first_half(t);
    }
  }
  // Edges in order of their first half-edge.
  n.he_edge.assign(12 * F, -1);
  Surface out;
  const bool intrinsic = !s.embedded();
  std::vector<double> old_sq;
  if (intrinsic) old_sq = s.edge_sq_lengths;
  for (int g = 0; g < 12 * F; ++g) {
    if (n.he_edge[g] >= 0) continue;
    int e = (int)n.edge_halfedge.size();
    n.edge_halfedge.push_back(g);
    n.he_edge[g] = e;
    if (n.he_twin[g] >= 0) n.he_edge[n.he_twin[g]] = e;
    if (intrinsic) {
      int f = g / 3 / 4, piece = (g / 3) % 4, k = g % 3;
      double sq;
      if (piece == 3) sq = old_sq[c.he_edge[3 * f + (k + 2) % 3]];  // m_k -> m_{k+1} parallels the side opposite
      else if (k == 1) sq = old_sq[c.he_edge[3 * f + (piece + 1) % 3]];
      else if (k == 0) sq = old_sq[c.he_edge[3 * f + piece]];
      else sq = old_sq[c.he_edge[3 * f + (piece + 2) % 3]];
      out.edge_sq_lengths.push_back(sq / 4);
    }
  }
  n.check_invariants();
  if (!intrinsic) {
    out.positions = s.positions;
    for (int e = 0; e < E; ++e) {
      const auto& p = s.positions[c.edge_tail(e)];
      const auto& q = s.positions[c.edge_head(e)];
      out.positions.push_back({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
    }
  }
  out.complex = std::move(n);
  out.input_vertex = s.input_vertex;
  std::int64_t next = 0;
  for (auto v : s.input_vertex) next = std::max<std::int64_t>(next, v + 1);
  out.input_vertex.resize(V);
  for (int e = 0; e < E; ++e) out.input_vertex.push_back(next + e);
  out.input_face.resize(4 * F);
  for (int f = 0; f < 4 * F; ++f) out.input_face[f] = f / 4 < (int)s.input_face.size() ? s.input_face[f / 4] : f / 4;
  out.notes = s.notes;
  return out;
}

}  // namespace pm
