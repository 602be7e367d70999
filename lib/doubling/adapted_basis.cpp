#include "doubling/adapted_basis.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <string>

#include "core/error.hpp"

namespace pm {

Complex input_copy(const DoubledSurface& d) {
  const Complex& dc = d.surface.complex;
  int F = 0, V = 0, E = 0;
  for (int s : d.face_sheet) F += s == 0;
  for (int s : d.vertex_sheet) V += s == 0;
  for (int s : d.edge_sheet) E += s == 0;
  Complex c;
  c.num_vertices = V;
  c.he_vertex.assign(dc.he_vertex.begin(), dc.he_vertex.begin() + 3 * F);
  c.he_edge.assign(dc.he_edge.begin(), dc.he_edge.begin() + 3 * F);
  c.he_twin.resize(3 * F);
  for (int h = 0; h < 3 * F; ++h) c.he_twin[h] = dc.he_twin[h] < 3 * F ? dc.he_twin[h] : -1;
  c.edge_halfedge.assign(dc.edge_halfedge.begin(), dc.edge_halfedge.begin() + E);
  return c;
}

std::vector<Walk> adapted_cycles_genus0(const DoubledSurface& d) {
  if (d.input_genus != 0)
    throw Error(ErrorCode::usage, "adapted_cycles_genus0 needs a genus-0 input (got genus " +
                                      std::to_string(d.input_genus) + ")");
  const Complex& dc = d.surface.complex;
  const Complex copy = input_copy(d);
  const auto loops = boundary_loop_halfedges(copy);
  const int k = static_cast<int>(loops.size());
  std::vector<Walk> a_cycles, b_cycles;
  if (k <= 1) return {};

  for (int i = 0; i + 1 < k; ++i) {
    Walk walk;
    for (int h : loops[i]) walk.push_back(WalkStep{dc.he_edge[h], dc.sign(h)});
    a_cycles.push_back(std::move(walk));
  }

  // Sheet-0 graph: edges of the input copy, traversable both ways.
  const int V = copy.num_vertices, E = copy.num_edges();
  std::vector<int> start(V + 1, 0), incident(2 * E);
  for (int e = 0; e < E; ++e) {
    ++start[copy.edge_tail(e) + 1];
    ++start[copy.edge_head(e) + 1];
  }
  for (int v = 0; v < V; ++v) start[v + 1] += start[v];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int e = 0; e < E; ++e) {
      incident[fill[copy.edge_tail(e)]++] = e;
      incident[fill[copy.edge_head(e)]++] = e;
    }
  }
  std::vector<int> loop_of(V, -1);
  for (int i = 0; i < k; ++i)
    for (int h : loops[i]) loop_of[copy.tail(h)] = i;

  for (int i = 0; i + 1 < k; ++i) {
    // Multi-source Dijkstra from L_i to the first vertex of L_{k-1} popped.
    std::vector<double> dist(V, INFINITY);
    std::vector<WalkStep> parent_step(V, WalkStep{-1, 0});  // step arriving at v
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int h : loops[i]) {
      dist[copy.tail(h)] = 0;
      queue.emplace(0.0, copy.tail(h));
    }
    int target = -1;
    while (!queue.empty()) {
      auto [du, u] = queue.top();
      queue.pop();
      if (du > dist[u]) continue;
      if (loop_of[u] == k - 1) {
        target = u;
        break;
      }
      for (int j = start[u]; j < start[u + 1]; ++j) {
        int e = incident[j];
        int dir = copy.edge_tail(e) == u ? 1 : -1;
        int w = dir > 0 ? copy.edge_head(e) : copy.edge_tail(e);
        double nd = du + std::sqrt(d.surface.edge_sq_lengths[e]);
        if (nd < dist[w]) {
          dist[w] = nd;
          parent_step[w] = WalkStep{e, dir};
          queue.emplace(nd, w);
        }
      }
    }
    if (target < 0) throw Error(ErrorCode::internal, "adapted_cycles_genus0: boundary loops not connected");
    Walk path;  // P_i from L_i to target
    for (int v = target; dist[v] > 0;) {
      const WalkStep step = parent_step[v];
      path.push_back(step);
      v = step.dir > 0 ? copy.edge_tail(step.edge) : copy.edge_head(step.edge);
    }
    std::reverse(path.begin(), path.end());
    Walk walk = path;
    const Walk back = reversed_walk(mirror_walk(d, path));
    walk.insert(walk.end(), back.begin(), back.end());
    b_cycles.push_back(std::move(walk));
  }
  std::vector<Walk> out = std::move(a_cycles);
  for (auto& b : b_cycles) out.push_back(std::move(b));
  return out;
}

}  // namespace pm
