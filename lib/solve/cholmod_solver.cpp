#include "solve/cholmod_solver.hpp"

#include <chrono>

#include "core/error.hpp"
#include "solve/threads.hpp"

namespace pm {

bool cholmod_available() {
#ifdef PM_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

DoubleFactorOptions double_factor_options(const SolverOptions& options) {
  DoubleFactorOptions o;
  o.cholmod_threshold = options.cholmod_threshold;
  o.blas_threads = resolved_blas_threads(options);
  return o;
}

CholmodSolver::CholmodSolver(const SolverOptions& options, bool force_cholmod)
    : options_(options), force_cholmod_(force_cholmod) {
  if (force_cholmod && !cholmod_available())
    throw Error(ErrorCode::unsupported_precision, "this build has no CHOLMOD");
  report_.method = force_cholmod ? "cholmod-supernodal" : "";
}
CholmodSolver::~CholmodSolver() = default;

void CholmodSolver::factor(const WeightedLaplacian<double>& L) {
  auto t0 = std::chrono::steady_clock::now();
  report_ = SolveReport{};
  op_ = std::make_unique<LaplacianOperator<double>>(L);
  factor_ = std::make_unique<DoubleLaplacianFactor>();
  DoubleFactorOptions o = double_factor_options(options_);
  if (force_cholmod_) o.cholmod_threshold = 0;
  if (!factor_->factor(L.num_vertices, op_->edges(), L.weights, L.pinned, o))
    throw Error(ErrorCode::numerical_failure,
                (force_cholmod_ ? std::string("CHOLMOD") : std::string("LDLT")) +
                    " factorization failed (pinned Laplacian not positive definite?)");
  report_.method = factor_->method();
  if (force_cholmod_ && report_.method != "cholmod-supernodal")
    throw Error(ErrorCode::numerical_failure,
                "CHOLMOD factorization failed (pinned Laplacian not positive definite?)");
  report_.factor_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

CholmodSolver::Matrix CholmodSolver::solve(const Matrix& b) {
  if (!op_) throw Error(ErrorCode::usage, "CholmodSolver::solve before factor");
  if (b.rows() != op_->num_vertices()) throw Error(ErrorCode::usage, "solve: wrong number of rows");
  auto t0 = std::chrono::steady_clock::now();
  Matrix x = b;
  factor_->solve(x);
  Eigen::VectorXd bc, r;
  for (Eigen::Index c = 0; c < b.cols(); ++c) {
    if (!x.col(c).allFinite())
      throw Error(ErrorCode::numerical_failure, "double solve produced a non-finite value",
                  "right-hand side " + std::to_string(c));
    bc = b.col(c);
    bc(op_->pinned()) = 0;
    op_->residual(bc, x.col(c), r);
    const double nb = bc.lpNorm<Eigen::Infinity>();
    const double res = nb == 0 ? 0.0 : r.lpNorm<Eigen::Infinity>() / nb;
    if (res > report_.relative_residual) report_.relative_residual = res;
  }
  report_.solve_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return x;
}

}  // namespace pm
