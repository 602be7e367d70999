#include "solve/double_factor.hpp"

#include <Eigen/Sparse>

#ifdef PM_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include "core/error.hpp"

namespace pm {

using SparseD = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct DoubleLaplacianFactor::Impl {
  std::unique_ptr<Eigen::SimplicialLDLT<SparseD, Eigen::Lower, Eigen::AMDOrdering<int>>> ldlt;
#ifdef PM_HAVE_CHOLMOD
  std::unique_ptr<Eigen::CholmodSupernodalLLT<SparseD, Eigen::Lower>> cholmod;
#endif
};

DoubleLaplacianFactor::DoubleLaplacianFactor() : impl_(std::make_unique<Impl>()) {}
DoubleLaplacianFactor::~DoubleLaplacianFactor() = default;

bool DoubleLaplacianFactor::factor(int num_vertices, const std::vector<std::array<int, 2>>& edges,
                                   const std::vector<double>& weights, int pinned,
                                   int cholmod_threshold) {
  num_vertices_ = num_vertices;
  pinned_ = pinned;
  impl_ = std::make_unique<Impl>();
  method_.clear();
  const int m = num_vertices - 1;
  auto reduced = [pinned](int v) { return v < pinned ? v : v - 1; };
  // Lower triangle of the pinned Laplacian.
  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(3 * edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    auto [u, v] = edges[e];
    double w = weights[e];
    if (u != pinned) triplets.emplace_back(reduced(u), reduced(u), w);
    if (v != pinned) triplets.emplace_back(reduced(v), reduced(v), w);
    if (u != pinned && v != pinned) {
      int a = reduced(u), b = reduced(v);
      if (a < b) std::swap(a, b);
      triplets.emplace_back(a, b, -w);
    }
  }
  SparseD A(m, m);
  A.setFromTriplets(triplets.begin(), triplets.end());
  triplets.clear();
  triplets.shrink_to_fit();
  A.makeCompressed();

#ifdef PM_HAVE_CHOLMOD
  if (num_vertices > cholmod_threshold) {
    impl_->cholmod = std::make_unique<Eigen::CholmodSupernodalLLT<SparseD, Eigen::Lower>>();
    impl_->cholmod->compute(A);
    if (impl_->cholmod->info() == Eigen::Success) {
      method_ = "cholmod-supernodal";
      factor_nonzeros_ = static_cast<long>(impl_->cholmod->cholmod().lnz);
      return true;
    }
    impl_->cholmod.reset();
  }
#else
  (void)cholmod_threshold;
#endif
  impl_->ldlt =
      std::make_unique<Eigen::SimplicialLDLT<SparseD, Eigen::Lower, Eigen::AMDOrdering<int>>>();
  impl_->ldlt->compute(A);
  if (impl_->ldlt->info() != Eigen::Success || (m > 0 && !(impl_->ldlt->vectorD().minCoeff() > 0))) {
    impl_->ldlt.reset();
    return false;
  }
  method_ = "simplicial-ldlt";
  factor_nonzeros_ = impl_->ldlt->matrixL().nestedExpression().nonZeros() + m;
  return true;
}

void DoubleLaplacianFactor::solve(Eigen::VectorXd& rhs) const {
  const int m = num_vertices_ - 1;
  Eigen::VectorXd reduced_rhs(m);
  for (int v = 0, k = 0; v < num_vertices_; ++v)
    if (v != pinned_) reduced_rhs(k++) = rhs(v);
  Eigen::VectorXd y;
#ifdef PM_HAVE_CHOLMOD
  if (impl_->cholmod) y = impl_->cholmod->solve(reduced_rhs);
#endif
  if (impl_->ldlt) y = impl_->ldlt->solve(reduced_rhs);
  if (y.size() != m) throw Error(ErrorCode::internal, "DoubleLaplacianFactor::solve before factor");
  for (int v = 0, k = 0; v < num_vertices_; ++v) rhs(v) = v == pinned_ ? 0.0 : y(k++);
}

}  // namespace pm
