#include "doubling/punch.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <queue>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "doubling/doubling.hpp"
#include "core/union_find.hpp"

namespace pm {

namespace {

double distance(const std::array<double, 3>& p, const std::array<double, 3>& q) {
  double s = 0;
  for (int k = 0; k < 3; ++k) s += (p[k] - q[k]) * (p[k] - q[k]);
  return std::sqrt(s);
}

/// Vertices at distance < radius from `center` along edges (Dijkstra, pruned at radius).
std::vector<int> geodesic_ball(const Surface& s, const std::vector<int>& adjacency_start,
                               const std::vector<int>& adjacency, int center, double radius,
                               std::vector<double>& dist_scratch) {
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::vector<int> reached;
  dist_scratch[center] = 0;
  reached.push_back(center);
  queue.emplace(0.0, center);
  std::vector<int> ball;
  while (!queue.empty()) {
    auto [d, v] = queue.top();
    queue.pop();
    if (d > dist_scratch[v]) continue;
    ball.push_back(v);
    for (int i = adjacency_start[v]; i < adjacency_start[v + 1]; ++i) {
      int w = adjacency[i];
      double nd = d + distance(s.positions[v], s.positions[w]);
      if (nd >= radius || nd >= dist_scratch[w]) continue;
      if (std::isinf(dist_scratch[w])) reached.push_back(w);
      dist_scratch[w] = nd;
      queue.emplace(nd, w);
    }
  }
  for (int v : reached) dist_scratch[v] = INFINITY;
  std::sort(ball.begin(), ball.end());
  return ball;
}

}  // namespace

Surface punch_holes(const Surface& s, const std::vector<int>& center_vertices, double radius,
                    bool geodesic) {
  const Complex& c = s.complex;
  const int V = c.num_vertices, F = c.num_faces(), H = c.num_halfedges();
  if (!s.embedded()) throw Error(ErrorCode::usage, "punch_holes needs an embedded surface (vertex positions)");
  if (!(radius > 0) || !std::isfinite(radius))
    throw Error(ErrorCode::usage, "punch_holes: the radius must be positive and finite");
  if (!c.orientable) throw Error(ErrorCode::usage, "punch_holes needs an orientable surface");
  auto input_number = [&](int v) -> std::int64_t { return s.input_vertex.empty() ? v : s.input_vertex[v]; };
  auto name = [&](int v) { return "vertex " + std::to_string(input_number(v)); };

  // Centers: input numbering -> complex vertices, deduplicated, increasing.
  std::vector<std::pair<std::int64_t, int>> by_input(V);
  for (int v = 0; v < V; ++v) by_input[v] = {input_number(v), v};
  std::sort(by_input.begin(), by_input.end());
  std::vector<int> centers;
  for (int x : center_vertices) {
    auto it = std::lower_bound(by_input.begin(), by_input.end(), std::pair<std::int64_t, int>(x, -1));
    if (it == by_input.end() || it->first != x)
      throw Error(ErrorCode::usage, "punch_holes: no such center vertex in this surface", ErrorElement::vertex(x));
    centers.push_back(it->second);
  }
  std::sort(centers.begin(), centers.end());
  centers.erase(std::unique(centers.begin(), centers.end()), centers.end());
  if (centers.empty()) return s;

  // Faces incident to each vertex (CSR), and vertex neighbours for Dijkstra.
  std::vector<int> vf_start(V + 1, 0), vf(H);
  for (int h = 0; h < H; ++h) ++vf_start[c.tail(h) + 1];
  for (int v = 0; v < V; ++v) vf_start[v + 1] += vf_start[v];
  std::vector<int> outgoing(H);  // half-edges by tail vertex
  {
    std::vector<int> fill(vf_start.begin(), vf_start.end() - 1);
    for (int h = 0; h < H; ++h) outgoing[fill[c.tail(h)]++] = h;
    for (int i = 0; i < H; ++i) vf[i] = Complex::face(outgoing[i]);
  }
  for (int center : centers)
    if (vf_start[center] == vf_start[center + 1])
      throw Error(ErrorCode::usage, "punch_holes: the center vertex is in no face", name(center));
  std::vector<char> on_boundary(V, 0);
  for (int h = 0; h < H; ++h)
    if (c.he_twin[h] < 0) on_boundary[c.tail(h)] = on_boundary[c.head(h)] = 1;

  // Balls and the faces they remove.
  std::vector<char> removed(F, 0);
  std::vector<int> ball_center(F, -1);  // the first center whose ball removed the face
  {
    std::vector<int> adj_start, adj;
    std::vector<double> dist;
    if (geodesic) {
      adj_start.assign(V + 1, 0);
      for (int h = 0; h < H; ++h) {
        ++adj_start[c.tail(h) + 1];
        ++adj_start[c.head(h) + 1];
      }
      for (int v = 0; v < V; ++v) adj_start[v + 1] += adj_start[v];
      adj.resize(2 * H);
      std::vector<int> fill(adj_start.begin(), adj_start.end() - 1);
      for (int h = 0; h < H; ++h) {
        adj[fill[c.tail(h)]++] = c.head(h);
        adj[fill[c.head(h)]++] = c.tail(h);
      }
      dist.assign(V, INFINITY);
    }
    for (int center : centers) {
      std::vector<int> ball;
      if (geodesic) {
        ball = geodesic_ball(s, adj_start, adj, center, radius, dist);
      } else {
        for (int v = 0; v < V; ++v)
          if (distance(s.positions[v], s.positions[center]) < radius) ball.push_back(v);
      }
      for (int v : ball)
        for (int i = vf_start[v]; i < vf_start[v + 1]; ++i)
          if (!removed[vf[i]]) {
            removed[vf[i]] = 1;
            ball_center[vf[i]] = center;
          }
    }
  }
  const int removed_by_balls = static_cast<int>(std::count(removed.begin(), removed.end(), 1));

  // Cleanup: at a vertex with several fans of kept faces, keep only the largest fan.
  std::vector<char> candidate(V, 0);
  for (int f = 0; f < F; ++f)
    if (removed[f])
      for (int i = 0; i < 3; ++i) candidate[c.tail(3 * f + i)] = 1;
  int removed_by_cleanup = 0;
  std::vector<char> visited(H, 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (int v = 0; v < V; ++v) {
      if (!candidate[v]) continue;
      candidate[v] = 0;
      // Outgoing half-edges of kept faces at v; rotation h -> twin(prev(h)).
      std::vector<int> out;
      for (int i = vf_start[v]; i < vf_start[v + 1]; ++i)
        if (!removed[Complex::face(outgoing[i])]) out.push_back(outgoing[i]);
      if (out.size() <= 1) continue;
      auto rotate = [&](int h) {
        int t = c.he_twin[Complex::prev(h)];
        return (t >= 0 && !removed[Complex::face(t)]) ? t : -1;
      };
      std::vector<char> is_target(out.size(), 0);
      for (size_t i = 0; i < out.size(); ++i) {
        int t = rotate(out[i]);
        if (t >= 0) is_target[std::find(out.begin(), out.end(), t) - out.begin()] = 1;
      }
      std::vector<std::vector<int>> fans;
      for (size_t i = 0; i < out.size(); ++i) {
        if (is_target[i] || visited[out[i]]) continue;
        fans.emplace_back();
        for (int h = out[i]; h >= 0 && !visited[h]; h = rotate(h)) {
          visited[h] = 1;
          fans.back().push_back(Complex::face(h));
        }
      }
      for (size_t i = 0; i < out.size(); ++i)  // a closed fan (interior vertex) has no start
        if (!visited[out[i]]) {
          fans.emplace_back();
          for (int h = out[i]; h >= 0 && !visited[h]; h = rotate(h)) {
            visited[h] = 1;
            fans.back().push_back(Complex::face(h));
          }
        }
      for (int h : out) visited[h] = 0;
      if (fans.size() <= 1) continue;
      size_t best = 0;
      auto smallest = [](const std::vector<int>& fan) { return *std::min_element(fan.begin(), fan.end()); };
      for (size_t i = 1; i < fans.size(); ++i)
        if (fans[i].size() > fans[best].size() ||
            (fans[i].size() == fans[best].size() && smallest(fans[i]) < smallest(fans[best])))
          best = i;
      for (size_t i = 0; i < fans.size(); ++i) {
        if (i == best) continue;
        for (int f : fans[i]) {
          removed[f] = 1;
          ++removed_by_cleanup;
          for (int j = 0; j < 3; ++j) candidate[c.tail(3 * f + j)] = 1;
        }
      }
      changed = true;
    }
  }

  // Holes: vertex-connected components of removed faces; one center each, away from the boundary.
  UnionFind components(F);
  for (int v = 0; v < V; ++v) {
    int first = -1;
    for (int i = vf_start[v]; i < vf_start[v + 1]; ++i) {
      int f = vf[i];
      if (!removed[f]) continue;
      if (first < 0) first = f;
      else components.unite(first, f);
    }
  }
  std::vector<int> center_of_component(F, -1);
  for (int center : centers) {
    int root = components.find(vf[vf_start[center]]);
    if (center_of_component[root] >= 0)
      throw Error(ErrorCode::usage,
                  "punch_holes: the holes around " + name(center_of_component[root]) + " and " +
                      name(center) + " merge (use a smaller radius)",
                  name(center));
    center_of_component[root] = center;
  }
  for (int f = 0; f < F; ++f) {
    // Every removed component holds a ball face (cleanup faces touch removed faces).
    if (!removed[f] || ball_center[f] < 0 || center_of_component[components.find(f)] >= 0) continue;
    throw Error(ErrorCode::usage,
                "punch_holes: the ball around " + name(ball_center[f]) +
                    " is not connected on the surface; its far part would make an extra hole "
                    "(use a smaller radius or geodesic distance)",
                name(ball_center[f]));
  }
  for (int f = 0; f < F; ++f) {
    if (!removed[f]) continue;
    for (int i = 0; i < 3; ++i)
      if (on_boundary[c.tail(3 * f + i)])
        throw Error(ErrorCode::usage,
                    "punch_holes: the hole around " + name(center_of_component[components.find(f)]) +
                        " reaches the surface's boundary (use a smaller radius)",
                    name(center_of_component[components.find(f)]));
  }

  std::vector<int> kept;
  for (int f = 0; f < F; ++f)
    if (!removed[f]) kept.push_back(f);
  const int holes = static_cast<int>(centers.size());
  if (kept.empty()) throw Error(ErrorCode::usage, "punch_holes: the holes remove the whole surface", name(centers[0]));
  Surface result = restrict_to_faces(s, kept);
  const Complex& rc = result.complex;
  if (connected_components(rc).size() != 1)
    throw Error(ErrorCode::usage, "punch_holes: the holes cut the surface into several pieces", name(centers[0]));
  size_t loops_before = boundary_loop_halfedges(c, s.input_vertex).size(), loops_after = 0;
  try {
    loops_after = boundary_loop_halfedges(rc, result.input_vertex).size();
  } catch (const Error& e) {
    throw Error(ErrorCode::usage, std::string("punch_holes: the result's boundary is not simple: ") + e.what(), e.element());
  }
  // Each hole a disk <=> one new loop per hole and χ drops by one per hole (proofs/doubling.md).
  if (loops_after != loops_before + holes || rc.euler_characteristic() != c.euler_characteristic() - holes)
    throw Error(ErrorCode::usage,
                "punch_holes: some hole is not a disk (it changes the genus or leaves several loops; "
                "use a smaller radius)",
                name(centers[0]));

  std::ostringstream note;
  note << "punched " << holes << " hole(s) of " << (geodesic ? "geodesic" : "Euclidean") << " radius "
       << radius << " around input vertices";
  for (int center : centers) note << ' ' << input_number(center);
  note << ": removed " << removed_by_balls << " face(s) within the radius and " << removed_by_cleanup
       << " more made non-manifold";
  result.notes.push_back(note.str());
  return result;
}

}  // namespace pm
