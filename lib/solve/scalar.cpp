#include "solve/scalar.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace pm {

static void check_mpfr_bits(int bits) {
  if (bits < 24 || bits > 4096)
    throw Error(ErrorCode::unsupported_precision, "MPFR precision must be 24..4096 bits",
                std::to_string(bits) + " bits");
}

unsigned long mpfr_thread_bits() { return boost::multiprecision::detail::pm_mpfr_thread_bits; }
void set_mpfr_thread_bits(unsigned long bits) {
  boost::multiprecision::detail::pm_mpfr_thread_bits = bits;
}

MpfrPrecisionScope::MpfrPrecisionScope(int bits) : bits_(bits), saved_(mpfr_thread_bits()) {
  check_mpfr_bits(bits);
  set_mpfr_thread_bits(static_cast<unsigned long>(bits));
}

MpfrPrecisionScope::~MpfrPrecisionScope() { set_mpfr_thread_bits(saved_); }

int set_mpfr_precision_bits(int bits) {
  check_mpfr_bits(bits);
  set_mpfr_thread_bits(static_cast<unsigned long>(bits));
  return bits;
}

int mpfr_precision_bits() {
  if (unsigned long bits = mpfr_thread_bits()) return static_cast<int>(bits);
  Mpfr probe = 0;
  return static_cast<int>(mpfr_get_prec(probe.backend().data()));
}

std::optional<Rational> exact_rational_sqrt(const Rational& x) {
  if (x < 0) return std::nullopt;
  mpq_srcptr q = x.backend().data();
  if (!mpz_perfect_square_p(mpq_numref(q)) || !mpz_perfect_square_p(mpq_denref(q)))
    return std::nullopt;
  BigInt n, d;
  mpz_sqrt(n.backend().data(), mpq_numref(q));
  mpz_sqrt(d.backend().data(), mpq_denref(q));
  return Rational(n, d);
}

Rational sqrt_s(const Rational& x, const char* what) {
  std::optional<Rational> r = exact_rational_sqrt(x);
  if (!r) throw Error(ErrorCode::not_rational, what, x.str());
  return *r;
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

std::string to_decimal(const Rational& x, int digits) {
  if (digits <= 0) return x.str();
  mpfr_t r;
  mpfr_init2(r, static_cast<mpfr_prec_t>(digits * 3.3219280948873623) + 16);
  mpfr_set_q(r, x.backend().data(), MPFR_RNDN);
  char* buffer = nullptr;
  mpfr_asprintf(&buffer, "%.*Re", digits - 1, r);
  std::string out(buffer);
  mpfr_free_str(buffer);
  mpfr_clear(r);
  return out;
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
