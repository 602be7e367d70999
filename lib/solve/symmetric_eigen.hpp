// periodmatrix: eigen-decomposition of small symmetric matrices (2g×2g) over any scalar T by
// the cyclic Jacobi method. Eigen's SelfAdjointEigenSolver needs NumTraits::infinity(), which
// Boost's float128 and MPFR NumTraits lack (it does not compile on them); Jacobi is also the
// most accurate method for these sizes (relative accuracy for definite matrices).
#pragma once
#include <Eigen/Dense>
#include <vector>

namespace pm {

template <class T>
struct SymmetricEigen {
  Eigen::Matrix<T, Eigen::Dynamic, 1> values;                    ///< ascending
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> vectors;      ///< orthonormal columns
};

/// A = V diag(values) Vᵀ for the symmetric part of A (n×n). Sweeps until every off-diagonal
/// entry is at most 4(n+1)·u times the largest diagonal entry (u = unit roundoff of T), or until
/// a sweep stops reducing an off-diagonal part already below 10^6 times that; throws
/// Error(numerical_failure) after 100 + 2·bits sweeps (proofs/period-matrix.md §7).
template <class T>
SymmetricEigen<T> symmetric_eigen(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& A);

/// The eigenvalues of symmetric_eigen(A), ascending (empty for a 0×0 matrix). The one Jacobi
/// kernel of the library: period bounds and diagnostics, and compare's invariant distance.
template <class T>
std::vector<T> symmetric_eigenvalues(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& A);

}  // namespace pm
