// periodmatrix: a double-precision factorization of the pinned weighted Laplacian, the one double
// engine of the library: the factor of the `cholmod` / automatic double solver, of mixed-precision
// refinement and the preconditioner of high-precision CG. The weights are rounded to double by the
// caller; the factor holds all the sparse structure, so the high-precision data stays O(E + n)
// (proofs/precision.md §1).
//
// The lower triangle is assembled directly in compressed columns from the edge list (a counting
// sort by column, multi-edges merged), never through triplets. Above the CHOLMOD threshold the
// factor is CHOLMOD's supernodal LLᵀ with the fill-reducing ordering chosen by size
// (bench/RESULTS.md, "Orderings"), its BLAS on the requested number of threads.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace pm {

/// The fill-reducing ordering of the CHOLMOD factor.
enum class FillOrdering {
  automatic,        ///< by size: the measured winner of analyse + factor (double_factor.cpp)
  amd,              ///< CHOLMOD_AMD
  metis,            ///< CHOLMOD_METIS
  nesdis,           ///< CHOLMOD_NESDIS
  cholmod_default,  ///< CHOLMOD's own choice (AMD, then METIS if AMD fills much)
  bfs_nd,           ///< nested dissection by BFS level sets of the mesh graph (nested_dissection.hpp)
};

struct DoubleFactorOptions {
  int cholmod_threshold = 20000;  ///< vertices above which CHOLMOD is used (when available)
  FillOrdering ordering = FillOrdering::automatic;
  int blas_threads = 0;  ///< threads of the BLAS during factor and solves; 0: leave as it is
};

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
  /// unusable and solve() must not be called. Edges must be valid (u != v, in range).
  bool factor(int num_vertices, const std::vector<std::array<int, 2>>& edges,
              const std::vector<double>& weights, int pinned, const DoubleFactorOptions& options);
  bool factor(int num_vertices, const std::vector<std::array<int, 2>>& edges,
              const std::vector<double>& weights, int pinned, int cholmod_threshold);

  /// In place: rhs has num_vertices rows (the pinned entry is ignored); on return it holds
  /// L_pinned^{-1} rhs with pinned entry 0, computed in double.
  void solve(Eigen::VectorXd& rhs) const;
  /// The same for every column of rhs (num_vertices rows), in one call.
  void solve(Eigen::MatrixXd& rhs) const;

  /// "cholmod-supernodal" or "simplicial-ldlt" (empty before factor()).
  const std::string& method() const { return method_; }
  /// The ordering CHOLMOD used ("amd", "metis", "nesdis", ...; "amd" for SimplicialLDLT).
  const std::string& ordering() const { return ordering_; }
  /// Nonzeros of the factor (for memory reports).
  long factor_nonzeros() const { return factor_nonzeros_; }
  /// Floating-point operations of the numeric factorization (CHOLMOD's count; 0 otherwise).
  double factor_flops() const { return factor_flops_; }
  double assemble_seconds() const { return assemble_seconds_; }
  double analyse_seconds() const { return analyse_seconds_; }
  double numeric_seconds() const { return numeric_seconds_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string method_, ordering_;
  long factor_nonzeros_ = 0;
  double factor_flops_ = 0;
  double assemble_seconds_ = 0, analyse_seconds_ = 0, numeric_seconds_ = 0;
  int num_vertices_ = 0, pinned_ = 0, blas_threads_ = 0;
  std::vector<int> position_;  ///< [n] row of vertex v in the factored matrix (-1: pinned)
};

}  // namespace pm
