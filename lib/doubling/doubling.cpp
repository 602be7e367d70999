#include "doubling/doubling.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace pm {

namespace {

std::string vertex_name(const std::vector<std::int64_t>& input_vertex, int v) {
  std::int64_t shown = input_vertex.empty() ? v : input_vertex[v];
  return "vertex " + std::to_string(shown);
}

/// outgoing[v] = the boundary half-edge leaving v, or -1; throws on a pinched boundary vertex.
std::vector<int> outgoing_boundary_halfedge(const Complex& c,
                                            const std::vector<std::int64_t>& input_vertex) {
  std::vector<int> outgoing(c.num_vertices, -1);
  for (int h = 0; h < c.num_halfedges(); ++h) {
    if (c.he_twin[h] >= 0) continue;
    int v = c.tail(h);
    if (outgoing[v] >= 0)
      throw Error(ErrorCode::boundary_not_simple,
                  "the boundary is not a set of simple loops: a boundary vertex with more than two "
                  "boundary edges (pinched boundary)",
                  vertex_name(input_vertex, v));
    outgoing[v] = h;
  }
  return outgoing;
}

std::vector<std::vector<int>> loops_as_halfedges(const Complex& c,
                                                 const std::vector<std::int64_t>& input_vertex) {
  std::vector<int> outgoing = outgoing_boundary_halfedge(c, input_vertex);
  std::vector<char> visited(c.num_halfedges(), 0);
  std::vector<std::vector<int>> loops;
  // Vertices in increasing order: the first unvisited boundary vertex met is its loop's smallest.
  for (int v = 0; v < c.num_vertices; ++v) {
    int start = outgoing[v];
    if (start < 0 || visited[start]) continue;
    std::vector<int> loop;
    for (int h = start; !visited[h];) {
      visited[h] = 1;
      loop.push_back(h);
      h = outgoing[c.head(h)];
      if (h < 0)  // a boundary half-edge whose head has no outgoing one: not a manifold boundary
        throw Error(ErrorCode::boundary_not_simple, "a boundary path does not close up",
                    vertex_name(input_vertex, c.head(loop.back())));
    }
    if (loop.front() != start || c.head(loop.back()) != v)
      throw Error(ErrorCode::boundary_not_simple, "a boundary path does not close up",
                  vertex_name(input_vertex, v));
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace

std::vector<std::vector<int>> boundary_loop_halfedges(
    const Complex& complex, const std::vector<std::int64_t>& input_vertex) {
  return loops_as_halfedges(complex, input_vertex);
}

std::vector<std::vector<int>> boundary_loops(const Complex& complex) {
  std::vector<std::vector<int>> out;
  for (const auto& loop : loops_as_halfedges(complex, {})) {
    std::vector<int> vertices;
    for (int h : loop) vertices.push_back(complex.tail(h));
    out.push_back(std::move(vertices));
  }
  return out;
}

DoubledSurface double_surface(const Surface& open_surface) {
  const Complex& c = open_surface.complex;
  const int V = c.num_vertices, E = c.num_edges(), F = c.num_faces(), H = c.num_halfedges();
  if (!c.orientable)
    throw Error(ErrorCode::usage, "double_surface needs an orientable surface");
  if (F == 0) throw Error(ErrorCode::usage, "double_surface: empty surface");
  if (connected_components(c).size() != 1)
    throw Error(ErrorCode::usage, "double_surface needs a connected surface (double each component)");
  {
    std::vector<char> used(V, 0);
    for (int h = 0; h < H; ++h) used[c.tail(h)] = 1;
    for (int v = 0; v < V; ++v)
      if (!used[v])
        throw Error(ErrorCode::usage, "double_surface: a vertex in no face",
                    vertex_name(open_surface.input_vertex, v));
  }
  const auto loops = loops_as_halfedges(c, open_surface.input_vertex);
  if (loops.empty())
    throw Error(ErrorCode::usage,
                "double_surface needs an open surface; this one is closed (use it as it is)");

  std::vector<char> on_boundary(V, 0);
  for (const auto& loop : loops)
    for (int h : loop) on_boundary[c.tail(h)] = 1;

  DoubledSurface d;
  // Vertices.
  d.vertex_origin.resize(V);
  d.vertex_sheet.assign(V, 0);
  d.vertex_involution.resize(V);
  for (int v = 0; v < V; ++v) {
    d.vertex_origin[v] = v;
    if (on_boundary[v]) {
      d.vertex_involution[v] = v;
    } else {
      int mirror = static_cast<int>(d.vertex_origin.size());
      d.vertex_involution[v] = mirror;
      d.vertex_origin.push_back(v);
      d.vertex_sheet.push_back(1);
      d.vertex_involution.push_back(v);
    }
  }
  const int V2 = static_cast<int>(d.vertex_origin.size());

  // Half-edges and faces.
  const int F2 = 2 * F, H2 = 2 * H;
  auto mu = [&](int h) { return h < H ? 3 * (F + h / 3) + (2 - h % 3) : 3 * (h / 3 - F) + (2 - h % 3); };
  Complex& dc = d.surface.complex;
  dc.num_vertices = V2;
  dc.orientable = true;
  dc.he_vertex.resize(H2);
  dc.he_twin.resize(H2);
  dc.he_edge.assign(H2, -1);
  d.halfedge_involution.resize(H2);
  for (int h = 0; h < H; ++h) {
    int m = mu(h);
    d.halfedge_involution[h] = m;
    d.halfedge_involution[m] = h;
    dc.he_vertex[h] = c.tail(h);
    dc.he_vertex[m] = d.vertex_involution[c.head(h)];  // μ(h) runs from ι(head h) to ι(tail h)
    int t = c.he_twin[h];
    if (t >= 0) {
      dc.he_twin[h] = t;
      dc.he_twin[m] = mu(t);
    } else {
      dc.he_twin[h] = m;
      dc.he_twin[m] = h;
    }
  }
  d.face_origin.resize(F2);
  d.face_sheet.resize(F2);
  d.face_involution.resize(F2);
  for (int f = 0; f < F; ++f) {
    d.face_origin[f] = d.face_origin[F + f] = f;
    d.face_sheet[f] = 0;
    d.face_sheet[F + f] = 1;
    d.face_involution[f] = F + f;
    d.face_involution[F + f] = f;
  }

  // Edges.
  d.edge_origin.resize(E);
  d.edge_sheet.assign(E, 0);
  d.edge_involution.resize(E);
  dc.edge_halfedge.resize(E);
  for (int e = 0; e < E; ++e) {
    int h = c.edge_halfedge[e];
    d.edge_origin[e] = e;
    dc.edge_halfedge[e] = h;
    dc.he_edge[h] = e;
    int t = c.he_twin[h];
    if (t < 0) {
      d.edge_involution[e] = e;
      dc.he_edge[mu(h)] = e;
    } else {
      dc.he_edge[t] = e;
      int mirror = static_cast<int>(d.edge_origin.size());
      d.edge_involution[e] = mirror;
      d.edge_origin.push_back(e);
      d.edge_sheet.push_back(1);
      d.edge_involution.push_back(e);
      dc.edge_halfedge.push_back(mu(t));  // runs ι(tail e) -> ι(head e)
      dc.he_edge[mu(t)] = mirror;
      dc.he_edge[mu(h)] = mirror;
    }
  }
  const int E2 = static_cast<int>(d.edge_origin.size());
  d.edge_involution_sign.resize(E2);
  for (int e = 0; e < E2; ++e) {
    int image = d.edge_involution[e];
    bool along = dc.edge_tail(image) == d.vertex_involution[dc.edge_tail(e)] &&
                 dc.edge_head(image) == d.vertex_involution[dc.edge_head(e)];
    bool against = dc.edge_tail(image) == d.vertex_involution[dc.edge_head(e)] &&
                   dc.edge_head(image) == d.vertex_involution[dc.edge_tail(e)];
    // Both can hold for a loop edge; the half-edge construction makes `along` the truth.
    if (!along && !against) throw Error(ErrorCode::internal, "edge involution inconsistent", "edge " + std::to_string(e));
    d.edge_involution_sign[e] = along ? 1 : -1;
  }
  dc.check_invariants();

  // Geometry: intrinsic, squared length of e = squared length of edge_origin[e] of the input.
  d.surface.edge_sq_lengths = pull_back_edge_values(d, open_surface.squared_lengths_double());
  if (!open_surface.embedded() && !open_surface.edge_sq_length_text.empty())
    d.surface.edge_sq_length_text = pull_back_edge_values(d, open_surface.edge_sq_length_text);
  if (!open_surface.input_vertex.empty())
    for (int v : d.vertex_origin) d.surface.input_vertex.push_back(open_surface.input_vertex[v]);
  if (!open_surface.input_face.empty())
    for (int f : d.face_origin) d.surface.input_face.push_back(open_surface.input_face[f]);
  d.surface.notes = open_surface.notes;

  // Topology: χ(M) = 2 - 2g - k, χ(double) = 2χ(M) (proofs/doubling.md, Theorem 3).
  const int k = static_cast<int>(loops.size());
  const int chi = c.euler_characteristic();
  if ((2 - k - chi) % 2 != 0 || 2 - k - chi < 0)
    throw Error(ErrorCode::internal, "Euler characteristic inconsistent with a surface with boundary");
  d.input_genus = (2 - k - chi) / 2;
  d.boundary_loops = k;
  d.double_genus = 2 * d.input_genus + k - 1;
  if (dc.euler_characteristic() != 2 - 2 * d.double_genus)
    throw Error(ErrorCode::internal, "double has the wrong Euler characteristic");
  d.surface.notes.push_back("doubled along " + std::to_string(k) + " boundary loop(s): genus " +
                            std::to_string(d.input_genus) + " with boundary -> closed genus " +
                            std::to_string(d.double_genus));
  return d;
}

std::vector<std::int64_t> mirror_chain(const DoubledSurface& d,
                                       const std::vector<std::int64_t>& edge_chain) {
  if (edge_chain.size() != d.edge_involution.size())
    throw Error(ErrorCode::usage, "mirror_chain: chain size differs from the double's edge count");
  std::vector<std::int64_t> out(edge_chain.size(), 0);
  for (size_t e = 0; e < edge_chain.size(); ++e)
    out[d.edge_involution[e]] += d.edge_involution_sign[e] * edge_chain[e];
  return out;
}

Walk mirror_walk(const DoubledSurface& d, const Walk& walk) {
  Walk out;
  out.reserve(walk.size());
  for (auto [e, s] : walk) {
    if (e < 0 || e >= static_cast<int>(d.edge_involution.size()) || (s != 1 && s != -1))
      throw Error(ErrorCode::usage, "mirror_walk: bad step", "edge " + std::to_string(e));
    out.push_back(WalkStep{d.edge_involution[e], s * d.edge_involution_sign[e]});
  }
  return out;
}

std::vector<int> mirror_vertices(const DoubledSurface& d, const std::vector<int>& vertices) {
  std::vector<int> out;
  out.reserve(vertices.size());
  for (int v : vertices) out.push_back(d.vertex_involution[v]);
  return out;
}

}  // namespace pm
