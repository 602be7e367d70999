// Validation of embedded polygon meshes into per-component Surfaces (stage order: load.hpp).
// Each stage is a member of EmbeddedValidation; the half-edges are sorted once by their edge key
// (halfedges_by_edge_key, linear) and that order serves the duplicate-face test, the edge test
// and the gluing of the complex (build_complex_sorted).
#include <algorithm>
#include <cmath>

#include "core/halfedge_order.hpp"
#include "core/large_buffer.hpp"
#include "mesh/exact_geometry.hpp"
#include "mesh/load.hpp"
#include "mesh/surface_checks.hpp"

namespace pm {

namespace {

using mesh_detail::Problems;

std::string face_name(long long f) { return "face " + std::to_string(f); }
std::string vertex_name(long long v) { return "vertex " + std::to_string(v); }

struct Triangles {
  std::vector<std::array<int, 3>> corners;  // input vertex indices (compacted ones after compact_vertices)
  std::vector<int> input_face;
  // Keeps the triangles with keep[i]; returns whether any was dropped.
  bool keep_if(const std::vector<char>& keep) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < corners.size(); ++i)
      if (keep[i]) {
        corners[w] = corners[i];
        input_face[w] = input_face[i];
        ++w;
      }
    const bool dropped = w != corners.size();
    corners.resize(w);
    input_face.resize(w);
    return dropped;
  }
};

class EmbeddedValidation {
 public:
  // `owned`: the same mesh when the caller gives it away; its coordinates are then moved into
  // the surface instead of copied when no vertex is dropped.
  EmbeddedValidation(const PolygonMesh& m, const LoadOptions& options, Problems& problems, PolygonMesh* owned = nullptr)
      : m_(m), options_(options), problems_(problems), owned_(owned), V_(static_cast<std::int64_t>(m.positions.size())) {}

  // Runs every stage; returns surfaces only when no problem was found and build is requested.
  std::vector<Surface> run(bool build) {
    if (!check_arrays()) return {};
    faces_stage();
    coordinates_stage();
    degenerate_stage();
    edges_stage();
    compact_vertices();
    fans_and_orientation_stage();
    if (!build || problems_.any()) return {};
    return build_surfaces();
  }

 private:
  // ---- sizes; an empty mesh is the problem empty_file
  bool check_arrays() {
    const std::int64_t F = m_.num_faces();
    if (!m_.position_text.empty() && static_cast<std::int64_t>(m_.position_text.size()) != V_)
      throw Error(ErrorCode::usage, "position_text must be empty or have one entry per vertex");
    if (F < 0 || m_.face_start.empty() || m_.face_start.front() != 0 ||
        m_.face_start.back() != static_cast<std::int64_t>(m_.face_vertices.size()))
      throw Error(ErrorCode::usage, "face_start must begin with 0 and end with face_vertices.size()");
    if (F == 0) {
      problems_.add(0, Error(ErrorCode::empty_file, "the mesh has no faces"));
      problems_.end_stage();
      return false;
    }
    if (V_ > INT32_MAX || F > INT32_MAX / 3) throw Error(ErrorCode::count_too_large, "more than 2^31-1 vertices or half-edges");
    return true;
  }

