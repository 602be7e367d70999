// Smith normal form against brute force (determinantal divisors), transforms against their
// materialized matrices. proofs/homology.md names these tests.
#include <doctest/doctest.h>

#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "homology/integer_matrix.hpp"
#include "homology/smith.hpp"

using namespace pm;

namespace {

using Grid = std::vector<std::vector<std::int64_t>>;

// Deterministic, platform-independent draws in [lo, hi].
struct Draw {
  std::mt19937_64 rng;
  explicit Draw(std::uint64_t seed) : rng(seed) {}
  int operator()(int lo, int hi) { return lo + static_cast<int>(rng() % std::uint64_t(hi - lo + 1)); }
};

// Laplace expansion along the first row: independent of the library's Bareiss determinant.
std::int64_t laplace_det(const Grid& m) {
  const std::size_t n = m.size();
  if (n == 0) return 1;
  if (n == 1) return m[0][0];
  std::int64_t det = 0;
  for (std::size_t j = 0; j < n; ++j) {
    if (m[0][j] == 0) continue;
    Grid minor;
    for (std::size_t r = 1; r < n; ++r) {
      std::vector<std::int64_t> row;
      for (std::size_t c = 0; c < n; ++c)
        if (c != j) row.push_back(m[r][c]);
      minor.push_back(row);
    }
    det += (j % 2 ? -1 : 1) * m[0][j] * laplace_det(minor);
  }
  return det;
}

void subsets(int n, int k, std::vector<std::vector<int>>& out) {
  std::vector<int> idx(k);
  std::iota(idx.begin(), idx.end(), 0);
  if (k > n) return;
  for (;;) {
    out.push_back(idx);
    int i = k - 1;
    while (i >= 0 && idx[i] == n - k + i) --i;
    if (i < 0) return;
    ++idx[i];
    for (int j = i + 1; j < k; ++j) idx[j] = idx[j - 1] + 1;
  }
}

// Invariant factors s_k = g_k / g_{k-1}, g_k = gcd of all k x k minors (brute force).
std::vector<ExactInteger> invariant_factors_by_minors(const Grid& a) {
  const int R = static_cast<int>(a.size()), C = R ? static_cast<int>(a[0].size()) : 0;
  std::vector<ExactInteger> out;
  std::int64_t prev = 1;
  for (int k = 1; k <= std::min(R, C); ++k) {
    std::vector<std::vector<int>> rs, cs;
    subsets(R, k, rs);
    subsets(C, k, cs);
    std::int64_t g = 0;
    for (const auto& r : rs)
      for (const auto& c : cs) {
        Grid sub(k, std::vector<std::int64_t>(k));
        for (int i = 0; i < k; ++i)
          for (int j = 0; j < k; ++j) sub[i][j] = a[r[i]][c[j]];
        g = std::gcd(g, laplace_det(sub));
      }
    if (g == 0) break;
    out.push_back(ExactInteger(g / prev));
    prev = g;
  }
  return out;
}

SparseIntMatrix to_sparse(const Grid& a) {
  std::vector<IntTriplet> t;
  for (int i = 0; i < (int)a.size(); ++i)
    for (int j = 0; j < (int)a[i].size(); ++j)
      if (a[i][j] != 0) t.push_back({i, j, a[i][j]});
  return SparseIntMatrix::from_triplets(static_cast<int>(a.size()), a.empty() ? 0 : (int)a[0].size(), t);
}

Grid random_matrix(Draw& draw, int& kind) {
  const int R = draw(1, 6), C = draw(1, 7);
  Grid a(R, std::vector<std::int64_t>(C));
  kind = draw(0, 3);
  if (kind == 0) {  // dense entries -5..5
    for (auto& row : a)
      for (auto& x : row) x = draw(-5, 5);
  } else if (kind == 1) {  // low rank: product of R x k and k x C
    const int k = draw(0, std::min(R, C) - 1 > 0 ? std::min(R, C) - 1 : 0);
    Grid p(R, std::vector<std::int64_t>(k)), q(k, std::vector<std::int64_t>(C));
    for (auto& row : p)
      for (auto& x : row) x = draw(-2, 2);
    for (auto& row : q)
      for (auto& x : row) x = draw(-2, 2);
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j)
        for (int l = 0; l < k; ++l) a[i][j] += p[i][l] * q[l][j];
  } else if (kind == 2) {  // sparse with many units
    for (auto& row : a)
      for (auto& x : row) x = draw(0, 3) == 0 ? draw(-2, 2) : 0;
  } else {  // multiples of a common factor, exercising non-unit diagonals
    const int f = draw(2, 4);
    for (auto& row : a)
      for (auto& x : row) x = f * draw(-3, 3);
  }
  return a;
}

