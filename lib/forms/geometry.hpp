// periodmatrix: intrinsic triangle geometry from squared edge lengths, at precision T.
// Conventions: core/complex.hpp. Proofs: proofs/harmonic.md (cotan weights), proofs/flat-torus.md.
#pragma once
#include <vector>

#include "core/complex.hpp"
#include "solve/scalar.hpp"

namespace pm {

/// Metric data of a triangulated surface, all derived from squared edge lengths.
template <class T>
struct Geometry {
  std::vector<T> sq_length;  ///< [E] squared length of each edge
  std::vector<T> area;       ///< [F] area of each face (> 0)
  std::vector<T> cot;        ///< [3F] cot of the angle at the corner OPPOSITE half-edge h (corner i+2 for h=3f+i)
  std::vector<T> weight;     ///< [E] cotan weight w_e = 1/2 sum of cot over the half-edges of e (Gu, Wang and Yau (2004), eq. 22/23)
  int negative_weights = 0;  ///< number of edges with w_e < 0 (non-Delaunay edges)
};

/// Area of a triangle with squared side lengths a2, b2, c2 by Kahan's stable Heron formula
/// (sides sorted a >= b >= c; A = 1/4 sqrt((a+(b+c))(c-(a-b))(c+(a-b))(a+(b-c)))). Returns 0
/// when the triangle inequality fails or is tight (a degenerate triangle).
template <class T>
T triangle_area(const T& a2, const T& b2, const T& c2);

/// Areas, cotangents and cotan weights. The weight of an edge sums cot over its half-edges (so an
/// edge whose two sides lie in the same face of a Δ-complex is handled; a boundary edge gets
/// cot/2). Throws Error(degenerate_face, "face f") if a face has zero area or violates the
/// triangle inequality, Error(usage) if sizes disagree.
template <class T>
Geometry<T> compute_geometry(const Complex& complex, const std::vector<T>& sq_lengths);

/// Squared edge lengths of `surface` computed at precision T from its exact input: embedded
/// positions (exact doubles converted exactly to T, differences squared in T), else the intrinsic
/// lengths' text parsed at T when present, else the stored doubles converted exactly.
template <class T>
std::vector<T> squared_lengths(const Surface& surface);

}  // namespace pm
