#include "solve/cg_solver.hpp"

#include <chrono>

#include "core/error.hpp"
#include "solve/cholmod_solver.hpp"

namespace pm {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class T>
void apply_preconditioner(const CgPreconditionerRef<T>& M,
                          const Eigen::Matrix<T, Eigen::Dynamic, 1>& r,
                          Eigen::Matrix<T, Eigen::Dynamic, 1>& z, int pinned) {
  if (M.factor) {
    Eigen::VectorXd rd;
    long k = scale_to_double(r, rd);
    M.factor->solve(rd);
    z = Eigen::Matrix<T, Eigen::Dynamic, 1>::Zero(r.size());
    add_scaled_double(z, rd, k);
  } else {
    z = r.cwiseQuotient(*M.diagonal);
  }
  z(pinned) = 0;
}

}  // namespace

template <class T>
CgOutcome preconditioned_cg(const LaplacianOperator<T>& op, const CgPreconditionerRef<T>& M,
                            const Eigen::Matrix<T, Eigen::Dynamic, 1>& b,
                            Eigen::Matrix<T, Eigen::Dynamic, 1>& x,
                            Eigen::Matrix<T, Eigen::Dynamic, 1>& r, const ConvergenceTest<T>& test,
                            int max_iterations) {
  using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  const int pinned = op.pinned();
  CgOutcome out;
  Vector bp = b;
  bp(pinned) = 0;
  const T norm_b = norm_inf(bp);
  op.residual(bp, x, r);
  if (test.converged(norm_inf(r), norm_b, norm_inf(x))) {
    out.converged = true;
    out.stop_reason = "converged";
    return out;
  }
  Vector z, p, q, r_old;
  apply_preconditioner(M, r, z, pinned);
  p = z;
  T rz = r.dot(z);
  while (out.iterations < max_iterations) {
    op.apply(p, q);
    T pq = p.dot(q);
    if (!(pq > 0) || !(rz > 0)) {
      out.stop_reason = "breakdown (p^T L p <= 0 or r^T M r <= 0)";
      break;
    }
    T alpha = rz / pq;
    x += alpha * p;
    r_old = r;
    r -= alpha * q;
    ++out.iterations;
    if (test.converged(norm_inf(r), norm_b, norm_inf(x))) {
      // The recursive residual may drift from the true one: confirm, else restart from the truth.
      op.residual(bp, x, r);
      if (test.converged(norm_inf(r), norm_b, norm_inf(x))) {
        out.converged = true;
        out.stop_reason = "converged";
        return out;
      }
      apply_preconditioner(M, r, z, pinned);
      p = z;
      rz = r.dot(z);
      continue;
    }
    apply_preconditioner(M, r, z, pinned);
    T beta = z.dot(r - r_old) / rz;  // Polak–Ribière (flexible CG)
    rz = r.dot(z);
    p = z + beta * p;
  }
  op.residual(bp, x, r);
  out.converged = test.converged(norm_inf(r), norm_b, norm_inf(x));
  out.stop_reason = out.converged ? "converged" : out.stop_reason.empty() ? "iteration cap" : out.stop_reason;
  return out;
}

template <class T>
CgSolver<T>::CgSolver(const SolverOptions& options, CgPreconditioner preconditioner)
    : options_(options), preconditioner_(preconditioner) {}

template <class T>
CgSolver<T>::~CgSolver() = default;

template <class T>
void CgSolver<T>::factor(const WeightedLaplacian<T>& L) {
  auto t0 = std::chrono::steady_clock::now();
  report_ = SolveReport{};
  op_ = std::make_unique<LaplacianOperator<T>>(L);
  factor_.reset();
  diagonal_ = op_->diagonal();
  report_.method = std::string("cg(") + ScalarTraits<T>::name() + ", jacobi)";
  if (preconditioner_ == CgPreconditioner::double_factor) {
    factor_ = std::make_unique<DoubleLaplacianFactor>();
    if (factor_->factor(L.num_vertices, op_->edges(), op_->weights_double(), L.pinned,
                        double_factor_options(options_))) {
      report_.method = std::string("cg(") + ScalarTraits<T>::name() + ", " + factor_->method() + ")";
    } else {
      factor_.reset();
      report_.note = "the double Laplacian is not numerically positive definite; CG uses Jacobi";
    }
  }
  report_.factor_seconds = seconds_since(t0);
}

template <class T>
typename CgSolver<T>::Matrix CgSolver<T>::solve(const Matrix& b) {
  if (!op_) throw Error(ErrorCode::usage, "CgSolver::solve before factor");
  if (b.rows() != op_->num_vertices())
    throw Error(ErrorCode::usage, "CgSolver::solve: right-hand side has the wrong number of rows");
  auto t0 = std::chrono::steady_clock::now();
  using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  ConvergenceTest<T> test(*op_, options_.tolerance);
  CgPreconditionerRef<T> M{factor_.get(), &diagonal_};
  Matrix x = Matrix::Zero(b.rows(), b.cols());
  for (Eigen::Index c = 0; c < b.cols(); ++c) {
    Vector bc = b.col(c), xc = Vector::Zero(b.rows()), r;
    bc(op_->pinned()) = 0;
    CgOutcome out = preconditioned_cg(*op_, M, bc, xc, r, test, options_.max_iterations);
    T norm_b = norm_inf(bc);
    double rel = norm_b == 0 ? 0.0 : to_double(T(norm_inf(r) / norm_b));
    report_.iterations = std::max(report_.iterations, out.iterations);
    report_.relative_residual = std::max(report_.relative_residual, rel);
    if (!out.converged) {
      report_.converged = false;
      report_.solve_seconds += seconds_since(t0);
      throw Error(ErrorCode::numerical_failure,
                  "CG did not reach " + test.describe() + " (" + out.stop_reason + ", " +
                      std::to_string(out.iterations) + " iterations, ||r||/||b|| = " +
                      to_decimal(rel, 3) + ")",
                  "right-hand side " + std::to_string(c));
    }
    x.col(c) = xc;
  }
  report_.solve_seconds += seconds_since(t0);
  return x;
}

#define PM_X(T)                                                                              \
  template CgOutcome preconditioned_cg<T>(                                                   \
      const LaplacianOperator<T>&, const CgPreconditionerRef<T>&,                            \
      const Eigen::Matrix<T, Eigen::Dynamic, 1>&, Eigen::Matrix<T, Eigen::Dynamic, 1>&,      \
      Eigen::Matrix<T, Eigen::Dynamic, 1>&, const ConvergenceTest<T>&, int);                 \
  template class CgSolver<T>;
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
