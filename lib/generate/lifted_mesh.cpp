#include "generate/lifted_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>

#include "core/error.hpp"
#include "core/union_find.hpp"

namespace pm::generate_detail {

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double SplitMix64::symmetric_unit() {
  // 53 random bits -> [0, 2^53), scaled to [-1, 1) exactly.
  double u = static_cast<double>(next() >> 11);
  return u * 0x1p-52 - 1.0;
}

QuotientSurface glue_lifted_mesh(const LiftedMesh& lift) {
  const int LV = static_cast<int>(lift.coords.size());
  const int F = static_cast<int>(lift.faces.size());
  const int H = 3 * F;
  auto lifted_tail = [&](int h) { return lift.faces[h / 3][h % 3]; };
  auto lifted_head = [&](int h) { return lift.faces[h / 3][(h % 3 + 1) % 3]; };
  auto sq_length = [&](int a, int b) {
    double dx = lift.coords[b][0] - lift.coords[a][0], dy = lift.coords[b][1] - lift.coords[a][1];
    return dx * dx + dy * dy;
  };

  for (int f = 0; f < F; ++f) {
    const auto& t = lift.faces[f];
    for (int v : t)
      if (v < 0 || v >= LV) throw Error(ErrorCode::internal, "lifted vertex out of range", ErrorElement::face(f));
    const auto &p = lift.coords[t[0]], &q = lift.coords[t[1]], &r = lift.coords[t[2]];
    double det = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    if (!(det > 0))
      throw Error(ErrorCode::degenerate_face, "generated triangle is not positively oriented", ErrorElement::face(f));
  }

  // Lifted (tail, head, half-edge), sorted: a directed edge's half-edge by binary search.
  std::vector<std::array<int, 3>> directed(H);
  for (int h = 0; h < H; ++h) directed[h] = {lifted_tail(h), lifted_head(h), h};
  std::sort(directed.begin(), directed.end());
  for (int k = 1; k < H; ++k)
    if (directed[k][0] == directed[k - 1][0] && directed[k][1] == directed[k - 1][1])
      throw Error(ErrorCode::internal, "lifted mesh repeats a directed edge", "half-edge " + std::to_string(directed[k][2]));
  auto find_halfedge = [&](int a, int b) {
    auto it = std::lower_bound(directed.begin(), directed.end(), std::array<int, 3>{a, b, -1});
    return it != directed.end() && (*it)[0] == a && (*it)[1] == b ? (*it)[2] : -1;
  };

  QuotientSurface out;
  Complex& c = out.surface.complex;
  c.he_twin.assign(H, -1);
  c.he_edge.assign(H, -1);
  c.he_vertex.resize(H);

  // Interior twins of the lift.
  for (int h = 0; h < H; ++h) c.he_twin[h] = find_halfedge(lifted_head(h), lifted_tail(h));

  // Pairings, and the vertex classes they generate (union-find, smaller index as root).
  UnionFind classes(LV);
  auto find = [&](int x) { return classes.find(x); };
  auto unite = [&](int x, int y) { classes.unite(x, y); };
  for (const auto& pair : lift.gluing) {
    int a = pair[0][0], b = pair[0][1], cc = pair[1][0], d = pair[1][1];
    int h = find_halfedge(a, b), g = find_halfedge(cc, d);
    std::string where = "lifted half-edges (" + std::to_string(a) + "," + std::to_string(b) + ") ~ (" +
                        std::to_string(cc) + "," + std::to_string(d) + ")";
    if (h < 0 || g < 0 || h == g || c.he_twin[h] >= 0 || c.he_twin[g] >= 0)
      throw Error(ErrorCode::internal, "gluing must pair two distinct free boundary half-edges", where);
    double lh = sq_length(a, b), lg = sq_length(cc, d);
    if (std::fabs(lh - lg) > 1e-9 * std::max(lh, lg))
      throw Error(ErrorCode::internal, "gluing is not an isometry", where);
    c.he_twin[h] = g;
    c.he_twin[g] = h;
    unite(a, d);
    unite(b, cc);
  }

  out.lifted_to_vertex.assign(LV, -1);
  std::vector<int> id_of_root(LV, -1);
  int nv = 0;
  for (int v = 0; v < LV; ++v) {
    int r = find(v);
    if (id_of_root[r] < 0) id_of_root[r] = nv++;
    out.lifted_to_vertex[v] = id_of_root[r];
  }
  c.num_vertices = nv;
  for (int h = 0; h < H; ++h) c.he_vertex[h] = out.lifted_to_vertex[lifted_tail(h)];

  for (int h = 0; h < H; ++h) {
    if (c.he_edge[h] >= 0) continue;
    int e = static_cast<int>(c.edge_halfedge.size());
    c.edge_halfedge.push_back(h);
    c.he_edge[h] = e;
    if (c.he_twin[h] >= 0) c.he_edge[c.he_twin[h]] = e;
    out.edge_lifted.push_back({lifted_tail(h), lifted_head(h)});
    out.surface.edge_sq_lengths.push_back(sq_length(lifted_tail(h), lifted_head(h)));
  }
  c.check_invariants();
  out.surface.input_vertex.resize(nv);
  std::iota(out.surface.input_vertex.begin(), out.surface.input_vertex.end(), 0);
  out.surface.input_face.resize(F);
  std::iota(out.surface.input_face.begin(), out.surface.input_face.end(), 0);
  return out;
}

}  // namespace pm::generate_detail
