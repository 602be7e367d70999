// periodmatrix: internal helpers of lib/topology (not part of the public API).
#pragma once
#include <cstdint>
#include <vector>

#include "core/complex.hpp"
#include "topology/walk.hpp"

namespace pm::detail {

/// intersection_matrix without the O(F) surface checks; the caller guarantees a closed,
/// connected, orientable complex and closed walks.
std::vector<std::vector<std::int64_t>> intersection_matrix_unchecked(const Complex& complex,
                                                                     const std::vector<Walk>& walks);

}  // namespace pm::detail
