// Flat tori C / (Z + tau Z) as intrinsic Δ-complexes with exact rational squared lengths.
// Proofs: proofs/reference-surfaces.md, "Flat tori".
#include <gmp.h>
#include <mpfr.h>

#include <boost/multiprecision/gmp.hpp>
#include <cctype>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "generate/lifted_mesh.hpp"
#include "generate/reference_surfaces.hpp"

namespace pm {
namespace {

using ExactRational =
    boost::multiprecision::number<boost::multiprecision::gmp_rational, boost::multiprecision::et_off>;
using generate_detail::LiftedMesh;
using generate_detail::SplitMix64;

/// Base-10 integer from decimal digits (an optional leading '-'). Boost's string constructor
/// would read a leading 0 as octal ("017" = 15), so the base is given explicitly.
boost::multiprecision::mpz_int decimal_integer(const std::string& digits) {
  boost::multiprecision::mpz_int z;
  if (mpz_set_str(z.backend().data(), digits.c_str(), 10) != 0)
    throw Error(ErrorCode::usage, "not a decimal integer", digits);
  return z;
}

ExactRational parse_rational(const std::string& text) {
  auto bad = [&]() { return Error(ErrorCode::usage, "not an exact rational number: '" + text + "'"); };
  std::string s;
  for (char ch : text)
    if (!std::isspace(static_cast<unsigned char>(ch))) s += ch;
  if (s.empty()) throw bad();
  size_t slash = s.find('/');
  auto parse_integer = [&](const std::string& digits) {
    size_t i = (digits.size() > 0 && (digits[0] == '+' || digits[0] == '-')) ? 1 : 0;
    if (i == digits.size()) throw bad();
    for (size_t k = i; k < digits.size(); ++k)
      if (!std::isdigit(static_cast<unsigned char>(digits[k]))) throw bad();
    return ExactRational(decimal_integer(digits[0] == '+' ? digits.substr(1) : digits));
  };
  if (slash != std::string::npos) {
    ExactRational p = parse_integer(s.substr(0, slash)), q = parse_integer(s.substr(slash + 1));
    if (q == 0) throw bad();
    return p / q;
  }
  // Decimal: [sign] digits [. digits] [e [sign] digits]
  size_t i = 0;
  bool negative = false;
  if (s[i] == '+' || s[i] == '-') negative = s[i++] == '-';
  std::string mantissa;
  long fraction_digits = 0;
  bool seen_point = false;
  for (; i < s.size() && s[i] != 'e' && s[i] != 'E'; ++i) {
    if (s[i] == '.' && !seen_point) {
      seen_point = true;
    } else if (std::isdigit(static_cast<unsigned char>(s[i]))) {
      mantissa += s[i];
      if (seen_point) ++fraction_digits;
    } else {
      throw bad();
    }
  }
  if (mantissa.empty()) throw bad();
  long exponent = 0;
  if (i < s.size()) {
    std::string e = s.substr(i + 1);
    ExactRational ev = parse_integer(e);
    if (abs(ev) > 4000) throw bad();
    exponent = std::stol(e[0] == '+' ? e.substr(1) : e);
  }
  exponent -= fraction_digits;
  ExactRational value{decimal_integer(mantissa)};
  ExactRational ten_power{boost::multiprecision::mpz_int(1)};
  for (long k = 0; k < std::labs(exponent); ++k) ten_power *= 10;
  value = exponent >= 0 ? value * ten_power : value / ten_power;
  return negative ? -value : value;
}

/// Correctly rounded (to nearest) double of an exact rational.
double to_nearest_double(const ExactRational& q) {
  mpfr_t x;
  mpfr_init2(x, 53);
  mpfr_set_q(x, q.backend().data(), MPFR_RNDN);
  double d = mpfr_get_d(x, MPFR_RNDN);
  mpfr_clear(x);
  return d;
}

std::string rational_text(const ExactRational& q) { return q.str(); }

Surface flat_torus_exact(const ExactRational& tau_re, const ExactRational& tau_im, int n, int m,
                         const FlatTorusOptions& options) {
  if (!(tau_im > 0)) throw Error(ErrorCode::usage, "flat torus needs Im tau > 0");
  if (n < 1 || m < 1) throw Error(ErrorCode::usage, "flat torus grid needs n, m >= 1");
  if (!(options.jitter >= 0 && options.jitter < 0.125))
    throw Error(ErrorCode::usage, "flat torus jitter must be in [0, 0.125) grid steps");
  if ((long long)n * m > 50'000'000) throw Error(ErrorCode::usage, "flat torus grid too large");

  SplitMix64 rng(options.seed);
  const int NV = n * m;
  // Exact jitter of each torus vertex (i, j), i < n, j < m, in grid steps.
  std::vector<ExactRational> jitter_u(NV), jitter_v(NV);
  for (int q = 0; q < NV; ++q) {
    if (options.jitter > 0) {
      double du = options.jitter * rng.symmetric_unit();
      double dv = options.jitter * rng.symmetric_unit();
      jitter_u[q] = ExactRational(du);
      jitter_v[q] = ExactRational(dv);
    }
  }
  const ExactRational b_re = tau_re + options.shear;  // second basis vector tau + shear
  const ExactRational inv_n = ExactRational(1) / n, inv_m = ExactRational(1) / m;
  auto lifted_index = [&](int i, int j) { return j * (n + 1) + i; };
  auto torus_index = [&](int i, int j) { return (j % m) * n + (i % n); };
  const int LV = (n + 1) * (m + 1);
  // Lattice coordinates (u, v) of each lifted vertex: z = u / n + (v / m) (tau + shear).
  std::vector<ExactRational> lu(LV), lv(LV);
  LiftedMesh lift;
  lift.coords.resize(LV);
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) {
      int a = lifted_index(i, j), q = torus_index(i, j);
      lu[a] = ExactRational(i) + jitter_u[q];
      lv[a] = ExactRational(j) + jitter_v[q];
      ExactRational x = lu[a] * inv_n + lv[a] * inv_m * b_re, y = lv[a] * inv_m * tau_im;
      lift.coords[a] = {to_nearest_double(x), to_nearest_double(y)};
    }
  lift.faces.reserve(2 * NV);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      int p00 = lifted_index(i, j), p10 = lifted_index(i + 1, j), p11 = lifted_index(i + 1, j + 1),
          p01 = lifted_index(i, j + 1);
      bool main_diagonal = true;
      if (options.diagonals == DiagonalPattern::alternating) main_diagonal = (i + j) % 2 == 0;
      if (options.diagonals == DiagonalPattern::random) main_diagonal = (rng.next() >> 63) == 0;
      if (main_diagonal) {
        lift.faces.push_back({p00, p10, p11});
        lift.faces.push_back({p00, p11, p01});
      } else {
        lift.faces.push_back({p00, p10, p01});
        lift.faces.push_back({p10, p11, p01});
      }
    }
  // Bottom row glued to the top row (translation by tau + shear), right column to the left
  // column (translation by -1); each pair is (a->b) ~ (image b -> image a).
  for (int i = 0; i < n; ++i)
    lift.gluing.push_back({{{lifted_index(i, 0), lifted_index(i + 1, 0)},
                            {lifted_index(i + 1, m), lifted_index(i, m)}}});
  for (int j = 0; j < m; ++j)
    lift.gluing.push_back({{{lifted_index(n, j), lifted_index(n, j + 1)},
                            {lifted_index(0, j + 1), lifted_index(0, j)}}});

