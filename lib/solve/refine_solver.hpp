// periodmatrix: mixed-precision iterative refinement for the pinned weighted Laplacian.
// The Laplacian (weights rounded to double) is factored once in double — CHOLMOD supernodal
// above options.cholmod_threshold vertices when available, else Eigen SimplicialLDLT. For each
// right-hand side b: x = 0; repeat { r = b - L x in T (edge loop, residual.hpp); d = double solve
// of r scaled by a power of two; x += d in T } until the convergence test of
// proofs/precision.md §2 holds. Each step contracts the error by about κ·u_double (§1). When a
// step fails to halve the residual (stagnation: κ·u_double too large), it switches to flexible
// PCG over T preconditioned by the same double factor, from the best iterate, and says so in
// SolveReport::note (§3). If the double matrix is not numerically positive definite, every
// right-hand side goes to Jacobi-preconditioned CG over T. T data held: E weights + O(n) per
// right-hand side; the factor holds all the structure.
#pragma once
#include <memory>

#include "solve/cg_solver.hpp"
#include "solve/double_factor.hpp"
#include "solve/residual.hpp"
#include "solve/solver.hpp"

namespace pm {

template <class T>
class RefinementSolver : public SpdSolver<T> {
 public:
  using Matrix = typename SpdSolver<T>::Matrix;
  /// Uses options.tolerance (0: backward error at the rounding level of T, §2),
  /// options.max_iterations (refinement steps, and again CG iterations for a fallback) and
  /// options.cholmod_threshold.
  explicit RefinementSolver(const SolverOptions& options = {});
  ~RefinementSolver() override;
  /// For Mpfr, factor() and solve() must run at the same MPFR precision (set_mpfr_precision_bits).
  void factor(const WeightedLaplacian<T>& L) override;
  /// Throws Error(numerical_failure, ..., "right-hand side c") if neither refinement nor the CG
  /// fallback reaches the tolerance.
  Matrix solve(const Matrix& b) override;
  /// iterations: max over right-hand sides of refinement steps (+ CG iterations after a fallback).
  /// relative_residual: max of ||b - L x||_inf / ||b||_inf, computed in T.
  SolveReport report() const override { return report_; }
  const DoubleLaplacianFactor* double_factor() const override { return factor_.get(); }
  /// Refinement steps taken for each right-hand side of the last solve().
  const std::vector<int>& refinement_steps() const { return refinement_steps_; }
  /// CG iterations after a fallback for each right-hand side of the last solve() (0: none).
  const std::vector<int>& fallback_cg_iterations() const { return fallback_iterations_; }

 private:
  /// Mpfr with a double factor: all columns refined together, each step's correction solved by
  /// refinement in double-double on the double factor (block solves; proofs/precision.md §1b), the
  /// MPFR work of the columns in parallel on compact vectors.
  Matrix solve_mpfr_block(const Matrix& b);
  SolverOptions options_;
  std::unique_ptr<LaplacianOperator<T>> op_;
  std::unique_ptr<DoubleLaplacianFactor> factor_;  ///< null when the double matrix is not SPD
  Eigen::Matrix<T, Eigen::Dynamic, 1> diagonal_;
  SolveReport report_;
  std::vector<int> refinement_steps_, fallback_iterations_;
};

}  // namespace pm
