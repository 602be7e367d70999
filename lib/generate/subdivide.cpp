// Midpoint subdivision. Proof: proofs/extrapolation.md, "Midpoint subdivision".
#include "generate/subdivide.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"

namespace pm {

namespace {

/// The corner angle opposite the side of squared length c2 in a triangle with the other squared
/// sides a2, b2 (law of cosines, clamped).
double corner_angle(double a2, double b2, double c2) {
  const double cosine = (a2 + b2 - c2) / (2 * std::sqrt(a2 * b2));
  return std::acos(std::clamp(cosine, -1.0, 1.0));
}

/// Splits every edge e at the fraction t[e] from its tail (t = 1/2: midpoint subdivision).
Surface subdivide_at(const Surface& s, const std::vector<double>& t) {
  const Complex& c = s.complex;
  const int F = c.num_faces(), V = c.num_vertices, E = c.num_edges();
  if (!c.orientable) throw Error(ErrorCode::non_orientable, "subdivision needs an oriented surface");
  if (12LL * F > (1LL << 30)) throw Error(ErrorCode::usage, "subdivision: the result would be too large");
  // The split of half-edge h as a fraction from its own tail.
  auto split = [&](int h) { return h == c.edge_halfedge[c.he_edge[h]] ? t[c.he_edge[h]] : 1 - t[c.he_edge[h]]; };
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
  // The old face laid out in the plane (v_0 = 0, v_1 on the x axis) and its split points m_i on
  // side v_i v_{i+1}: computed once per old face (g runs through the faces in order).
  int laid_out = -1;
  std::array<std::array<double, 2>, 3> v{}, m{};
  for (int g = 0; g < 12 * F; ++g) {
    if (n.he_edge[g] >= 0) continue;
    int e = (int)n.edge_halfedge.size();
    n.edge_halfedge.push_back(g);
    n.he_edge[g] = e;
    if (n.he_twin[g] >= 0) n.he_edge[n.he_twin[g]] = e;
    if (intrinsic) {
      int f = g / 3 / 4, piece = (g / 3) % 4, k = g % 3;
      const int h0 = 3 * f;
      const bool midpoints = split(h0) == 0.5 && split(h0 + 1) == 0.5 && split(h0 + 2) == 0.5;
      double sq;
      if (midpoints) {  // exact: halves and midsegments, l^2 / 4
        if (piece == 3) sq = old_sq[c.he_edge[3 * f + (k + 2) % 3]];  // m_k -> m_{k+1} parallels the side opposite
        else if (k == 1) sq = old_sq[c.he_edge[3 * f + (piece + 1) % 3]];
        else if (k == 0) sq = old_sq[c.he_edge[3 * f + piece]];
        else sq = old_sq[c.he_edge[3 * f + (piece + 2) % 3]];
        sq /= 4;
      } else {
        if (laid_out != f) {
          const double l01 = old_sq[c.he_edge[h0]], l12 = old_sq[c.he_edge[h0 + 1]], l20 = old_sq[c.he_edge[h0 + 2]];
          const double a = std::sqrt(l01);
          const double x2 = (l01 + l20 - l12) / (2 * a), y2 = std::sqrt(std::max(0.0, l20 - x2 * x2));
          v = {{{0, 0}, {a, 0}, {x2, y2}}};
          for (int i = 0; i < 3; ++i) {
            const double si = split(h0 + i);
            const auto& p = v[i];
            const auto& q = v[(i + 1) % 3];
            m[i] = {p[0] + si * (q[0] - p[0]), p[1] + si * (q[1] - p[1])};
          }
          laid_out = f;
        }
        // Slots of the new face: corner i is (v_i, m_i, m_{i-1}), the middle one (m_0, m_1, m_2).
        const int prev = (piece + 2) % 3;
        const std::array<std::array<double, 2>, 3> slot =
            piece == 3 ? m : std::array<std::array<double, 2>, 3>{v[piece], m[piece], m[prev]};
        const auto& p = slot[k];
        const auto& q = slot[(k + 1) % 3];
        sq = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]);
      }
      out.edge_sq_lengths.push_back(sq);
    }
  }
  n.check_invariants();
  if (!intrinsic) {
    out.positions = s.positions;
    for (int e = 0; e < E; ++e) {
      const auto& p = s.positions[c.edge_tail(e)];
      const auto& q = s.positions[c.edge_head(e)];
      const double te = t[e];
      if (te == 0.5)
        out.positions.push_back({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
      else
        out.positions.push_back({p[0] + te * (q[0] - p[0]), p[1] + te * (q[1] - p[1]), p[2] + te * (q[2] - p[2])});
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

}  // namespace

std::vector<double> vertex_angle_sums(const Surface& s) { return vertex_angle_sums(s.complex, s.squared_lengths_double()); }

std::vector<double> vertex_angle_sums(const Complex& c, const std::vector<double>& sq) {
  std::vector<double> theta(c.num_vertices, 0.0);
  for (int f = 0; f < c.num_faces(); ++f)
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * f + i;  // corner at the tail of h, between h and the previous side
      const double a2 = sq[c.he_edge[h]], b2 = sq[c.he_edge[3 * f + (i + 2) % 3]], o2 = sq[c.he_edge[3 * f + (i + 1) % 3]];
      theta[c.he_vertex[h]] += corner_angle(a2, b2, o2);
    }
  return theta;
}

Surface midpoint_subdivide(const Surface& s) {
  return subdivide_at(s, std::vector<double>(s.complex.num_edges(), 0.5));
}

double graded_split_ratio(double effective_angle) {
  constexpr double kTwoPi = 6.283185307179586;
  if (!(effective_angle > kTwoPi * (1 + 1e-9))) return 0.5;
  return std::max(0.25, std::exp2(-effective_angle / kTwoPi));
}

Surface graded_subdivide(const Surface& s) {
  const Complex& c = s.complex;
  std::vector<double> theta = vertex_angle_sums(s);
  std::vector<char> on_boundary(c.num_vertices, 0);
  for (int h = 0; h < c.num_halfedges(); ++h)
    if (c.he_twin[h] < 0) on_boundary[c.he_vertex[h]] = on_boundary[c.he_vertex[3 * (h / 3) + (h % 3 + 1) % 3]] = 1;
  // r_v = mu_v / (1 - mu_v): 1 at regular vertices; the new vertex divides edge uw as r_u : r_w.
  std::vector<double> r(c.num_vertices);
  for (int v = 0; v < c.num_vertices; ++v) {
    const double mu = graded_split_ratio(on_boundary[v] ? 2 * theta[v] : theta[v]);
    r[v] = mu / (1 - mu);
  }
  std::vector<double> t(c.num_edges());
  for (int e = 0; e < c.num_edges(); ++e) {
    const double ru = r[c.edge_tail(e)], rw = r[c.edge_head(e)];
    t[e] = ru == rw ? 0.5 : ru / (ru + rw);
  }
  return subdivide_at(s, t);
}

}  // namespace pm
