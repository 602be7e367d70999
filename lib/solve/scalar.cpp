#include "solve/scalar.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace pm {

int set_mpfr_precision_bits(int bits) {
  if (bits < 24 || bits > 4096)
    throw Error(ErrorCode::unsupported_precision, "MPFR precision must be 24..4096 bits",
                std::to_string(bits) + " bits");
  // Boost takes decimal digits; pick the fewest digits whose binary precision is >= bits.
  for (unsigned d = 1;; ++d) {
    Mpfr::default_precision(d);
    if (mpfr_precision_bits() >= bits) return mpfr_precision_bits();
  }
}

namespace {
std::recursive_mutex& mpfr_default_precision_mutex() {
  static std::recursive_mutex m;
  return m;
}
}  // namespace

MpfrPrecisionGuard::MpfrPrecisionGuard(int bits)
    : lock_(mpfr_default_precision_mutex()), saved_digits10_(Mpfr::default_precision()) {
  bits_ = set_mpfr_precision_bits(bits);
}

MpfrPrecisionGuard::~MpfrPrecisionGuard() { Mpfr::default_precision(saved_digits10_); }

int mpfr_precision_bits() {
  Mpfr probe = 0;
  return static_cast<int>(mpfr_get_prec(probe.backend().data()));
}

template <class F>
static std::string format_with(F&& x, int digits, int default_digits) {
  std::ostringstream os;
  os.precision(digits > 0 ? digits : default_digits);
  os << std::scientific << x;
  return os.str();
}

std::string to_decimal(double x, int digits) { return format_with(x, digits, 17); }
std::string to_decimal(long double x, int digits) { return format_with(x, digits, 21); }
std::string to_decimal(const Float128& x, int digits) { return format_with(x, digits, 36); }
std::string to_decimal(const Mpfr& x, int digits) {
  // round-trip digits for b bits: ceil(b*log10(2)) + 1
  int d = static_cast<int>(std::ceil(mpfr_get_prec(x.backend().data()) * 0.30102999566398120)) + 1;
  return format_with(x, digits, d);
}

template <class T>
T parse_scalar(const std::string& text) {
  try {
    auto slash = text.find('/');
    if (slash != std::string::npos) {
      T num = parse_scalar<T>(text.substr(0, slash));
      T den = parse_scalar<T>(text.substr(slash + 1));
      return num / den;
    }
    if constexpr (std::is_floating_point_v<T>) {
      size_t pos = 0;
      long double v = std::stold(text, &pos);
      if (pos != text.size()) throw std::invalid_argument("trailing");
      if constexpr (std::is_same_v<T, double>) return std::stod(text);
      return static_cast<T>(v);
    } else {
      return T(text);
    }
  } catch (const Error&) {
    throw;
  } catch (const std::exception&) {
    throw Error(ErrorCode::bad_token, "not a number", "\"" + text + "\"");
  }
}

template double parse_scalar<double>(const std::string&);
template long double parse_scalar<long double>(const std::string&);
template Float128 parse_scalar<Float128>(const std::string&);
template Mpfr parse_scalar<Mpfr>(const std::string&);
template Rational parse_scalar<Rational>(const std::string&);

}  // namespace pm
