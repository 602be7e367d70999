#include "solve/direct_solver.hpp"

#include <Eigen/SparseCholesky>
#include <chrono>

#include "core/error.hpp"

namespace pm {

template <class T>
using DenseMatrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

template <class T>
Eigen::SparseMatrix<T> pinned_laplacian_matrix(const WeightedLaplacian<T>& laplacian) {
  const int n = laplacian.num_vertices;
  const int p = laplacian.pinned;
  if (n < 1 || p < 0 || p >= n)
    throw Error(ErrorCode::usage, "pinned vertex out of range", ErrorElement::vertex(p));
  auto reduced = [p](int v) { return v < p ? v : v - 1; };
  std::vector<Eigen::Triplet<T>> triplets;
  triplets.reserve(4 * laplacian.edges.size());
  for (size_t k = 0; k < laplacian.edges.size(); ++k) {
    const int u = laplacian.edges[k][0], v = laplacian.edges[k][1];
    if (u == v || u < 0 || v < 0 || u >= n || v >= n)
      throw Error(ErrorCode::usage, "Laplacian edge is a loop or out of range",
                  "edge (" + std::to_string(u) + ", " + std::to_string(v) + ")");
    const T& w = laplacian.weights[k];
    if (u != p) triplets.emplace_back(reduced(u), reduced(u), w);
    if (v != p) triplets.emplace_back(reduced(v), reduced(v), w);
    if (u != p && v != p) {
      triplets.emplace_back(reduced(u), reduced(v), -w);
      triplets.emplace_back(reduced(v), reduced(u), -w);
    }
  }
  Eigen::SparseMatrix<T> A(n - 1, n - 1);
  A.setFromTriplets(triplets.begin(), triplets.end());
  A.makeCompressed();
  return A;
}

template <class T>
DenseMatrix<T> drop_pinned_row(const DenseMatrix<T>& b, int pinned) {
  DenseMatrix<T> r(b.rows() - 1, b.cols());
  for (Eigen::Index i = 0, k = 0; i < b.rows(); ++i)
    if (i != pinned) r.row(k++) = b.row(i);
  return r;
}

template <class T>
DenseMatrix<T> insert_pinned_zero(const DenseMatrix<T>& x, int pinned) {
  DenseMatrix<T> r(x.rows() + 1, x.cols());
  for (Eigen::Index i = 0, k = 0; i < r.rows(); ++i) {
    if (i == pinned)
      r.row(i).setZero();
    else
      r.row(i) = x.row(k++);
  }
  return r;
}

template <class T>
T max_relative_residual(const Eigen::SparseMatrix<T>& A, const DenseMatrix<T>& x,
                        const DenseMatrix<T>& b) {
  T worst = 0;
  DenseMatrix<T> r = b - A * x;
  for (Eigen::Index c = 0; c < b.cols(); ++c) {
    T bn = 0, rn = 0;
    for (Eigen::Index i = 0; i < b.rows(); ++i) {
      if (abs_s(T(b(i, c))) > bn) bn = abs_s(T(b(i, c)));
      if (abs_s(T(r(i, c))) > rn) rn = abs_s(T(r(i, c)));
    }
    if (bn > 0 && rn / bn > worst) worst = rn / bn;
  }
  return worst;
}

template <class T>
struct SimplicialLdltSolver<T>::Impl {
  Eigen::SparseMatrix<T> A;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<T>> ldlt;
  int pinned = 0, n = 0;
};

template <class T>
SimplicialLdltSolver<T>::SimplicialLdltSolver(std::string method_name) : impl_(new Impl) {
  report_.method = std::move(method_name);
}
template <class T>
SimplicialLdltSolver<T>::~SimplicialLdltSolver() = default;

template <class T>
void SimplicialLdltSolver<T>::factor(const WeightedLaplacian<T>& L) {
  auto t0 = std::chrono::steady_clock::now();
  impl_->A = pinned_laplacian_matrix(L);
  impl_->pinned = L.pinned;
  impl_->n = L.num_vertices;
  if (impl_->A.rows() > 0) {
    impl_->ldlt.compute(impl_->A);
    if (impl_->ldlt.info() != Eigen::Success)
      throw Error(ErrorCode::numerical_failure, "SimplicialLDLT factorization failed");
    // LDLT succeeds on indefinite matrices too; the pinned Laplacian must be definite.
    auto d = impl_->ldlt.vectorD();
    for (Eigen::Index i = 0; i < d.size(); ++i)
      if (!(d(i) > 0))
        throw Error(ErrorCode::numerical_failure,
                    "pinned Laplacian is not positive definite (disconnected surface?)",
                    "pivot " + std::to_string(i));
  }
  report_.factor_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class T>
typename SimplicialLdltSolver<T>::Matrix SimplicialLdltSolver<T>::solve(const Matrix& b) {
  if (b.rows() != impl_->n) throw Error(ErrorCode::usage, "solve: wrong number of rows");
  auto t0 = std::chrono::steady_clock::now();
  DenseMatrix<T> rhs = drop_pinned_row<T>(b, impl_->pinned);
  DenseMatrix<T> x(rhs.rows(), rhs.cols());
  if (rhs.rows() > 0) {
    x = impl_->ldlt.solve(rhs);
    if (impl_->ldlt.info() != Eigen::Success)
      throw Error(ErrorCode::numerical_failure, "SimplicialLDLT solve failed");
    T res = max_relative_residual<T>(impl_->A, x, rhs);
    if (to_double(res) > report_.relative_residual) report_.relative_residual = to_double(res);
  }
  report_.solve_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return insert_pinned_zero<T>(x, impl_->pinned);
}

#define PM_X(T)                                                                             \
  template Eigen::SparseMatrix<T> pinned_laplacian_matrix<T>(const WeightedLaplacian<T>&); \
  template DenseMatrix<T> drop_pinned_row<T>(const DenseMatrix<T>&, int);                  \
  template DenseMatrix<T> insert_pinned_zero<T>(const DenseMatrix<T>&, int);               \
  template T max_relative_residual<T>(const Eigen::SparseMatrix<T>&, const DenseMatrix<T>&, \
                                      const DenseMatrix<T>&);                               \
  template class SimplicialLdltSolver<T>;
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
