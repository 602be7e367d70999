// periodmatrix: thread counts of the numeric layer. The library's own parallel loops (over
// right-hand sides, over rows of MPFR residuals) split their index range into fixed blocks and
// combine per-block results in block order, so their bits never depend on the thread count
// (proofs/precision.md §6).
// BLAS (OpenBLAS under CHOLMOD's supernodal factor) is set through its own API when present,
// found at run time (dlsym), so any BLAS links.
#pragma once
#include <functional>

#include "solve/solver.hpp"

namespace pm {

/// The BLAS's current thread count, or 0 when the BLAS offers no such control (reference BLAS).
int blas_threads();
/// Sets the BLAS's thread count (no-op without a control). Returns the previous count (or 0).
int set_blas_threads(int n);

/// Sets the BLAS thread count for a scope and restores the previous one on exit.
class BlasThreadScope {
 public:
  explicit BlasThreadScope(int n) : previous_(set_blas_threads(n)) {}
  ~BlasThreadScope() {
    if (previous_ > 0) set_blas_threads(previous_);
  }
  BlasThreadScope(const BlasThreadScope&) = delete;
  BlasThreadScope& operator=(const BlasThreadScope&) = delete;

 private:
  int previous_;
};

/// Runs body(i) for i = 0 .. count-1 on up to `threads` threads (the calling one included);
/// iterations must be independent. Exceptions are rethrown on the caller (the first by index).
void parallel_for(int count, int threads, const std::function<void(int)>& body);

}  // namespace pm
