// periodmatrix: preconditioned conjugate gradients over a scalar T on the pinned weighted
// Laplacian (edge-list operator, lib/solve/residual.hpp). The preconditioner is either the double
// factor of the same Laplacian (the CG analogue of GMRES-IR: converges in few iterations even
// when κ·u_double is too large for plain refinement) or the Jacobi diagonal. Because a double
// preconditioner applied to T vectors is only approximately linear, the iteration is the flexible
// (Polak–Ribière) variant. proofs/precision.md §3.
#pragma once
#include <memory>
#include <string>

#include "solve/double_factor.hpp"
#include "solve/residual.hpp"
#include "solve/solver.hpp"

namespace pm {

enum class CgPreconditioner { double_factor, jacobi };

/// The preconditioner: the double factor if given, else Jacobi with `diagonal` (L's diagonal).
template <class T>
struct CgPreconditionerRef {
  const DoubleLaplacianFactor* factor = nullptr;
  const Eigen::Matrix<T, Eigen::Dynamic, 1>* diagonal = nullptr;
};

struct CgOutcome {
  int iterations = 0;
  bool converged = false;
  std::string stop_reason;  ///< "converged", "iteration cap", "breakdown (p^T L p <= 0)"
};

/// Flexible PCG on L x = b from the initial guess in x (pinned entry 0); on return x is the last
/// iterate and r its true residual b - L x (recomputed, not recursive). Stops when `test` holds
/// for the true residual or after max_iterations.
template <class T>
CgOutcome preconditioned_cg(const LaplacianOperator<T>& op, const CgPreconditionerRef<T>& M,
                            const Eigen::Matrix<T, Eigen::Dynamic, 1>& b,
                            Eigen::Matrix<T, Eigen::Dynamic, 1>& x,
                            Eigen::Matrix<T, Eigen::Dynamic, 1>& r, const ConvergenceTest<T>& test,
                            int max_iterations);

/// SpdSolver kind `cg`: PCG over T for every right-hand side, from x = 0. With the double-factor
/// preconditioner it falls back to Jacobi (saying so in the note) when the double matrix is not
/// numerically positive definite.
template <class T>
class CgSolver : public SpdSolver<T> {
 public:
  using Matrix = typename SpdSolver<T>::Matrix;
  explicit CgSolver(const SolverOptions& options = {},
                    CgPreconditioner preconditioner = CgPreconditioner::double_factor);
  ~CgSolver() override;
  void factor(const WeightedLaplacian<T>& L) override;
  Matrix solve(const Matrix& b) override;
  SolveReport report() const override { return report_; }
  const DoubleLaplacianFactor* double_factor() const override { return factor_.get(); }

 private:
  SolverOptions options_;
  CgPreconditioner preconditioner_;
  std::unique_ptr<LaplacianOperator<T>> op_;
  std::unique_ptr<DoubleLaplacianFactor> factor_;
  Eigen::Matrix<T, Eigen::Dynamic, 1> diagonal_;
  SolveReport report_;
};

}  // namespace pm
