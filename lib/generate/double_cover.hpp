// periodmatrix (internal to lib/generate): cyclic n-sheeted covers of a closed Δ-complex given by
// an integer shift per half-edge; the double cover branched where an odd number of "slit" edges
// meets a vertex is the n = 2 case.
#pragma once
#include <vector>

#include "core/complex.hpp"

namespace pm::generate_detail {

/// n copies of `base` (sheet s face f is face s F + f): half-edge h of sheet s is the twin of
/// half-edge twin(h) of sheet (s + shift[h]) mod n, so shift[twin h] = -shift[h] (mod n) is
/// required (Error(internal) otherwise). The monodromy around a base vertex is (up to sign) the sum
/// of the shifts of the half-edges leaving it, mod n; a vertex where it is a unit mod n has one
/// preimage (angle multiplied by n), one where it is 0 has n. Vertices are the classes of corners
/// under the twin relation, numbered in order of first corner; edge e of the cover gets
/// base_sq_length[base edge under it], edges numbered in order of their first half-edge.
/// 2 <= sheets <= 64; `base` closed. Proofs: proofs/reference-surfaces.md, "Cyclic covers of the
/// sphere".
Surface cyclic_cover(const Complex& base, const std::vector<int>& shift, int sheets,
                     const std::vector<double>& base_sq_length);

/// cyclic_cover with 2 sheets and shift 1 across the edges with slit[e] != 0: a base vertex met by
/// an odd number of slit edges has one preimage (a branch point, angle doubled), every other
/// vertex two.
Surface double_cover(const Complex& base, const std::vector<char>& slit,
                     const std::vector<double>& base_sq_length);

}  // namespace pm::generate_detail
