#include "solve/exact.hpp"

#include <Eigen/Sparse>
#include <cctype>
#include <map>
#include <mpfr.h>

#include "core/error.hpp"

namespace pm {

// ---------------------------------------------------------------------------------------------
// Exact parsing

namespace {

BigInt power_of_ten(long e) {
  BigInt r;
  mpz_ui_pow_ui(r.backend().data(), 10, static_cast<unsigned long>(e));
  return r;
}

Rational parse_decimal(const std::string& s, const std::string& whole) {
  auto bad = [&whole] { return Error(ErrorCode::bad_token, "not an exact decimal number", "\"" + whole + "\""); };
  std::size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  std::string digits;
  long fraction_digits = 0;
  bool any_digit = false;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) digits += s[i++], any_digit = true;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])))
      digits += s[i++], ++fraction_digits, any_digit = true;
  }
  if (!any_digit) throw bad();
  long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) exp_negative = s[i++] == '-';
    if (i == s.size()) throw bad();
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      exponent = exponent * 10 + (s[i++] - '0');
      if (exponent > 100000) throw Error(ErrorCode::bad_token, "decimal exponent too large", "\"" + whole + "\"");
    }
    if (exp_negative) exponent = -exponent;
  }
  if (i != s.size()) throw bad();
  BigInt mantissa;  // explicit base 10: Boost's string constructor reads a leading 0 as octal
  if (mpz_set_str(mantissa.backend().data(), digits.c_str(), 10) != 0) throw bad();
  long scale = exponent - fraction_digits;
  Rational value = scale >= 0 ? Rational(mantissa * power_of_ten(scale))
                              : Rational(mantissa, power_of_ten(-scale));
  return negative ? Rational(-value) : value;
}

}  // namespace

Rational parse_exact_rational(const std::string& text) {
  std::size_t b = 0, e = text.size();
  while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
  std::string s = text.substr(b, e - b);
  auto slash = s.find('/');
  if (slash == std::string::npos) return parse_decimal(s, text);
  Rational num = parse_decimal(s.substr(0, slash), text);
  Rational den = parse_decimal(s.substr(slash + 1), text);
  if (den == 0) throw Error(ErrorCode::bad_token, "zero denominator", "\"" + text + "\"");
  return num / den;
}

// ---------------------------------------------------------------------------------------------
// Exact geometry

std::vector<Rational> exact_squared_lengths(const Surface& surface, bool exact_input) {
  const Complex& c = surface.complex;
  const int E = c.num_edges();
  std::vector<Rational> sq(E);
  if (surface.embedded()) {
    std::vector<std::array<Rational, 3>> p(surface.positions.size());
    const bool use_text = exact_input && surface.position_text.size() == surface.positions.size();
    for (std::size_t v = 0; v < p.size(); ++v)
      for (int k = 0; k < 3; ++k)
        p[v][k] = use_text ? parse_exact_rational(surface.position_text[v][k])
                           : Rational(surface.positions[v][k]);  // exact: mpq_set_d
    for (int e = 0; e < E; ++e) {
      int t = c.edge_tail(e), h = c.edge_head(e);
      Rational s = 0;
      for (int k = 0; k < 3; ++k) {
        Rational d = p[h][k] - p[t][k];
        s += d * d;
      }
      sq[e] = s;
    }
  } else {
    if (surface.edge_sq_lengths.size() != static_cast<std::size_t>(E) &&
        surface.edge_sq_length_text.size() != static_cast<std::size_t>(E))
      throw Error(ErrorCode::usage, "intrinsic surface without a squared length per edge");
    for (int e = 0; e < E; ++e) {
      const std::string* text =
          surface.edge_sq_length_text.size() == static_cast<std::size_t>(E) ? &surface.edge_sq_length_text[e] : nullptr;
      if (text && !text->empty()) {
        if (text->rfind("L:", 0) == 0) {
          Rational l = parse_exact_rational(text->substr(2));
          sq[e] = l * l;
          if (l <= 0) sq[e] = 0;  // reported below
        } else {
          sq[e] = parse_exact_rational(*text);
        }
      } else {
        sq[e] = Rational(surface.edge_sq_lengths.at(e));
      }
    }
  }
  for (int e = 0; e < E; ++e)
    if (!(sq[e] > 0))
      throw Error(ErrorCode::invalid_length, "exact squared length is not positive", "edge " + std::to_string(e));
  return sq;
}

// ---------------------------------------------------------------------------------------------
// Exact LDL^T

