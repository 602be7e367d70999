// periodmatrix: a double-precision factorization of the pinned weighted Laplacian, the engine
// of mixed-precision refinement and the preconditioner of high-precision CG. The weights are
// rounded to double by the caller; the factor holds all the sparse structure, so the
// high-precision data stays O(E + n) (proofs/precision.md §1).
#pragma once
#include <Eigen/Dense>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace pm {

class DoubleLaplacianFactor {
 public:
  DoubleLaplacianFactor();
  ~DoubleLaplacianFactor();
  DoubleLaplacianFactor(const DoubleLaplacianFactor&) = delete;
  DoubleLaplacianFactor& operator=(const DoubleLaplacianFactor&) = delete;

  /// Factors L = sum_e w_e (δ_u - δ_v)(δ_u - δ_v)^T without row/column `pinned`
  /// ((n-1) x (n-1)). Uses CHOLMOD supernodal LL^T when built with CHOLMOD and
  /// num_vertices > cholmod_threshold, else Eigen SimplicialLDLT (AMD order); when CHOLMOD finds
  /// the double matrix not positive definite, retries with SimplicialLDLT. Returns false when the
  /// double matrix is not numerically positive definite (a pivot <= 0): then the factor is
  /// unusable and solve() must not be called.
  bool factor(int num_vertices, const std::vector<std::array<int, 2>>& edges,
              const std::vector<double>& weights, int pinned, int cholmod_threshold);

  /// In place: rhs has num_vertices rows (the pinned entry is ignored); on return it holds
  /// L_pinned^{-1} rhs with pinned entry 0, computed in double.
  void solve(Eigen::VectorXd& rhs) const;

  /// "cholmod-supernodal" or "simplicial-ldlt" (empty before factor()).
  const std::string& method() const { return method_; }
  /// Nonzeros of the factor (for memory reports).
  long factor_nonzeros() const { return factor_nonzeros_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string method_;
  long factor_nonzeros_ = 0;
  int num_vertices_ = 0, pinned_ = 0;
};

}  // namespace pm
