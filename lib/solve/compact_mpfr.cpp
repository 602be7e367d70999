#include "solve/compact_mpfr.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "solve/threads.hpp"

namespace pm {

CompactMpfrArray::CompactMpfrArray(std::size_t size, mpfr_prec_t precision_bits)
    : precision_(precision_bits) {
  const std::size_t limbs = mpfr_custom_get_size(precision_bits) / sizeof(mp_limb_t);
  pool_.assign(size * limbs, 0);
  headers_.resize(size);
  for (std::size_t i = 0; i < size; ++i) {
    void* significand = pool_.data() + i * limbs;
    mpfr_custom_init(significand, precision_bits);
    mpfr_custom_init_set(&headers_[i], MPFR_ZERO_KIND, 0, precision_bits, significand);
  }
}

Mpfr CompactMpfrArray::get(std::size_t i) const {
  Mpfr v;
  mpfr_set_prec(v.backend().data(), precision_);
  mpfr_set(v.backend().data(), ptr(i), MPFR_RNDN);
  return v;
}

std::size_t CompactMpfrArray::bytes() const {
  return pool_.size() * sizeof(mp_limb_t) + headers_.size() * sizeof(__mpfr_struct);
}

std::vector<Mpfr> make_mpfr_vector(std::size_t n, int threads, const std::vector<Mpfr>* copy_of) {
  if (copy_of && copy_of->size() != n) throw Error(ErrorCode::usage, "make_mpfr_vector: source of the wrong size");
  const int blocks = static_cast<int>(std::min<std::size_t>(64, std::max<std::size_t>(1, n / 4096)));
  auto begin = [&](int b) { return n * static_cast<std::size_t>(b) / static_cast<std::size_t>(blocks); };
  std::vector<std::vector<Mpfr>> parts(blocks);
  parallel_for(blocks, threads, [&](int b) {
    if (copy_of)
      parts[b].assign(copy_of->begin() + static_cast<std::ptrdiff_t>(begin(b)),
                      copy_of->begin() + static_cast<std::ptrdiff_t>(begin(b + 1)));
    else
      parts[b].resize(begin(b + 1) - begin(b));
  });
  std::vector<Mpfr> out;
  out.reserve(n);
  for (auto& part : parts)
    for (Mpfr& x : part) out.push_back(std::move(x));  // moves the significand pointer: no allocation
  parallel_for(blocks, threads, [&](int b) { std::vector<Mpfr>().swap(parts[b]); });
  return out;
}

}  // namespace pm
