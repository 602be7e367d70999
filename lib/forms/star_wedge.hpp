// periodmatrix: the star-wedge product (Gu, Wang and Yau (2004), Definition 3.5). The published quadratic form
// (eq. 20) is negative definite on every triangle and therefore wrong; the corrected form agrees
// with the cotan energy on closed cochains. Proof and worked example: proofs/star-wedge.md §2-§4.
#pragma once
#include <Eigen/Dense>
#include <array>

#include "core/complex.hpp"
#include "forms/geometry.hpp"

namespace pm {

enum class StarWedgeForm {
  corrected,  ///< G = 1/(8A) [[2l0², l0²+l1²−l2², l0²+l2²−l1²], ...] (proofs/star-wedge.md)
  published,  ///< Gu, Wang and Yau (2004), eq. 20: 1/(24A) with −4l_i² on the diagonal (negative definite)
};

/// The 3×3 quadratic form G of one face, indexed by the face's half-edges 3f+i (i = 0,1,2), from
/// the squared lengths l_i² of edge(3f+i) and the area A: (ω ∧* τ)(f) = Ωᵀ G Τ with Ω_i the value
/// of ω on half-edge 3f+i.
template <class T>
std::array<std::array<T, 3>, 3> star_wedge_form(const T& l0sq, const T& l1sq, const T& l2sq,
                                                 const T& area, StarWedgeForm which);

/// G restricted to the face's closed cochains, in the coordinates (Ω_0, Ω_1) (Ω_2 = −Ω_0 − Ω_1):
/// G' = PᵀGP with P = [[1, 0], [0, 1], [−1, −1]], written out (proofs/star-wedge.md §2, Corollary 2):
/// corrected 1/(8A) [[2l1², l0²+l1²−l2²], [., 2l0²]], published 1/(24A) [[2l1²−6(l0²+l2²),
/// l0²+l1²−7l2²], [., 2l0²−6(l1²+l2²)]]. Symmetric 2×2.
template <class T>
std::array<std::array<T, 2>, 2> closed_star_wedge_form(const T& l0sq, const T& l1sq, const T& l2sq,
                                                        const T& area, StarWedgeForm which);

/// S_kl = sum_f Ω_kᵀ G_f Ω_l (K×K, symmetric) for closed forms in the columns of `forms` (E×K),
/// each face evaluated as Ω'_kᵀ G'_f Ω'_l on its closed coordinates (closed_star_wedge_form; equal
/// on closed cochains, at 4 products per form and 2 per pair instead of 9 and 3). For the
/// corrected form this equals energy_matrix (proofs/star-wedge.md, Thm 2).
template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> star_wedge_matrix(
    const Complex& complex, const Geometry<T>& geometry,
    const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& forms, StarWedgeForm which);

}  // namespace pm
