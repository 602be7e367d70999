// periodmatrix: midpoint subdivision of a triangulated surface, keeping its polyhedral metric.
// Proof: proofs/extrapolation.md, "Midpoint subdivision".
#pragma once
#include "core/complex.hpp"

namespace pm {

/// Splits every triangle into four at its edge midpoints (any Δ-complex: loops, multi-edges,
/// boundary). New vertices: V + e is the midpoint of old edge e. Face 4f + c (c = 0, 1, 2) is the
/// corner triangle at corner c of old face f, 4f + 3 the middle one; orientation kept. The
/// polyhedral metric is unchanged: intrinsic squared lengths become l²/4 (halves) and l_opp²/4
/// (midsegments), exactly; embedded positions of midpoints are (p + q) / 2 (rounded once).
/// input_vertex / input_face: old vertices keep theirs, the midpoint of edge e gets
/// (1 + the largest old one) + e; each new face carries its old face's. Error(usage) when the result would exceed 2^30 half-edges.
Surface midpoint_subdivide(const Surface& surface);

}  // namespace pm
