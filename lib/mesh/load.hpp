// periodmatrix: mesh input, validation and output (library pm_mesh).
//
// Readers turn a file (OFF, OBJ, PLY ascii/binary, STL ascii/binary, or the intrinsic format
// .pmi, see docs/intrinsic-format.md) into a raw PolygonMesh / IntrinsicMesh that still uses the
// input's own numbering (STL: facets in file order; vertices, after welding, numbered by first
// occurrence). Validation turns a raw mesh into one pm::Surface per connected component, or
// reports what is wrong with it. Every problem is a pm::Error naming the offending element in the
// input's numbering (0-based vertex and face indices, also for OBJ, whose 1-based and negative
// indices are converted).
//
// Validation stages, in this fixed order (the error thrown is the first problem of the first
// stage that has one; within a stage problems are ordered by their position in the file):
//   1. per face: index_out_of_range, non_triangular_face (unless triangulate), repeated_index
//      (intrinsic: invalid_length and index_out_of_range per edge line first, then per face
//      index_out_of_range and refs that do not chain, reported as bad_token naming the face);
//   2. non_finite_coordinate of the vertices used by faces (embedded only);
//   3. degenerate_face: embedded: the three corners are collinear in exact arithmetic on the
//      double coordinates; intrinsic: the strict triangle inequality fails in exact arithmetic
//      on the lengths as written (see lib/mesh/exact_geometry.hpp);
//   4. duplicate_face (embedded only: same vertex set in any order) and non_manifold_edge
//      (more than two faces on an edge);
//   5. non_manifold_vertex (the faces around a vertex form more than one fan);
//   6. non_orientable (unless LoadOptions::allow_nonorientable).
// Repairs, recorded in Surface::notes: fan triangulation (option), dropping unreferenced
// vertices (and unused intrinsic edges), and reorienting faces against the majority of their
// component (proofs/mesh.md).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/complex.hpp"
#include "core/error.hpp"

