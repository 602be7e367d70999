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

/// a b with overflow checks (Eigen's operator* would wrap).
IntMatrix product(const IntMatrix& a, const IntMatrix& b) {
  IntMatrix c = IntMatrix::Zero(a.rows(), b.cols());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index l = 0; l < a.cols(); ++l) {
      if (a(i, l) == 0) continue;
      for (Eigen::Index j = 0; j < b.cols(); ++j) c(i, j) = checked_add64(c(i, j), checked_mul64(a(i, l), b(l, j)));
    }
  return c;
}

/// column j -= q · column i, in both M and U.
void column_axpy(IntMatrix& m, IntMatrix& u, int j, int i, std::int64_t q) {
  for (Eigen::Index r = 0; r < m.rows(); ++r) m(r, j) = checked_add64(m(r, j), -checked_mul64(q, m(r, i)));
  for (Eigen::Index r = 0; r < u.rows(); ++r) u(r, j) = checked_add64(u(r, j), -checked_mul64(q, u(r, i)));
}
void column_swap(IntMatrix& m, IntMatrix& u, int i, int j) {
  if (i == j) return;
  m.col(i).swap(m.col(j));
  u.col(i).swap(u.col(j));
}

/// Unimodular column reduction: returns the rank r and U (n×n, det ±1) with M U = [E | 0], E
/// (m×r) in column echelon form (the first nonzero row of column c is strictly below that of
/// column c − 1). M is overwritten by M U. Columns r..n−1 of U are a Z-basis of ker M
/// (proofs/real-curves.md, Lemma 1).
int column_echelon(IntMatrix& m, IntMatrix& u) {
  const int rows = static_cast<int>(m.rows());
  const int n = static_cast<int>(m.cols());
  u = IntMatrix::Identity(n, n);
  int col = 0;
  for (int r = 0; r < rows && col < n; ++r) {
    for (;;) {
      int pivot = -1;
      for (int j = col; j < n; ++j)
        if (m(r, j) != 0 && (pivot < 0 || std::llabs(m(r, j)) < std::llabs(m(r, pivot)))) pivot = j;
      if (pivot < 0) break;  // row r is zero beyond col
      column_swap(m, u, col, pivot);
      bool others = false;
      for (int j = col + 1; j < n; ++j)
        if (m(r, j) != 0) {
          column_axpy(m, u, j, col, m(r, j) / m(r, col));
          if (m(r, j) != 0) others = true;
        }
      if (!others) {
        ++col;
        break;
      }
    }
  }
  return col;
}

std::int64_t pairing(const IntMatrix& C, const std::vector<std::int64_t>& x, const std::vector<std::int64_t>& y) {
  std::int64_t s = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    if (x[i] == 0) continue;
    for (size_t j = 0; j < y.size(); ++j)
      if (C(i, j) != 0 && y[j] != 0) s = checked_add64(s, checked_mul64(x[i], checked_mul64(C(i, j), y[j])));
  }
  return s;
}

std::vector<std::int64_t> column(const IntMatrix& m, int j) {
  std::vector<std::int64_t> c(static_cast<size_t>(m.rows()));
  for (size_t i = 0; i < c.size(); ++i) c[i] = m(i, j);
  return c;
}

}  // namespace

IntMatrix involution_matrix(const DoubledSurface& d, const SymplecticBasis& basis) {
  const Complex& c = d.surface.complex;
  const int n = static_cast<int>(basis.cycles.size());
  IntMatrix N = IntMatrix::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    std::vector<std::int64_t> image = mirror_chain(d, walk_chain(c, basis.cycles[j]));
    for (int k = 0; k < n; ++k) {
      const auto& h = basis.dual_cochains[k];
      std::int64_t s = 0;
      for (size_t e = 0; e < image.size(); ++e)
        if (image[e] != 0 && h[e] != 0) s = checked_add64(s, checked_mul64(h[e], image[e]));
      N(k, j) = s;
    }
  }
  return N;
}

