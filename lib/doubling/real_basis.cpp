#include "doubling/real_basis.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "topology/detail.hpp"
#include "topology/generators.hpp"
#include "topology/walk.hpp"

namespace pm {

namespace {

std::int64_t checked_mul64(std::int64_t a, std::int64_t b) { return detail::mul_or_throw(a, b, "the real basis reduction"); }
std::int64_t checked_add64(std::int64_t a, std::int64_t b) { return detail::add_or_throw(a, b, "the real basis reduction"); }

IntRowMatrix zeros(int rows, int cols) { return IntRowMatrix(rows, std::vector<std::int64_t>(cols, 0)); }

IntRowMatrix identity(int n) {
  IntRowMatrix m = zeros(n, n);
  for (int i = 0; i < n; ++i) m[i][i] = 1;
  return m;
}

IntRowMatrix product(const IntRowMatrix& a, const IntRowMatrix& b) {
  const int n = static_cast<int>(a.size()), k = static_cast<int>(b.size());
  const int m = b.empty() ? 0 : static_cast<int>(b[0].size());
  IntRowMatrix c = zeros(n, m);
  for (int i = 0; i < n; ++i)
    for (int l = 0; l < k; ++l) {
      if (a[i][l] == 0) continue;
      for (int j = 0; j < m; ++j) c[i][j] = checked_add64(c[i][j], checked_mul64(a[i][l], b[l][j]));
    }
  return c;
}

IntRowMatrix transpose(const IntRowMatrix& a) {
  const int n = static_cast<int>(a.size()), m = a.empty() ? 0 : static_cast<int>(a[0].size());
  IntRowMatrix t = zeros(m, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) t[j][i] = a[i][j];
  return t;
}

/// column j -= q · column i, in both M and U.
void column_axpy(IntRowMatrix& m, IntRowMatrix& u, int j, int i, std::int64_t q) {
  for (auto& row : m) row[j] = checked_add64(row[j], -checked_mul64(q, row[i]));
  for (auto& row : u) row[j] = checked_add64(row[j], -checked_mul64(q, row[i]));
}
void column_swap(IntRowMatrix& m, IntRowMatrix& u, int i, int j) {
  if (i == j) return;
  for (auto& row : m) std::swap(row[i], row[j]);
  for (auto& row : u) std::swap(row[i], row[j]);
}

/// Unimodular column reduction: returns the rank r and U (n×n, det ±1) with M U = [E | 0], E
/// (m×r) in column echelon form (the first nonzero row of column c is strictly below that of
/// column c − 1). M is overwritten by M U. Columns r..n−1 of U are a Z-basis of ker M
/// (proofs/real-curves.md, Lemma 1).
int column_echelon(IntRowMatrix& m, IntRowMatrix& u) {
  const int rows = static_cast<int>(m.size());
  const int n = rows == 0 ? 0 : static_cast<int>(m[0].size());
  u = identity(n);
  int col = 0;
  for (int r = 0; r < rows && col < n; ++r) {
    for (;;) {
      int pivot = -1;
      for (int j = col; j < n; ++j)
        if (m[r][j] != 0 && (pivot < 0 || std::llabs(m[r][j]) < std::llabs(m[r][pivot]))) pivot = j;
      if (pivot < 0) break;  // row r is zero beyond col
      column_swap(m, u, col, pivot);
      bool others = false;
      for (int j = col + 1; j < n; ++j)
        if (m[r][j] != 0) {
          column_axpy(m, u, j, col, m[r][j] / m[r][col]);
          if (m[r][j] != 0) others = true;
        }
      if (!others) {
        ++col;
        break;
      }
    }
  }
  return col;
}

std::int64_t pairing(const IntRowMatrix& C, const std::vector<std::int64_t>& x, const std::vector<std::int64_t>& y) {
  std::int64_t s = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    if (x[i] == 0) continue;
    for (size_t j = 0; j < y.size(); ++j)
      if (C[i][j] != 0 && y[j] != 0) s = checked_add64(s, checked_mul64(x[i], checked_mul64(C[i][j], y[j])));
  }
  return s;
}

std::vector<std::int64_t> column(const IntRowMatrix& m, int j) {
  std::vector<std::int64_t> c(m.size());
  for (size_t i = 0; i < m.size(); ++i) c[i] = m[i][j];
  return c;
}

}  // namespace

IntRowMatrix involution_matrix(const DoubledSurface& d, const SymplecticBasis& basis) {
  const Complex& c = d.surface.complex;
  const int n = static_cast<int>(basis.cycles.size());
  IntRowMatrix N = zeros(n, n);
  for (int j = 0; j < n; ++j) {
    std::vector<std::int64_t> image = mirror_chain(d, walk_chain(c, basis.cycles[j]));
    for (int k = 0; k < n; ++k) {
      const auto& h = basis.dual_cochains[k];
      std::int64_t s = 0;
      for (size_t e = 0; e < image.size(); ++e)
        if (image[e] != 0 && h[e] != 0) s = checked_add64(s, checked_mul64(h[e], image[e]));
      N[k][j] = s;
    }
  }
  return N;
}

