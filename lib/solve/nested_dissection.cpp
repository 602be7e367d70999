#include "solve/nested_dissection.hpp"

#include <algorithm>

namespace pm {

namespace {

class Dissector {
 public:
  Dissector(int n, const std::vector<int>& start, const std::vector<int>& adj, int leaf)
      : start_(start), adj_(adj), leaf_(std::max(leaf, 1)), part_(n, -1), level_(n, -1) {
    order_.reserve(n);
  }

  std::vector<int> run(int n) {
    // Components first: each is dissected on its own.
    std::vector<int> all(n);
    for (int v = 0; v < n; ++v) all[v] = v;
    const int id = next_id_++;
    for (int v : all) part_[v] = id;
    split_components(all, id);
    return std::move(order_);
  }

 private:
  /// BFS inside part `id` from `root`; fills `visit` (BFS order) and level_.
  void bfs(int root, int id, std::vector<int>& visit) {
    visit.clear();
    visit.push_back(root);
    level_[root] = 0;
    const int mark = -2 - id;  // visited marker in part_ (restored by the caller)
    part_[root] = mark;
    for (std::size_t k = 0; k < visit.size(); ++k) {
      const int u = visit[k];
      for (int j = start_[u]; j < start_[u + 1]; ++j) {
        const int v = adj_[j];
        if (part_[v] != id) continue;
        part_[v] = mark;
        level_[v] = level_[u] + 1;
        visit.push_back(v);
      }
    }
    for (int v : visit) part_[v] = id;
  }

  void split_components(const std::vector<int>& vertices, int id) {
    std::vector<int> visit;
    for (int v : vertices) {
      if (part_[v] != id) continue;
      bfs(v, id, visit);
      const int comp = next_id_++;
      for (int w : visit) part_[w] = comp;
      dissect(visit, comp);
    }
  }

  /// Orders the connected set `vertices` (all in part `id`).
  void dissect(std::vector<int> vertices, int id) {
    const std::size_t n = vertices.size();
    if (n <= static_cast<std::size_t>(leaf_)) {
      for (int v : vertices) {
        order_.push_back(v);
        part_[v] = -1;
      }
      return;
    }
    std::vector<int> visit;
    // Pseudo-peripheral root: two sweeps.
    bfs(vertices[0], id, visit);
    int root = visit.back();
    bfs(root, id, visit);
    const int depth = level_[visit.back()];
    if (depth < 2) {  // a clique-like set: nothing to split
      for (int v : visit) {
        order_.push_back(v);
        part_[v] = -1;
      }
      return;
    }
    std::vector<int> count(depth + 1, 0);
    for (int v : visit) ++count[level_[v]];
    // The smallest level whose cumulative share lies in [30%, 70%] (else the median level).
    int best = -1, median = -1;
    long long before = 0;
    for (int l = 1; l < depth; ++l) {
      const long long after = static_cast<long long>(n) - before - count[l];
      if (median < 0 && before + count[l] >= static_cast<long long>(n) / 2) median = l;
      if (10 * before >= 3 * static_cast<long long>(n) && 10 * after >= 3 * static_cast<long long>(n) &&
          (best < 0 || count[l] < count[best]))
        best = l;
      before += count[l];
    }
    const int sep = best >= 0 ? best : (median >= 1 ? median : 1);
    std::vector<int> lo, hi, separator;
    for (int v : visit) {
      const int l = level_[v];
      if (l < sep) {
        lo.push_back(v);
      } else if (l > sep) {
        hi.push_back(v);
      } else {
        // A level-sep vertex with no neighbour one level up separates nothing: it joins lo.
        bool touches_hi = false;
        for (int j = start_[v]; j < start_[v + 1] && !touches_hi; ++j)
          touches_hi = part_[adj_[j]] == id && level_[adj_[j]] == sep + 1;
        (touches_hi ? separator : lo).push_back(v);
      }
    }
    const int id_lo = next_id_++, id_hi = next_id_++;
    for (int v : lo) part_[v] = id_lo;
    for (int v : hi) part_[v] = id_hi;
    for (int v : separator) part_[v] = -1;  // out of every part from now on
    vertices.clear();
    vertices.shrink_to_fit();
    // Each side may have fallen apart into components.
    split_components(lo, id_lo);
    split_components(hi, id_hi);
    for (int v : separator) order_.push_back(v);
  }

  const std::vector<int>& start_;
  const std::vector<int>& adj_;
  int leaf_;
  std::vector<int> part_, level_, order_;
  int next_id_ = 0;
};

}  // namespace

std::vector<int> bfs_nested_dissection(int n, const std::vector<int>& start, const std::vector<int>& adj,
                                       int leaf_size) {
  if (n <= 0) return {};
  Dissector d(n, start, adj, leaf_size);
  return d.run(n);
}

}  // namespace pm
