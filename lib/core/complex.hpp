// periodmatrix: the connectivity of a triangulated surface, as a Δ-complex, and a surface
// (connectivity plus exact geometric input). Connectivity is kept apart from geometry.
//
// Conventions (proofs/conventions.md):
//  * Face f owns half-edges 3f, 3f+1, 3f+2. Half-edge 3f+i runs from corner i to corner i+1
//    (mod 3) of f; the corners are listed counter-clockwise with respect to the surface's
//    orientation. The corner opposite half-edge 3f+i is corner i+2.
//  * Each edge e is oriented from tail(edge_halfedge[e]) to head(edge_halfedge[e]). A 1-cochain
//    is a value per edge in that orientation; its value on half-edge h is sign(h) * value[edge(h)].
//  * ∂2 f = sum_i sign(3f+i) * edge(3f+i); ∂1 e = head(e) - tail(e).
//  * A Δ-complex allows loops (tail == head), multi-edges and faces sharing all three vertices:
//    gluing is recorded by twin half-edges, never inferred from vertex pairs.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pm {

/// Connectivity of an oriented triangulated surface (possibly with boundary) as a Δ-complex.
struct Complex {
  int num_vertices = 0;
  std::vector<int> he_vertex;      ///< [3F] tail vertex of each half-edge
  std::vector<int> he_twin;        ///< [3F] opposite half-edge, or -1 on the boundary
  std::vector<int> he_edge;        ///< [3F] edge of each half-edge
  std::vector<int> edge_halfedge;  ///< [E] canonical half-edge; fixes the edge's orientation
  /// False when no consistent orientation exists: then some twins run parallel (same tail) rather
  /// than reversed. Only homology accepts such complexes; everything metric requires true.
  bool orientable = true;

  int num_faces() const { return static_cast<int>(he_vertex.size() / 3); }
  int num_edges() const { return static_cast<int>(edge_halfedge.size()); }
  int num_halfedges() const { return static_cast<int>(he_vertex.size()); }

  static int face(int h) { return h / 3; }
  static int next(int h) { return h - h % 3 + (h % 3 + 1) % 3; }
  static int prev(int h) { return h - h % 3 + (h % 3 + 2) % 3; }
  int tail(int h) const { return he_vertex[h]; }
  int head(int h) const { return he_vertex[next(h)]; }
  /// +1 when h runs along its edge's orientation, -1 against it. Read off the vertices when the
  /// edge is not a loop (right for the parallel twins of a non-orientable complex too); a loop's
  /// direction is only known through its canonical half-edge (its twin taken reversed).
  int sign(int h) const {
    int c = edge_halfedge[he_edge[h]];
    if (tail(c) != head(c)) return tail(h) == tail(c) ? 1 : -1;
    return c == h ? 1 : -1;
  }
  int edge_tail(int e) const { return tail(edge_halfedge[e]); }
  int edge_head(int e) const { return head(edge_halfedge[e]); }
  bool is_boundary_edge(int e) const { return he_twin[edge_halfedge[e]] < 0; }
  int euler_characteristic() const { return num_vertices - num_edges() + num_faces(); }

  /// Checks every structural invariant (twins are involutive and reversed, edges consistent);
  /// throws Error(internal) naming the first violation. O(F).
  void check_invariants() const;
};

/// Builds the Δ-complex of an oriented manifold triangle list (vertex triples, counter-clockwise).
/// Half-edges (u,v) and (v,u) of different faces are glued; an edge is oriented along the first
/// half-edge that meets it (in face order). Precondition: each directed pair occurs at most once
/// and each undirected pair at most twice (what lib/mesh validation guarantees); otherwise throws
/// Error(non_manifold_edge) / Error(internal). Deterministic. O(F log F).
/// With allow_nonorientable, two half-edges with the same direction are glued too (a
/// non-orientable gluing, or faces not yet oriented) and `orientable` is set to false if any is.
Complex build_complex(int num_vertices, const std::vector<std::array<int, 3>>& faces,
                      bool allow_nonorientable = false);

/// A connected surface: connectivity plus the exact geometric input, in one of two forms.
/// Embedded: a position per vertex (doubles read from the file, exact binary rationals).
/// Intrinsic: a squared length per edge. Any precision recomputes lengths from this input.
struct Surface {
  Complex complex;
  std::vector<std::array<double, 3>> positions;            ///< [V] embedded input, or empty
  std::vector<std::array<std::string, 3>> position_text;   ///< [V] decimal text, or empty
  std::vector<double> edge_sq_lengths;                     ///< [E] intrinsic input, or empty
  std::vector<std::string> edge_sq_length_text;            ///< [E] exact text ("p/q" or decimal), or empty
  std::vector<std::int64_t> input_vertex;  ///< [V] the input file's 0-based vertex index
  std::vector<std::int64_t> input_face;    ///< [F] the input file's 0-based face index
  std::vector<std::string> notes;          ///< what validation repaired or dropped
  int component = 0;                       ///< its index in load_surfaces' list (input order)

  bool embedded() const { return !positions.empty(); }
  /// Squared length of every edge in double: from positions when embedded, else the stored ones.
  std::vector<double> squared_lengths_double() const;
};

/// Keeps only the listed faces of `surface`, renumbering vertices, edges and faces compactly in
/// increasing order of their old index; input numbering and geometry are carried along.
Surface restrict_to_faces(const Surface& surface, const std::vector<int>& faces);

/// Faces of each connected component (faces sharing a vertex are in one component; on a
/// validated manifold that is the same as sharing an edge), each list increasing, components
/// ordered by their smallest face index. Components are what the CLI reports one by one.
std::vector<std::vector<int>> connected_components(const Complex& complex);

}  // namespace pm
