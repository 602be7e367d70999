// periodmatrix: a fixed-precision array of MPFR numbers whose significands live in one pool.
// Boost's Mpfr allocates every significand separately (a malloc per number, ~2x the payload at
// 256 bits); the refinement solver keeps its long-lived high-precision data (the edge weights)
// here instead. Each element is a genuine mpfr_t (MPFR's "custom interface"), so every mpfr_*
// function accepts ptr(i). Not copyable by accident: the element headers point into the pool.
#pragma once
#include <mpfr.h>

#include <cstddef>
#include <vector>

#include "solve/scalar.hpp"

namespace pm {

class CompactMpfrArray {
 public:
  CompactMpfrArray() = default;
  /// `size` zeros of `precision_bits` bits each.
  CompactMpfrArray(std::size_t size, mpfr_prec_t precision_bits);
  CompactMpfrArray(const CompactMpfrArray&) = delete;
  CompactMpfrArray& operator=(const CompactMpfrArray&) = delete;
  CompactMpfrArray(CompactMpfrArray&&) noexcept = default;
  CompactMpfrArray& operator=(CompactMpfrArray&&) noexcept = default;

  std::size_t size() const { return headers_.size(); }
  mpfr_prec_t precision() const { return precision_; }
  mpfr_ptr ptr(std::size_t i) { return &headers_[i]; }
  mpfr_srcptr ptr(std::size_t i) const { return &headers_[i]; }
  /// Element i := v, rounded to nearest at this array's precision.
  void set(std::size_t i, const Mpfr& v) { mpfr_set(ptr(i), v.backend().data(), MPFR_RNDN); }
  /// Element i as a Boost Mpfr of this array's precision.
  Mpfr get(std::size_t i) const;
  /// Bytes held (headers plus significand pool).
  std::size_t bytes() const;

 private:
  mpfr_prec_t precision_ = 0;
  std::vector<mp_limb_t> pool_;       ///< [size * limbs per number] significands
  std::vector<__mpfr_struct> headers_;  ///< [size] mpfr_t headers pointing into pool_
};

/// `n` Boost numbers at the current MPFR precision: zeros, or copies of `copy_of` (n entries) when
/// given. Built in fixed blocks on `threads` threads and moved into one vector, so the n
/// allocations (the bulk of the cost at millions of numbers) run in parallel; the values do not
/// depend on the thread count.
std::vector<Mpfr> make_mpfr_vector(std::size_t n, int threads, const std::vector<Mpfr>* copy_of = nullptr);

}  // namespace pm