namespace pm {

struct LoadOptions {
  bool triangulate = false;          ///< fan-triangulate faces with more than 3 corners
  bool allow_nonorientable = false;  ///< return non-orientable surfaces (Complex::orientable = false)
  /// STL only: weld corners whose coordinates differ by at most this much in each coordinate
  /// (chains included; 0 = exactly equal coordinates). Rule and guarantee: proofs/mesh.md, "Welding".
  double weld_tolerance = 0;
  /// Keep the decimal text of every coordinate (Surface::position_text), which exact input
  /// (AnalysisOptions::exact_input, --exact-input) parses exactly; without it the surfaces hold
  /// only the nearest doubles, and loading is faster and smaller.
  bool keep_decimal_text = false;
  /// Called by load_surfaces after "read" (parsing the file) and "validate" (validation and the
  /// complexes) with the seconds that stage took; empty: silent.
  std::function<void(std::string_view stage, double seconds)> progress;
};

enum class MeshFormat { off, obj, ply, pmi, stl };

/// A polygon soup exactly as read, in the input's numbering (0-based).
struct PolygonMesh {
  std::vector<std::array<double, 3>> positions;           ///< [V] nearest doubles
  std::vector<std::array<std::string, 3>> position_text;  ///< [V] decimal text (text formats), or empty (binary PLY: the doubles are exact)
  std::vector<std::int64_t> face_start{0};                ///< [F+1] face f is face_vertices[face_start[f] .. face_start[f+1])
  std::vector<std::int64_t> face_vertices;                ///< vertex indices, unchecked
  std::vector<std::string> notes;                         ///< what the reader or welding did (copied to every Surface)
  std::int64_t num_faces() const { return static_cast<std::int64_t>(face_start.size()) - 1; }
};

/// One edge of an intrinsic Δ-complex: endpoints (0-based) and squared length.
/// sq_length_text convention (also Surface::edge_sq_length_text): "L:<decimal>" when the input
/// gave the length l (the squared length is l^2 exactly; sq_length is the double l*l), otherwise
/// the squared length itself as "<decimal>" or "<p>/<q>" (sq_length is its nearest double). Empty
/// text means sq_length is the exact value.
struct IntrinsicEdge {
  std::int64_t tail = 0;
  std::int64_t head = 0;
  double sq_length = 0;
  std::string sq_length_text;
};

/// A signed edge reference: edge k traversed tail->head (+k) or head->tail (-k, reversed).
struct EdgeRef {
  std::int64_t edge = 0;
  bool reversed = false;
};

/// An intrinsic Δ-complex as read: faces are three signed edge refs each (docs/intrinsic-format.md).
struct IntrinsicMesh {
  std::int64_t num_vertices = 0;
  std::vector<IntrinsicEdge> edges;
  std::vector<std::array<EdgeRef, 3>> faces;
};

// ---- readers (lib/mesh/read_*.cpp). They check syntax, counts and PLY/OBJ index resolution;
// ---- everything else is validation's job. They throw pm::Error.
// keep_text: fill PolygonMesh::position_text with each coordinate's decimal text (text formats).
PolygonMesh read_off(std::string_view data, bool keep_text = true);
PolygonMesh read_obj(std::string_view data, bool keep_text = true);
PolygonMesh read_ply(std::string_view data, bool keep_text = true);
IntrinsicMesh read_pmi(std::string_view data);
/// STL soup: facet k has vertices 3k, 3k+1, 3k+2 (weld_vertices merges them). keep_text keeps
/// the decimal text of ASCII coordinates (for exact input).
PolygonMesh read_stl(std::string_view data, bool keep_text = true);
/// Binary or ASCII STL, by content: binary unless the file starts with "solid" and is not a
/// binary file of exactly 84 + 50 n bytes containing non-text bytes (read_stl.cpp).
bool stl_is_binary(std::string_view data);
/// Merges vertices with equal coordinates (tolerance 0) or within `tolerance` in each
/// coordinate, transitively; classes are numbered by their smallest member, whose position they
/// keep; face indices are renumbered; a note says how many were merged. O(n log n).
/// Throws Error(usage) for a negative or non-finite tolerance, or one so large (or small) that
/// the cell grid breaks down. proofs/mesh.md, "Welding".
void weld_vertices(PolygonMesh& mesh, double tolerance = 0);

/// Format from the extension (.off .obj .ply .pmi .stl, any case), else from the first bytes
/// ("ply", "PMI", "OFF", "solid"), else binary STL when the size is 84 + 50 n with n >= 1;
/// throws Error(unsupported_format).
MeshFormat detect_format(const std::string& path, std::string_view data);
/// The whole file; throws Error(io) when it cannot be read.
std::string read_file_bytes(const std::string& path);

// ---- validation (lib/mesh/validate.cpp, lib/mesh/intrinsic.cpp)

/// One Surface per connected component (ordered by smallest input face), notes filled.
/// Throws the first problem (see the stage order above).
std::vector<Surface> surfaces_from_polygons(const PolygonMesh& mesh, const LoadOptions& options = {});
/// Same, taking the mesh: its coordinates move into the surface when no vertex is dropped.
std::vector<Surface> surfaces_from_polygons(PolygonMesh&& mesh, const LoadOptions& options = {});
/// In-memory API: same validation on a triangle list (vertex indices 0-based).
std::vector<Surface> surfaces_from_triangles(const std::vector<std::array<double, 3>>& positions,
                                             const std::vector<std::array<int, 3>>& faces,
                                             const LoadOptions& options = {});
/// Same for an intrinsic Δ-complex; one Surface per connected component.
std::vector<Surface> surfaces_from_intrinsic(const IntrinsicMesh& mesh, const LoadOptions& options = {});

/// Encoding of a signed face ref in make_intrinsic_surface: +k -> 2k, -k -> 2k+1.
inline int encode_edge_ref(int edge, bool reversed) { return 2 * edge + (reversed ? 1 : 0); }
/// The API form of the intrinsic format: face refs encoded with encode_edge_ref. Same validation
/// as read_pmi + surfaces_from_intrinsic; the complex must be connected (else Error(usage)).
Surface make_intrinsic_surface(int num_vertices, const std::vector<IntrinsicEdge>& edges,
                               const std::vector<std::array<int, 3>>& signed_face_refs,
                               const LoadOptions& options = {});

/// Every problem found, in the order described above (empty when the mesh is valid). Faces
/// involved in a problem are left out of the later stages so one defect is not reported many
/// times; the first element is what surfaces_from_* would throw.
std::vector<Error> validate_all(const PolygonMesh& mesh, const LoadOptions& options = {});
std::vector<Error> validate_all(const IntrinsicMesh& mesh, const LoadOptions& options = {});
/// Reads and validates a file; a reader error is returned as the only element.
std::vector<Error> validate_file(const std::string& path, const LoadOptions& options = {});

/// Reads `path` (format by extension or magic) and validates it. The file's bytes are released
/// once parsed, before validation.
std::vector<Surface> load_surfaces(const std::string& path, const LoadOptions& options = {});
/// Same on bytes in memory.
std::vector<Surface> load_surfaces_from_bytes(std::string_view data, MeshFormat format,
                                              const LoadOptions& options = {});

// ---- writers (lib/mesh/write.cpp). Doubles are printed with 17 significant digits, so reading
// ---- the file back gives bitwise the same coordinates / squared lengths.
void write_off(const std::string& path, const Surface& surface);   ///< embedded only
void write_obj(const std::string& path, const Surface& surface);   ///< embedded only
void write_ply(const std::string& path, const Surface& surface);   ///< embedded only; binary little endian, double x y z, int indices
/// Intrinsic surfaces: their edges and texts as given. Embedded surfaces: each edge's squared
/// length computed exactly from the double coordinates and written as a rational L2=p/q.
void write_pmi(const std::string& path, const Surface& surface);
enum class StlEncoding { binary, ascii };
/// Embedded only. Binary: coordinates rounded to the nearest float (binary STL holds floats;
/// Error(usage) beyond the float range); ASCII: 17 significant digits (reads back bitwise).
/// Normals are the normalised cross products of the corners (0 for a zero-area facet).
void write_stl(const std::string& path, const Surface& surface, StlEncoding encoding = StlEncoding::binary);
/// By extension (any case): .off .obj .ply .pmi .stl (binary); Error(usage) otherwise, or for an
/// intrinsic surface in anything but .pmi.
void write_mesh(const std::string& path, const Surface& surface);

}  // namespace pm
