// periodmatrix (internal to lib/generate): the double cover of a closed Δ-complex branched where
// an odd number of "slit" edges meets a vertex.
#pragma once
#include <vector>

#include "core/complex.hpp"

namespace pm::generate_detail {

/// Two copies of `base` (sheet s face f is face s F + f) whose twins cross sheets exactly at the
/// edges with slit[e] != 0. Vertices are the classes of corners under the twin relation, so a base
/// vertex met by an odd number of slit edges has one preimage (a branch point, angle doubled) and
/// every other vertex two. Edge e of the cover gets base_sq_length[base edge under it]; edges are
/// numbered in order of their first half-edge. `base` must be closed (Error(internal) otherwise).
Surface double_cover(const Complex& base, const std::vector<char>& slit,
                     const std::vector<double>& base_sq_length);

}  // namespace pm::generate_detail
