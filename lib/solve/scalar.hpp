// periodmatrix: the scalar policy. The numeric layer (lib/solve, lib/forms, lib/period) is
// templated over a scalar T from one closed set, instantiated explicitly at the end of each .cpp
// with PM_INSTANTIATE_FLOAT_SCALARS. The precision is chosen once, at the API or CLI boundary.
//
// Floating scalars: double, long double, Float128 (GCC __float128 via Boost), Mpfr (Boost MPFR,
// variable precision, expression templates OFF). Exact rationals (Rational, GMP mpq) share the
// kernels that need no rounding (PM_INSTANTIATE_ALL_SCALARS: cotan weights, wedge); where those
// need a square root, sqrt_s(Rational) returns it exactly or throws Error(not_rational).
#pragma once
#include <boost/multiprecision/eigen.hpp>
#include <boost/multiprecision/float128.hpp>
#include <boost/multiprecision/gmp.hpp>
// Everything Boost's MPFR header includes, first, so that the macro below renames nothing in them.
#include <boost/cstdint.hpp>
#include <boost/math/special_functions/fpclassify.hpp>
#include <boost/multiprecision/debug_adaptor.hpp>
#include <boost/multiprecision/detail/atomic.hpp>
#include <boost/multiprecision/detail/big_lanczos.hpp>
#include <boost/multiprecision/detail/digits.hpp>
#include <boost/multiprecision/number.hpp>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>

#include "core/error.hpp"

// Exact MPFR precision in bits, per thread. Boost 1.74 keeps the default precision of
// mpfr_float_backend<0> as one process-wide count of decimal digits and converts it with
// detail::digits10_2_2 whenever a value is created (77 digits give 257 bits; no count gives 256).
// Here, and only here, Boost's MPFR header is compiled with that conversion routed through
// pm_mpfr_new_value_bits, which returns this thread's MpfrPrecisionScope bits when one is active
// and Boost's own conversion otherwise. No other file of the project includes Boost's MPFR
// header (tests/solve/test_scalar.cpp checks the exact bits and the per-thread independence).
namespace boost::multiprecision::detail {
/// Bits of new Mpfr values on this thread; 0 means Boost's process-wide decimal default.
inline thread_local unsigned long pm_mpfr_thread_bits = 0;
inline unsigned long pm_mpfr_new_value_bits(unsigned long digits10) {
  return pm_mpfr_thread_bits != 0 ? pm_mpfr_thread_bits : digits10_2_2(digits10);
}
}  // namespace boost::multiprecision::detail
#define digits10_2_2 pm_mpfr_new_value_bits
#include <boost/multiprecision/mpfr.hpp>
#undef digits10_2_2

namespace pm {

using Float128 = boost::multiprecision::float128;
using Mpfr = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<0>,
                                           boost::multiprecision::et_off>;
using Rational = boost::multiprecision::number<boost::multiprecision::gmp_rational,
                                               boost::multiprecision::et_off>;
using BigInt = boost::multiprecision::number<boost::multiprecision::gmp_int,
                                             boost::multiprecision::et_off>;

/// The MPFR working precision of this thread for the scope's lifetime: every Mpfr value created
/// meanwhile on this thread (literals, temporaries, results of arithmetic) has exactly `bits`
/// bits. The destructor restores the thread's previous precision, also during unwinding. Other
/// threads are unaffected, so concurrent analyses at different precisions run in parallel and give
/// the bits of sequential calls. pm::parallel_for hands the caller's precision to its workers.
/// Throws Error(unsupported_precision) unless 24 <= bits <= 4096.
class MpfrPrecisionScope {
 public:
  explicit MpfrPrecisionScope(int bits);
  ~MpfrPrecisionScope();
  MpfrPrecisionScope(const MpfrPrecisionScope&) = delete;
  MpfrPrecisionScope& operator=(const MpfrPrecisionScope&) = delete;
  int bits() const { return bits_; }

