#include "solve/compact_mpfr.hpp"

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

}  // namespace pm