ExactLaplacianSolver::ExactLaplacianSolver(int num_vertices, const std::vector<std::array<int, 2>>& edges,
                                           const std::vector<Rational>& weights, int pinned)
    : num_vertices_(num_vertices), pinned_(pinned) {
  if (num_vertices < 1 || pinned < 0 || pinned >= num_vertices || edges.size() != weights.size())
    throw Error(ErrorCode::usage, "ExactLaplacianSolver: bad arguments");
  const int m = num_vertices - 1;
  auto reduced = [pinned](int v) { return v < pinned ? v : v - 1; };
  // Fill-reducing order from the pattern (scalar-free AMD).
  std::vector<Eigen::Triplet<double, int>> pattern;
  for (int i = 0; i < m; ++i) pattern.emplace_back(i, i, 1.0);
  for (auto [u, v] : edges)
    if (u != v && u != pinned && v != pinned) {
      pattern.emplace_back(reduced(u), reduced(v), 1.0);
      pattern.emplace_back(reduced(v), reduced(u), 1.0);
    }
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> P(m, m);
  P.setFromTriplets(pattern.begin(), pattern.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;  // indices()[new] = old
  Eigen::AMDOrdering<int> amd;
  amd(P, order);
  new_of_vertex_.assign(num_vertices, -1);
  vertex_of_new_.assign(m, -1);
  for (int k = 0; k < m; ++k) {
    int old_reduced = order.indices()[k];
    int vertex = old_reduced < pinned ? old_reduced : old_reduced + 1;
    vertex_of_new_[k] = vertex;
    new_of_vertex_[vertex] = k;
  }
  // Assemble: diagonal and strict upper triangle (in the new order) of L_pinned.
  pivots_.assign(m, Rational(0));
  std::vector<std::map<int, Rational>> upper(m);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    auto [u, v] = edges[e];
    if (u == v) continue;
    int a = new_of_vertex_[u], b = new_of_vertex_[v];
    if (a >= 0) pivots_[a] += weights[e];
    if (b >= 0) pivots_[b] += weights[e];
    if (a >= 0 && b >= 0) upper[std::min(a, b)][std::max(a, b)] -= weights[e];
  }
  // Right-looking elimination: A_ij -= A_ki A_kj / d_k for i <= j in row k.
  columns_.resize(m);
  for (int k = 0; k < m; ++k) {
    const Rational& d = pivots_[k];
    if (!(d > 0))
      throw Error(ErrorCode::numerical_failure,
                  "exact LDL^T: pivot <= 0 (the pinned Laplacian is not positive definite; is the "
                  "complex connected?)",
                  ErrorElement::vertex(vertex_of_new_[k]));
    std::vector<std::pair<int, Rational>> row(upper[k].begin(), upper[k].end());
    std::map<int, Rational>().swap(upper[k]);
    auto& col = columns_[k];
    col.reserve(row.size());
    for (auto& [j, a] : row) col.emplace_back(j, a / d);
    for (std::size_t p = 0; p < row.size(); ++p) {
      const int i = row[p].first;
      const Rational& l_i = col[p].second;
      pivots_[i] -= l_i * row[p].second;
      for (std::size_t q = p + 1; q < row.size(); ++q) upper[i][row[q].first] -= l_i * row[q].second;
    }
  }
}

std::vector<Rational> ExactLaplacianSolver::solve(const std::vector<Rational>& b) const {
  if (b.size() != static_cast<std::size_t>(num_vertices_))
    throw Error(ErrorCode::usage, "ExactLaplacianSolver::solve: wrong right-hand side size");
  const int m = num_vertices_ - 1;
  std::vector<Rational> y(m);
  for (int k = 0; k < m; ++k) y[k] = b[vertex_of_new_[k]];
  for (int k = 0; k < m; ++k)
    for (auto& [j, l] : columns_[k]) y[j] -= l * y[k];
  for (int k = 0; k < m; ++k) y[k] /= pivots_[k];
  for (int k = m - 1; k >= 0; --k)
    for (auto& [j, l] : columns_[k]) y[k] -= l * y[j];
  std::vector<Rational> x(num_vertices_, Rational(0));
  for (int k = 0; k < m; ++k) x[vertex_of_new_[k]] = y[k];
  return x;
}

long ExactLaplacianSolver::factor_nonzeros() const {
  long n = 0;
  for (auto& c : columns_) n += static_cast<long>(c.size());
  return n;
}

namespace {
long bits_of(const Rational& q) {
  mpq_srcptr p = q.backend().data();
  return static_cast<long>(mpz_sizeinbase(mpq_numref(p), 2) + mpz_sizeinbase(mpq_denref(p), 2));
}
}  // namespace

long ExactLaplacianSolver::max_entry_bits() const {
  long best = 0;
  for (auto& d : pivots_) best = std::max(best, bits_of(d));
  for (auto& c : columns_)
    for (auto& [j, l] : c) best = std::max(best, bits_of(l));
  return best;
}

