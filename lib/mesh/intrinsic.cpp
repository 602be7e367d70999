// Validation of intrinsic Δ-complexes (docs/intrinsic-format.md) into per-component Surfaces.
#include <algorithm>
#include <cmath>

#include "mesh/exact_geometry.hpp"
#include "mesh/load.hpp"
#include "mesh/surface_checks.hpp"

namespace pm {

namespace {

using mesh_detail::Problems;

std::string face_name(long long f) { return "face " + std::to_string(f); }
std::string edge_name(long long e) { return "edge " + std::to_string(e); }
std::string ref_text(const EdgeRef& r) { return (r.reversed ? "-" : "+") + std::to_string(r.edge); }

struct Glued {
  Complex complex;
  std::vector<char> parallel;  // [3F]
};

// Half-edge 3f+i is ref i of face f, from its start to its end; the two uses of an edge are
// twins, parallel when their signs agree. The edge's canonical half-edge is its first use
// traversing it tail->head when there is one, else its first use.
Glued glue(int num_vertices, const std::vector<std::array<int, 2>>& edge_ends,
           const std::vector<std::array<EdgeRef, 3>>& faces) {
  Glued g;
  Complex& c = g.complex;
  const int F = static_cast<int>(faces.size()), E = static_cast<int>(edge_ends.size());
  c.num_vertices = num_vertices;
  c.he_vertex.resize(3 * F);
  c.he_edge.resize(3 * F);
  c.he_twin.assign(3 * F, -1);
  c.edge_halfedge.assign(E, -1);
  g.parallel.assign(3 * F, 0);
  std::vector<int> first_use(E, -1);
  for (int f = 0; f < F; ++f)
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * f + i;
      const EdgeRef& r = faces[f][i];
      const int e = static_cast<int>(r.edge);
      c.he_vertex[h] = edge_ends[e][r.reversed ? 1 : 0];
      c.he_edge[h] = e;
      if (first_use[e] < 0) {
        first_use[e] = h;
        c.edge_halfedge[e] = h;
      } else {
        const int a = first_use[e];
        c.he_twin[a] = h;
        c.he_twin[h] = a;
        const bool par = faces[a / 3][a % 3].reversed == r.reversed;
        g.parallel[a] = g.parallel[h] = par;
        if (faces[a / 3][a % 3].reversed && !r.reversed) c.edge_halfedge[e] = h;
        if (par) c.orientable = false;
      }
    }
  return g;
}

class IntrinsicValidation {
 public:
  IntrinsicValidation(const IntrinsicMesh& m, const LoadOptions& options, Problems& problems)
      : m_(m), options_(options), problems_(problems), V_(m.num_vertices),
        E_(static_cast<std::int64_t>(m.edges.size())), F_(static_cast<std::int64_t>(m.faces.size())) {}

  // Runs every stage; returns surfaces only when no problem was found and build is requested.
  std::vector<Surface> run(bool build) {
    if (!check_counts()) return {};
    edges_stage();
    faces_stage();
    problems_.end_stage();  // stage 1 is edges, then faces
    triangle_stage();
    edge_use_stage();
    compact();
    fans_and_orientation_stage();
    if (!build || problems_.any()) return {};
    return build_surfaces();
  }

 private:
  bool check_counts() {
    if (V_ < 0) throw Error(ErrorCode::usage, "negative vertex count");
    if (V_ > INT32_MAX || E_ > INT32_MAX || F_ > INT32_MAX / 3)
      throw Error(ErrorCode::count_too_large, "more than 2^31-1 vertices, edges or half-edges");
    if (F_ == 0) {
      problems_.add(0, Error(ErrorCode::empty_file, "the intrinsic complex has no faces"));
      problems_.end_stage();
      return false;
    }
    return true;
  }

