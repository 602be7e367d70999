#include "topology/generators.hpp"
#include "core/large_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <queue>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "core/union_find.hpp"

namespace pm {

namespace {

/// A primal spanning tree (parent half-edge into each vertex, -1 at the root) and a spanning
/// tree of the dual graph on edges not in the primal tree (gluing edge of each face to its
/// parent face, -1 at the root face; faces listed parents before children).
struct TreeCotree {
  int root_vertex = 0;
  std::vector<int> parent_halfedge;  // [V]
  std::vector<int> dual_parent_edge; // [F]
  std::vector<int> face_order;       // [F]
};

/// Outgoing half-edges of every vertex in increasing index order (CSR).
struct VertexStar {
  std::vector<int> offset, halfedges;
  explicit VertexStar(const Complex& c)
      : offset(large_vector<int>(c.num_vertices + 1, 0)), halfedges(large_vector<int>(c.num_halfedges())) {
    for (int h = 0; h < c.num_halfedges(); ++h) ++offset[c.tail(h) + 1];
    for (int v = 0; v < c.num_vertices; ++v) offset[v + 1] += offset[v];
    for (int h = 0; h < c.num_halfedges(); ++h) halfedges[offset[c.tail(h)]++] = h;  // offset[v]: end of v
    for (int v = c.num_vertices; v > 0; --v) offset[v] = offset[v - 1];
    offset[0] = 0;
  }
};

/// Binary min-heap of vertices ordered by (dist[v], v), with decrease-key: each vertex is in it
/// at most once, at its current distance.
class VertexHeap {
 public:
  VertexHeap(const std::vector<double>& dist, int num_vertices)
      : dist_(dist), pos_(large_vector<int>(num_vertices, -1)) {}
  bool empty() const { return heap_.empty(); }
  /// Inserts v, or restores the order after dist[v] decreased.
  void update(int v) {
    if (pos_[v] < 0) {
      pos_[v] = static_cast<int>(heap_.size());
      heap_.push_back(v);
    }
    sift_up(pos_[v]);
  }
  int pop() {
    const int top = heap_.front();
    pos_[top] = -1;
    const int last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_[0] = last;
      pos_[last] = 0;
      sift_down(0);
    }
    return top;
  }

 private:
  bool before(int a, int b) const { return dist_[a] < dist_[b] || (dist_[a] == dist_[b] && a < b); }
  void place(int i, int v) {
    heap_[i] = v;
    pos_[v] = i;
  }
  void sift_up(int i) {
    const int v = heap_[i];
    while (i > 0) {
      const int parent = (i - 1) / 2;
      if (!before(v, heap_[parent])) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, v);
  }
  void sift_down(int i) {
    const int v = heap_[i], n = static_cast<int>(heap_.size());
    for (;;) {
      int child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
      if (!before(heap_[child], v)) break;
      place(i, heap_[child]);
      i = child;
    }
    place(i, v);
  }

  const std::vector<double>& dist_;
  std::vector<int> pos_;   // index in heap_, or -1
  std::vector<int> heap_;
};

struct WeightedEdge {
  double weight;
  int edge;
};

/// Sorts by decreasing weight, equal weights keeping their order: the order of std::sort by
/// (weight descending, edge ascending) when the edges come in increasing order. Weights are
/// positive and finite, so their IEEE bit patterns order like the values; a stable LSD radix sort
/// (8 bits a pass, passes where every key has the same byte skipped) on the complemented patterns.
void sort_by_decreasing_weight(std::vector<WeightedEdge>& items) {
  const std::size_t n = items.size();
  auto key = [](const WeightedEdge& x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x.weight, sizeof bits);
    return ~bits;
  };
  std::vector<WeightedEdge> other = large_vector<WeightedEdge>(n);
  for (int shift = 0; shift < 64; shift += 8) {
    std::size_t count[257] = {};
    for (const WeightedEdge& x : items) ++count[((key(x) >> shift) & 0xff) + 1];
    if (n == 0 || std::find(count + 1, count + 257, n) != count + 257) continue;  // one byte value: order kept
    for (int b = 0; b < 256; ++b) count[b + 1] += count[b];
    for (const WeightedEdge& x : items) other[count[(key(x) >> shift) & 0xff]++] = x;
    items.swap(other);
  }
}

int genus_of(const Complex& c) {
  int chi = c.euler_characteristic();
  if (chi > 2 || (2 - chi) % 2 != 0)
    throw Error(ErrorCode::internal, "closed orientable surface with Euler characteristic " + std::to_string(chi));
  return (2 - chi) / 2;
}

