// Double covers of closed Δ-complexes along slit edges. Proofs: proofs/reference-surfaces.md,
// "Hyperelliptic covers" (the cover) and "Hyperelliptic covers on the sphere".
#include "generate/double_cover.hpp"

#include <algorithm>
#include <numeric>

#include "core/error.hpp"
#include "core/union_find.hpp"

namespace pm::generate_detail {

Surface double_cover(const Complex& base, const std::vector<char>& slit, const std::vector<double>& base_sq_length) {
  const int F = base.num_faces();
  if ((int)slit.size() != base.num_edges() || (int)base_sq_length.size() != base.num_edges())
    throw Error(ErrorCode::internal, "double_cover: one slit flag and one length per base edge");
  // Cover: sheet s face f is face s F + f. Twins cross sheets at slit edges.
  Complex c;
  const int H = 6 * F;
  c.he_twin.resize(H);
  for (int s = 0; s < 2; ++s)
    for (int h = 0; h < 3 * F; ++h) {
      int t = base.he_twin[h];
      if (t < 0) throw Error(ErrorCode::internal, "double_cover: base is not closed");
      int sheet = slit[base.he_edge[h]] ? 1 - s : s;
      c.he_twin[s * 3 * F + h] = sheet * 3 * F + t;
    }
  // Vertices: corners (tails) identified across twins, tail(H) ~ tail(next(twin H)).
  UnionFind corners(H);
  auto find = [&](int x) { return corners.find(x); };
  for (int g = 0; g < H; ++g) corners.unite(g, Complex::next(c.he_twin[g]));
  std::vector<int> vertex_of_root(H, -1);
  c.he_vertex.resize(H);
  int vertices = 0;
  for (int g = 0; g < H; ++g) {
    int r = find(g);
    if (vertex_of_root[r] < 0) vertex_of_root[r] = vertices++;
    c.he_vertex[g] = vertex_of_root[r];
  }
  c.num_vertices = vertices;
  c.he_edge.assign(H, -1);
  Surface out;
  for (int g = 0; g < H; ++g) {
    if (c.he_edge[g] >= 0) continue;
    int e = (int)c.edge_halfedge.size();
    c.edge_halfedge.push_back(g);
    c.he_edge[g] = c.he_edge[c.he_twin[g]] = e;
    out.edge_sq_lengths.push_back(base_sq_length[base.he_edge[g % (3 * F)]]);
  }
  c.check_invariants();
  out.complex = std::move(c);
  out.input_vertex.resize(out.complex.num_vertices);
  std::iota(out.input_vertex.begin(), out.input_vertex.end(), 0);
  out.input_face.resize(out.complex.num_faces());
  std::iota(out.input_face.begin(), out.input_face.end(), 0);
  return out;
}

}  // namespace pm::generate_detail
