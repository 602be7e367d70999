#include "topology/symplectic.hpp"

#include <cstdlib>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "homology/integer_matrix.hpp"
#include "topology/detail.hpp"
#include "topology/generators.hpp"

namespace pm {

namespace {

std::int64_t add_checked(std::int64_t a, std::int64_t b) { return detail::add_or_throw(a, b, "symplectic reduction"); }
std::int64_t mul_checked(std::int64_t a, std::int64_t b) { return detail::mul_or_throw(a, b, "symplectic reduction"); }

/// Product Aᵀ B C with overflow checks (square matrices of one size).
IntMatrix congruence(const IntMatrix& P, const IntMatrix& C) {
  const Eigen::Index n = C.rows();
  IntMatrix CP = IntMatrix::Zero(n, n), R = IntMatrix::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < n; ++k)
      if (C(i, k) != 0)
        for (Eigen::Index j = 0; j < n; ++j) CP(i, j) = add_checked(CP(i, j), mul_checked(C(i, k), P(k, j)));
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index i = 0; i < n; ++i)
      if (P(k, i) != 0)
        for (Eigen::Index j = 0; j < n; ++j) R(i, j) = add_checked(R(i, j), mul_checked(P(k, i), CP(k, j)));
  return R;
}

/// Current basis (columns of P) and its Gram matrix G = Pᵀ C P, updated together.
struct Reduction {
  IntMatrix P, G;
  size_t n;
  explicit Reduction(const IntMatrix& C)
      : P(IntMatrix::Identity(C.rows(), C.rows())), G(C), n(static_cast<size_t>(C.rows())) {}
  /// w_a <- w_a + q w_b (a != b).
  void add_multiple(size_t a, size_t b, std::int64_t q) {
    if (q == 0) return;
    for (size_t k = 0; k < n; ++k) P(k, a) = add_checked(P(k, a), mul_checked(q, P(k, b)));
    for (size_t k = 0; k < n; ++k) G(a, k) = add_checked(G(a, k), mul_checked(q, G(b, k)));
    for (size_t k = 0; k < n; ++k) G(k, a) = add_checked(G(k, a), mul_checked(q, G(k, b)));
  }
  void negate(size_t b) {
    for (size_t k = 0; k < n; ++k) P(k, b) = -P(k, b);
    for (size_t k = 0; k < n; ++k) G(b, k) = -G(b, k);
    for (size_t k = 0; k < n; ++k) G(k, b) = -G(k, b);
  }
};

/// Kronecker-dual cochains h_k = Σ_j Cinv[k][j] η_j of `cycles` and the verification
/// <h_k, cycles[j]> = δ_jk. Also returns the intersection matrix of `cycles`.
void dual_cochains_of(const Complex& c, const std::vector<Walk>& cycles, const IntMatrix& Cinv,
                      SymplecticBasis& out) {
  const size_t n = cycles.size();
  const int E = c.num_edges();
  std::vector<std::vector<std::pair<int, int>>> crossings(n);
  for (size_t j = 0; j < n; ++j) crossings[j] = left_push_crossings(c, cycles[j]);
  out.dual_cochains.assign(n, std::vector<std::int64_t>(E, 0));
  for (size_t k = 0; k < n; ++k) {
    auto& h = out.dual_cochains[k];
    for (size_t j = 0; j < n; ++j) {
      std::int64_t q = Cinv(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j));
      if (q == 0) continue;
      for (auto [e, s] : crossings[j]) h[e] = add_checked(h[e], q * s);
    }
  }
  for (size_t k = 0; k < n; ++k)
    for (size_t j = 0; j < n; ++j)
      if (evaluate_cochain(c, out.dual_cochains[k], cycles[j]) != (j == k ? 1 : 0))
        throw Error(ErrorCode::internal, "dual cochain not Kronecker dual to the cycles",
                    "cochain " + std::to_string(k) + ", cycle " + std::to_string(j));
}

}  // namespace

