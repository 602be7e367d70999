// periodmatrix: the double of an open surface (Gu, Wang and Yau (2004), Algorithm 5) and its mirror involution ι
// (Gu, Wang and Yau (2004), eqs. 36-39), acting on vertices, edges, faces, chains, cochains and walks.
//
// Construction and numbering (proofs/doubling.md, "Construction"). Input M: V vertices, E edges,
// F faces; k boundary loops; V_b boundary vertices, E_b boundary edges.
//  * Vertices: 0..V-1 are the vertices of M (sheet 0; boundary vertices are shared by both
//    sheets); V..V+(V-V_b)-1 are the mirrors of the interior vertices of M, in increasing order.
//  * Faces: 0..F-1 are the faces of M with their half-edges unchanged; F+f is the mirror of f,
//    reversed. Half-edge 3f+i of M has mirror half-edge μ(3f+i) = 3(F+f) + (2-i), which runs from
//    ι(head) to ι(tail). Corner j of face F+f is the mirror of corner (3-j)%3 of f.
//  * Twins: copy 0 keeps M's twins, copy 1 has μ(h) <-> μ(twin h), and a boundary half-edge h of M
//    is twinned with μ(h) (which runs along the same edge, in the opposite direction).
//  * Edges: 0..E-1 are the edges of M with M's orientation (boundary edges are shared);
//    E..E+(E-E_b)-1 mirror the interior edges of M in increasing order, oriented from ι(tail) to
//    ι(head) (canonical half-edge μ(twin(edge_halfedge[e]))), so ι maps every oriented edge to
//    +1 times its image: edge_involution_sign is all +1 by construction, but code must use it.
//  * The double is oriented by sheet 0; ι reverses that orientation.
// The double is a Δ-complex: an interior edge of M joining two boundary vertices becomes a double
// edge, a face of M with three boundary vertices gets a twin face on the same vertices.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "core/complex.hpp"
#include "topology/walk.hpp"

