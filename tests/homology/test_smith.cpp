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

// smith_invariants (no transforms) against the invariant factors from minors.
void check_invariants(const Grid& grid, const SmithInvariants& s) {
  const std::vector<ExactInteger> d = invariant_factors_by_minors(grid);
  CHECK(s.rank == static_cast<int>(d.size()));
  std::vector<ExactInteger> expanded(s.unit_factors, ExactInteger(1));
  expanded.insert(expanded.end(), s.nontrivial.begin(), s.nontrivial.end());
  CHECK(expanded == d);
}

// Incidence-like matrices of "closed ±1 blocks": the faces of n x m periodic grids (2nm columns,
// 3nm rows, two ±1 entries per row whose signed column sum vanishes when `orientable`), then
// every row and column multiplied by a random sign and both permuted. Not orientable: one
// row's two entries get the same sign relative to the face signs (a Klein-bottle-like gluing).
SparseIntMatrix signed_block(Draw& draw, int n, int m, bool orientable, int* rows) {
  // edges of the grid torus: horizontal, vertical, diagonal per vertex
  auto vtx = [&](int i, int j) { return ((i % n) + n) % n + n * (((j % m) + m) % m); };
  auto edge = [&](int kind, int i, int j) { return 3 * vtx(i, j) + kind; };
  std::vector<IntTriplet> t;
  const int F = 2 * n * m, E = 3 * n * m;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int f = 2 * vtx(i, j);
      // lower triangle (i,j)-(i+1,j)-(i+1,j+1): h(i,j) + v(i+1,j) - d(i,j)
      t.push_back({edge(0, i, j), f, 1});
      t.push_back({edge(1, i + 1, j), f, 1});
      t.push_back({edge(2, i, j), f, -1});
      // upper triangle (i,j)-(i+1,j+1)-(i,j+1): d(i,j) - h(i,j+1) - v(i,j)
      t.push_back({edge(2, i, j), f + 1, 1});
      t.push_back({edge(0, i, j + 1), f + 1, -1});
      t.push_back({edge(1, i, j), f + 1, -1});
    }
  if (!orientable)
    for (auto& x : t)
      if (x.row == edge(0, 0, 0) && x.col == 0) x.value = -x.value;
  std::vector<int> row_sign(E), col_sign(F), row_perm(E), col_perm(F);
  for (auto& x : row_sign) x = draw(0, 1) ? 1 : -1;
  for (auto& x : col_sign) x = draw(0, 1) ? 1 : -1;
  std::iota(row_perm.begin(), row_perm.end(), 0);
  std::iota(col_perm.begin(), col_perm.end(), 0);
  for (int k = E - 1; k > 0; --k) std::swap(row_perm[k], row_perm[draw(0, k)]);
  for (int k = F - 1; k > 0; --k) std::swap(col_perm[k], col_perm[draw(0, k)]);
  for (auto& x : t) {
    x.value *= row_sign[x.row] * col_sign[x.col];
    x.row = row_perm[x.row];
    x.col = col_perm[x.col];
  }
  *rows = E;
  return SparseIntMatrix::from_triplets(E, F, std::move(t));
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
    check_invariants(a, smith_invariants(to_sparse(a)));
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
    const SmithInvariants inv = smith_invariants(to_sparse(a));
    std::vector<ExactInteger> expanded(inv.unit_factors, ExactInteger(1));
    expanded.insert(expanded.end(), inv.nontrivial.begin(), inv.nontrivial.end());
    CHECK(expanded == dense.diagonal);
    const DenseIntMatrix m = DenseIntMatrix::from_rows(a);
    CHECK(multiply(multiply(sparse.materialize_U(), m), sparse.materialize_V()) == sparse.materialize_D());
  }
}

TEST_CASE("smith: materialize refuses large transforms, zero and empty matrices") {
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

TEST_CASE("smith: closed ±1 blocks are eliminated fill-free, signs and order arbitrary (Lemma E4)") {
  Draw draw(11);
  for (int trial = 0; trial < 6; ++trial) {
    const int n = draw(3, 9), m = draw(3, 9);
    int E = 0;
    const SparseIntMatrix a = signed_block(draw, n, m, true, &E);
    const int F = a.cols();
    // the orientable block: rank F - 1, every factor 1, nothing left to the fill-in or dense phases
    const SmithInvariants inv = smith_invariants(a);
    CHECK(inv.rank == F - 1);
    CHECK(inv.unit_factors == F - 1);
    CHECK(inv.nontrivial.empty());
    CHECK(inv.unit_pivots == F - 1);
    CHECK(inv.dense_block_rows == 0);
    const SmithForm s = compute_smith_form(a);
    CHECK(s.num_unit_pivots == F - 1);
    CHECK(s.dense_block_rows == 0);
    CHECK(multiply(multiply(s.materialize_U(), a.to_dense()), s.materialize_V()) == s.materialize_D());
    // one gluing reversed: rank F, factors 1, ..., 1, 2 (the Klein bottle's Z/2), from both routines
    const SparseIntMatrix k = signed_block(draw, n, m, false, &E);
    const SmithInvariants kinv = smith_invariants(k);
    CHECK(kinv.rank == F);
    CHECK(kinv.unit_factors == F - 1);
    CHECK(kinv.nontrivial == std::vector<ExactInteger>{2});
    const SmithForm ks = compute_smith_form(k);
    CHECK(ks.diagonal == dense_smith_form(k.to_dense()).diagonal);
    CHECK(ks.rank() == F);
    CHECK(multiply(multiply(ks.materialize_U(), k.to_dense()), ks.materialize_V()) == ks.materialize_D());
  }
}

TEST_CASE("determinant: Bareiss against Laplace expansion, and the 0x0 matrix has determinant 1") {
  CHECK(determinant(DenseIntMatrix(0, 0)) == 1);
  Draw draw(7);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + trial % 5;
    Grid m(n, std::vector<std::int64_t>(n));
    for (auto& row : m)
      for (auto& x : row) x = draw(-4, 4);
    if (trial % 7 == 0) m[n - 1] = m[0];  // singular
    CAPTURE(trial);
    CHECK(determinant(DenseIntMatrix::from_rows(m)) == laplace_det(m));
  }
}
