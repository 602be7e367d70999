// periodmatrix: the double-precision solver on DoubleLaplacianFactor: CHOLMOD supernodal Cholesky
// of the pinned Laplacian (available when PM_HAVE_CHOLMOD is defined, i.e. SuiteSparse was found
// at configure time), or Eigen SimplicialLDLT below the CHOLMOD threshold (the automatic double
// solver). All right-hand sides are solved in one block call.
#pragma once
#include <memory>

#include "solve/double_factor.hpp"
#include "solve/residual.hpp"
#include "solve/solver.hpp"

namespace pm {

/// True when this build links CHOLMOD.
bool cholmod_available();

/// force_cholmod: "cholmod-supernodal" at every size (constructing it without CHOLMOD throws
/// Error(unsupported_precision)); else CHOLMOD above options.cholmod_threshold vertices and
/// SimplicialLDLT below. Ordering and BLAS threads: DoubleFactorOptions from `options`.
class CholmodSolver final : public SpdSolver<double> {
 public:
  explicit CholmodSolver(const SolverOptions& options = {}, bool force_cholmod = true);
  ~CholmodSolver() override;
  void factor(const WeightedLaplacian<double>& L) override;
  Matrix solve(const Matrix& b) override;
  SolveReport report() const override { return report_; }
  const DoubleLaplacianFactor* double_factor() const override { return factor_.get(); }

 private:
  SolverOptions options_;
  bool force_cholmod_;
  std::unique_ptr<LaplacianOperator<double>> op_;
  std::unique_ptr<DoubleLaplacianFactor> factor_;
  SolveReport report_;
};

/// DoubleFactorOptions for a solver's options (threshold, BLAS threads).
DoubleFactorOptions double_factor_options(const SolverOptions& options);

}  // namespace pm