  auto glued = generate_detail::glue_lifted_mesh(lift);
  Surface& s = glued.surface;
  const int E = s.complex.num_edges();
  s.edge_sq_length_text.resize(E);
  // Without jitter an edge's length depends only on its grid offset: compute each once.
  std::map<std::pair<int, int>, std::pair<double, std::string>> by_offset;
  for (int e = 0; e < E; ++e) {
    auto [a, b] = glued.edge_lifted[e];
    std::pair<int, int> offset{b % (n + 1) - a % (n + 1), b / (n + 1) - a / (n + 1)};
    if (options.jitter == 0) {
      auto it = by_offset.find(offset);
      if (it != by_offset.end()) {
        s.edge_sq_lengths[e] = it->second.first;
        s.edge_sq_length_text[e] = it->second.second;
        continue;
      }
    }
    ExactRational du = lu[b] - lu[a], dv = lv[b] - lv[a];
    ExactRational dx = du * inv_n + dv * inv_m * b_re, dy = dv * inv_m * tau_im;
    ExactRational sq = dx * dx + dy * dy;
    s.edge_sq_lengths[e] = to_nearest_double(sq);
    s.edge_sq_length_text[e] = rational_text(sq);
    if (options.jitter == 0) by_offset[offset] = {s.edge_sq_lengths[e], s.edge_sq_length_text[e]};
  }
  return s;
}

}  // namespace

std::string canonical_rational_text(const std::string& text) { return rational_text(parse_rational(text)); }

Surface flat_torus(double tau_re, double tau_im, int n, int m, const FlatTorusOptions& options) {
  if (!std::isfinite(tau_re) || !std::isfinite(tau_im)) throw Error(ErrorCode::usage, "tau must be finite");
  return flat_torus_exact(ExactRational(tau_re), ExactRational(tau_im), n, m, options);
}

Surface flat_torus(const std::string& tau_re, const std::string& tau_im, int n, int m,
                   const FlatTorusOptions& options) {
  return flat_torus_exact(parse_rational(tau_re), parse_rational(tau_im), n, m, options);
}

Surface one_vertex_torus(double tau_re, double tau_im) { return flat_torus(tau_re, tau_im, 1, 1); }

Surface one_vertex_torus(const std::string& tau_re, const std::string& tau_im) {
  return flat_torus(tau_re, tau_im, 1, 1);
}

}  // namespace pm