IntMatrix symplectic_change_of_basis(const IntMatrix& C) {
  const size_t n = static_cast<size_t>(C.rows());
  if (C.cols() != C.rows()) throw Error(ErrorCode::usage, "intersection matrix not square");
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j)
      if (C(i, j) != -C(j, i) || (i == j && C(i, i) != 0))
        throw Error(ErrorCode::usage, "intersection matrix not alternating",
                    "entry (" + std::to_string(i) + ", " + std::to_string(j) + ")");
  }
  if (n % 2 != 0) throw Error(ErrorCode::usage, "odd-dimensional alternating matrix is singular");
  Reduction r(C);
  std::vector<size_t> remaining(n);
  for (size_t i = 0; i < n; ++i) remaining[i] = i;
  std::vector<size_t> as, bs;
  while (!remaining.empty()) {
    // Pivot: the remaining vector pairing nonzero with the fewest others (ties: lowest index),
    // so the orthogonalisation below touches few vectors and the combined loops stay short.
    auto nonzeros = [&](size_t u) {
      int k = 0;
      for (size_t w : remaining) k += r.G(u, w) != 0;
      return k;
    };
    size_t x = remaining.front();
    int x_nonzeros = nonzeros(x);
    for (size_t u : remaining)
      if (int k = nonzeros(u); k < x_nonzeros) {
        x = u;
        x_nonzeros = k;
      }
    std::vector<size_t> others;
    for (size_t u : remaining)
      if (u != x) others.push_back(u);
    // Prefer an existing partner with pairing ±1 (again the one pairing with the fewest others);
    // otherwise Euclid on the pairings <x, w> (unimodular column operations among the others)
    // until a single one, ±gcd, is nonzero.
    long partner = -1;
    int partner_nonzeros = 0;
    for (size_t w : others)
      if (std::llabs(r.G(x, w)) == 1) {
        int k = nonzeros(w);
        if (partner < 0 || k < partner_nonzeros) {
          partner = static_cast<long>(w);
          partner_nonzeros = k;
        }
      }
    while (partner < 0) {
      long best = -1;
      for (size_t w : others)
        if (r.G(x, w) != 0 && (best < 0 || std::llabs(r.G(x, w)) < std::llabs(r.G(x, best)))) best = static_cast<long>(w);
      if (best < 0) throw Error(ErrorCode::usage, "intersection matrix is singular (not a basis of H1)");
      bool single = true;
      for (size_t w : others) {
        if (static_cast<long>(w) == best || r.G(x, w) == 0) continue;
        single = false;
        r.add_multiple(w, best, -(r.G(x, w) / r.G(x, best)));
      }
      if (single) {
        if (std::llabs(r.G(x, best)) != 1)
          throw Error(ErrorCode::usage, "intersection matrix is not unimodular (not a basis of H1(M; Z))");
        partner = best;
      }
    }
    size_t y = static_cast<size_t>(partner);
    if (r.G(x, y) == -1) r.negate(y);
    std::vector<size_t> rest;
    for (size_t w : others)
      if (w != y) rest.push_back(w);
    for (size_t w : rest) {
      std::int64_t wy = r.G(w, y), wx = r.G(w, x);
      r.add_multiple(w, x, -wy);  // now <w, y> = 0, <w, x> unchanged
      r.add_multiple(w, y, wx);   // now <w, x> = 0
    }
    as.push_back(x);
    bs.push_back(y);
    remaining = rest;
  }
  const size_t g = n / 2;
  IntMatrix P = IntMatrix::Zero(n, n);
  for (size_t i = 0; i < g; ++i)
    for (size_t k = 0; k < n; ++k) {
      P(k, i) = r.P(k, as[i]);
      P(k, g + i) = r.P(k, bs[i]);
    }
  if (congruence(P, C) != symplectic_j(static_cast<int>(g)))
    throw Error(ErrorCode::internal, "symplectic reduction: Pᵀ C P != J");
  return P;
}

Walk combine_loops(const std::vector<Walk>& loops, const std::vector<std::int64_t>& coefficients) {
  Walk w;
  for (size_t j = 0; j < loops.size(); ++j) {
    std::int64_t q = coefficients[j];
    if (q == 0) continue;
    Walk piece = q > 0 ? loops[j] : reversed_walk(loops[j]);
    for (std::int64_t t = 0; t < std::llabs(q); ++t) w.insert(w.end(), piece.begin(), piece.end());
  }
  return cancel_backtracks(w);
}