/// Steps from the root to v along the primal tree.
Walk tree_path_from_root(const Complex& c, const TreeCotree& t, int v) {
  Walk path;
  while (v != t.root_vertex) {
    int h = t.parent_halfedge[v];
    path.push_back({c.he_edge[h], c.sign(h)});
    v = c.tail(h);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

/// Builds the tree-cotree system of loops and (optionally) the dual cochains by peeling the
/// cotree from its leaves (proofs/symplectic.md, "Tree-cotree").
GeneratorSystem build_system(const Complex& c, const TreeCotree& t, bool with_duals) {
  const int E = c.num_edges(), F = c.num_faces();
  GeneratorSystem out;
  out.genus = genus_of(c);
  out.root_vertex = t.root_vertex;
  std::vector<char> kind(E, 0);  // 1 primal tree, 2 cotree, 0 generator
  for (int v = 0; v < c.num_vertices; ++v)
    if (t.parent_halfedge[v] >= 0) kind[c.he_edge[t.parent_halfedge[v]]] = 1;
  for (int f = 0; f < F; ++f)
    if (t.dual_parent_edge[f] >= 0) {
      if (kind[t.dual_parent_edge[f]] != 0) throw Error(ErrorCode::internal, "tree and cotree share an edge");
      kind[t.dual_parent_edge[f]] = 2;
    }
  for (int e = 0; e < E; ++e)
    if (kind[e] == 0) out.generator_edges.push_back(e);
  if ((int)out.generator_edges.size() != 2 * out.genus)
    throw Error(ErrorCode::internal, "tree-cotree left " + std::to_string(out.generator_edges.size()) +
                                         " edges, expected 2g = " + std::to_string(2 * out.genus));
  for (int e : out.generator_edges) {
    Walk loop = tree_path_from_root(c, t, c.edge_tail(e));
    loop.push_back({e, 1});
    Walk back = reversed_walk(tree_path_from_root(c, t, c.edge_head(e)));
    loop.insert(loop.end(), back.begin(), back.end());
    out.loops.push_back(std::move(loop));
  }
  if (!with_duals) return out;
  for (int e : out.generator_edges) {
    std::vector<std::int64_t> z(E, 0);
    z[e] = 1;
    for (int k = F - 1; k >= 0; --k) {
      int f = t.face_order[k];
      int p = t.dual_parent_edge[f];
      std::int64_t rest = 0;
      int hp = -1;
      for (int i = 0; i < 3; ++i) {
        int h = 3 * f + i;
        if (c.he_edge[h] == p && hp < 0) {
          hp = h;
          continue;
        }
        rest += c.sign(h) * z[c.he_edge[h]];
      }
      if (p < 0) {
        if (rest != 0) throw Error(ErrorCode::internal, "reverse peeling: root face not closed", ErrorElement::face(f));
      } else {
        z[p] = -c.sign(hp) * rest;
      }
    }
    out.duals.push_back(std::move(z));
  }
  return out;
}

/// Parents-first order of the dual tree given by `is_cotree`, breadth first from face 0
/// (half-edges in index order); fills dual_parent_edge and face_order.
void order_cotree(const Complex& c, const std::vector<char>& is_cotree, TreeCotree& t) {
  const int F = c.num_faces();
  t.dual_parent_edge = large_vector<int>(F, -1);
  t.face_order.clear();
  reserve_large(t.face_order, F);
  std::vector<char> seen(F, 0);
  seen[0] = 1;
  t.face_order.push_back(0);
  for (size_t k = 0; k < t.face_order.size(); ++k) {
    int f = t.face_order[k];
    for (int i = 0; i < 3; ++i) {
      int h = 3 * f + i, e = c.he_edge[h];
      if (!is_cotree[e]) continue;
      int g = Complex::face(c.he_twin[h]);
      if (seen[g]) continue;
      seen[g] = 1;
      t.dual_parent_edge[g] = e;
      t.face_order.push_back(g);
    }
  }
  if ((int)t.face_order.size() != F) throw Error(ErrorCode::internal, "cotree does not span the faces");
}

void check_root(const Complex& c, int root_vertex) {
  if (root_vertex < 0 || root_vertex >= c.num_vertices)
    throw Error(ErrorCode::usage, "root vertex out of range", ErrorElement::vertex(root_vertex));
}

}  // namespace

GeneratorSystem greedy_generators(const Complex& c, const std::vector<double>& len, int root, bool with_duals) {
  require_closed_orientable_connected(c, "greedy_generators");
  check_root(c, root);
  const int V = c.num_vertices, E = c.num_edges();
  if ((int)len.size() != E) throw Error(ErrorCode::usage, "edge length count differs from the edge count");
  for (int e = 0; e < E; ++e)
    if (!(std::isfinite(len[e]) && len[e] > 0))
      throw Error(ErrorCode::invalid_length, "edge length must be positive and finite", "edge " + std::to_string(e));
  VertexStar star(c);
  // Dijkstra, ties by vertex index; a tree edge changes only on a strictly shorter distance.
  std::vector<double> dist = large_vector<double>(V, INFINITY);
  TreeCotree t;
  t.root_vertex = root;
  t.parent_halfedge = large_vector<int>(V, -1);
  // The vertex popped next is the unfinished one with the least (dist, index), as with a lazy
  // priority queue of (dist, vertex) pairs; the indexed heap holds each vertex once.
  std::vector<char> done(V, 0);
  VertexHeap queue(dist, V);
  dist[root] = 0;
  queue.update(root);
  while (!queue.empty()) {
    const int u = queue.pop();
    const double d = dist[u];
    done[u] = 1;
    for (int k = star.offset[u]; k < star.offset[u + 1]; ++k) {
      int h = star.halfedges[k], v = c.head(h);
      if (done[v]) continue;
      double nd = d + len[c.he_edge[h]];
      if (nd < dist[v]) {
        dist[v] = nd;
        t.parent_halfedge[v] = h;
        queue.update(v);
      }
    }
  }
  std::vector<char> in_tree(E, 0);
  for (int v = 0; v < V; ++v)
    if (t.parent_halfedge[v] >= 0) in_tree[c.he_edge[t.parent_halfedge[v]]] = 1;
  // Maximum-weight spanning tree of the dual graph on the edges not in T (Kruskal).
  std::vector<WeightedEdge> candidates;  // (loop length, edge), edges increasing
  reserve_large(candidates, std::max(0, E - V + 1));
  for (int e = 0; e < E; ++e)
    if (!in_tree[e]) candidates.push_back({dist[c.edge_tail(e)] + len[e] + dist[c.edge_head(e)], e});
  sort_by_decreasing_weight(candidates);
  UnionFind faces(c.num_faces());
  std::vector<char> is_cotree(E, 0);
  for (const WeightedEdge& we : candidates) {
    const int e = we.edge;
    int h = c.edge_halfedge[e];
    if (faces.unite(Complex::face(h), Complex::face(c.he_twin[h]))) is_cotree[e] = 1;
  }
  order_cotree(c, is_cotree, t);
  return build_system(c, t, with_duals);
}

GeneratorSystem seed_generators(const Complex& c, int root_vertex, int root_face) {
  require_closed_orientable_connected(c, "seed_generators");
  check_root(c, root_vertex);
  const int F = c.num_faces(), E = c.num_edges(), V = c.num_vertices;
  if (root_face < 0 || root_face >= F)
    throw Error(ErrorCode::usage, "root face out of range", ErrorElement::face(root_face));
  // Algorithm 1: breadth-first peeling. A face is glued along its first half-edge whose twin
  // face is already in the domain; those gluing edges form a spanning tree of the dual graph.
  TreeCotree t;
  t.root_vertex = root_vertex;
  t.dual_parent_edge.assign(F, -1);
  std::vector<char> in_domain(F, 0), queued(F, 0);
  std::queue<int> queue;
  auto enqueue_neighbours = [&](int f) {
    for (int i = 0; i < 3; ++i) {
      int g = Complex::face(c.he_twin[3 * f + i]);
      if (!in_domain[g] && !queued[g]) {
        queued[g] = 1;
        queue.push(g);
      }
    }
  };
  in_domain[root_face] = 1;
  t.face_order.push_back(root_face);
  enqueue_neighbours(root_face);
  std::vector<char> glued(E, 0);
  while (!queue.empty()) {
    int f = queue.front();
    queue.pop();
    int gluing = -1;
    for (int i = 0; i < 3 && gluing < 0; ++i)
      if (in_domain[Complex::face(c.he_twin[3 * f + i])]) gluing = c.he_edge[3 * f + i];
    if (gluing < 0) throw Error(ErrorCode::internal, "peeling: queued face has no neighbour in the domain");
    t.dual_parent_edge[f] = gluing;
    glued[gluing] = 1;
    in_domain[f] = 1;
    t.face_order.push_back(f);
    enqueue_neighbours(f);
  }
  if ((int)t.face_order.size() != F) throw Error(ErrorCode::internal, "peeling did not reach every face");
  // Algorithm 2: spanning tree of the cut graph (edges not glued) by breadth-first search.
  // (Gu, Wang and Yau's (2004) step 3 prunes dangling cut-graph edges first; those are bridges of the cut
  // graph, in every spanning tree, so the 2g leftover edges are the same.)
  VertexStar star(c);
  t.parent_halfedge.assign(V, -1);
  std::vector<char> seen(V, 0);
  std::vector<int> order{root_vertex};
  seen[root_vertex] = 1;
  for (size_t k = 0; k < order.size(); ++k) {
    int u = order[k];
    for (int j = star.offset[u]; j < star.offset[u + 1]; ++j) {
      int h = star.halfedges[j], v = c.head(h);
      if (glued[c.he_edge[h]] || seen[v]) continue;
      seen[v] = 1;
      t.parent_halfedge[v] = h;
      order.push_back(v);
    }
  }
  if ((int)order.size() != V) throw Error(ErrorCode::internal, "cut graph does not reach every vertex");
  return build_system(c, t, true);
}

std::vector<Walk> seed_homology_basis(const Complex& c, int root_vertex, int root_face) {
  return seed_generators(c, root_vertex, root_face).loops;
}

std::vector<std::vector<std::int64_t>> seed_cohomology_basis(const Complex& c, int root_vertex, int root_face) {
  return seed_generators(c, root_vertex, root_face).duals;
}

}  // namespace pm
