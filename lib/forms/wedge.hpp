// periodmatrix: the discrete wedge product of 1-cochains (Gu, Wang and Yau (2004), Definition 3.4, eq. 16, which is
// correct as published) and the wedge matrix of a family of forms. Proof: proofs/star-wedge.md §1.
#pragma once
#include <Eigen/Dense>

#include "core/complex.hpp"

namespace pm {

/// (x∧y)(f) = 1/6 det[[x0,x1,x2],[y0,y1,y2],[1,1,1]] with x_i = sign(3f+i) x(edge(3f+i)), the
/// value of x on the half-edges of f in their counter-clockwise order.
template <class T>
T wedge_on_face(const T x[3], const T y[3]);

/// W_kl = sum_f (h_k ∧ h_l)(f), K×K antisymmetric, for closed forms in the columns of `forms`
/// (E×K), each face evaluated as (x0 y1 − x1 y0) / 2, which equals wedge_on_face on closed
/// cochains (proofs/star-wedge.md, Lemma 1) at a third of the products. For closed cochains
/// Kronecker dual to a symplectic basis (a_1..a_g, b_1..b_g) it equals J = [[0, I], [−I, 0]] in
/// exact arithmetic (Theorem 1).
template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> wedge_matrix(
    const Complex& complex, const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& forms);

/// J = [[0, I_g], [−I_g, 0]] (2g×2g), the intersection matrix of a symplectic basis.
template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> standard_symplectic(int g);

}  // namespace pm