SymplecticBasis compute_symplectic_basis(const Complex& c, const std::vector<double>& edge_lengths,
                                         const BasisOptions& options) {
  GeneratorSystem sys = greedy_generators(c, edge_lengths, options.root_vertex, /*with_duals=*/false);
  SymplecticBasis out;
  out.genus = sys.genus;
  out.root_vertex = sys.root_vertex;
  const int n = 2 * sys.genus;
  out.canonical = true;
  if (n == 0) return out;
  IntMatrix C = detail::intersection_matrix_unchecked(c, sys.loops);
  IntMatrix P;
  try {
    P = symplectic_change_of_basis(C);
  } catch (const Error& e) {
    throw Error(ErrorCode::internal, std::string("greedy loops are not a basis of H1: ") + e.what());
  }
  for (int k = 0; k < n; ++k) {
    std::vector<std::int64_t> column(n);
    for (int j = 0; j < n; ++j) column[j] = P(j, k);
    Walk w = combine_loops(sys.loops, column);
    if (!is_closed_walk(c, w)) throw Error(ErrorCode::internal, "combined cycle is not a closed walk", "cycle " + std::to_string(k));
    out.cycles.push_back(std::move(w));
  }
  out.intersection = detail::intersection_matrix_unchecked(c, out.cycles);
  IntMatrix J = symplectic_j(sys.genus);
  if (out.intersection != J) throw Error(ErrorCode::internal, "output cycles: intersection matrix != J");
  if (!options.dual_cochains) return out;
  const IntMatrix Jinv = -J;  // J⁻¹ = -J
  dual_cochains_of(c, out.cycles, Jinv, out);
  return out;
}

SymplecticBasis symplectic_basis_from_walks(const Complex& c, const std::vector<Walk>& user_cycles) {
  require_closed_orientable_connected(c, "symplectic_basis_from_walks");
  const int chi = c.euler_characteristic();
  const int g = (2 - chi) / 2;
  for (size_t k = 0; k < user_cycles.size(); ++k)
    if (!is_closed_walk(c, user_cycles[k]))
      throw Error(ErrorCode::bad_cycles, "not a closed edge walk", "cycle " + std::to_string(k));
  if ((int)user_cycles.size() != 2 * g)
    throw Error(ErrorCode::bad_cycles, "expected 2g = " + std::to_string(2 * g) + " cycles, got " +
                                           std::to_string(user_cycles.size()));
  SymplecticBasis out;
  out.genus = g;
  out.root_vertex = -1;
  out.cycles = user_cycles;
  out.intersection = detail::intersection_matrix_unchecked(c, user_cycles);
  out.canonical = same_matrix(out.intersection, symplectic_j(g));
  if (g == 0) return out;
  IntMatrix P;
  try {
    P = symplectic_change_of_basis(out.intersection);
  } catch (const Error& e) {
    if (e.code() != ErrorCode::usage) throw;
    throw Error(ErrorCode::bad_cycles, std::string("the cycles are not a basis of H1(M; Z): ") + e.what());
  }
  // Pᵀ C P = J  =>  C⁻¹ = P J⁻¹ Pᵀ = -P J Pᵀ (integer).
  const int n = 2 * g;
  const IntMatrix Jm = symplectic_j(g);
  IntMatrix PJ = IntMatrix::Zero(n, n), Cinv = IntMatrix::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
      if (P(i, k) != 0)
        for (int j = 0; j < n; ++j) PJ(i, j) = add_checked(PJ(i, j), mul_checked(P(i, k), Jm(k, j)));
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
      if (PJ(i, k) != 0)
        for (int j = 0; j < n; ++j) Cinv(i, j) = add_checked(Cinv(i, j), -mul_checked(PJ(i, k), P(j, k)));
  dual_cochains_of(c, out.cycles, Cinv, out);
  return out;
}

}  // namespace pm
