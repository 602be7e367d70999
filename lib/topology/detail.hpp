// periodmatrix: internal helpers of lib/topology (not part of the public API).
#pragma once
#include <cstdint>
#include <vector>

#include <string>

#include "core/complex.hpp"
#include "core/error.hpp"
#include "topology/walk.hpp"

namespace pm::detail {

/// a + b in int64; Error(internal, "int64 overflow in <what>") instead of wrapping.
inline std::int64_t add_or_throw(std::int64_t a, std::int64_t b, const char* what) {
  std::int64_t r;
  if (__builtin_add_overflow(a, b, &r)) throw Error(ErrorCode::internal, std::string("int64 overflow in ") + what);
  return r;
}
/// a * b in int64; Error(internal, "int64 overflow in <what>") instead of wrapping.
inline std::int64_t mul_or_throw(std::int64_t a, std::int64_t b, const char* what) {
  std::int64_t r;
  if (__builtin_mul_overflow(a, b, &r)) throw Error(ErrorCode::internal, std::string("int64 overflow in ") + what);
  return r;
}

/// intersection_matrix without the O(F) surface checks; the caller guarantees a closed,
/// connected, orientable complex and closed walks.
IntMatrix intersection_matrix_unchecked(const Complex& complex, const std::vector<Walk>& walks);

}  // namespace pm::detail
