#include "solve/cholmod_solver.hpp"

#include <chrono>

#include "core/error.hpp"
#include "solve/direct_solver.hpp"

#ifdef PM_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace pm {

bool cholmod_available() {
#ifdef PM_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

struct CholmodSolver::Impl {
  Eigen::SparseMatrix<double> A;
#ifdef PM_HAVE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
#endif
  int pinned = 0, n = 0;
};

CholmodSolver::CholmodSolver() : impl_(new Impl) {
  if (!cholmod_available())
    throw Error(ErrorCode::unsupported_precision, "this build has no CHOLMOD");
  report_.method = "cholmod-supernodal";
}
CholmodSolver::~CholmodSolver() = default;

void CholmodSolver::factor(const WeightedLaplacian<double>& L) {
  auto t0 = std::chrono::steady_clock::now();
  impl_->A = pinned_laplacian_matrix(L);
  impl_->pinned = L.pinned;
  impl_->n = L.num_vertices;
#ifdef PM_HAVE_CHOLMOD
  if (impl_->A.rows() > 0) {
    impl_->llt.compute(impl_->A);
    if (impl_->llt.info() != Eigen::Success)
      throw Error(ErrorCode::numerical_failure,
                  "CHOLMOD factorization failed (pinned Laplacian not positive definite?)");
  }
#endif
  report_.factor_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

CholmodSolver::Matrix CholmodSolver::solve(const Matrix& b) {
  if (b.rows() != impl_->n) throw Error(ErrorCode::usage, "solve: wrong number of rows");
  auto t0 = std::chrono::steady_clock::now();
  Matrix rhs = drop_pinned_row<double>(b, impl_->pinned);
  Matrix x(rhs.rows(), rhs.cols());
#ifdef PM_HAVE_CHOLMOD
  if (rhs.rows() > 0) {
    x = impl_->llt.solve(rhs);
    if (impl_->llt.info() != Eigen::Success)
      throw Error(ErrorCode::numerical_failure, "CHOLMOD solve failed");
    double res = max_relative_residual<double>(impl_->A, x, rhs);
    if (res > report_.relative_residual) report_.relative_residual = res;
  }
#endif
  report_.solve_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return insert_pinned_zero<double>(x, impl_->pinned);
}

}  // namespace pm
