// periodmatrix: the direct SPD solver over any floating scalar T (Eigen SimplicialLDLT), and the
// assembly of the pinned Laplacian as a sparse matrix shared by the direct solvers.
#pragma once
#include <Eigen/Sparse>

#include "solve/scalar.hpp"
#include "solve/solver.hpp"

namespace pm {

/// The Laplacian L of `laplacian` with row and column `pinned` removed, as an (n-1)×(n-1)
/// sparse matrix (both triangles stored). Vertex v maps to row v (v < pinned) or v-1 (v > pinned).
/// Positive definite on a connected surface (proofs/harmonic.md). Throws Error(usage) if an edge
/// is a loop or an endpoint is out of range.
template <class T>
Eigen::SparseMatrix<T> pinned_laplacian_matrix(const WeightedLaplacian<T>& laplacian);

/// Removes the pinned entry: rows of b (n rows) to the reduced (n-1)-row system, and back.
template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> drop_pinned_row(
    const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& b, int pinned);
template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> insert_pinned_zero(
    const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& x, int pinned);

/// Eigen SimplicialLDLT over T ("simplicial-ldlt"; `direct` for T != double). One factorization,
/// any number of solves. The report's relative_residual is max over columns of
/// ||b - L x||_inf / ||b||_inf over the reduced system, evaluated in T.
template <class T>
class SimplicialLdltSolver final : public SpdSolver<T> {
 public:
  using Matrix = typename SpdSolver<T>::Matrix;
  explicit SimplicialLdltSolver(std::string method_name = "simplicial-ldlt");
  ~SimplicialLdltSolver() override;
  void factor(const WeightedLaplacian<T>& L) override;
  Matrix solve(const Matrix& b) override;
  SolveReport report() const override { return report_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  SolveReport report_;
};

/// max over columns of ||b - A x||_inf / ||b||_inf (0 for a zero column b).
template <class T>
T max_relative_residual(const Eigen::SparseMatrix<T>& A,
                        const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& x,
                        const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& b);

}  // namespace pm
