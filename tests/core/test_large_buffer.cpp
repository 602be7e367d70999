// reserve_large / large_vector (lib/core/large_buffer.hpp): only the storage is advised; sizes,
// capacities and contents are those of plain std::vector calls.
#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "core/large_buffer.hpp"

using namespace pm;

TEST_CASE("large_buffer: reserve_large keeps size and contents, large_vector fills, huge and tiny sizes") {
  for (std::size_t n : {std::size_t(0), std::size_t(3), std::size_t(1) << 22}) {  // 4M ints = 16 MiB: advised
    CAPTURE(n);
    std::vector<int> v{7, -1, 4};
    reserve_large(v, n);
    CHECK(v.capacity() >= n);
    CHECK(v == std::vector<int>{7, -1, 4});
    const std::vector<std::int64_t> w = large_vector<std::int64_t>(n, -5);
    CHECK(w.size() == n);
    std::size_t wrong = 0;
    for (std::int64_t x : w) wrong += x != -5;
    CHECK(wrong == 0);
    const std::vector<double> z = large_vector<double>(n);
    CHECK(z == std::vector<double>(n, 0.0));
  }
  std::vector<char> small(10, 'a');
  const auto* before = small.data();
  reserve_large(small, 5);  // no growth: no reallocation
  CHECK(small.data() == before);
  advise_huge_pages(nullptr, std::size_t(1) << 30);  // advice only: ignored
}