  // ---- stage 1a: edge endpoints and lengths
  void edges_stage() {
    edge_ok_.assign(E_, 1);
    for (std::int64_t e = 0; e < E_; ++e) {
      const IntrinsicEdge& edge = m_.edges[e];
      for (std::int64_t v : {edge.tail, edge.head})
        if (edge_ok_[e] && (v < 0 || v >= V_)) {
          problems_.add(e, Error(ErrorCode::index_out_of_range,
                                 "vertex " + std::to_string(v) + " is outside [0, " + std::to_string(V_) + ")",
                                 edge_name(e) + " (vertex index " + std::to_string(v) + ")"));
          edge_ok_[e] = 0;
        }
      if (edge_ok_[e] && !(edge.sq_length > 0 && std::isfinite(edge.sq_length))) {
        problems_.add(e, Error(ErrorCode::invalid_length,
                               "squared length " +
                                   (edge.sq_length_text.empty() ? std::to_string(edge.sq_length) : edge.sq_length_text) +
                                   " is not positive and finite",
                               edge_name(e)));
        edge_ok_[e] = 0;
      }
    }
  }

  // ---- stage 1b: face refs in range, on valid edges, chaining end to start
  bool refs_chain(std::int64_t f) {
    const auto& refs = m_.faces[f];
    for (int i = 0; i < 3; ++i) {
      const EdgeRef &r = refs[i], &s = refs[(i + 1) % 3];
      const auto& er = m_.edges[r.edge];
      const auto& es = m_.edges[s.edge];
      const std::int64_t end = r.reversed ? er.tail : er.head;
      const std::int64_t start = s.reversed ? es.head : es.tail;
      if (end != start) {
        problems_.add(E_ + f, Error(ErrorCode::bad_token,
                                    "edge refs do not chain: ref " + ref_text(r) + " ends at vertex " + std::to_string(end) +
                                        " but the next ref " + ref_text(s) + " starts at vertex " + std::to_string(start),
                                    face_name(f)));
        return false;
      }
    }
    return true;
  }

  void faces_stage() {
    face_ok_.assign(F_, 1);
    for (std::int64_t f = 0; f < F_; ++f) {
      const auto& refs = m_.faces[f];
      for (const EdgeRef& r : refs)
        if (face_ok_[f] && (r.edge < 0 || r.edge >= E_)) {
          problems_.add(E_ + f, Error(ErrorCode::index_out_of_range,
                                      "edge ref " + ref_text(r) + " is outside [0, " + std::to_string(E_) + ")",
                                      face_name(f) + " (edge ref " + ref_text(r) + ")"));
          face_ok_[f] = 0;
        }
      if (!face_ok_[f]) continue;
      for (const EdgeRef& r : refs) face_ok_[f] &= edge_ok_[r.edge];
      if (face_ok_[f]) face_ok_[f] = refs_chain(f);  // a face on a bad edge: the edge was reported
    }
  }

  // ---- stage 3: strict triangle inequality, exactly
  void triangle_stage() {
    for (std::int64_t f = 0; f < F_; ++f) {
      if (!face_ok_[f]) continue;
      std::array<std::string_view, 3> text;
      std::array<double, 3> value;
      for (int i = 0; i < 3; ++i) {
        const IntrinsicEdge& e = m_.edges[m_.faces[f][i].edge];
        text[i] = e.sq_length_text;
        value[i] = e.sq_length;
      }
      if (mesh_detail::strict_triangle_exact(text, value)) continue;
      problems_.add(f, Error(ErrorCode::degenerate_face,
                             "the lengths of edges " + std::to_string(m_.faces[f][0].edge) + ", " +
                                 std::to_string(m_.faces[f][1].edge) + ", " + std::to_string(m_.faces[f][2].edge) +
                                 " violate the strict triangle inequality",
                             face_name(f)));
      face_ok_[f] = 0;
    }
    problems_.end_stage();
  }

  // ---- stage 4: edges of more than two face sides
  void edge_use_stage() {
    std::vector<int> uses(E_, 0);
    for (std::int64_t f = 0; f < F_; ++f)
      if (face_ok_[f])
        for (const EdgeRef& r : m_.faces[f]) ++uses[r.edge];
    for (std::int64_t e = 0; e < E_; ++e)
      if (uses[e] > 2)
        problems_.add(e, Error(ErrorCode::non_manifold_edge, "edge is used by " + std::to_string(uses[e]) + " face sides",
                               edge_name(e)));
    if (problems_.collect())
      for (std::int64_t f = 0; f < F_; ++f)
        if (face_ok_[f])
          for (const EdgeRef& r : m_.faces[f])
            if (uses[r.edge] > 2) face_ok_[f] = 0;
    problems_.end_stage();
  }

