// periodmatrix: CHOLMOD supernodal Cholesky of the pinned Laplacian (double only; available when
// PM_HAVE_CHOLMOD is defined, i.e. SuiteSparse was found at configure time).
#pragma once
#include "solve/solver.hpp"

namespace pm {

/// True when this build links CHOLMOD.
bool cholmod_available();

/// "cholmod-supernodal": Eigen::CholmodSupernodalLLT on the pinned Laplacian (METIS/AMD ordering
/// chosen by CHOLMOD). Constructing it without CHOLMOD throws Error(unsupported_precision).
class CholmodSolver final : public SpdSolver<double> {
 public:
  CholmodSolver();
  ~CholmodSolver() override;
  void factor(const WeightedLaplacian<double>& L) override;
  Matrix solve(const Matrix& b) override;
  SolveReport report() const override { return report_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  SolveReport report_;
};

}  // namespace pm