int rank_mod2(const IntRowMatrix& m) {
  std::vector<std::vector<int>> a;
  for (const auto& row : m) {
    a.emplace_back();
    for (auto x : row) a.back().push_back(static_cast<int>(((x % 2) + 2) % 2));
  }
  const int rows = static_cast<int>(a.size()), cols = rows ? static_cast<int>(a[0].size()) : 0;
  int rank = 0;
  for (int c = 0; c < cols && rank < rows; ++c) {
    int p = -1;
    for (int r = rank; r < rows; ++r)
      if (a[r][c]) { p = r; break; }
    if (p < 0) continue;
    std::swap(a[p], a[rank]);
    for (int r = 0; r < rows; ++r)
      if (r != rank && a[r][c])
        for (int k = 0; k < cols; ++k) a[r][k] ^= a[rank][k];
    ++rank;
  }
  return rank;
}

RealSymplecticBasis involution_adapted_basis(const DoubledSurface& d, const std::vector<double>& edge_lengths,
                                             int root_vertex) {
  const Complex& complex = d.surface.complex;
  const int G = d.double_genus;
  RealSymplecticBasis out;
  if (G == 0) return out;
  // 1. Greedy loops at the root, their duals and intersection matrix C (unimodular).
  GeneratorSystem gens = greedy_generators(complex, edge_lengths, root_vertex, false);
  SymplecticBasis loops = symplectic_basis_from_walks(complex, gens.loops);
  const IntRowMatrix& C = loops.intersection;
  const int n = 2 * G;
  // 2. L+ = ker(N − I).
  IntRowMatrix N = involution_matrix(d, loops);
  IntRowMatrix M = N;
  for (int i = 0; i < n; ++i) M[i][i] -= 1;
  IntRowMatrix U;
  const int rank = column_echelon(M, U);
  if (rank != G)
    throw Error(ErrorCode::internal, "rank of iota_* - 1 is " + std::to_string(rank) + ", expected the double genus " + std::to_string(G));
  IntRowMatrix A = zeros(n, G);  // columns a_1..a_G in loop coordinates
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < G; ++j) A[i][j] = U[i][rank + j];
  // 3. Solve Aᵀ C X = I over Z: (AᵀC) V = [D | 0], D lower triangular with ±1 diagonal.
  IntRowMatrix F = product(transpose(A), C);  // G×n, row i: x ↦ a_i·x
  IntRowMatrix V;
  if (column_echelon(F, V) != G) throw Error(ErrorCode::internal, "L+ pairs degenerately with H_1");
  // F now holds [D | 0]; invert D column by column (forward substitution; D_ii must be ±1).
  IntRowMatrix Dinv = zeros(G, G);
  for (int i = 0; i < G; ++i)
    if (std::llabs(F[i][i]) != 1)
      throw Error(ErrorCode::internal, "L+ is not primitive (pivot " + std::to_string(F[i][i]) + ")");
  for (int j = 0; j < G; ++j)
    for (int i = 0; i < G; ++i) {
      std::int64_t s = i == j ? 1 : 0;
      for (int l = 0; l < i; ++l) s = checked_add64(s, -checked_mul64(F[i][l], Dinv[l][j]));
      Dinv[i][j] = checked_mul64(s, F[i][i]);  // divide by ±1
    }
  IntRowMatrix Vg = zeros(n, G);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < G; ++j) Vg[i][j] = V[i][j];
  IntRowMatrix Bp = product(Vg, Dinv);  // columns b'_j with a_i·b'_j = δ_ij
  // Isotropic b_j = b'_j − Σ_{m<j} (b'_j·b'_m) a_m.
  IntRowMatrix B = Bp;
  for (int j = 0; j < G; ++j)
    for (int m = 0; m < j; ++m) {
      std::int64_t c = pairing(C, column(Bp, j), column(Bp, m));
      if (c == 0) continue;
      for (int i = 0; i < n; ++i) B[i][j] = checked_add64(B[i][j], -checked_mul64(c, A[i][m]));
    }
  // 4. Walks.
  std::vector<Walk> walks;
  for (int j = 0; j < G; ++j) walks.push_back(combine_loops(gens.loops, column(A, j)));
  for (int j = 0; j < G; ++j) walks.push_back(combine_loops(gens.loops, column(B, j)));
  out.basis = symplectic_basis_from_walks(complex, walks);
  out.basis.root_vertex = root_vertex;
  if (!out.basis.canonical) throw Error(ErrorCode::internal, "involution-adapted basis is not canonical");
  out.involution = involution_matrix(d, out.basis);
  out.K = zeros(G, G);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      std::int64_t expected;
      if (j < G) expected = i == j ? 1 : 0;
      else if (i >= G) expected = i == j ? -1 : 0;
      else { out.K[j - G][i] = out.involution[i][j]; continue; }
      if (out.involution[i][j] != expected)
        throw Error(ErrorCode::internal, "involution matrix of the adapted basis is not in normal form");
    }
  for (int i = 0; i < G; ++i)
    for (int j = 0; j < G; ++j)
      if (out.K[i][j] != out.K[j][i]) throw Error(ErrorCode::internal, "K is not symmetric");
  return out;
}

}  // namespace pm
