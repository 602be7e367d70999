#include "solve/compact_mpfr.hpp"

#include <gmp.h>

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

namespace {
inline void copy_limbs(mp_limb_t* to, const mp_limb_t* from, long n) {
  for (long i = 0; i < n; ++i) to[i] = from[i];
}
}  // namespace

void fma_nearest(mpfr_ptr r, mpfr_srcptr x, mpfr_srcptr y, mpfr_srcptr z) {
  // Integers: z = m_z 2^(e_z - P) (n limbs), x y = m_x m_y 2^(e_x + e_y - 2P) (2n limbs, exact);
  // both are shifted onto a common bottom exponent, added or subtracted exactly, and the exact sum
  // is rounded once to P bits (round bit, sticky bit, ties to even), as MPFR defines RNDN.
  const mpfr_prec_t P = mpfr_get_prec(r);
  enum { kMaxLimbs = 8, kBuf = 4 * kMaxLimbs + 2 };
  const long n = P / GMP_NUMB_BITS;
  if (P % GMP_NUMB_BITS != 0 || n > kMaxLimbs || mpfr_get_prec(x) != P || mpfr_get_prec(y) != P ||
      mpfr_get_prec(z) != P || !mpfr_regular_p(x) || !mpfr_regular_p(y) || !mpfr_regular_p(z)) {
    mpfr_fma(r, x, y, z, MPFR_RNDN);
    return;
  }
  const mpfr_exp_t ex = mpfr_get_exp(x), ey = mpfr_get_exp(y), ez = mpfr_get_exp(z);
  const long lim = 1L << 40;
  if (ex > lim || ex < -lim || ey > lim || ey < -lim || ez > lim || ez < -lim) {
    mpfr_fma(r, x, y, z, MPFR_RNDN);
    return;
  }
  mp_limb_t prod[2 * kMaxLimbs];
  mpn_mul_n(prod, x->_mpfr_d, y->_mpfr_d, n);
  // integers: z = mz 2^(ez - P), product = prod 2^(ex + ey - 2P)
  const long bz = ez - P, bp = ex + ey - 2 * P;
  const long bot = bz < bp ? bz : bp;
  const long sz = bz - bot, sp = bp - bot; // left shifts in bits
  const long top_z = sz + P, top_p = sp + 2 * P; // bit lengths bound
  const long span = top_z > top_p ? top_z : top_p;
  if (span > (kBuf - 1) * GMP_NUMB_BITS) {
    mpfr_fma(r, x, y, z, MPFR_RNDN);
    return;
  }
  const long L = (span + GMP_NUMB_BITS - 1) / GMP_NUMB_BITS + 1;
  mp_limb_t a[kBuf], b[kBuf];
  for (long i = 0; i < L; ++i) a[i] = b[i] = 0;
  {
    const long q = sz / GMP_NUMB_BITS, s = sz % GMP_NUMB_BITS;
    if (s) a[q + n] = mpn_lshift(a + q, z->_mpfr_d, n, s);
    else copy_limbs(a + q, z->_mpfr_d, n);
  }
  {
    const long q = sp / GMP_NUMB_BITS, s = sp % GMP_NUMB_BITS;
    if (s) b[q + 2 * n] = mpn_lshift(b + q, prod, 2 * n, s);
    else copy_limbs(b + q, prod, 2 * n);
  }
  const int sign_z = mpfr_signbit(z) ? -1 : 1;
  const int sign_p = (mpfr_signbit(x) != 0) != (mpfr_signbit(y) != 0) ? -1 : 1;
  int sign;
  mp_limb_t *s;
  if (sign_z == sign_p) {
    mpn_add_n(a, a, b, L);
    s = a;
    sign = sign_z;
  } else {
    const int c = mpn_cmp(a, b, L);
    if (c == 0) {
      mpfr_fma(r, x, y, z, MPFR_RNDN); // exact zero: MPFR's signed zero
      return;
    }
    if (c > 0) {
      mpn_sub_n(a, a, b, L);
      s = a;
      sign = sign_z;
    } else {
      mpn_sub_n(b, b, a, L);
      s = b;
      sign = sign_p;
    }
  }
  long t = L - 1;
  while (s[t] == 0) --t;
  const int lz = __builtin_clzl(s[t]);
  const long T = t * GMP_NUMB_BITS + (GMP_NUMB_BITS - 1 - lz); // top bit index
  long e = T + 1 + bot;
  // the P bits [T-P+1, T] into m (n limbs), round bit T-P, sticky below
  mp_limb_t m[kMaxLimbs + 1];
  const long low = T - P + 1; // lowest kept bit index (may be negative)
  int round = 0, sticky = 0;
  if (low <= 0) {
    // exact: s fits in P bits; shift left by -low
    const long sh = -low;
    // s occupies bits [0, T]; copy t+1 limbs into a zero-padded m, shifted
    mp_limb_t tmp[kMaxLimbs + 2];
    for (mp_limb_t& v : tmp) v = 0;
    const long q = sh / GMP_NUMB_BITS, rb = sh % GMP_NUMB_BITS;
    if (rb) tmp[q + t + 1] = mpn_lshift(tmp + q, s, t + 1, rb);
    else copy_limbs(tmp + q, s, t + 1);
    copy_limbs(m, tmp, n);
  } else {
    const long q = low / GMP_NUMB_BITS, rb = low % GMP_NUMB_BITS;
    // m = bits from low upward: limbs q..t shifted right by rb
    const long cnt = t - q + 1; // n or n+1 limbs
    mp_limb_t tmp[kMaxLimbs + 2];
    if (rb) mpn_rshift(tmp, s + q, cnt, rb);
    else copy_limbs(tmp, s + q, cnt);
    copy_limbs(m, tmp, n);
    const long rbit = low - 1;
    round = (s[rbit / GMP_NUMB_BITS] >> (rbit % GMP_NUMB_BITS)) & 1;
    const long rq = rbit / GMP_NUMB_BITS, rr = rbit % GMP_NUMB_BITS;
    if (rr && (s[rq] & (((mp_limb_t{1}) << rr) - 1))) sticky = 1;
    for (long i = 0; i < rq && !sticky; ++i)
      if (s[i]) sticky = 1;
  }
  if (round && (sticky || (m[0] & 1))) {
    if (mpn_add_1(m, m, n, 1)) {
      m[n - 1] = (mp_limb_t{1}) << (GMP_NUMB_BITS - 1);
      ++e;
    }
  }
  copy_limbs(r->_mpfr_d, m, n);
  r->_mpfr_exp = e;
  r->_mpfr_sign = sign;
}

}  // namespace pm
