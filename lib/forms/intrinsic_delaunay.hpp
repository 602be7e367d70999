// periodmatrix: intrinsic Delaunay triangulation by edge flips (Bobenko & Springborn, "A discrete
// Laplace–Beltrami operator for simplicial surfaces", DCG 2007; Fisher, Springborn, Schröder &
// Bobenko, "An algorithm for the construction of intrinsic Delaunay triangulations with
// applications to digital geometry processing", Computing 2007). Proof sketch of what is kept
// invariant: proofs/harmonic.md §4.
#pragma once
#include <cstdint>
#include <vector>

#include "core/complex.hpp"

namespace pm {

template <class T>
struct IntrinsicDelaunayResult {
  Complex complex;                                   ///< the flipped Δ-complex (same V, E, F)
  std::vector<T> sq_lengths;                         ///< [E] squared lengths after flips
  std::vector<std::vector<std::int64_t>> cochains;   ///< the input cochains carried along
  int flips = 0;
};

/// Flips edges (in place of their edge index; vertex and face counts are unchanged) until no
/// edge has a negative cotan weight (cot α + cot β < 0). Each flip replaces the diagonal of the
/// two triangles by the other one, with its squared length from unfolding the pair in the plane
/// (computed in T), and its cochain value ω(new) = ω of the two-edge path it replaces (exact
/// integers; equal along both paths because the cochains are closed). The surface metric, the
/// closedness and the periods of every cochain are unchanged. Loops and multi-edges may appear.
/// An edge whose two sides lie in the same face is never flipped (its weight is > 0).
/// Terminates (Fisher et al. 2007, Thm 2; Bobenko–Springborn 2007, Prop. 10); `max_flips` is a
/// safety cap (default: 100·E + 1000) beyond which Error(numerical_failure) is thrown.
template <class T>
IntrinsicDelaunayResult<T> intrinsic_delaunay(
    const Complex& complex, const std::vector<T>& sq_lengths,
    const std::vector<std::vector<std::int64_t>>& cochains, long long max_flips = -1);

}  // namespace pm
