// periodmatrix: the one union–find (disjoint sets over 0..n-1) of the library. Path halving; the
// root of a merged pair is the smaller index, so classes and their representatives do not depend
// on the order of the unions' arguments (deterministic numbering downstream).
#pragma once
#include <vector>

namespace pm {

class UnionFind {
 public:
  explicit UnionFind(int n);
  /// The representative (smallest index reached) of x's class.
  int find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  /// Merges the classes of a and b; true when they were different.
  bool unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (a < b)
      parent_[b] = a;
    else
      parent_[a] = b;
    return true;
  }
  int size() const { return static_cast<int>(parent_.size()); }

 private:
  std::vector<int> parent_;
};

}  // namespace pm
