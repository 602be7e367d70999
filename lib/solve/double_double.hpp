// periodmatrix: error-free transformations and double-double arithmetic (Dekker 1971, Knuth TAOCP
// 4.2.2; the "accurate" double-double sum of Li et al., ACM TOMS 28 (2002)), for the
// double-double correction solve of the MPFR refinement (proofs/precision.md §1b). Exact in IEEE
// double with round-to-nearest; std::fma is correctly rounded, so two_prod is exact and the bits
// are the same on every conforming machine. Files that include this are compiled with
// -ffp-contract=off (CMakeLists.txt), so the transformations are not fused.
#pragma once
#include <cmath>

namespace pm::dd {

struct DD {
  double hi, lo;
};

inline DD two_sum(double a, double b) {
  const double s = a + b, bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

inline DD quick_two_sum(double a, double b) {  // |a| >= |b| or a = 0
  const double s = a + b;
  return {s, b - (s - a)};
}

inline DD two_prod(double a, double b) {
  const double p = a * b;
  return {p, std::fma(a, b, -p)};
}

inline DD add(DD a, DD b) {
  DD s = two_sum(a.hi, b.hi), t = two_sum(a.lo, b.lo);
  s.lo += t.hi;
  s = quick_two_sum(s.hi, s.lo);
  s.lo += t.lo;
  return quick_two_sum(s.hi, s.lo);
}

/// a + c for a double c (two_sum, the low part added, renormalised).
inline DD add(DD a, double c) {
  DD s = two_sum(a.hi, c);
  return quick_two_sum(s.hi, s.lo + a.lo);
}

inline DD mul(DD a, DD b) {
  DD p = two_prod(a.hi, b.hi);
  p.lo += a.hi * b.lo + a.lo * b.hi;
  return quick_two_sum(p.hi, p.lo);
}

}  // namespace pm::dd
