// periodmatrix: the few transcendental functions lib/reduce needs, for every floating scalar of
// the closed set (solve/scalar.hpp provides sqrt_s, abs_s only). Header-only, additive.
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/error.hpp"
#include "solve/scalar.hpp"

namespace pm {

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