void check_smith(const Grid& grid, const SmithForm& s) {
  const DenseIntMatrix a = DenseIntMatrix::from_rows(grid);
  const DenseIntMatrix u = s.materialize_U(), v = s.materialize_V(), d = s.materialize_D();
  CHECK(multiply(multiply(u, a), v) == d);
  const ExactInteger du = determinant(u), dv = determinant(v);
  CHECK((du == 1 || du == -1));
  CHECK((dv == 1 || dv == -1));
  for (int i = 0; i < s.rank(); ++i) {
    CHECK(s.diagonal[i] > 0);
    if (i + 1 < s.rank()) CHECK(s.diagonal[i + 1] % s.diagonal[i] == 0);
  }
  CHECK(s.diagonal == invariant_factors_by_minors(grid));
}

}  // namespace

TEST_CASE("smith: U A V = D, unimodular, divisibility, invariant factors = quotients of gcds of minors") {
  Draw draw(20240611);
  int kinds[4] = {0, 0, 0, 0};
  for (int trial = 0; trial < 300; ++trial) {
    int kind = 0;
    const Grid a = random_matrix(draw, kind);
    ++kinds[kind];
    CAPTURE(trial);
    check_smith(a, dense_smith_form(DenseIntMatrix::from_rows(a)));
    check_smith(a, compute_smith_form(to_sparse(a)));
  }
  for (int k : kinds) CHECK(k > 30);
}

TEST_CASE("smith: implicit transforms agree with the materialized matrices") {
  Draw draw(77);
  for (int trial = 0; trial < 100; ++trial) {
    int kind = 0;
    const Grid grid = random_matrix(draw, kind);
    const SmithForm s = trial % 2 ? dense_smith_form(DenseIntMatrix::from_rows(grid)) : compute_smith_form(to_sparse(grid));
    const DenseIntMatrix u = s.materialize_U(), v = s.materialize_V();
    DenseIntMatrix x(s.rows, 1), y(s.cols, 1);
    for (int i = 0; i < s.rows; ++i) x(i, 0) = draw(-9, 9);
    for (int i = 0; i < s.cols; ++i) y(i, 0) = draw(-9, 9);
    CHECK(s.apply_U(x) == multiply(u, x));
    CHECK(s.apply_V(y) == multiply(v, y));
    CHECK(s.apply_U(s.apply_U_inverse(x)) == x);
    CHECK(s.apply_U_inverse(s.apply_U(x)) == x);
    CHECK(s.apply_V(s.apply_V_inverse(y)) == y);
    CHECK(s.apply_V_inverse(s.apply_V(y)) == y);
    // int64 overloads
    std::vector<std::int64_t> x64(s.rows);
    for (int i = 0; i < s.rows; ++i) x64[i] = x(i, 0).convert_to<std::int64_t>();
    const auto ux = s.apply_U(x64);
    for (int i = 0; i < s.rows; ++i) CHECK(ExactInteger(ux[i]) == multiply(u, x)(i, 0));
    // U_inverse_columns(first): U * column j = e_j
    const int first = draw(0, s.rows);
    const auto cols = s.U_inverse_columns(first);
    REQUIRE((int)cols.size() == s.rows - first);
    for (int j = first; j < s.rows; ++j) {
      DenseIntMatrix c(s.rows, 1);
      for (const auto& [i, val] : cols[j - first]) c(i, 0) = val;
      DenseIntMatrix e(s.rows, 1);
      e(j, 0) = 1;
      CHECK(multiply(u, c) == e);
    }
  }
}

TEST_CASE("smith: sparse elimination and the dense routine agree on larger sparse matrices") {
  Draw draw(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int R = draw(10, 40), C = draw(10, 40);
    Grid a(R, std::vector<std::int64_t>(C));
    for (auto& row : a)
      for (auto& x : row) x = draw(0, 5) == 0 ? draw(-2, 2) : 0;
    const SmithForm sparse = compute_smith_form(to_sparse(a));
    const SmithForm dense = dense_smith_form(DenseIntMatrix::from_rows(a));
    CHECK(sparse.diagonal == dense.diagonal);
    const DenseIntMatrix m = DenseIntMatrix::from_rows(a);
    CHECK(multiply(multiply(sparse.materialize_U(), m), sparse.materialize_V()) == sparse.materialize_D());
  }
}

TEST_CASE("smith: materialize refuses large transforms; zero and empty matrices") {
  const SmithForm big = compute_smith_form(SparseIntMatrix(3000, 2));
  CHECK(big.rank() == 0);
  CHECK_THROWS_AS(big.materialize_U(), Error);
  try {
    (void)big.materialize_U();
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::usage);
  }
  CHECK(big.materialize_V().rows() == 2);
  const SmithForm empty = compute_smith_form(SparseIntMatrix(0, 0));
  CHECK(empty.rank() == 0);
  const SmithForm one = dense_smith_form(DenseIntMatrix::from_rows({{-6}}));
  CHECK(one.diagonal == std::vector<ExactInteger>{6});
}
