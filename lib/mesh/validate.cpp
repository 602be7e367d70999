// Validation of embedded polygon meshes into per-component Surfaces (stage order: load.hpp).
#include <algorithm>
#include <cmath>

#include "mesh/exact_geometry.hpp"
#include "mesh/load.hpp"
#include "mesh/surface_checks.hpp"

namespace pm {

namespace {

using mesh_detail::Problems;

std::string face_name(long long f) { return "face " + std::to_string(f); }
std::string vertex_name(long long v) { return "vertex " + std::to_string(v); }

struct Triangles {
  std::vector<std::array<int, 3>> corners;  // input vertex indices
  std::vector<int> input_face;
  void keep_if(const std::vector<char>& keep) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < corners.size(); ++i)
      if (keep[i]) {
        corners[w] = corners[i];
        input_face[w] = input_face[i];
        ++w;
      }
    corners.resize(w);
    input_face.resize(w);
  }
};

// Runs every stage; returns surfaces only when `problems` stays empty and build is requested.
std::vector<Surface> run(const PolygonMesh& m, const LoadOptions& options, Problems& problems, bool build) {
  const std::int64_t V = static_cast<std::int64_t>(m.positions.size());
  const std::int64_t F = m.num_faces();
  if (!m.position_text.empty() && static_cast<std::int64_t>(m.position_text.size()) != V)
    throw Error(ErrorCode::usage, "position_text must be empty or have one entry per vertex");
  if (F <= 0 || m.face_start.back() != static_cast<std::int64_t>(m.face_vertices.size())) {
    if (F < 0 || m.face_start.back() != static_cast<std::int64_t>(m.face_vertices.size()))
      throw Error(ErrorCode::usage, "face_start must begin with 0 and end with face_vertices.size()");
    problems.add(0, Error(ErrorCode::empty_file, "the mesh has no faces"));
    problems.end_stage();
    return {};
  }
  if (V > INT32_MAX || F > INT32_MAX) throw Error(ErrorCode::count_too_large, "more than 2^31-1 vertices or faces");

  // ---- stage 1: per face
  Triangles tris;
  tris.corners.reserve(F);
  tris.input_face.reserve(F);
  long long triangulated = 0;
  std::vector<std::int64_t> sorted;
  for (std::int64_t f = 0; f < F; ++f) {
    const std::int64_t b = m.face_start[f], e = m.face_start[f + 1];
    const std::int64_t k = e - b;
    bool ok = true;
    for (std::int64_t i = b; i < e && ok; ++i)
      if (m.face_vertices[i] < 0 || m.face_vertices[i] >= V) {
        problems.add(f, Error(ErrorCode::index_out_of_range,
                              "vertex index " + std::to_string(m.face_vertices[i]) + " (0-based) is outside [0, " +
                                  std::to_string(V) + ")",
                              face_name(f) + " (vertex index " + std::to_string(m.face_vertices[i]) + ")"));
        ok = false;
      }
    if (ok && (k < 3 || (k > 3 && !options.triangulate))) {
      problems.add(f, Error(ErrorCode::non_triangular_face,
                            "face has " + std::to_string(k) + " corners" +
                                (k > 3 ? " (LoadOptions::triangulate / --triangulate fan-triangulates it)" : ""),
                            face_name(f)));
      ok = false;
    }
    if (ok) {
      sorted.assign(m.face_vertices.begin() + b, m.face_vertices.begin() + e);
      std::sort(sorted.begin(), sorted.end());
      auto rep = std::adjacent_find(sorted.begin(), sorted.end());
      if (rep != sorted.end()) {
        problems.add(f, Error(ErrorCode::repeated_index, "vertex " + std::to_string(*rep) + " occurs twice in the face",
                              face_name(f)));
        ok = false;
      }
    }
    if (!ok) continue;
    for (std::int64_t i = 1; i + 1 < k; ++i) {
      tris.corners.push_back({static_cast<int>(m.face_vertices[b]), static_cast<int>(m.face_vertices[b + i]),
                              static_cast<int>(m.face_vertices[b + i + 1])});
      tris.input_face.push_back(static_cast<int>(f));
    }
    if (k > 3) ++triangulated;
  }
  problems.end_stage();

  // ---- stage 2: coordinates of the vertices in use
  {
    std::vector<char> used(V, 0), bad(V, 0);
    for (const auto& t : tris.corners)
      for (int v : t) used[v] = 1;
    bool any = false;
    for (std::int64_t v = 0; v < V; ++v) {
      if (!used[v]) continue;
      const auto& p = m.positions[v];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
        std::string shown;
        for (int k = 0; k < 3; ++k)
          shown += (k ? " " : "") + (m.position_text.empty() ? std::to_string(p[k]) : m.position_text[v][k]);
        problems.add(v, Error(ErrorCode::non_finite_coordinate, "coordinates (" + shown + ") are not all finite",
                              vertex_name(v)));
        bad[v] = 1;
        any = true;
      }
    }
    problems.end_stage();
    if (any) {
      std::vector<char> keep(tris.corners.size(), 1);
      for (std::size_t i = 0; i < keep.size(); ++i)
        for (int v : tris.corners[i]) keep[i] &= !bad[v];
      tris.keep_if(keep);
    }
  }

  // ---- stage 3: zero-area faces (exact collinearity)
  {
    std::vector<char> keep(tris.corners.size(), 1);
    for (std::size_t i = 0; i < keep.size(); ++i) {
      const auto& t = tris.corners[i];
      if (mesh_detail::collinear_exact(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]])) {
        problems.add(tris.input_face[i],
                     Error(ErrorCode::degenerate_face,
                           "zero area: corners " + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
                               std::to_string(t[2]) + " are collinear (exactly, in the double coordinates)",
                           face_name(tris.input_face[i])));
        keep[i] = 0;
      }
    }
    problems.end_stage();
    tris.keep_if(keep);
  }

  // ---- stage 4: duplicate faces, then edges of more than two faces
  {
    const std::size_t T = tris.corners.size();
    std::vector<char> keep(T, 1);
    struct Key {
      std::array<int, 3> v;
      int t;
    };
    std::vector<Key> keys(T);
    for (std::size_t i = 0; i < T; ++i) {
      keys[i] = {tris.corners[i], static_cast<int>(i)};
      std::sort(keys[i].v.begin(), keys[i].v.end());
    }
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.v != b.v ? a.v < b.v : a.t < b.t; });
    for (std::size_t i = 1; i < T; ++i)
      if (keys[i].v == keys[i - 1].v) {
        // report against the first face of the run
        std::size_t first = i - 1;
        while (first > 0 && keys[first - 1].v == keys[i].v) --first;
        const int a = tris.input_face[keys[first].t], b = tris.input_face[keys[i].t];
        if (a != b)
          problems.add(2LL * b, Error(ErrorCode::duplicate_face,
                                      "faces " + std::to_string(a) + " and " + std::to_string(b) +
                                          " have the same vertices",
                                      face_name(a) + " and " + face_name(b)));
        keep[keys[i].t] = 0;
      }
    std::vector<Key>().swap(keys);
    // Edges, over all faces (a duplicate face counts: it is one more face on each of its edges).
    std::vector<std::pair<std::uint64_t, int>> half;  // (undirected key, half-edge 3t+i)
    half.reserve(3 * T);
    for (std::size_t t = 0; t < T; ++t) {
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t a = tris.corners[t][i], b = tris.corners[t][(i + 1) % 3];
        const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
        half.emplace_back(key, static_cast<int>(3 * t + i));
      }
    }
    std::sort(half.begin(), half.end());
    for (std::size_t i = 0; i < half.size();) {
      std::size_t j = i;
      while (j < half.size() && half[j].first == half[i].first) ++j;
      if (j - i > 2) {
        const std::uint64_t key = half[i].first;
        std::vector<long long> faces;
        for (std::size_t k = i; k < j; ++k) faces.push_back(tris.input_face[half[k].second / 3]);
        const int third = half[i + 2].second / 3;
        problems.add(2LL * tris.input_face[third] + 1,
                     Error(ErrorCode::non_manifold_edge,
                           "edge shared by " + std::to_string(j - i) + " faces (" + mesh_detail::list_numbers(faces) + ")",
                           "edge (" + std::to_string(key >> 32) + ", " + std::to_string(key & 0xffffffffu) + ")"));
        if (problems.collect())
          for (std::size_t k = i; k < j; ++k) keep[half[k].second / 3] = 0;
      }
      i = j;
    }
    problems.end_stage();
    tris.keep_if(keep);
  }

  // ---- compact the vertices in use; input_vertex maps back
  std::vector<int> new_id(V, -1);
  std::vector<std::int64_t> input_vertex;
  for (const auto& t : tris.corners)
    for (int v : t) new_id[v] = 0;
  for (std::int64_t v = 0; v < V; ++v)
    if (new_id[v] == 0) {
      new_id[v] = static_cast<int>(input_vertex.size());
      input_vertex.push_back(v);
    }
  const int NV = static_cast<int>(input_vertex.size());
  std::vector<std::array<int, 3>>& faces = tris.corners;
  for (auto& t : faces)
    for (int& v : t) v = new_id[v];
  std::vector<long long> dropped;
  for (std::int64_t v = 0; v < V; ++v)
    if (new_id[v] < 0) dropped.push_back(v);
  std::vector<int>().swap(new_id);

  // ---- stage 5: vertex fans; stage 6: orientation
  Complex glued = build_complex(NV, faces, true);
  std::vector<char> parallel(glued.num_halfedges(), 0);
  for (int h = 0; h < glued.num_halfedges(); ++h) {
    const int t = glued.he_twin[h];
    parallel[h] = t >= 0 && glued.tail(t) == glued.tail(h);
  }
  for (int v : mesh_detail::vertices_with_several_fans(glued, parallel))
    problems.add(v, Error(ErrorCode::non_manifold_vertex,
                          "the faces around the vertex form more than one fan (surfaces touching at a point)",
                          vertex_name(input_vertex[v])));
  problems.end_stage();
  mesh_detail::Orientation orientation = mesh_detail::orient_by_majority(glued, parallel);
  bool any_nonorientable = false;
  for (std::size_t comp = 0; comp < orientation.conflict_face.size(); ++comp) {
    const int g = orientation.conflict_face[comp];
    if (g < 0) continue;
    any_nonorientable = true;
    if (!options.allow_nonorientable) {
      problems.add(static_cast<long long>(comp),
                   Error(ErrorCode::non_orientable,
                         "the surface is not orientable: propagating the orientation of its first face reaches face " +
                             std::to_string(tris.input_face[g]) + " with both orientations (allow_nonorientable / "
                             "--allow-nonorientable keeps it for homology)",
                         face_name(tris.input_face[g])));
    }
  }
  problems.end_stage();
  if (!build || problems.any()) return {};

  // ---- build: reorient, glue, split into components
  std::vector<std::string> file_notes = m.notes;
  if (triangulated)
    file_notes.push_back("triangulated " + std::to_string(triangulated) + " non-triangular faces by fans from their first corner");
  if (!dropped.empty())
    file_notes.push_back("dropped " + std::to_string(dropped.size()) + " unreferenced vertices (input vertices " +
                         mesh_detail::list_numbers(dropped) + ")");
  bool any_flip = false;
  for (std::size_t t = 0; t < faces.size(); ++t)
    if (orientation.flip[t]) {
      std::swap(faces[t][1], faces[t][2]);
      any_flip = true;
    }
  Surface whole;
  whole.complex = (any_flip || any_nonorientable) ? build_complex(NV, faces, any_nonorientable) : std::move(glued);
  std::vector<std::array<int, 3>>().swap(faces);
  whole.positions.resize(NV);
  if (!m.position_text.empty()) whole.position_text.resize(NV);
  for (int v = 0; v < NV; ++v) {
    whole.positions[v] = m.positions[input_vertex[v]];
    if (!m.position_text.empty()) whole.position_text[v] = m.position_text[input_vertex[v]];
  }
  whole.input_vertex = std::move(input_vertex);
  whole.input_face.assign(tris.input_face.begin(), tris.input_face.end());

  std::vector<std::vector<int>> comps = connected_components(whole.complex);
  std::vector<Surface> out;
  out.reserve(comps.size());
  for (const auto& comp_faces : comps) {
    Surface s = comps.size() == 1 ? std::move(whole) : restrict_to_faces(whole, comp_faces);
    s.notes = file_notes;
    const int bfs_comp = orientation.component_of_face[comp_faces[0]];
    if (orientation.conflict_face[bfs_comp] >= 0) {
      s.complex.orientable = false;
      s.notes.push_back("non-orientable surface kept (allow_nonorientable): only homology is meaningful");
    } else {
      s.complex.orientable = true;
    }
    const auto& flipped = orientation.flipped[bfs_comp];
    if (!flipped.empty()) {
      std::vector<long long> input_faces;
      for (int t : flipped) input_faces.push_back(tris.input_face[t]);
      input_faces.erase(std::unique(input_faces.begin(), input_faces.end()), input_faces.end());
      s.notes.push_back("reoriented " + std::to_string(input_faces.size()) + " faces (input faces " +
                        mesh_detail::list_numbers(input_faces) + ") to agree with the majority of their component");
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

std::vector<Surface> surfaces_from_polygons(const PolygonMesh& mesh, const LoadOptions& options) {
  Problems problems(false);
  return run(mesh, options, problems, true);
}

std::vector<Error> validate_all(const PolygonMesh& mesh, const LoadOptions& options) {
  Problems problems(true);
  run(mesh, options, problems, false);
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
  return surfaces_from_polygons(m, options);
}

}  // namespace pm