  // ---- compact: faces kept, edges used (file order), vertices used (increasing)
  void compact() {
    for (std::int64_t f = 0; f < F_; ++f)
      if (face_ok_[f]) input_face_.push_back(f);
    edge_id_.assign(E_, -1);
    for (std::int64_t f : input_face_)
      for (const EdgeRef& r : m_.faces[f]) edge_id_[r.edge] = 0;
    for (std::int64_t e = 0; e < E_; ++e)
      if (edge_id_[e] == 0) {
        edge_id_[e] = static_cast<int>(input_edge_.size());
        input_edge_.push_back(e);
      }
    for (std::int64_t e : input_edge_) {  // sorted; V may be large, so no V-sized array
      input_vertex_.push_back(m_.edges[e].tail);
      input_vertex_.push_back(m_.edges[e].head);
    }
    std::sort(input_vertex_.begin(), input_vertex_.end());
    input_vertex_.erase(std::unique(input_vertex_.begin(), input_vertex_.end()), input_vertex_.end());
    auto vertex_id = [&](std::int64_t v) {
      return static_cast<int>(std::lower_bound(input_vertex_.begin(), input_vertex_.end(), v) - input_vertex_.begin());
    };
    edge_ends_.resize(input_edge_.size());
    for (std::size_t e = 0; e < input_edge_.size(); ++e)
      edge_ends_[e] = {vertex_id(m_.edges[input_edge_[e]].tail), vertex_id(m_.edges[input_edge_[e]].head)};
    faces_.resize(input_face_.size());
    for (std::size_t f = 0; f < input_face_.size(); ++f)
      for (int i = 0; i < 3; ++i) {
        const EdgeRef& r = m_.faces[input_face_[f]][i];
        faces_[f][i] = EdgeRef{edge_id_[r.edge], r.reversed};
      }
    NV_ = static_cast<int>(input_vertex_.size());
  }

  // ---- stage 5: vertex fans; stage 6: orientation
  void fans_and_orientation_stage() {
    Glued glued = glue(NV_, edge_ends_, faces_);
    for (int v : mesh_detail::vertices_with_several_fans(glued.complex, glued.parallel))
      problems_.add(v, Error(ErrorCode::non_manifold_vertex, "the faces around the vertex form more than one fan",
                             "vertex " + std::to_string(input_vertex_[v])));
    problems_.end_stage();
    orientation_ = mesh_detail::orient_by_majority(glued.complex, glued.parallel);
    for (std::size_t comp = 0; comp < orientation_.conflict_face.size(); ++comp) {
      const int g = orientation_.conflict_face[comp];
      if (g < 0) continue;
      any_nonorientable_ = true;
      if (!options_.allow_nonorientable)
        problems_.add(static_cast<long long>(comp),
                      Error(ErrorCode::non_orientable,
                            "the complex is not orientable: propagating the orientation of its first face reaches face " +
                                std::to_string(input_face_[g]) + " with both orientations",
                            face_name(input_face_[g])));
    }
    problems_.end_stage();
  }

  // ---- build: reorient, glue, split into components
  Complex reoriented_complex() {
    for (std::size_t f = 0; f < faces_.size(); ++f)
      if (orientation_.flip[f]) {
        auto& r = faces_[f];
        std::array<EdgeRef, 3> flipped = {EdgeRef{r[2].edge, !r[2].reversed}, EdgeRef{r[1].edge, !r[1].reversed},
                                          EdgeRef{r[0].edge, !r[0].reversed}};
        r = flipped;
      }
    Glued final_glue = glue(NV_, edge_ends_, faces_);
    if (any_nonorientable_)
      for (int h = 0; h < final_glue.complex.num_halfedges(); ++h)
        if (final_glue.parallel[h] && final_glue.complex.tail(h) == final_glue.complex.head(h))
          throw Error(ErrorCode::non_orientable,
                      "a loop edge glued with a twist cannot be represented by pm::Complex (whose parallel twins are "
                      "recognised by their tails)",
                      edge_name(input_edge_[final_glue.complex.he_edge[h]]));
    return std::move(final_glue.complex);
  }

