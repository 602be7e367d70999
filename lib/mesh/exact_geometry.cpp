#include "mesh/exact_geometry.hpp"

#include <gmp.h>
#include <mpfr.h>

#include <cmath>
#include <memory>

#include "core/error.hpp"
#include "mesh/text_scan.hpp"

namespace pm::mesh_detail {

namespace {

// RAII wrapper of an mpq_t.
struct Q {
  mpq_t v;
  Q() { mpq_init(v); }
  explicit Q(double d) {
    mpq_init(v);
    mpq_set_d(v, d);  // exact: a finite double is a dyadic rational
  }
  ~Q() { mpq_clear(v); }
  Q(const Q&) = delete;
  Q& operator=(const Q&) = delete;
};

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

// Strict decimal "[+-]digits[.digits][(e|E)[+-]digits]" (at least one digit in the mantissa)
// into an exact rational. False on other syntax or an absurd exponent.
bool decimal_to_rational(std::string_view s, mpq_t out) {
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  std::size_t epos = s.find_first_of("eE");
  std::string_view mant = s.substr(0, epos);
  long exponent = 0;
  if (epos != std::string_view::npos) {
    std::string_view ex = s.substr(epos + 1);
    bool eneg = false;
    if (!ex.empty() && (ex[0] == '+' || ex[0] == '-')) {
      eneg = ex[0] == '-';
      ex.remove_prefix(1);
    }
    if (!all_digits(ex) || ex.size() > 7) return false;
    exponent = std::stol(std::string(ex));
    if (eneg) exponent = -exponent;
  }
  std::size_t dot = mant.find('.');
  std::string digits(mant.substr(0, dot));
  if (dot != std::string_view::npos) {
    std::string_view frac = mant.substr(dot + 1);
    digits += frac;
    exponent -= static_cast<long>(frac.size());
  }
  if (!all_digits(digits)) return false;
  if (exponent > 1000000 || exponent < -1000000) return false;
  mpz_t num, pow;
  mpz_init_set_str(num, digits.c_str(), 10);
  mpz_init(pow);
  mpz_ui_pow_ui(pow, 10, static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
  mpq_set_z(out, num);
  if (exponent >= 0) {
    mpz_mul(mpq_numref(out), mpq_numref(out), pow);
  } else {
    mpz_set(mpq_denref(out), pow);
    mpq_canonicalize(out);
  }
  if (negative) mpq_neg(out, out);
  mpz_clear(num);
  mpz_clear(pow);
  return true;
}

// "p/q" with p an optionally signed integer and q a positive integer.
bool fraction_to_rational(std::string_view s, mpq_t out) {
  std::size_t slash = s.find('/');
  std::string_view p = s.substr(0, slash), q = s.substr(slash + 1);
  bool negative = false;
  if (!p.empty() && (p[0] == '+' || p[0] == '-')) {
    negative = p[0] == '-';
    p.remove_prefix(1);
  }
  if (!all_digits(p) || !all_digits(q)) return false;
  mpz_set_str(mpq_numref(out), std::string(p).c_str(), 10);
  mpz_set_str(mpq_denref(out), std::string(q).c_str(), 10);
  if (mpz_sgn(mpq_denref(out)) == 0) return false;
  mpq_canonicalize(out);
  if (negative) mpq_neg(out, out);
  return true;
}

// The exact squared length described by (text, value); see strict_triangle_exact.
void squared_length_rational(std::string_view text, double value, mpq_t out) {
  bool ok;
  if (text.empty()) {
    mpq_set_d(out, value);
    ok = true;
  } else if (text.substr(0, 2) == "L:") {
    ok = decimal_to_rational(text.substr(2), out);
    if (ok) mpq_mul(out, out, out);
  } else if (text.find('/') != std::string_view::npos) {
    ok = fraction_to_rational(text, out);
  } else {
    ok = decimal_to_rational(text, out);
  }
  if (!ok) throw Error(ErrorCode::bad_token, "squared length text '" + std::string(text.substr(0, 40)) + "' is not an exact number");
}

}  // namespace

bool parse_exact_number(std::string_view text, double& nearest) {
  if (text.find('/') == std::string_view::npos) {
    Q check;
    return parse_double(text, nearest) && (decimal_to_rational(text, check.v) || !std::isfinite(nearest));
  }
  Q q;
  if (!fraction_to_rational(text, q.v)) return false;
  mpfr_t r;
  mpfr_init2(r, 53);
  mpfr_set_q(r, q.v, MPFR_RNDN);
  nearest = mpfr_get_d(r, MPFR_RNDN);
  mpfr_clear(r);
  return true;
}

bool collinear_exact(const std::array<double, 3>& a, const std::array<double, 3>& b,
                     const std::array<double, 3>& c) {
  // Filter: orient2d of each coordinate-plane projection (Shewchuk's ccwerrboundA), valid when
  // nothing overflows or underflows; a projection with a certified non-zero determinant proves
  // the points are not collinear.
  const double eps = std::ldexp(1.0, -53);
  const double bound_factor = (3.0 + 16.0 * eps) * eps;
  bool undecided = false;
  for (int k = 0; k < 3; ++k) {
    const int i = k, j = (k + 1) % 3;
    const double left = (a[i] - c[i]) * (b[j] - c[j]);
    const double right = (a[j] - c[j]) * (b[i] - c[i]);
    const double det = left - right;
    const double bound = bound_factor * (std::fabs(left) + std::fabs(right));
    if (!std::isfinite(det) || !std::isfinite(bound) || bound < 1e-280) {
      undecided = true;
      continue;
    }
    if (std::fabs(det) > bound) return false;
    if (det != 0 || bound != 0) undecided = true;
  }
  if (!undecided) return true;  // every projection is exactly 0 with zero error bound
  // Exact: the three 2x2 minors of the differences.
  Q d1[3], d2[3], t1, t2;
  for (int k = 0; k < 3; ++k) {
    Q ak(a[k]), bk(b[k]), ck(c[k]);
    mpq_sub(d1[k].v, bk.v, ak.v);
    mpq_sub(d2[k].v, ck.v, ak.v);
  }
  for (int k = 0; k < 3; ++k) {
    const int i = k, j = (k + 1) % 3;
    mpq_mul(t1.v, d1[i].v, d2[j].v);
    mpq_mul(t2.v, d1[j].v, d2[i].v);
    if (!mpq_equal(t1.v, t2.v)) return false;
  }
  return true;
}

bool strict_triangle_exact(const std::array<std::string_view, 3>& text, const std::array<double, 3>& value) {
  Q s[3], sum, prod, sq;
  for (int k = 0; k < 3; ++k) squared_length_rational(text[k], value[k], s[k].v);
  // 16A^2 = 2(ab + bc + ca) - (a^2 + b^2 + c^2)
  for (int k = 0; k < 3; ++k) {
    mpq_mul(prod.v, s[k].v, s[(k + 1) % 3].v);
    mpq_add(sum.v, sum.v, prod.v);
  }
  mpq_add(sum.v, sum.v, sum.v);
  for (int k = 0; k < 3; ++k) {
    mpq_mul(sq.v, s[k].v, s[k].v);
    mpq_sub(sum.v, sum.v, sq.v);
  }
  return mpq_sgn(sum.v) > 0;
}

std::string exact_squared_distance_text(const std::array<double, 3>& p, const std::array<double, 3>& q) {
  Q total, d, sq;
  for (int k = 0; k < 3; ++k) {
    Q pk(p[k]), qk(q[k]);
    mpq_sub(d.v, pk.v, qk.v);
    mpq_mul(sq.v, d.v, d.v);
    mpq_add(total.v, total.v, sq.v);
  }
  std::unique_ptr<char, void (*)(void*)> str(mpq_get_str(nullptr, 10, total.v), free);
  return std::string(str.get());
}

}  // namespace pm::mesh_detail