  // ---- stage 1: per face (index range, corner count, repeated index); fan triangulation
  bool face_ok(std::int64_t f) {
    const std::int64_t b = m_.face_start[f], e = m_.face_start[f + 1], k = e - b;
    for (std::int64_t i = b; i < e; ++i)
      if (m_.face_vertices[i] < 0 || m_.face_vertices[i] >= V_) {
        problems_.add(f, Error(ErrorCode::index_out_of_range,
                               "vertex index " + std::to_string(m_.face_vertices[i]) + " (0-based) is outside [0, " +
                                   std::to_string(V_) + ")",
                               face_name(f) + " (vertex index " + std::to_string(m_.face_vertices[i]) + ")"));
        return false;
      }
    if (k < 3 || (k > 3 && !options_.triangulate)) {
      problems_.add(f, Error(ErrorCode::non_triangular_face,
                             "face has " + std::to_string(k) + " corners" +
                                 (k > 3 ? " (LoadOptions::triangulate / --triangulate fan-triangulates it)" : ""),
                             face_name(f)));
      return false;
    }
    std::int64_t repeated = -1;
    if (k == 3) {
      const std::int64_t* v = &m_.face_vertices[b];
      if (v[0] == v[1] || v[0] == v[2]) repeated = v[0];
      else if (v[1] == v[2]) repeated = v[1];
    } else {
      sorted_.assign(m_.face_vertices.begin() + b, m_.face_vertices.begin() + e);
      std::sort(sorted_.begin(), sorted_.end());
      auto rep = std::adjacent_find(sorted_.begin(), sorted_.end());
      if (rep != sorted_.end()) repeated = *rep;
    }
    if (repeated >= 0) {
      problems_.add(f, Error(ErrorCode::repeated_index, "vertex " + std::to_string(repeated) + " occurs twice in the face",
                             face_name(f)));
      return false;
    }
    return true;
  }

  void faces_stage() {
    const std::int64_t F = m_.num_faces();
    reserve_large(tris_.corners, F);
    reserve_large(tris_.input_face, F);
    for (std::int64_t f = 0; f < F; ++f) {
      if (!face_ok(f)) continue;
      const std::int64_t b = m_.face_start[f], k = m_.face_start[f + 1] - b;
      for (std::int64_t i = 1; i + 1 < k; ++i) {
        tris_.corners.push_back({static_cast<int>(m_.face_vertices[b]), static_cast<int>(m_.face_vertices[b + i]),
                                 static_cast<int>(m_.face_vertices[b + i + 1])});
        tris_.input_face.push_back(static_cast<int>(f));
      }
      if (k > 3) ++triangulated_;
    }
    problems_.end_stage();
  }

