// periodmatrix: punching small holes at feature points (Gu, Wang and Yau (2004), Section 6.3), before doubling.
#pragma once
#include <vector>

#include "core/complex.hpp"

namespace pm {

/// Removes, for each center c, every face having a vertex at distance < radius from c
/// (geodesic: shortest path along edges with Euclidean edge lengths, in double; otherwise the
/// Euclidean distance in space). The star of c is always removed (distance 0 < radius).
/// Then a deterministic cleanup removes faces made non-manifold: at a vertex whose remaining faces
/// form several fans (e.g. a face hanging by a vertex) only the fan with most faces is kept (ties:
/// the fan containing the smallest face), repeated in increasing vertex order until none is left.
/// The result is restrict_to_faces of the kept faces (input numbering carried along) with a note
/// in Surface::notes of what was removed.
///
/// centers: input numbering (Surface::input_vertex; the complex index when that is empty);
/// duplicates are ignored. Requirements (else Error(usage) naming the offending center "vertex c"):
/// embedded surface, radius > 0 and finite, every center exists; two holes must not merge (their
/// removed faces are not vertex-connected), no hole may reach the existing boundary, and the
/// result must be one connected surface whose boundary is simple loops, with exactly one new
/// boundary loop per center and unchanged genus (χ drops by one per hole), i.e. each hole is a
/// disk. See proofs/doubling.md ("Punching holes"). O(F + size of the balls · log) for geodesic,
/// O(V · #centers + F) for Euclidean.
Surface punch_holes(const Surface& embedded_surface, const std::vector<int>& center_vertices,
                    double radius, bool geodesic);

}  // namespace pm
