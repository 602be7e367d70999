// Cyclic covers of closed Δ-complexes by shifts across edges. Proofs: proofs/reference-surfaces.md,
// "Hyperelliptic covers" (the double cover), "Hyperelliptic covers on the sphere" and "Cyclic
// covers of the sphere".
#include "generate/double_cover.hpp"

#include <algorithm>
#include <numeric>

#include "core/error.hpp"
#include "core/union_find.hpp"

namespace pm::generate_detail {

Surface cyclic_cover(const Complex& base, const std::vector<int>& shift, int sheets, const std::vector<double>& base_sq_length) {
  const int F = base.num_faces();
  if (sheets < 2 || sheets > 64) throw Error(ErrorCode::internal, "cyclic_cover: 2..64 sheets");
  if ((int)shift.size() != 3 * F || (int)base_sq_length.size() != base.num_edges())
    throw Error(ErrorCode::internal, "cyclic_cover: one shift per base half-edge and one length per base edge");
  if ((long long)sheets * 3 * F > 2147483647LL) throw Error(ErrorCode::internal, "cyclic_cover: too many half-edges");
  auto mod = [&](long long x) { return int(((x % sheets) + sheets) % sheets); };
  // Cover: sheet s face f is face s F + f; half-edge h of sheet s is s 3F + h.
  Complex c;
  const int H = sheets * 3 * F;
  c.he_twin.resize(H);
  for (int h = 0; h < 3 * F; ++h) {
    int t = base.he_twin[h];
    if (t < 0) throw Error(ErrorCode::internal, "cyclic_cover: base is not closed");
    if (mod((long long)shift[h] + shift[t]) != 0) throw Error(ErrorCode::internal, "cyclic_cover: shift[twin] != -shift");
  }
  for (int s = 0; s < sheets; ++s)
    for (int h = 0; h < 3 * F; ++h) c.he_twin[s * 3 * F + h] = mod((long long)s + shift[h]) * 3 * F + base.he_twin[h];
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

Surface double_cover(const Complex& base, const std::vector<char>& slit, const std::vector<double>& base_sq_length) {
  if ((int)slit.size() != base.num_edges()) throw Error(ErrorCode::internal, "double_cover: one slit flag per base edge");
  std::vector<int> shift(3 * base.num_faces());
  for (int h = 0; h < (int)shift.size(); ++h) shift[h] = slit[base.he_edge[h]] ? 1 : 0;
  return cyclic_cover(base, shift, 2, base_sq_length);
}

}  // namespace pm::generate_detail
