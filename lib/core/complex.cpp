#include "core/complex.hpp"
#include "core/large_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "core/halfedge_order.hpp"
#include "core/union_find.hpp"

namespace pm {

void Complex::check_invariants() const {
  const int H = num_halfedges();
  auto fail = [](const std::string& what, const std::string& where) {
    throw Error(ErrorCode::internal, "complex invariant violated: " + what, where);
  };
  if (H % 3 != 0 || (int)he_twin.size() != H || (int)he_edge.size() != H) fail("array sizes", "");
  for (int h = 0; h < H; ++h) {
    if (he_vertex[h] < 0 || he_vertex[h] >= num_vertices) fail("vertex out of range", "half-edge " + std::to_string(h));
    int e = he_edge[h];
    if (e < 0 || e >= num_edges()) fail("edge out of range", "half-edge " + std::to_string(h));
    int t = he_twin[h];
    if (t >= 0) {
      if (t >= H || t == h || he_twin[t] != h) fail("twin not involutive", "half-edge " + std::to_string(h));
      if (he_edge[t] != e) fail("twins on different edges", "half-edge " + std::to_string(h));
      bool reversed = tail(t) == head(h) && head(t) == tail(h);
      bool parallel = tail(t) == tail(h) && head(t) == head(h);
      if (!reversed && !(parallel && !orientable)) fail("twin not reversed", "half-edge " + std::to_string(h));
    }
  }
  for (int e = 0; e < num_edges(); ++e) {
    int h = edge_halfedge[e];
    if (h < 0 || h >= H || he_edge[h] != e) fail("edge_halfedge inconsistent", "edge " + std::to_string(e));
  }
}

std::vector<int> halfedges_by_edge_key(int num_vertices, const std::vector<std::array<int, 3>>& faces) {
  const int H = 3 * static_cast<int>(faces.size());
  auto lo = [&](int h) { return std::min(faces[h / 3][h % 3], faces[h / 3][(h % 3 + 1) % 3]); };
  auto hi = [&](int h) { return std::max(faces[h / 3][h % 3], faces[h / 3][(h % 3 + 1) % 3]); };
  std::vector<int> start = large_vector<int>(num_vertices + 1, 0), order = large_vector<int>(H);
  for (int h = 0; h < H; ++h) ++start[lo(h) + 1];
  for (int v = 0; v < num_vertices; ++v) start[v + 1] += start[v];
  {
    std::vector<int> next(start.begin(), start.end() - 1);
    for (int h = 0; h < H; ++h) order[next[lo(h)]++] = h;  // increasing h within each run
  }
  for (int v = 0; v < num_vertices; ++v)
    if (start[v + 1] - start[v] > 1)
      std::sort(order.begin() + start[v], order.begin() + start[v + 1], [&](int a, int b) {
        const int ha = hi(a), hb = hi(b);
        return ha != hb ? ha < hb : a < b;
      });
  return order;
}

Complex build_complex(int num_vertices, const std::vector<std::array<int, 3>>& faces,
                      bool allow_nonorientable) {
  const int F = static_cast<int>(faces.size());
  for (int f = 0; f < F; ++f)
    for (int v : faces[f])
      if (v < 0 || v >= num_vertices)
        throw Error(ErrorCode::index_out_of_range, "vertex index out of range", "face " + std::to_string(f));
  return build_complex_sorted(num_vertices, faces, halfedges_by_edge_key(num_vertices, faces), allow_nonorientable);
}

Complex build_complex_sorted(int num_vertices, const std::vector<std::array<int, 3>>& faces,
                             const std::vector<int>& order, bool allow_nonorientable) {
  Complex c;
  c.num_vertices = num_vertices;
  const int F = static_cast<int>(faces.size());
  for (auto* a : {&c.he_vertex, &c.he_twin, &c.he_edge}) reserve_large(*a, 3 * std::size_t(F));
  c.he_vertex.resize(3 * F);
  c.he_twin.assign(3 * F, -1);
  c.he_edge.assign(3 * F, -1);
  for (int f = 0; f < F; ++f)
    for (int i = 0; i < 3; ++i) {
      int v = faces[f][i];
      if (v < 0 || v >= num_vertices)
        throw Error(ErrorCode::index_out_of_range, "vertex index out of range", ErrorElement::face(f));
      c.he_vertex[3 * f + i] = v;
    }
  if (static_cast<int>(order.size()) != 3 * F) throw Error(ErrorCode::internal, "build_complex_sorted: order size");
  // `order` lists half-edges by (min vertex, max vertex, index), so the two sides of an edge are
  // adjacent and the first of a run is its smallest half-edge.
  auto key = [&](int h) {
    const std::uint64_t a = static_cast<std::uint32_t>(c.tail(h)), b = static_cast<std::uint32_t>(c.head(h));
    return std::min(a, b) << 32 | std::max(a, b);
  };
  auto pair_of = [](std::uint64_t k) {
    return std::pair<int, int>(static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffu));
  };
  for (size_t i = 0; i < order.size();) {
    const std::uint64_t k = key(order[i]);
    size_t j = i + 1;
    while (j < order.size() && key(order[j]) == k) ++j;
    if (i > 0 && key(order[i - 1]) > k) throw Error(ErrorCode::internal, "build_complex_sorted: half-edges not sorted");
    int a = order[i];
    if (j - i > 2) {
      auto p = pair_of(k);
      throw Error(ErrorCode::non_manifold_edge, "edge shared by more than two faces",
                  "edge (" + std::to_string(p.first) + ", " + std::to_string(p.second) + ")");
    }
    int b = (j - i == 2) ? order[i + 1] : -1;
    if (b >= 0 && b < a) throw Error(ErrorCode::internal, "build_complex_sorted: half-edges not sorted");
    if (b >= 0 && c.tail(a) == c.tail(b) && c.tail(a) != c.head(a)) {
      if (!allow_nonorientable) {
        auto p = pair_of(k);
        throw Error(ErrorCode::internal, "build_complex needs consistently oriented faces",
                    "edge (" + std::to_string(p.first) + ", " + std::to_string(p.second) + ")");
      }
      c.orientable = false;
    }
    // Provisionally: he_edge of both sides = the first side; numbered below.
    c.he_edge[a] = a;
    if (b >= 0) {
      c.he_edge[b] = a;
      c.he_twin[a] = b;
      c.he_twin[b] = a;
    }
    i = j;
  }
  // Number edges in order of their first half-edge, so numbering follows face order.
  int E = 0;
  for (int h = 0; h < 3 * F; ++h)
    if (c.he_edge[h] == h) ++E;
  reserve_large(c.edge_halfedge, E);
  c.edge_halfedge.resize(E);
  E = 0;
  for (int h = 0; h < 3 * F; ++h) {
    if (c.he_edge[h] == h) {
      c.edge_halfedge[E] = h;
      c.he_edge[h] = E++;
    } else {
      c.he_edge[h] = c.he_edge[c.he_edge[h]];  // its first side (smaller) is already numbered
    }
  }
  return c;
}

