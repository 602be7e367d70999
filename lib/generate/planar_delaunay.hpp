// periodmatrix (internal to lib/generate): incremental Delaunay triangulation of planar points.
#pragma once
#include <array>
#include <vector>

namespace pm::generate_detail {

/// Delaunay triangulation (Bowyer-Watson, walking point location) of `points`, inserted in the
/// order `insertion_order` (a permutation of the indices; empty = index order); triangles
/// counter-clockwise in the original indices, listed in creation order (deterministic). The
/// double-precision predicates need the input in general enough position that no *empty* circle
/// passes through four points: cocircular samples of a circle are fine if points strictly inside
/// the circle are inserted before them (then no triangle of three samples is ever near-Delaunay).
/// Throws Error(internal) if the triangulation becomes inconsistent.
std::vector<std::array<int, 3>> delaunay_triangulation(const std::vector<std::array<double, 2>>& points,
                                                       const std::vector<int>& insertion_order = {});

}  // namespace pm::generate_detail