// ---------------------------------------------------------------------------------------------
// Dense exact linear algebra

Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic> to_mpfr(const RationalMatrix& m) {
  Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic> out(m.rows, m.cols);
  for (int i = 0; i < m.rows; ++i)
    for (int j = 0; j < m.cols; ++j)
      mpfr_set_q(out(i, j).backend().data(), m(i, j).backend().data(), MPFR_RNDN);
  return out;
}

RationalMatrix solve_exact(const RationalMatrix& A, const RationalMatrix& B) {
  if (A.rows != A.cols || B.rows != A.rows) throw Error(ErrorCode::usage, "solve_exact: shapes");
  const int n = A.rows, c = B.cols;
  RationalMatrix M = A, X = B;
  for (int k = 0; k < n; ++k) {
    int p = k;
    while (p < n && M(p, k) == 0) ++p;
    if (p == n) throw Error(ErrorCode::numerical_failure, "solve_exact: singular matrix");
    if (p != k) {
      for (int j = 0; j < n; ++j) std::swap(M(k, j), M(p, j));
      for (int j = 0; j < c; ++j) std::swap(X(k, j), X(p, j));
    }
    Rational inv = 1 / M(k, k);
    for (int j = 0; j < n; ++j) M(k, j) *= inv;
    for (int j = 0; j < c; ++j) X(k, j) *= inv;
    for (int i = 0; i < n; ++i) {
      if (i == k || M(i, k) == 0) continue;
      Rational f = M(i, k);
      for (int j = 0; j < n; ++j) M(i, j) -= f * M(k, j);
      for (int j = 0; j < c; ++j) X(i, j) -= f * X(k, j);
    }
  }
  return X;
}

// ---------------------------------------------------------------------------------------------
// Exact periods


// ---------------------------------------------------------------------------------------------
// Genus 1

ExactGenusOneTau exact_genus_one_tau(const RationalMatrix& H) {
  if (H.rows != 2 || H.cols != 2 || H(0, 1) != H(1, 0))
    throw Error(ErrorCode::usage, "exact_genus_one_tau: H must be 2x2 symmetric");
  Rational det = H(0, 0) * H(1, 1) - H(0, 1) * H(0, 1);
  if (!(H(1, 1) > 0) || !(det > 0))
    throw Error(ErrorCode::usage, "exact_genus_one_tau: H must be positive definite");
  ExactGenusOneTau t;
  t.re = -H(0, 1) / H(1, 1);
  t.im_squared = det / (H(1, 1) * H(1, 1));
  // sqrt(p/q) = sqrt(p q) / q; pull square factors out of N = p q.
  mpq_srcptr dq = det.backend().data();
  BigInt N, q(mpq_denref(dq)), coefficient = 1;
  mpz_mul(N.backend().data(), mpq_numref(dq), mpq_denref(dq));
  for (long d = 2; d < 10000 && d * d <= N; ++d) {
    BigInt dd = d * d;
    while (N % dd == 0) {
      N /= dd;
      coefficient *= d;
    }
  }
  if (mpz_perfect_square_p(N.backend().data())) {
    BigInt r;
    mpz_sqrt(r.backend().data(), N.backend().data());
    coefficient *= r;
    N = 1;
  }
  t.im_coefficient = Rational(coefficient, q) / H(1, 1);
  t.im_radicand = N;
  return t;
}

std::string ExactGenusOneTau::text() const {
  std::string im;
  if (im_radicand == 1) {
    im = im_coefficient.str();
  } else {
    BigInt num = numerator(im_coefficient), den = denominator(im_coefficient);
    im = (num == 1 ? std::string() : num.str() + "*") + "sqrt(" + im_radicand.str() + ")" +
         (den == 1 ? std::string() : "/" + den.str());
  }
  return "re = " + re.str() + ", im = " + im;
}

namespace {
std::string decimal_of(const Rational& value, bool take_sqrt, int digits) {
  if (digits < 1) digits = 1;
  mpfr_t x;
  mpfr_init2(x, static_cast<mpfr_prec_t>(digits * 3.3219280948873623) + 16);
  mpfr_set_q(x, value.backend().data(), MPFR_RNDN);
  if (take_sqrt) mpfr_sqrt(x, x, MPFR_RNDN);
  char* buffer = nullptr;
  mpfr_asprintf(&buffer, "%.*Re", digits - 1, x);
  std::string s(buffer);
  mpfr_free_str(buffer);
  mpfr_clear(x);
  return s;
}
}  // namespace

std::string ExactGenusOneTau::re_decimal(int digits) const { return decimal_of(re, false, digits); }
std::string ExactGenusOneTau::im_decimal(int digits) const { return decimal_of(im_squared, true, digits); }

}  // namespace pm