  // ---- stage 2: coordinates of the vertices in use
  void coordinates_stage() {
    std::vector<char> bad(V_, 0);
    bool any = false;
    for (const auto& t : tris_.corners)
      for (int v : t) {
        if (bad[v]) continue;
        const auto& p = m_.positions[v];
        if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) continue;
        bad[v] = 1;
        any = true;
      }
    if (!any) {
      problems_.end_stage();
      return;
    }
    for (std::int64_t v = 0; v < V_; ++v) {
      if (!bad[v]) continue;
      const auto& p = m_.positions[v];
      std::string shown;
      for (int k = 0; k < 3; ++k)
        shown += (k ? " " : "") + (m_.position_text.empty() ? std::to_string(p[k]) : m_.position_text[v][k]);
      problems_.add(v, Error(ErrorCode::non_finite_coordinate, "coordinates (" + shown + ") are not all finite",
                             vertex_name(v)));
    }
    problems_.end_stage();
    std::vector<char> keep(tris_.corners.size(), 1);
    for (std::size_t i = 0; i < keep.size(); ++i)
      for (int v : tris_.corners[i]) keep[i] &= !bad[v];
    tris_.keep_if(keep);
  }

  // ---- stage 3: zero-area faces (exact collinearity)
  void degenerate_stage() {
    std::vector<char> keep;
    for (std::size_t i = 0; i < tris_.corners.size(); ++i) {
      const auto& t = tris_.corners[i];
      if (!mesh_detail::collinear_exact(m_.positions[t[0]], m_.positions[t[1]], m_.positions[t[2]])) continue;
      problems_.add(tris_.input_face[i],
                    Error(ErrorCode::degenerate_face,
                          "zero area: corners " + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
                              std::to_string(t[2]) + " are collinear (exactly, in the double coordinates)",
                          face_name(tris_.input_face[i])));
      if (keep.empty()) keep.assign(tris_.corners.size(), 1);
      keep[i] = 0;
    }
    problems_.end_stage();
    if (!keep.empty()) tris_.keep_if(keep);
  }

  // ---- stage 4: duplicate faces, then edges of more than two faces, on the sorted half-edges
  std::uint64_t edge_key(int h) const {
    const auto& t = tris_.corners[h / 3];
    const std::uint32_t a = t[h % 3], b = t[(h % 3 + 1) % 3];
    return static_cast<std::uint64_t>(std::min(a, b)) << 32 | std::max(a, b);
  }

  // A face's smallest edge {v0, v1} (v0 < v1 < v2 its sorted corners) and v2.
  static std::array<int, 3> sorted_corners(std::array<int, 3> t) {
    std::sort(t.begin(), t.end());
    return t;
  }

  void edges_stage() {
    order_ = halfedges_by_edge_key(static_cast<int>(V_), tris_.corners);
    const std::size_t T = tris_.corners.size(), H = order_.size();
    std::vector<char> keep(T, 1);
    // Faces with the same vertex set share their smallest edge: within the run of that edge,
    // the faces whose smallest edge it is are grouped by their third vertex; each face after the
    // first of its group (smallest triangle index) is reported against that first.
    std::vector<std::pair<int, int>> members;  // (third vertex, triangle)
    for (std::size_t i = 0; i < H;) {
      const std::uint64_t k = edge_key(order_[i]);
      std::size_t j = i + 1;
      while (j < H && edge_key(order_[j]) == k) ++j;
      if (j - i >= 2) {
        members.clear();
        for (std::size_t q = i; q < j; ++q) {
          const int t = order_[q] / 3;
          const auto s = sorted_corners(tris_.corners[t]);
          if ((static_cast<std::uint64_t>(s[0]) << 32 | static_cast<std::uint32_t>(s[1])) == k) members.emplace_back(s[2], t);
        }
        std::sort(members.begin(), members.end());
        for (std::size_t q = 1; q < members.size(); ++q) {
          if (members[q].first != members[q - 1].first) continue;
          std::size_t first = q - 1;
          while (first > 0 && members[first - 1].first == members[q].first) --first;
          const int a = tris_.input_face[members[first].second], b = tris_.input_face[members[q].second];
          if (a != b)
            problems_.add(2LL * b, Error(ErrorCode::duplicate_face,
                                         "faces " + std::to_string(a) + " and " + std::to_string(b) +
                                             " have the same vertices",
                                         face_name(a) + " and " + face_name(b)));
          keep[members[q].second] = 0;
        }
      }
      i = j;
    }
    // Edges, over all faces (a duplicate face counts: it is one more face on each of its edges).
    for (std::size_t i = 0; i < H;) {
      const std::uint64_t k = edge_key(order_[i]);
      std::size_t j = i + 1;
      while (j < H && edge_key(order_[j]) == k) ++j;
      if (j - i > 2) {
        std::vector<long long> faces;
        for (std::size_t q = i; q < j; ++q) faces.push_back(tris_.input_face[order_[q] / 3]);
        const int third = order_[i + 2] / 3;
        problems_.add(2LL * tris_.input_face[third] + 1,
                      Error(ErrorCode::non_manifold_edge,
                            "edge shared by " + std::to_string(j - i) + " faces (" + mesh_detail::list_numbers(faces) + ")",
                            "edge (" + std::to_string(k >> 32) + ", " + std::to_string(k & 0xffffffffu) + ")"));
        if (problems_.collect())
          for (std::size_t q = i; q < j; ++q) keep[order_[q] / 3] = 0;
      }
      i = j;
    }
    problems_.end_stage();
    if (tris_.keep_if(keep)) order_.clear();  // recomputed after compaction
  }

  // ---- compact the vertices in use (an increasing map, so order_ stays sorted)
  void compact_vertices() {
    std::vector<int> new_id = large_vector<int>(V_, -1);
    reserve_large(input_vertex_, V_);
    for (const auto& t : tris_.corners)
      for (int v : t) new_id[v] = 0;
    for (std::int64_t v = 0; v < V_; ++v)
      if (new_id[v] == 0) {
        new_id[v] = static_cast<int>(input_vertex_.size());
        input_vertex_.push_back(v);
      } else {
        dropped_.push_back(v);
      }
    for (auto& t : tris_.corners)
      for (int& v : t) v = new_id[v];
    NV_ = static_cast<int>(input_vertex_.size());
    if (order_.empty()) order_ = halfedges_by_edge_key(NV_, tris_.corners);
  }

  // ---- stage 5: vertex fans; stage 6: orientation
  void fans_and_orientation_stage() {
    glued_ = build_complex_sorted(NV_, tris_.corners, order_, true);
    reserve_large(parallel_, glued_.num_halfedges());
    parallel_.assign(glued_.num_halfedges(), 0);
    for (int h = 0; h < glued_.num_halfedges(); ++h) {
      const int t = glued_.he_twin[h];
      parallel_[h] = t >= 0 && glued_.tail(t) == glued_.tail(h);
    }
    for (int v : mesh_detail::vertices_with_several_fans(glued_, parallel_))
      problems_.add(v, Error(ErrorCode::non_manifold_vertex,
                             "the faces around the vertex form more than one fan (surfaces touching at a point)",
                             vertex_name(input_vertex_[v])));
    problems_.end_stage();
    orientation_ = mesh_detail::orient_by_majority(glued_, parallel_);
    for (std::size_t comp = 0; comp < orientation_.conflict_face.size(); ++comp) {
      const int g = orientation_.conflict_face[comp];
      if (g < 0) continue;
      any_nonorientable_ = true;
      if (!options_.allow_nonorientable)
        problems_.add(static_cast<long long>(comp),
                      Error(ErrorCode::non_orientable,
                            "the surface is not orientable: propagating the orientation of its first face reaches face " +
                                std::to_string(tris_.input_face[g]) + " with both orientations (allow_nonorientable / "
                                "--allow-nonorientable keeps it for homology)",
                            face_name(tris_.input_face[g])));
    }
    problems_.end_stage();
  }

  // ---- build: reorient, glue, split into components
  std::vector<std::string> file_notes() const {
    std::vector<std::string> notes = m_.notes;
    if (triangulated_)
      notes.push_back("triangulated " + std::to_string(triangulated_) + " non-triangular faces by fans from their first corner");
    if (!dropped_.empty())
      notes.push_back("dropped " + std::to_string(dropped_.size()) + " unreferenced vertices (input vertices " +
                      mesh_detail::list_numbers(dropped_) + ")");
    return notes;
  }

  // Reverses the flipped faces (corners 1 and 2 exchanged) and glues again. A flip maps the
  // face's half-edges 3t, 3t+1, 3t+2 to 3t+2, 3t+1, 3t: the two sides of an edge lie in
  // different faces, so order_ stays sorted by (key, index).
  Complex reoriented_complex() {
    bool any_flip = false;
    for (std::size_t t = 0; t < tris_.corners.size(); ++t)
      if (orientation_.flip[t]) {
        std::swap(tris_.corners[t][1], tris_.corners[t][2]);
        any_flip = true;
      }
    if (!any_flip && !any_nonorientable_) return std::move(glued_);
    glued_ = Complex();  // free it before gluing again
    for (int& h : order_)
      if (orientation_.flip[h / 3] && h % 3 != 1) h += h % 3 == 0 ? 2 : -2;
    return build_complex_sorted(NV_, tris_.corners, order_, any_nonorientable_);
  }

  std::vector<Surface> build_surfaces() {
    const std::vector<std::string> notes = file_notes();
    Surface whole;
    whole.complex = reoriented_complex();
    std::vector<std::array<int, 3>>().swap(tris_.corners);
    std::vector<int>().swap(order_);
    if (owned_ && NV_ == V_) {  // input_vertex_ is the identity
      whole.positions = std::move(owned_->positions);
      whole.position_text = std::move(owned_->position_text);
    } else {
      whole.positions.resize(NV_);
      if (!m_.position_text.empty()) whole.position_text.resize(NV_);
      for (int v = 0; v < NV_; ++v) {
        whole.positions[v] = m_.positions[input_vertex_[v]];
        if (!m_.position_text.empty()) whole.position_text[v] = m_.position_text[input_vertex_[v]];
      }
    }
    whole.input_vertex = std::move(input_vertex_);
    reserve_large(whole.input_face, tris_.input_face.size());
    whole.input_face.assign(tris_.input_face.begin(), tris_.input_face.end());

    std::vector<std::vector<int>> comps = connected_components(whole.complex);
    std::vector<Surface> out;
    out.reserve(comps.size());
    for (const auto& comp_faces : comps) {
      Surface s = comps.size() == 1 ? std::move(whole) : restrict_to_faces(whole, comp_faces);
      s.notes = notes;
      const int bfs_comp = orientation_.component_of_face[comp_faces[0]];
      s.complex.orientable = orientation_.conflict_face[bfs_comp] < 0;
      if (!s.complex.orientable) s.notes.push_back("non-orientable surface kept (allow_nonorientable): only homology is meaningful");
      const auto& flipped = orientation_.flipped[bfs_comp];
      if (!flipped.empty()) {
        std::vector<long long> input_faces;
        for (int t : flipped) input_faces.push_back(tris_.input_face[t]);
        input_faces.erase(std::unique(input_faces.begin(), input_faces.end()), input_faces.end());
        s.notes.push_back(mesh_detail::reoriented_note(input_faces));
      }
      out.push_back(std::move(s));
    }
    return out;
  }

  const PolygonMesh& m_;
  const LoadOptions& options_;
  Problems& problems_;
  PolygonMesh* owned_;
  const std::int64_t V_;
  std::vector<std::int64_t> sorted_;  // scratch of face_ok
  Triangles tris_;
  long long triangulated_ = 0;
  std::vector<int> order_;            // half-edges by edge key (halfedges_by_edge_key)
  std::vector<std::int64_t> input_vertex_;
  std::vector<long long> dropped_;
  int NV_ = 0;
  Complex glued_;
  std::vector<char> parallel_;
  mesh_detail::Orientation orientation_;
  bool any_nonorientable_ = false;
};

}  // namespace

std::vector<Surface> surfaces_from_polygons(const PolygonMesh& mesh, const LoadOptions& options) {
  Problems problems(false);
  return EmbeddedValidation(mesh, options, problems).run(true);
}

std::vector<Surface> surfaces_from_polygons(PolygonMesh&& mesh, const LoadOptions& options) {
  Problems problems(false);
  return EmbeddedValidation(mesh, options, problems, &mesh).run(true);
}

std::vector<Error> validate_all(const PolygonMesh& mesh, const LoadOptions& options) {
  Problems problems(true);
  EmbeddedValidation(mesh, options, problems).run(false);
  return problems.take();
}

std::vector<Surface> surfaces_from_triangles(const std::vector<std::array<double, 3>>& positions,
                                             const std::vector<std::array<int, 3>>& faces, const LoadOptions& options) {
  PolygonMesh m;
  m.positions = positions;
  m.face_start.resize(faces.size() + 1);
  m.face_vertices.resize(3 * faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    m.face_start[f + 1] = static_cast<std::int64_t>(3 * (f + 1));
    for (int i = 0; i < 3; ++i) m.face_vertices[3 * f + i] = faces[f][i];
  }
  return surfaces_from_polygons(std::move(m), options);
}

}  // namespace pm
