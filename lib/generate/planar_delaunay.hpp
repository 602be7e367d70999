// periodmatrix (internal to lib/generate): incremental Delaunay triangulation of planar points.
#pragma once
#include <array>
#include <vector>

namespace pm::generate_detail {

/// Delaunay triangulation (Bowyer-Watson, walking point location) of `points`, inserted in the
/// given order; triangles counter-clockwise, listed in creation order (deterministic). Inputs
/// are assumed in general enough position that no empty circle passes through four points
/// (double-precision predicates). O(n) expected per insertion for spatially coherent orders.
/// Throws Error(internal) if the triangulation becomes inconsistent.
std::vector<std::array<int, 3>> delaunay_triangulation(const std::vector<std::array<double, 2>>& points);

}  // namespace pm::generate_detail
