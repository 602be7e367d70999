// periodmatrix: closed edge walks on a closed orientable Δ-complex, their exact algebraic
// intersection numbers (via the left-push Poincaré dual cochain) and the exact discrete wedge
// integral of two 1-cochains (Gu, Wang and Yau (2004), eq. 16).
//
// Conventions (proofs/intersection.md):
//  * A walk step (edge, dir) traverses `edge` along (+1) or against (-1) its orientation; its
//    half-edge is edge_halfedge[edge] (dir +1) or its twin (dir -1).
//  * a·b counts +1 at a crossing where (tangent of a, tangent of b) is positively oriented w.r.t.
//    the surface orientation (faces counter-clockwise). On the flat torus with a horizontal and b
//    vertical (both in the positive coordinate direction), a·b = +1.
//  * The Poincaré dual cochain η_a is the integer closed 1-cochain with <η_a, c> = a·c for every
//    1-cycle c, hence a·b = <η_a, chain(b)> and ∫ η_a ∧ η_b = a·b (wedge_integral).
#pragma once
#include <boost/multiprecision/gmp.hpp>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/complex.hpp"
#include "homology/integer_matrix.hpp"  // IntMatrix

namespace pm {

/// Exact rationals (GMP mpq, expression templates off). Same type as pm::Rational of
/// solve/scalar.hpp (a repeated alias declaration of the same type is legal).
using Rational = boost::multiprecision::number<boost::multiprecision::gmp_rational,
                                               boost::multiprecision::et_off>;
/// Arbitrary-precision integers (GMP mpz, expression templates off); same as solve/scalar.hpp.
using BigInt = boost::multiprecision::number<boost::multiprecision::gmp_int,
                                             boost::multiprecision::et_off>;

/// One step of an edge walk: traverse edge `edge` along (+1) or against (-1) its orientation.
struct WalkStep {
  int edge;
  int dir;
  bool operator==(const WalkStep&) const = default;
};
/// A closed walk: the head of each step is the tail of the next, cyclically (last -> first).
using Walk = std::vector<WalkStep>;

/// The half-edge a step runs along: edge_halfedge[edge] for dir +1, its twin for dir -1.
/// Precondition: the edge has a twin when dir is -1 (closed surface).
int step_halfedge(const Complex& complex, const WalkStep& step);

/// True when `walk` is non-empty, every step names an existing edge with dir ±1 (and a twin for
/// dir -1), and consecutive steps meet head to tail, cyclically.
bool is_closed_walk(const Complex& complex, const Walk& walk);

/// The 1-chain of the walk: [E] coefficient per edge, in the edge's orientation.
std::vector<std::int64_t> walk_chain(const Complex& complex, const Walk& walk);

/// The vertices visited: tail of each step, then the first vertex repeated at the end
/// (size walk.size() + 1).
std::vector<int> walk_vertices(const Complex& complex, const Walk& walk);

/// The walk reversed (same vertices backwards, each step with dir negated).
Walk reversed_walk(const Walk& walk);

/// Cancels backtracking: removes consecutive steps on the same edge in opposite directions,
/// including across the end (cyclically), until none remain. The result is a closed walk
/// homologous to the input (proofs/symplectic.md, "Backtrack cancellation"); it is empty only
/// when the input is null-homotopic along a tree-like path.
Walk cancel_backtracks(const Walk& walk);

/// Sparse form of the Poincaré dual: the signed crossings (edge, ±1) of the walk pushed to its
/// left, one entry per crossing (an edge may repeat). Summing them per edge gives η_a.
/// O(length + sum of the degrees of the visited vertices). Precondition: is_closed_walk and a
/// closed orientable complex. See proofs/intersection.md ("Left push").
std::vector<std::pair<int, int>> left_push_crossings(const Complex& complex, const Walk& walk);

/// The Poincaré dual of a closed walk a: the [E] integer closed 1-cochain η_a with
/// <η_a, c> = a·c for every 1-cycle c (proofs/intersection.md, Theorems 1 and 2).
/// Throws Error(usage) when the walk is not closed or the complex is not closed and orientable.
std::vector<std::int64_t> poincare_dual_cochain(const Complex& complex, const Walk& walk);

/// Algebraic intersection number a·b = <η_a, chain(b)> (sign convention above). Exact.
/// Throws Error(usage) on a walk that is not closed. Each call re-checks the surface in O(F);
/// use intersection_matrix for many pairs.
std::int64_t intersection_number(const Complex& complex, const Walk& a, const Walk& b);

/// Intersection matrix C_ij = walks[i]·walks[j] ([n×n], alternating). O(n · total length +
/// degrees). Throws Error(usage) on a walk that is not closed.
IntMatrix intersection_matrix(const Complex& complex, const std::vector<Walk>& walks);

/// <x, walk>: the value of the [E] cochain x on the walk's chain. Exact (throws Error(internal)
/// on int64 overflow, Error(usage) when x does not have E entries). Precondition: the steps name
/// existing edges (is_closed_walk).
std::int64_t evaluate_cochain(const Complex& complex, const std::vector<std::int64_t>& x,
                              const Walk& walk);

/// Exact Σ_f (x∧y)(f) of Gu, Wang and Yau (2004), eq. 16, (x∧y)(f) = 1/6 det[[x(e0),x(e1),x(e2)],[y(e0),y(e1),y(e2)],
/// [1,1,1]] with e_i = half-edge 3f+i valued sign(h)·x(edge(h)). For closed x, y on a closed
/// surface it depends only on the cohomology classes and ∫ η_a ∧ η_b = a·b
/// (proofs/intersection.md, Theorems 3-4). x, y: [E].
Rational wedge_integral(const Complex& complex, const std::vector<std::int64_t>& x,
                        const std::vector<std::int64_t>& y);

/// True when δx = 0 on every face (x: [E]).
bool is_closed_cochain(const Complex& complex, const std::vector<std::int64_t>& x);

/// Throws Error(usage) unless the complex is orientable, every half-edge has a twin, and it is
/// connected (one component); `what` names the caller in the message.
void require_closed_orientable_connected(const Complex& complex, const char* what);

}  // namespace pm
