#include "core/union_find.hpp"

#include <numeric>

namespace pm {

UnionFind::UnionFind(int n) : parent_(static_cast<std::size_t>(n)) {
  std::iota(parent_.begin(), parent_.end(), 0);
}

}  // namespace pm
