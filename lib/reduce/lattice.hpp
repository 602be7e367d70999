// periodmatrix: reduction of positive definite quadratic forms over Z (the lattice step of
// Siegel's algorithm) and short-vector enumeration (also used by the equivalence search).
// Proofs: proofs/siegel.md, section 2.
#pragma once
#include <cstddef>
#include <vector>

#include "reduce/symplectic.hpp"
#include "solve/symmetric_eigen.hpp"  // symmetric_eigenvalues

namespace pm {

/// All nonzero integer vectors v with vᵀ G v ≤ bound (both v and −v), for G n×n symmetric
/// positive definite (Fincke–Pohst enumeration on the Cholesky factor, with a relative slack of
/// 2^-20 on the pruning bounds and the exact test vᵀGv ≤ bound, evaluated in T, at the leaves).
/// Order: deterministic (lexicographic from the last coordinate, ascending). Throws
/// Error(numerical_failure) when G is not positive definite or more than max_count vectors
/// qualify.
template <class T>
std::vector<IntVector> short_vectors(const RealMatrix<T>& G, const T& bound,
                                     std::size_t max_count = 2000000);

/// LLL reduction (δ = 0.99) of the Gram matrix G: returns U unimodular such that UᵀGU is
/// LLL-reduced (size-reduced |μ_ij| ≤ 1/2, Lovász condition). Iteration cap → numerical_failure.
template <class T>
IntMatrix lll_reduce(const RealMatrix<T>& G);

/// Minkowski reduction of G (exact up to the rounding of T in comparisons): returns U unimodular
/// such that Y = UᵀGU satisfies y_kk ≤ vᵀYv for every integer v with gcd(v_k, …, v_n) = 1, and
/// y_{k,k+1} ≥ 0. Greedy construction (b_k = a shortest vector extending b_1..b_{k-1} to a
/// primitive system) by enumeration after LLL; intended for n ≤ 4 (enumeration grows
/// exponentially with n). For n > max_exact_dimension it returns lll_reduce(G) instead.
template <class T>
IntMatrix minkowski_reduce(const RealMatrix<T>& G, int max_exact_dimension = 4);

/// True when the integer columns (n×k, k ≤ n) extend to a basis of Z^n (gcd of the k×k minors
/// is 1). Exact.
bool is_primitive_system(const IntMatrix& columns);

}  // namespace pm
