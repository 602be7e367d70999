// periodmatrix: the scalar policy. The numeric layer (lib/solve, lib/forms, lib/period) is
// templated over a scalar T from one closed set, instantiated explicitly at the end of each .cpp
// with PM_INSTANTIATE_FLOAT_SCALARS. The precision is chosen once, at the API or CLI boundary.
//
// Floating scalars: double, long double, Float128 (GCC __float128 via Boost), Mpfr (Boost MPFR,
// variable precision, expression templates OFF). Exact rationals (Rational, GMP mpq) are served
// by lib/solve/exact.hpp, not by the floating instantiations.
#pragma once
#include <boost/multiprecision/eigen.hpp>
#include <boost/multiprecision/float128.hpp>
#include <boost/multiprecision/gmp.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <cmath>
#include <mutex>
#include <string>

namespace pm {

using Float128 = boost::multiprecision::float128;
using Mpfr = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<0>,
                                           boost::multiprecision::et_off>;
using Rational = boost::multiprecision::number<boost::multiprecision::gmp_rational,
                                               boost::multiprecision::et_off>;
using BigInt = boost::multiprecision::number<boost::multiprecision::gmp_int,
                                             boost::multiprecision::et_off>;

/// Sets the working precision of Mpfr values created from now on, in bits (24..4096). Boost
/// expresses MPFR precision in decimal digits, so the effective precision is the smallest one
/// Boost can express that is >= bits; it is returned (and is what reports must quote).
int set_mpfr_precision_bits(int bits);
/// The precision in bits of Mpfr values created now.
int mpfr_precision_bits();

/// Sets the MPFR working precision (set_mpfr_precision_bits) for a scope and restores the
/// caller's default exactly on exit. Boost's default MPFR precision is process-wide, so a guard
/// also holds one process-wide recursive lock: the MPFR sections of concurrent analyses run one
/// after another and give the bits of sequential calls; nested guards in one thread are fine.
class MpfrPrecisionGuard {
 public:
  explicit MpfrPrecisionGuard(int bits);
  ~MpfrPrecisionGuard();
  MpfrPrecisionGuard(const MpfrPrecisionGuard&) = delete;
  MpfrPrecisionGuard& operator=(const MpfrPrecisionGuard&) = delete;
  int bits() const { return bits_; }  ///< the effective bits

 private:
  std::unique_lock<std::recursive_mutex> lock_;
  unsigned saved_digits10_;
  int bits_;
};

/// Per-scalar facts and the few functions generic code needs. Generic code calls pm::sqrt_s etc.
/// rather than std:: or boost:: directly, so every scalar in the set works the same way.
template <class T>
struct ScalarTraits;

template <>
struct ScalarTraits<double> {
  static const char* name() { return "double"; }
  static int bits() { return 53; }
};
template <>
struct ScalarTraits<long double> {
  static const char* name() { return "long-double"; }
  static int bits() { return 64; }
};
template <>
struct ScalarTraits<Float128> {
  static const char* name() { return "float128"; }
  static int bits() { return 113; }
};
template <>
struct ScalarTraits<Mpfr> {
  static const char* name() { return "mpfr"; }
  static int bits() { return mpfr_precision_bits(); }
};

/// Unit roundoff 2^-bits of the scalar (at the current MPFR precision for Mpfr).
template <class T>
T unit_roundoff() {
  T u = 1;
  for (int i = 0; i < ScalarTraits<T>::bits(); ++i) u /= 2;
  return u;
}

inline double sqrt_s(double x) { return std::sqrt(x); }
inline long double sqrt_s(long double x) { return std::sqrt(x); }
inline Float128 sqrt_s(const Float128& x) { return boost::multiprecision::sqrt(x); }
inline Mpfr sqrt_s(const Mpfr& x) { return boost::multiprecision::sqrt(x); }

inline double abs_s(double x) { return std::fabs(x); }
inline long double abs_s(long double x) { return std::fabs(x); }
inline Float128 abs_s(const Float128& x) { return boost::multiprecision::abs(x); }
inline Mpfr abs_s(const Mpfr& x) { return boost::multiprecision::abs(x); }

inline double to_double(double x) { return x; }
inline double to_double(long double x) { return static_cast<double>(x); }
inline double to_double(const Float128& x) { return x.convert_to<double>(); }
inline double to_double(const Mpfr& x) { return x.convert_to<double>(); }
inline double to_double(const Rational& x) { return x.convert_to<double>(); }

/// Decimal text with enough significant digits to round-trip T (digits = 0), or `digits` digits.
std::string to_decimal(double x, int digits = 0);
std::string to_decimal(long double x, int digits = 0);
std::string to_decimal(const Float128& x, int digits = 0);
std::string to_decimal(const Mpfr& x, int digits = 0);

/// Converts decimal text ("1.5e-3", "-2", "3/7") to the nearest T. Throws Error(bad_token).
template <class T>
T parse_scalar(const std::string& text);

/// Converts an exact double to T (exactly, for every T in the set).
template <class T>
T from_double(double x) {
  return T(x);
}

}  // namespace pm

/// Instantiates a template for every floating scalar of the closed set. Use at the end of a .cpp:
///   #define PM_X(T) template Foo<T> compute_foo<T>(const Bar&);
///   PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#define PM_INSTANTIATE_FLOAT_SCALARS(X) \
  X(double)                             \
  X(long double)                        \
  X(::pm::Float128)                     \
  X(::pm::Mpfr)
