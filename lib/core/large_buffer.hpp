// periodmatrix: large per-element arrays (one entry per vertex, edge, half-edge or face of a big
// mesh) reserved so that their first write costs few page faults: on Linux the untouched pages are
// advised for transparent huge pages (madvise MADV_HUGEPAGE), one fault per 2 MiB instead of one
// per 4 KiB when the system's THP mode is "madvise". Contents and semantics of the vector are
// unchanged; elsewhere, or below the size where it pays, it is a plain reserve.
#pragma once
#include <cstddef>
#include <vector>

namespace pm {

/// Advises transparent huge pages for the whole pages inside [data, data + bytes) when bytes is
/// at least a few MiB; advice only, so any failure is ignored. No-op off Linux.
void advise_huge_pages(const void* data, std::size_t bytes);

/// v.reserve(n), then advise_huge_pages on the new storage (before it is written).
template <class T>
void reserve_large(std::vector<T>& v, std::size_t n) {
  if (n <= v.capacity()) return;
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

/// A vector of n copies of value, its storage reserved by reserve_large.
template <class T>
std::vector<T> large_vector(std::size_t n, const T& value = T()) {
  std::vector<T> v;
  reserve_large(v, n);
  v.assign(n, value);
  return v;
}

}  // namespace pm
