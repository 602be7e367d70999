// periodmatrix: midpoint subdivision of a triangulated surface, keeping its polyhedral metric.
// Proof: proofs/extrapolation.md, "Midpoint subdivision".
#pragma once
#include <vector>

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

/// The angle sum at every vertex ([V], radians) of complex c with squared edge lengths sq ([E]),
/// by the law of cosines.
std::vector<double> vertex_angle_sums(const Complex& c, const std::vector<double>& sq);
/// The same for a surface (its squared lengths, embedded or intrinsic).
std::vector<double> vertex_angle_sums(const Surface& surface);

/// The fraction mu of a graded split next to a vertex of (effective) angle sum theta: 1/2 when
/// theta <= 2 pi, else 2^(-theta / (2 pi)), at least 1/4. A cone of angle theta > 2 pi limits a
/// harmonic function to r^(2 pi / theta) there; shrinking its corner triangles by mu per level
/// makes the local mesh size after K levels mu^K = (2^-K)^(theta / 2 pi), the grading that
/// restores the O(h^2) energy error of a smooth surface (proofs/extrapolation.md, "Graded
/// subdivision").
double graded_split_ratio(double theta);

/// Subdivision into four like midpoint_subdivide, but each edge uw is split at the fraction
/// r_u / (r_u + r_w) from u, r = mu / (1 - mu) with mu = graded_split_ratio of the vertex's angle
/// sum (doubled on the boundary, as in the doubled surface): the corner triangles at cone points
/// of angle above 2 pi shrink by mu per level, elsewhere the split is the midpoint. The polyhedral
/// metric is kept exactly (every new vertex lies on a flat edge; its new edges are straight in a
/// flat face); new vertices have angle 2 pi (pi on the boundary), old ones keep theirs, so
/// repeating it keeps grading towards the same cone points. Same numbering and orientation as
/// midpoint_subdivide; identical to it (bit for bit) when no vertex has angle above 2 pi.
Surface graded_subdivide(const Surface& surface);

}  // namespace pm
