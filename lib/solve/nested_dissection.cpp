#include "solve/nested_dissection.hpp"

#include <algorithm>

namespace pm {

namespace {

class Dissector {
 public:
  Dissector(int n, const std::vector<int>& start, const std::vector<int>& adj, int leaf)
      : start_(start), adj_(adj), leaf_(std::max(leaf, 1)), part_(n, -1), level_(n, -1), other_level_(n, -1) {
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
  /// BFS inside part `id` from `root`; fills `visit` (BFS order) and level[v].
  void bfs(int root, int id, std::vector<int>& visit, std::vector<int>& level) {
    visit.clear();
    visit.push_back(root);
    level[root] = 0;
    const int mark = -2 - id;  // visited marker in part_ (restored below)
    part_[root] = mark;
    for (std::size_t k = 0; k < visit.size(); ++k) {
      const int u = visit[k];
      for (int j = start_[u]; j < start_[u + 1]; ++j) {
        const int v = adj_[j];
        if (part_[v] != id) continue;
        part_[v] = mark;
        level[v] = level[u] + 1;
        visit.push_back(v);
      }
    }
    for (int v : visit) part_[v] = id;
  }

  struct Cut {
    int level = 1;  ///< the separator level
    int size = 0;   ///< its number of vertices
  };

  /// The smallest level whose cumulative share lies in [30%, 70%] (else the median level) of
  /// the BFS `visit` (levels in `level`, depth = the last level).
  static Cut best_level(const std::vector<int>& visit, const std::vector<int>& level, int depth) {
    const long long n = static_cast<long long>(visit.size());
    std::vector<int> count(depth + 1, 0);
    for (int v : visit) ++count[level[v]];
    int best = -1, median = -1;
    long long before = 0;
    for (int l = 1; l < depth; ++l) {
      const long long after = n - before - count[l];
      if (median < 0 && before + count[l] >= n / 2) median = l;
      if (10 * before >= 3 * n && 10 * after >= 3 * n && (best < 0 || count[l] < count[best])) best = l;
      before += count[l];
    }
    const int l = best >= 0 ? best : (median >= 1 ? median : 1);
    return {l, count[l]};
  }

  void split_components(const std::vector<int>& vertices, int id) {
    std::vector<int> visit;
    for (int v : vertices) {
      if (part_[v] != id) continue;
      bfs(v, id, visit, level_);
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
    bfs(vertices[0], id, visit, level_);
    const int root = visit.back();
    bfs(root, id, visit, level_);
    const int depth = level_[visit.back()];
    if (depth < 2) {  // a clique-like set: nothing to split
      for (int v : visit) {
        order_.push_back(v);
        part_[v] = -1;
      }
      return;
    }
    // The level sets seen from the other end of the diameter cut in other places: keep the
    // smaller of the two separators (16% fewer factor flops at 1.66M faces, bench/RESULTS.md).
    Cut cut = best_level(visit, level_, depth);
    const std::vector<int>* level = &level_;
    std::vector<int> other;
    bfs(visit.back(), id, other, other_level_);
    const int other_depth = other_level_[other.back()];
    if (other_depth >= 2) {
      const Cut c = best_level(other, other_level_, other_depth);
      if (c.size < cut.size) {
        cut = c;
        level = &other_level_;
        visit.swap(other);
      }
    }
    const int sep = cut.level;
    const std::vector<int>& lev = *level;
    std::vector<int> lo, hi, separator;
    for (int v : visit) {
      const int l = lev[v];
      if (l < sep) {
        lo.push_back(v);
      } else if (l > sep) {
        hi.push_back(v);
      } else {
        // A level-sep vertex with no neighbour one level up separates nothing: it joins lo.
        bool touches_hi = false;
        for (int j = start_[v]; j < start_[v + 1] && !touches_hi; ++j)
          touches_hi = part_[adj_[j]] == id && lev[adj_[j]] == sep + 1;
        (touches_hi ? separator : lo).push_back(v);
      }
    }
    const int id_lo = next_id_++, id_hi = next_id_++;
    for (int v : lo) part_[v] = id_lo;
    for (int v : hi) part_[v] = id_hi;
    for (int v : separator) part_[v] = -1;  // out of every part from now on
    vertices.clear();
    vertices.shrink_to_fit();
    std::vector<int>().swap(visit);
    std::vector<int>().swap(other);
    // Each side may have fallen apart into components.
    split_components(lo, id_lo);
    split_components(hi, id_hi);
    for (int v : separator) order_.push_back(v);
  }

  const std::vector<int>& start_;
  const std::vector<int>& adj_;
  int leaf_;
  std::vector<int> part_, level_, other_level_, order_;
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