  std::vector<std::string> file_notes() const {
    std::vector<std::string> notes;
    if (NV_ < V_) notes.push_back("dropped " + std::to_string(V_ - NV_) + " unreferenced vertices");
    if (static_cast<std::int64_t>(input_edge_.size()) < E_) {
      std::vector<long long> unused;
      for (std::int64_t e = 0; e < E_; ++e)
        if (edge_id_[e] < 0) unused.push_back(e);
      notes.push_back("dropped " + std::to_string(unused.size()) + " edges used by no face (input edges " +
                      mesh_detail::list_numbers(unused) + ")");
    }
    return notes;
  }

  std::vector<Surface> build_surfaces() {
    Surface whole;
    whole.complex = reoriented_complex();
    whole.edge_sq_lengths.resize(input_edge_.size());
    whole.edge_sq_length_text.resize(input_edge_.size());
    for (std::size_t e = 0; e < input_edge_.size(); ++e) {
      whole.edge_sq_lengths[e] = m_.edges[input_edge_[e]].sq_length;
      whole.edge_sq_length_text[e] = m_.edges[input_edge_[e]].sq_length_text;
    }
    whole.input_vertex = input_vertex_;
    whole.input_face = input_face_;
    const std::vector<std::string> notes = file_notes();
    std::vector<std::vector<int>> comps = connected_components(whole.complex);
    std::vector<Surface> out;
    for (const auto& comp_faces : comps) {
      Surface s = comps.size() == 1 ? std::move(whole) : restrict_to_faces(whole, comp_faces);
      s.notes = notes;
      const int bfs_comp = orientation_.component_of_face[comp_faces[0]];
      s.complex.orientable = orientation_.conflict_face[bfs_comp] < 0;
      if (!s.complex.orientable)
        s.notes.push_back("non-orientable complex kept (allow_nonorientable): only homology is meaningful");
      const auto& flipped = orientation_.flipped[bfs_comp];
      if (!flipped.empty()) {
        std::vector<long long> inputs;
        for (int f : flipped) inputs.push_back(input_face_[f]);
        s.notes.push_back(mesh_detail::reoriented_note(inputs));
      }
      out.push_back(std::move(s));
    }
    return out;
  }

  const IntrinsicMesh& m_;
  const LoadOptions& options_;
  Problems& problems_;
  const std::int64_t V_, E_, F_;
  std::vector<char> edge_ok_, face_ok_;
  std::vector<std::int64_t> input_face_, input_edge_, input_vertex_;
  std::vector<int> edge_id_;
  std::vector<std::array<int, 2>> edge_ends_;
  std::vector<std::array<EdgeRef, 3>> faces_;
  int NV_ = 0;
  mesh_detail::Orientation orientation_;
  bool any_nonorientable_ = false;
};

}  // namespace

std::vector<Surface> surfaces_from_intrinsic(const IntrinsicMesh& mesh, const LoadOptions& options) {
  Problems problems(false);
  return IntrinsicValidation(mesh, options, problems).run(true);
}

std::vector<Error> validate_all(const IntrinsicMesh& mesh, const LoadOptions& options) {
  Problems problems(true);
  IntrinsicValidation(mesh, options, problems).run(false);
  return problems.take();
}

Surface make_intrinsic_surface(int num_vertices, const std::vector<IntrinsicEdge>& edges,
                               const std::vector<std::array<int, 3>>& signed_face_refs, const LoadOptions& options) {
  IntrinsicMesh m;
  m.num_vertices = num_vertices;
  m.edges = edges;
  m.faces.resize(signed_face_refs.size());
  for (std::size_t f = 0; f < signed_face_refs.size(); ++f)
    for (int i = 0; i < 3; ++i) {
      const int code = signed_face_refs[f][i];
      if (code < 0)
        throw Error(ErrorCode::index_out_of_range, "negative encoded edge ref " + std::to_string(code),
                    face_name(static_cast<long long>(f)));
      m.faces[f][i] = EdgeRef{code / 2, (code % 2) != 0};
    }
  std::vector<Surface> s = surfaces_from_intrinsic(m, options);
  if (s.size() != 1)
    throw Error(ErrorCode::usage, "the intrinsic complex has " + std::to_string(s.size()) +
                                      " connected components; use surfaces_from_intrinsic");
  return std::move(s.front());
}

}  // namespace pm
