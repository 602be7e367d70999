// periodmatrix: the exact predicates of mesh validation (GMP rationals; doubles are dyadic
// rationals, so every test below is exact, with a floating-point filter in front).
#pragma once
#include <array>
#include <string>
#include <string_view>

namespace pm::mesh_detail {

/// True iff the points a, b, c (exact values of the doubles) are collinear, i.e. the cross
/// product (b - a) x (c - a) is the zero vector in exact arithmetic. A double filter with
/// Shewchuk's orient2d error bound decides most faces; the rest are decided with GMP.
bool collinear_exact(const std::array<double, 3>& a, const std::array<double, 3>& b,
                     const std::array<double, 3>& c);

/// Parses "<decimal>" or "<p>/<q>" (q > 0) into its nearest double. False on bad syntax.
bool parse_exact_number(std::string_view text, double& nearest);

/// True iff three positive squared lengths satisfy the strict triangle inequality in exact
/// arithmetic, i.e. 16 A^2 = 2(ab + bc + ca) - a^2 - b^2 - c^2 > 0 for squared lengths a, b, c
/// (proofs/mesh.md, "Heron"). Each squared length is given by its text (convention of
/// IntrinsicEdge::sq_length_text: "L:<decimal>" means the square of the decimal) or, when the
/// text is empty, by the double value.
bool strict_triangle_exact(const std::array<std::string_view, 3>& text, const std::array<double, 3>& value);

/// The exact squared distance |p - q|^2 of two double points, as "p/q" or an integer "p".
std::string exact_squared_distance_text(const std::array<double, 3>& p, const std::array<double, 3>& q);

}  // namespace pm::mesh_detail
