#include "core/union_find.hpp"
#include "core/large_buffer.hpp"

#include <numeric>

namespace pm {

UnionFind::UnionFind(int n) {
  reserve_large(parent_, static_cast<std::size_t>(n));
  parent_.resize(static_cast<std::size_t>(n));
  std::iota(parent_.begin(), parent_.end(), 0);
}

}  // namespace pm