std::vector<double> Surface::squared_lengths_double() const {
  const int E = complex.num_edges();
  if (!embedded()) return edge_sq_lengths;
  std::vector<double> out = large_vector<double>(E);
  for (int e = 0; e < E; ++e) {
    const auto& p = positions[complex.edge_tail(e)];
    const auto& q = positions[complex.edge_head(e)];
    double s = 0;
    for (int k = 0; k < 3; ++k) s += (p[k] - q[k]) * (p[k] - q[k]);
    out[e] = s;
  }
  return out;
}

Surface restrict_to_faces(const Surface& s, const std::vector<int>& faces) {
  const Complex& c = s.complex;
  std::vector<int> vmap(c.num_vertices, -1), emap(c.num_edges(), -1), fmap(c.num_faces(), -1);
  std::vector<char> vused(c.num_vertices, 0), eused(c.num_edges(), 0);
  for (int f : faces) {
    fmap[f] = 0;
    for (int i = 0; i < 3; ++i) {
      vused[c.he_vertex[3 * f + i]] = 1;
      eused[c.he_edge[3 * f + i]] = 1;
    }
  }
  int nv = 0, ne = 0, nf = 0;
  for (int v = 0; v < c.num_vertices; ++v) if (vused[v]) vmap[v] = nv++;
  for (int e = 0; e < c.num_edges(); ++e) if (eused[e]) emap[e] = ne++;
  for (int f = 0; f < c.num_faces(); ++f) if (fmap[f] == 0) fmap[f] = nf++;
  Surface r;
  Complex& d = r.complex;
  d.num_vertices = nv;
  d.orientable = c.orientable;
  d.he_vertex.resize(3 * nf);
  d.he_twin.assign(3 * nf, -1);
  d.he_edge.resize(3 * nf);
  d.edge_halfedge.assign(ne, -1);
  auto hmap = [&](int h) { return h < 0 || fmap[h / 3] < 0 ? -1 : 3 * fmap[h / 3] + h % 3; };
  for (int f = 0; f < c.num_faces(); ++f) {
    if (fmap[f] < 0) continue;
    for (int i = 0; i < 3; ++i) {
      int h = 3 * f + i, g = 3 * fmap[f] + i;
      d.he_vertex[g] = vmap[c.he_vertex[h]];
      d.he_twin[g] = hmap(c.he_twin[h]);
      d.he_edge[g] = emap[c.he_edge[h]];
    }
  }
  for (int e = 0; e < c.num_edges(); ++e) {
    if (emap[e] < 0) continue;
    int h = c.edge_halfedge[e];
    int g = hmap(h);
    if (g < 0) g = hmap(c.he_twin[h]);  // canonical side was dropped: keep the other, reversing the edge
    d.edge_halfedge[emap[e]] = g;
  }
  for (int v = 0; v < c.num_vertices; ++v) {
    if (vmap[v] < 0) continue;
    if (!s.positions.empty()) r.positions.push_back(s.positions[v]);
    if (!s.position_text.empty()) r.position_text.push_back(s.position_text[v]);
    if (!s.input_vertex.empty()) r.input_vertex.push_back(s.input_vertex[v]);
  }
  for (int e = 0; e < c.num_edges(); ++e) {
    if (emap[e] < 0) continue;
    if (!s.edge_sq_lengths.empty()) r.edge_sq_lengths.push_back(s.edge_sq_lengths[e]);
    if (!s.edge_sq_length_text.empty()) r.edge_sq_length_text.push_back(s.edge_sq_length_text[e]);
  }
  for (int f = 0; f < c.num_faces(); ++f)
    if (fmap[f] >= 0 && !s.input_face.empty()) r.input_face.push_back(s.input_face[f]);
  r.notes = s.notes;
  return r;
}

std::vector<std::vector<int>> connected_components(const Complex& c) {
  UnionFind sets(c.num_vertices);
  auto find = [&](int x) { return sets.find(x); };
  for (int h = 0; h < c.num_halfedges(); ++h) sets.unite(c.tail(h), c.head(h));
  std::vector<int> comp_of_root(c.num_vertices, -1), size;
  for (int f = 0; f < c.num_faces(); ++f) {  // number the components, count their faces
    int& k = comp_of_root[find(c.he_vertex[3 * f])];
    if (k < 0) {
      k = static_cast<int>(size.size());
      size.push_back(0);
    }
    ++size[k];
  }
  std::vector<std::vector<int>> comps(size.size());
  for (std::size_t k = 0; k < comps.size(); ++k) reserve_large(comps[k], size[k]);
  for (int f = 0; f < c.num_faces(); ++f) comps[comp_of_root[find(c.he_vertex[3 * f])]].push_back(f);
  return comps;
}

}  // namespace pm