 private:
  int bits_;
  unsigned long saved_;
};

/// Sets this thread's MPFR working precision to exactly `bits` (24..4096), without restoring it;
/// returns `bits`. Prefer MpfrPrecisionScope, which restores the caller's precision.
int set_mpfr_precision_bits(int bits);
/// The precision in bits of Mpfr values created now on this thread.
int mpfr_precision_bits();
/// This thread's scope precision in bits, 0 when none is set (Boost's process-wide default
/// applies); for handing the precision to worker threads (set_mpfr_thread_bits).
unsigned long mpfr_thread_bits();
void set_mpfr_thread_bits(unsigned long bits);

/// Per-scalar facts and the functions generic code needs (sqrt_s, abs_s, log_s, exp_s, cos_s,
/// sin_s, atan_s, floor_s, isfinite_s, pi_s, nearest_integer). Generic code calls these rather
/// than std:: or boost:: directly, so every scalar in the set works the same way.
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

template <>
struct ScalarTraits<Rational> {
  static const char* name() { return "exact"; }
};

/// True for the exact scalar (Rational): no rounding, and no square root unless it is rational.
template <class T>
inline constexpr bool is_exact_v = std::is_same_v<T, Rational>;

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

/// sqrt(x) when x >= 0 is the square of a rational (numerator and denominator of the reduced
/// fraction both perfect squares), else nullopt.
std::optional<Rational> exact_rational_sqrt(const Rational& x);
/// The exact scalar's square-root hook of generic code: the rational square root of x, or
/// Error(not_rational, what) where it would be irrational (tests/solve/test_scalar.cpp).
Rational sqrt_s(const Rational& x, const char* what = "square root of a rational that is not a square");

inline double abs_s(double x) { return std::fabs(x); }
inline long double abs_s(long double x) { return std::fabs(x); }
inline Float128 abs_s(const Float128& x) { return boost::multiprecision::abs(x); }
inline Mpfr abs_s(const Mpfr& x) { return boost::multiprecision::abs(x); }
inline Rational abs_s(const Rational& x) { return boost::multiprecision::abs(x); }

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
/// Exact rationals: "p/q" (or "p") when digits = 0, else `digits` significant decimal digits.
std::string to_decimal(const Rational& x, int digits = 0);

/// Converts decimal text ("1.5e-3", "-2", "3/7") to the nearest T. Throws Error(bad_token).
template <class T>
T parse_scalar(const std::string& text);

/// Converts an exact double to T (exactly, for every T in the set).
template <class T>
T from_double(double x) {
  return T(x);
}

inline double log_s(double x) { return std::log(x); }
inline long double log_s(long double x) { return std::log(x); }
inline Float128 log_s(const Float128& x) { return boost::multiprecision::log(x); }
inline Mpfr log_s(const Mpfr& x) { return boost::multiprecision::log(x); }

inline double exp_s(double x) { return std::exp(x); }
inline long double exp_s(long double x) { return std::exp(x); }
inline Float128 exp_s(const Float128& x) { return boost::multiprecision::exp(x); }
inline Mpfr exp_s(const Mpfr& x) { return boost::multiprecision::exp(x); }

inline double cos_s(double x) { return std::cos(x); }
inline long double cos_s(long double x) { return std::cos(x); }
inline Float128 cos_s(const Float128& x) { return boost::multiprecision::cos(x); }
inline Mpfr cos_s(const Mpfr& x) { return boost::multiprecision::cos(x); }

inline double sin_s(double x) { return std::sin(x); }
inline long double sin_s(long double x) { return std::sin(x); }
inline Float128 sin_s(const Float128& x) { return boost::multiprecision::sin(x); }
inline Mpfr sin_s(const Mpfr& x) { return boost::multiprecision::sin(x); }

inline double atan_s(double x) { return std::atan(x); }
inline long double atan_s(long double x) { return std::atan(x); }
inline Float128 atan_s(const Float128& x) { return boost::multiprecision::atan(x); }
inline Mpfr atan_s(const Mpfr& x) { return boost::multiprecision::atan(x); }

inline double floor_s(double x) { return std::floor(x); }
inline long double floor_s(long double x) { return std::floor(x); }
inline Float128 floor_s(const Float128& x) { return boost::multiprecision::floor(x); }
inline Mpfr floor_s(const Mpfr& x) { return boost::multiprecision::floor(x); }

inline bool isfinite_s(double x) { return std::isfinite(x); }
inline bool isfinite_s(long double x) { return std::isfinite(x); }
inline bool isfinite_s(const Float128& x) { return boost::multiprecision::isfinite(x); }
inline bool isfinite_s(const Mpfr& x) { return boost::multiprecision::isfinite(x); }

/// π at the working precision of T (4 atan 1, computed at the current MPFR precision for Mpfr).
template <class T>
T pi_s() {
  return 4 * atan_s(T(1));
}

/// The integer n = floor(x + 1/2), so that x - n lies in [-1/2, 1/2). Throws
/// Error(numerical_failure) when x is not finite or |n| would exceed 2^62.
template <class T>
std::int64_t nearest_integer(const T& x) {
  if (!isfinite_s(x)) throw Error(ErrorCode::numerical_failure, "rounding a non-finite value");
  T n = floor_s(x + T(1) / 2);
  if (abs_s(n) > T(4611686018427387904.0))
    throw Error(ErrorCode::numerical_failure, "integer part exceeds 2^62", to_decimal(to_double(x)));
  if constexpr (std::is_floating_point_v<T>)
    return static_cast<std::int64_t>(n);
  else
    return n.template convert_to<long long>();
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

/// The floating scalars and the exact one (Rational), for the kernels every scalar shares
/// (cotan weights, wedge); a square root of a Rational goes through the sqrt_s hook.
#define PM_INSTANTIATE_ALL_SCALARS(X) \
  PM_INSTANTIATE_FLOAT_SCALARS(X)     \
  X(::pm::Rational)
