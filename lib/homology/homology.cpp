#include "homology/homology.hpp"
#include "core/large_buffer.hpp"

#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/union_find.hpp"

namespace pm {

SparseIntMatrix boundary_matrix_1(const Complex& c) {
  std::vector<IntTriplet> t;
  t.reserve(2 * std::size_t(c.num_edges()));
  for (int e = 0; e < c.num_edges(); ++e) {
    t.push_back({c.edge_head(e), e, 1});
    t.push_back({c.edge_tail(e), e, -1});  // cancels the +1 for a loop
  }
  return SparseIntMatrix::from_triplets(c.num_vertices, c.num_edges(), std::move(t));
}

namespace {

/// d2 column by column (face by face): the three sides sorted by edge, equal edges summed, zeros
/// dropped. sign_of(h) gives s(h) (validated by the caller).
template <class SignOf>
SparseIntMatrix boundary_matrix_2_from(const Complex& c, SignOf sign_of) {
  const int F = c.num_faces();
  std::vector<std::int64_t> col_start = large_vector<std::int64_t>(std::size_t(F) + 1, 0), value;
  std::vector<int> row_index;
  reserve_large(row_index, c.he_edge.size());
  reserve_large(value, c.he_edge.size());
  for (int f = 0; f < F; ++f) {
    std::pair<int, int> side[3];
    for (int i = 0; i < 3; ++i) side[i] = {c.he_edge[3 * f + i], sign_of(3 * f + i)};
    if (side[1].first < side[0].first) std::swap(side[0], side[1]);
    if (side[2].first < side[1].first) std::swap(side[1], side[2]);
    if (side[1].first < side[0].first) std::swap(side[0], side[1]);
    for (int i = 0; i < 3;) {
      int j = i, sum = 0;
      for (; j < 3 && side[j].first == side[i].first; ++j) sum += side[j].second;
      if (sum != 0) {
        row_index.push_back(side[i].first);
        value.push_back(sum);
      }
      i = j;
    }
    col_start[f + 1] = static_cast<std::int64_t>(row_index.size());
  }
  return SparseIntMatrix::from_columns(c.num_edges(), F, std::move(col_start), std::move(row_index), std::move(value));
}

void check_edge_indices(const Complex& c) {
  for (int e : c.he_edge)
    if (e < 0 || e >= c.num_edges()) throw Error(ErrorCode::usage, "half-edge edge index out of range");
}

/// s(h) as halfedge_signs defines it.
int halfedge_sign(const Complex& c, int h) {
  return c.tail(h) != c.head(h) ? (c.tail(h) == c.edge_tail(c.he_edge[h]) ? 1 : -1) : c.sign(h);
}

}  // namespace

SparseIntMatrix boundary_matrix_2(const Complex& c, const std::vector<int>& sign) {
  if ((int)sign.size() != c.num_halfedges())
    throw Error(ErrorCode::usage, "halfedge_sign must have one entry per half-edge");
  check_edge_indices(c);
  for (int h = 0; h < c.num_halfedges(); ++h) {
    if (sign[h] != 1 && sign[h] != -1)
      throw Error(ErrorCode::usage, "half-edge sign must be +1 or -1", "half-edge " + std::to_string(h));
    if (c.tail(h) != c.head(h) && sign[h] != halfedge_sign(c, h))
      throw Error(ErrorCode::usage, "half-edge sign contradicts its vertices", "half-edge " + std::to_string(h));
  }
  return boundary_matrix_2_from(c, [&](int h) { return sign[h]; });
}

SparseIntMatrix boundary_matrix_2(const Complex& c) {
  check_edge_indices(c);
  return boundary_matrix_2_from(c, [&](int h) { return halfedge_sign(c, h); });
}

std::vector<int> halfedge_signs(const Complex& c) {
  std::vector<int> s(c.num_halfedges());
  for (int h = 0; h < c.num_halfedges(); ++h) s[h] = halfedge_sign(c, h);
  return s;
}

int count_components_of_1_skeleton(const Complex& c) {
  // Union-find with path halving; the root of a merged pair is the smaller index (deterministic).
  UnionFind sets(c.num_vertices);
  int components = c.num_vertices;
  for (int e = 0; e < c.num_edges(); ++e)
    if (sets.unite(c.edge_tail(e), c.edge_head(e))) --components;
  return components;
}

namespace {

HomologyGroups homology_from_d2(const Complex& c, const SparseIntMatrix& d2) {
  // d1 needs no Smith form: rank d1 = V - #components, all invariant factors 1 (Theorem D1).
  const int r1 = c.num_vertices - count_components_of_1_skeleton(c);
  SmithInvariants s2 = smith_invariants(d2);
  HomologyGroups g;
  g.rank_boundary_1 = r1;
  g.rank_boundary_2 = s2.rank;
  g.betti = {c.num_vertices - r1, c.num_edges() - r1 - s2.rank, c.num_faces() - s2.rank};
  g.torsion[1] = std::move(s2.nontrivial);
  return g;
}

}  // namespace

HomologyGroups compute_homology(const Complex& c, const std::vector<int>& sign) {
  return homology_from_d2(c, boundary_matrix_2(c, sign));
}

HomologyGroups compute_homology(const Complex& c) { return homology_from_d2(c, boundary_matrix_2(c)); }

std::vector<std::vector<std::int64_t>> homology_generators_1(const Complex& c, const std::vector<int>& sign) {
  const int E = c.num_edges();
  const SparseIntMatrix d1 = boundary_matrix_1(c);
  const SmithForm s2 = compute_smith_form(boundary_matrix_2(c, sign));
  const int r2 = s2.rank();
  // u_j = U2^{-1} e_j, j = r2 .. E-1 (Theorem G: Z1 = span{u_j : j < r2} ⊕ (Z1 ∩ span{u_j : j >= r2})).
  const std::vector<SparseIntVector> u = s2.U_inverse_columns(r2);
  // M = d1 [u_r2 ... u_{E-1}], V x (E - r2).
  std::vector<IntTriplet> t;
  for (int j = 0; j < (int)u.size(); ++j)
    for (const auto& [v, x] : d1.multiply(u[j])) t.push_back({v, j, to_int64_checked(x, "d1 u_j")});
  const SparseIntMatrix m = SparseIntMatrix::from_triplets(c.num_vertices, static_cast<int>(u.size()), std::move(t));
  const SmithForm sm = compute_smith_form(m);
  // ker M has the Z-basis V_M e_j, j >= rank M.
  std::vector<std::vector<std::int64_t>> gens;
  for (int j = sm.rank(); j < m.cols(); ++j) {
    std::vector<ExactInteger> unit(m.cols());
    unit[j] = 1;
    const std::vector<ExactInteger> y = sm.apply_V(std::move(unit));
    std::vector<ExactInteger> z(E);
    for (int k = 0; k < (int)y.size(); ++k) {
      if (y[k] == 0) continue;
      for (const auto& [e, x] : u[k]) z[e] += y[k] * x;
    }
    std::vector<std::int64_t> z64(E);
    for (int e = 0; e < E; ++e) z64[e] = to_int64_checked(z[e], "homology generator coefficient");
    gens.push_back(std::move(z64));
  }
  return gens;
}

std::vector<std::vector<std::int64_t>> homology_generators_1(const Complex& c) {
  return homology_generators_1(c, halfedge_signs(c));
}

}  // namespace pm