namespace pm {

/// The double M ∪_∂ (−M) of an open surface M together with its mirror involution ι.
/// Lengths: the double is intrinsic; squared length of edge e of the double = squared length of
/// edge edge_origin[e] of the input (so any precision can recompute them from the input surface:
/// positions or exact length text). See proofs/doubling.md.
struct DoubledSurface {
  /// Closed, orientable, intrinsic (edge_sq_lengths [E2], edge_sq_length_text [E2] when the input
  /// carried text); input_vertex/input_face are the input's numbering of the origin element.
  Surface surface;
  std::vector<int> vertex_sheet;   ///< [V2] 0: copy of M (boundary vertices included), 1: mirror
  std::vector<int> vertex_origin;  ///< [V2] vertex of the input complex it copies
  std::vector<int> face_origin;    ///< [F2] face of the input complex it copies
  std::vector<int> face_sheet;     ///< [F2] 0 or 1
  std::vector<int> edge_origin;    ///< [E2] edge of the input complex it copies
  std::vector<int> edge_sheet;     ///< [E2] 0: copy of M (boundary edges included), 1: mirror
  std::vector<int> vertex_involution;     ///< [V2] ι on vertices (boundary vertices fixed)
  std::vector<int> edge_involution;       ///< [E2] ι on edges (boundary edges fixed)
  /// [E2] ι maps the oriented edge e to edge_involution_sign[e] * edge_involution[e].
  std::vector<int> edge_involution_sign;
  std::vector<int> face_involution;       ///< [F2] f <-> mirror face; as oriented 2-cells ι(f) = -face_involution[f]
  std::vector<int> halfedge_involution;   ///< [3F2] μ: h <-> mirror half-edge (runs ι(head) -> ι(tail))
  int input_genus = 0;     ///< g of M: χ(M) = 2 - 2g - k
  int boundary_loops = 0;  ///< k
  int double_genus = 0;    ///< 2g + k - 1
};

/// Boundary loops of an orientable complex as vertex lists: each loop follows its boundary
/// half-edges (so the surface is on its left), starts at its smallest vertex, and loops are
/// ordered by that vertex. A closed complex gives no loops.
/// Throws Error(boundary_not_simple, ..., "vertex v") (complex numbering) when a vertex has more
/// than one outgoing boundary half-edge (a pinched boundary).
std::vector<std::vector<int>> boundary_loops(const Complex& complex);

/// The boundary half-edges of each loop, in the order of boundary_loops (loop i, step j runs from
/// boundary_loops[i][j] to boundary_loops[i][j+1 mod n]). Same preconditions and errors; with a
/// non-empty input_vertex ([V], Surface::input_vertex) the error names the input's vertex number.
std::vector<std::vector<int>> boundary_loop_halfedges(
    const Complex& complex, const std::vector<std::int64_t>& input_vertex = {});

/// Gu, Wang and Yau (2004), Algorithm 5: glues M to its reversed copy along the boundary (numbering above).
/// Preconditions: `open_surface` is a connected orientable validated surface with boundary.
/// Throws Error(usage) for a closed input (nothing to double; the caller uses it as is), a
/// disconnected or non-orientable one, or an isolated vertex; Error(boundary_not_simple, ...,
/// "vertex v") in the input's numbering (Surface::input_vertex) for a pinched boundary.
/// O(F). Proofs: proofs/doubling.md (closed oriented surface, doubled metric, genus 2g+k-1).
DoubledSurface double_surface(const Surface& open_surface);

/// Per-edge input data carried to the double: out[e] = input_values[d.edge_origin[e]] ([E2]).
/// This is how a higher-precision caller recomputes the double's squared lengths.
template <class T>
std::vector<T> pull_back_edge_values(const DoubledSurface& d, const std::vector<T>& input_values) {
  std::vector<T> out;
  out.reserve(d.edge_origin.size());
  for (int e : d.edge_origin) out.push_back(input_values[e]);
  return out;
}

/// Pull-back of a 1-cochain by ι (Gu, Wang and Yau (2004), eq. 38, written with orientation signs):
/// (ι*ω)(e) = edge_involution_sign[e] · ω(edge_involution[e]). ω: [E2]. ι* is an involution and
/// commutes with the coboundaries when 0-cochains pull back by (ι*u)(v) = u(ι v) and 2-cochains by
/// (ι*σ)(f) = -σ(face_involution[f]) (proofs/doubling.md, "Involution on cochains").
/// A header template because it is a pure signed gather valid for any ring element type
/// (int64, Rational, every floating scalar) and pm_doubling does not depend on the scalar policy.
template <class T>
std::vector<T> pull_back_cochain(const DoubledSurface& d, const std::vector<T>& omega) {
  std::vector<T> out(omega.size());
  for (size_t e = 0; e < omega.size(); ++e) {
    const T& value = omega[d.edge_involution[e]];
    out[e] = d.edge_involution_sign[e] > 0 ? value : T(-value);
  }
  return out;
}

/// Symmetric part ½(ω + ι*ω) (ι*-invariant; Gu, Wang and Yau's (2004) "symmetric forms", eq. 37, are exactly
/// the forms with ι*ω = ω). T must allow division by 2 (a floating scalar or Rational).
template <class T>
std::vector<T> symmetric_part(const DoubledSurface& d, const std::vector<T>& omega) {
  std::vector<T> mirrored = pull_back_cochain(d, omega);
  for (size_t e = 0; e < omega.size(); ++e) mirrored[e] = (omega[e] + mirrored[e]) / T(2);
  return mirrored;
}

/// Antisymmetric part ½(ω − ι*ω) (satisfies ι*η = −η). T as for symmetric_part.
template <class T>
std::vector<T> antisymmetric_part(const DoubledSurface& d, const std::vector<T>& omega) {
  std::vector<T> mirrored = pull_back_cochain(d, omega);
  for (size_t e = 0; e < omega.size(); ++e) mirrored[e] = (omega[e] - mirrored[e]) / T(2);
  return mirrored;
}

/// Push-forward of an integer 1-chain by ι: ι_*(Σ c_e e) = Σ c_e · sign_e · ι(e). chain: [E2].
/// For every chain c and cochain ω: <ω, ι_* c> = <ι*ω, c>. On cycles this is ι_* on H_1; in a
/// homology basis γ_1..γ_n its matrix is read off by expressing mirror_chain(γ_j) in the basis.
std::vector<std::int64_t> mirror_chain(const DoubledSurface& d,
                                       const std::vector<std::int64_t>& edge_chain);

/// The mirror of a walk on the double: step (e, s) becomes
/// (ι(e), s · sign_e). A closed walk maps to a closed walk through the mirrored vertices, and
/// chain(mirror_walk(w)) = mirror_chain(chain(w)).
Walk mirror_walk(const DoubledSurface& d, const Walk& walk);

/// The mirror of a vertex sequence (ι applied to each vertex).
std::vector<int> mirror_vertices(const DoubledSurface& d, const std::vector<int>& vertices);

}  // namespace pm
