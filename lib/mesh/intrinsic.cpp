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

std::vector<Surface> run(const IntrinsicMesh& m, const LoadOptions& options, Problems& problems, bool build) {
  const std::int64_t V = m.num_vertices;
  const std::int64_t E = static_cast<std::int64_t>(m.edges.size());
  const std::int64_t F = static_cast<std::int64_t>(m.faces.size());
  if (V < 0) throw Error(ErrorCode::usage, "negative vertex count");
  if (V > INT32_MAX || E > INT32_MAX || F > INT32_MAX / 3)
    throw Error(ErrorCode::count_too_large, "more than 2^31-1 vertices, edges or half-edges");
  if (F == 0) {
    problems.add(0, Error(ErrorCode::empty_file, "the intrinsic complex has no faces"));
    problems.end_stage();
    return {};
  }

  // ---- stage 1: edges, then faces
  std::vector<char> edge_ok(E, 1);
  for (std::int64_t e = 0; e < E; ++e) {
    const IntrinsicEdge& edge = m.edges[e];
    for (std::int64_t v : {edge.tail, edge.head})
      if (edge_ok[e] && (v < 0 || v >= V)) {
        problems.add(e, Error(ErrorCode::index_out_of_range,
                              "vertex " + std::to_string(v) + " is outside [0, " + std::to_string(V) + ")",
                              edge_name(e) + " (vertex index " + std::to_string(v) + ")"));
        edge_ok[e] = 0;
      }
    if (edge_ok[e] && !(edge.sq_length > 0 && std::isfinite(edge.sq_length))) {
      problems.add(e, Error(ErrorCode::invalid_length,
                            "squared length " + (edge.sq_length_text.empty() ? std::to_string(edge.sq_length) : edge.sq_length_text) +
                                " is not positive and finite",
                            edge_name(e)));
      edge_ok[e] = 0;
    }
  }
  std::vector<char> face_ok(F, 1);
  for (std::int64_t f = 0; f < F; ++f) {
    const auto& refs = m.faces[f];
    for (const EdgeRef& r : refs)
      if (face_ok[f] && (r.edge < 0 || r.edge >= E)) {
        problems.add(E + f, Error(ErrorCode::index_out_of_range,
                                  "edge ref " + ref_text(r) + " is outside [0, " + std::to_string(E) + ")",
                                  face_name(f) + " (edge ref " + ref_text(r) + ")"));
        face_ok[f] = 0;
      }
    if (!face_ok[f]) continue;
    for (const EdgeRef& r : refs) face_ok[f] &= edge_ok[r.edge];
    if (!face_ok[f]) continue;  // its edge was reported
    for (int i = 0; i < 3 && face_ok[f]; ++i) {
      const EdgeRef &r = refs[i], &s = refs[(i + 1) % 3];
      const auto& er = m.edges[r.edge];
      const auto& es = m.edges[s.edge];
      const std::int64_t end = r.reversed ? er.tail : er.head;
      const std::int64_t start = s.reversed ? es.head : es.tail;
      if (end != start) {
        problems.add(E + f, Error(ErrorCode::bad_token,
                                  "edge refs do not chain: ref " + ref_text(r) + " ends at vertex " + std::to_string(end) +
                                      " but the next ref " + ref_text(s) + " starts at vertex " + std::to_string(start),
                                  face_name(f)));
        face_ok[f] = 0;
      }
    }
  }
  problems.end_stage();

  // ---- stage 3: strict triangle inequality, exactly
  for (std::int64_t f = 0; f < F; ++f) {
    if (!face_ok[f]) continue;
    std::array<std::string_view, 3> text;
    std::array<double, 3> value;
    for (int i = 0; i < 3; ++i) {
      const IntrinsicEdge& e = m.edges[m.faces[f][i].edge];
      text[i] = e.sq_length_text;
      value[i] = e.sq_length;
    }
    if (!mesh_detail::strict_triangle_exact(text, value)) {
      problems.add(f, Error(ErrorCode::degenerate_face,
                            "the lengths of edges " + std::to_string(m.faces[f][0].edge) + ", " +
                                std::to_string(m.faces[f][1].edge) + ", " + std::to_string(m.faces[f][2].edge) +
                                " violate the strict triangle inequality",
                            face_name(f)));
      face_ok[f] = 0;
    }
  }
  problems.end_stage();

  // ---- stage 4: edges of more than two face sides
  {
    std::vector<int> uses(E, 0);
    for (std::int64_t f = 0; f < F; ++f)
      if (face_ok[f])
        for (const EdgeRef& r : m.faces[f]) ++uses[r.edge];
    for (std::int64_t e = 0; e < E; ++e)
      if (uses[e] > 2)
        problems.add(e, Error(ErrorCode::non_manifold_edge, "edge is used by " + std::to_string(uses[e]) + " face sides",
                              edge_name(e)));
    if (problems.collect())
      for (std::int64_t f = 0; f < F; ++f)
        if (face_ok[f])
          for (const EdgeRef& r : m.faces[f])
            if (uses[r.edge] > 2) face_ok[f] = 0;
    problems.end_stage();
  }

  // ---- compact: faces kept, edges used (file order), vertices used (increasing)
  std::vector<std::int64_t> input_face;
  for (std::int64_t f = 0; f < F; ++f)
    if (face_ok[f]) input_face.push_back(f);
  std::vector<int> edge_id(E, -1);
  std::vector<std::int64_t> input_edge;
  for (std::int64_t f : input_face)
    for (const EdgeRef& r : m.faces[f]) edge_id[r.edge] = 0;
  for (std::int64_t e = 0; e < E; ++e)
    if (edge_id[e] == 0) {
      edge_id[e] = static_cast<int>(input_edge.size());
      input_edge.push_back(e);
    }
  std::vector<std::int64_t> input_vertex;  // sorted; V may be large, so no V-sized array
  for (std::int64_t e : input_edge) {
    input_vertex.push_back(m.edges[e].tail);
    input_vertex.push_back(m.edges[e].head);
  }
  std::sort(input_vertex.begin(), input_vertex.end());
  input_vertex.erase(std::unique(input_vertex.begin(), input_vertex.end()), input_vertex.end());
  auto vertex_id = [&](std::int64_t v) {
    return static_cast<int>(std::lower_bound(input_vertex.begin(), input_vertex.end(), v) - input_vertex.begin());
  };
  std::vector<std::array<int, 2>> edge_ends(input_edge.size());
  for (std::size_t e = 0; e < input_edge.size(); ++e)
    edge_ends[e] = {vertex_id(m.edges[input_edge[e]].tail), vertex_id(m.edges[input_edge[e]].head)};
  std::vector<std::array<EdgeRef, 3>> faces(input_face.size());
  for (std::size_t f = 0; f < input_face.size(); ++f)
    for (int i = 0; i < 3; ++i) {
      const EdgeRef& r = m.faces[input_face[f]][i];
      faces[f][i] = EdgeRef{edge_id[r.edge], r.reversed};
    }
  const int NV = static_cast<int>(input_vertex.size());

  // ---- stage 5: vertex fans; stage 6: orientation
  Glued glued = glue(NV, edge_ends, faces);
  for (int v : mesh_detail::vertices_with_several_fans(glued.complex, glued.parallel))
    problems.add(v, Error(ErrorCode::non_manifold_vertex, "the faces around the vertex form more than one fan",
                          "vertex " + std::to_string(input_vertex[v])));
  problems.end_stage();
  mesh_detail::Orientation orientation = mesh_detail::orient_by_majority(glued.complex, glued.parallel);
  bool any_nonorientable = false;
  for (std::size_t comp = 0; comp < orientation.conflict_face.size(); ++comp) {
    const int g = orientation.conflict_face[comp];
    if (g < 0) continue;
    any_nonorientable = true;
    if (!options.allow_nonorientable)
      problems.add(static_cast<long long>(comp),
                   Error(ErrorCode::non_orientable,
                         "the complex is not orientable: propagating the orientation of its first face reaches face " +
                             std::to_string(input_face[g]) + " with both orientations",
                         face_name(input_face[g])));
  }
  problems.end_stage();
  if (!build || problems.any()) return {};

  // ---- build
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (orientation.flip[f]) {
      auto& r = faces[f];
      std::array<EdgeRef, 3> flipped = {EdgeRef{r[2].edge, !r[2].reversed}, EdgeRef{r[1].edge, !r[1].reversed},
                                        EdgeRef{r[0].edge, !r[0].reversed}};
      r = flipped;
    }
  Glued final_glue = glue(NV, edge_ends, faces);
  if (any_nonorientable)
    for (int h = 0; h < final_glue.complex.num_halfedges(); ++h)
      if (final_glue.parallel[h] && final_glue.complex.tail(h) == final_glue.complex.head(h))
        throw Error(ErrorCode::non_orientable,
                    "a loop edge glued with a twist cannot be represented by pm::Complex (whose parallel twins are "
                    "recognised by their tails)",
                    edge_name(input_edge[final_glue.complex.he_edge[h]]));
  Surface whole;
  whole.complex = std::move(final_glue.complex);
  whole.edge_sq_lengths.resize(input_edge.size());
  whole.edge_sq_length_text.resize(input_edge.size());
  for (std::size_t e = 0; e < input_edge.size(); ++e) {
    whole.edge_sq_lengths[e] = m.edges[input_edge[e]].sq_length;
    whole.edge_sq_length_text[e] = m.edges[input_edge[e]].sq_length_text;
  }
  whole.input_vertex = input_vertex;
  whole.input_face = input_face;
  std::vector<std::string> file_notes;
  if (NV < V)
    file_notes.push_back("dropped " + std::to_string(V - NV) + " unreferenced vertices");
  if (static_cast<std::int64_t>(input_edge.size()) < E) {
    std::vector<long long> unused;
    for (std::int64_t e = 0; e < E; ++e)
      if (edge_id[e] < 0) unused.push_back(e);
    file_notes.push_back("dropped " + std::to_string(unused.size()) + " edges used by no face (input edges " +
                         mesh_detail::list_numbers(unused) + ")");
  }
  std::vector<std::vector<int>> comps = connected_components(whole.complex);
  std::vector<Surface> out;
  for (const auto& comp_faces : comps) {
    Surface s = comps.size() == 1 ? std::move(whole) : restrict_to_faces(whole, comp_faces);
    s.notes = file_notes;
    const int bfs_comp = orientation.component_of_face[comp_faces[0]];
    s.complex.orientable = orientation.conflict_face[bfs_comp] < 0;
    if (!s.complex.orientable)
      s.notes.push_back("non-orientable complex kept (allow_nonorientable): only homology is meaningful");
    const auto& flipped = orientation.flipped[bfs_comp];
    if (!flipped.empty()) {
      std::vector<long long> inputs;
      for (int f : flipped) inputs.push_back(input_face[f]);
      s.notes.push_back("reoriented " + std::to_string(inputs.size()) + " faces (input faces " +
                        mesh_detail::list_numbers(inputs) + ") to agree with the majority of their component");
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

std::vector<Surface> surfaces_from_intrinsic(const IntrinsicMesh& mesh, const LoadOptions& options) {
  Problems problems(false);
  return run(mesh, options, problems, true);
}

std::vector<Error> validate_all(const IntrinsicMesh& mesh, const LoadOptions& options) {
  Problems problems(true);
  run(mesh, options, problems, false);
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