int rank_mod2(const IntMatrix& m) {
  std::vector<std::vector<int>> a;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    a.emplace_back();
    for (Eigen::Index j = 0; j < m.cols(); ++j) a.back().push_back(static_cast<int>(((m(i, j) % 2) + 2) % 2));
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
  const IntMatrix& C = loops.intersection;
  const int n = 2 * G;
  // 2. L+ = ker(N − I).
  IntMatrix N = involution_matrix(d, loops);
  IntMatrix M = N;
  for (int i = 0; i < n; ++i) M(i, i) -= 1;
  IntMatrix U;
  const int rank = column_echelon(M, U);
  if (rank != G)
    throw Error(ErrorCode::internal, "rank of iota_* - 1 is " + std::to_string(rank) + ", expected the double genus " + std::to_string(G));
  const IntMatrix A = U.middleCols(rank, G);  // columns a_1..a_G in loop coordinates
  // 3. Solve Aᵀ C X = I over Z: (AᵀC) V = [D | 0], D lower triangular with ±1 diagonal.
  IntMatrix F = product(A.transpose(), C);  // G×n, row i: x ↦ a_i·x
  IntMatrix V;
  if (column_echelon(F, V) != G) throw Error(ErrorCode::internal, "L+ pairs degenerately with H_1");
  // F now holds [D | 0]; invert D column by column (forward substitution; D_ii must be ±1).
  IntMatrix Dinv = IntMatrix::Zero(G, G);
  for (int i = 0; i < G; ++i)
    if (std::llabs(F(i, i)) != 1)
      throw Error(ErrorCode::internal, "L+ is not primitive (pivot " + std::to_string(F(i, i)) + ")");
  for (int j = 0; j < G; ++j)
    for (int i = 0; i < G; ++i) {
      std::int64_t s = i == j ? 1 : 0;
      for (int l = 0; l < i; ++l) s = checked_add64(s, -checked_mul64(F(i, l), Dinv(l, j)));
      Dinv(i, j) = checked_mul64(s, F(i, i));  // divide by ±1
    }
  const IntMatrix Bp = product(V.leftCols(G), Dinv);  // columns b'_j with a_i·b'_j = δ_ij
  // Isotropic b_j = b'_j − Σ_{m<j} (b'_j·b'_m) a_m.
  IntMatrix B = Bp;
  for (int j = 0; j < G; ++j)
    for (int m = 0; m < j; ++m) {
      std::int64_t c = pairing(C, column(Bp, j), column(Bp, m));
      if (c == 0) continue;
      for (int i = 0; i < n; ++i) B(i, j) = checked_add64(B(i, j), -checked_mul64(c, A(i, m)));
    }
  // 4. Walks.
  std::vector<Walk> walks;
  for (int j = 0; j < G; ++j) walks.push_back(combine_loops(gens.loops, column(A, j)));
  for (int j = 0; j < G; ++j) walks.push_back(combine_loops(gens.loops, column(B, j)));
  out.basis = symplectic_basis_from_walks(complex, walks);
  out.basis.root_vertex = root_vertex;
  if (!out.basis.canonical) throw Error(ErrorCode::internal, "involution-adapted basis is not canonical");
  out.involution = involution_matrix(d, out.basis);
  out.K = IntMatrix::Zero(G, G);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      std::int64_t expected;
      if (j < G) expected = i == j ? 1 : 0;
      else if (i >= G) expected = i == j ? -1 : 0;
      else { out.K(j - G, i) = out.involution(i, j); continue; }
      if (out.involution(i, j) != expected)
        throw Error(ErrorCode::internal, "involution matrix of the adapted basis is not in normal form");
    }
  for (int i = 0; i < G; ++i)
    for (int j = 0; j < G; ++j)
      if (out.K(i, j) != out.K(j, i)) throw Error(ErrorCode::internal, "K is not symmetric");
  return out;
}

}  // namespace pm
