// periodmatrix: the pinned weighted Laplacian as an operator over a scalar T, for the
// high-precision solvers (refinement, CG). It keeps only the edge list and the T weights — never a
// SparseMatrix<T> — and computes residuals b - L x in place, edge by edge. For Mpfr the weights are
// stored in one limb pool (CompactMpfrArray) and the loops call mpfr_* on raw mpfr_t, so no
// temporaries are allocated inside them.
//
// Shapes: vectors have num_vertices rows; the pinned entry of every x is 0 and the pinned entry of
// every residual / product is set to 0 (the pinned row and column are removed, solver.hpp).
// Norms are infinity norms. The stopping rule is justified in proofs/precision.md §2.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <vector>

#include "solve/compact_mpfr.hpp"
#include "solve/scalar.hpp"
#include "solve/solver.hpp"

namespace pm {

template <class T>
class LaplacianOperator {
 public:
  using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;

  /// Copies the edge list and the weights (Mpfr: at the current MPFR precision, compactly).
  /// Throws Error(usage) on an endpoint out of range, a loop, or a bad pinned vertex.
  explicit LaplacianOperator(const WeightedLaplacian<T>& L);

  int num_vertices() const { return num_vertices_; }
  int pinned() const { return pinned_; }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  const std::vector<std::array<int, 2>>& edges() const { return edges_; }
  /// The weights rounded to double (what the double factor sees).
  std::vector<double> weights_double() const;
  /// ||L_pinned||_inf in double (max over unpinned rows of 2 sum |w|, an upper bound suffices).
  double norm_inf() const { return norm_inf_; }
  /// Largest vertex degree (counting multi-edges), for the residual rounding bound.
  int max_degree() const { return max_degree_; }
  /// Diagonal of L in T (pinned entry 1), for Jacobi preconditioning.
  Vector diagonal() const;

  /// r := b - L x (pinned entry of r := 0). x's pinned entry must be 0. r is resized if needed.
  /// Row by row (r_u = b_u + sum_{e=(u,v)} w_e (x_v - x_u), terms in a fixed order): each entry is
  /// written once, by one thread, so the bits never depend on how rows are shared out.
  void residual(const Vector& b, const Vector& x, Vector& r) const;
  /// The same on compact MPFR vectors (Mpfr only: Error(usage) otherwise); r must have the
  /// operator's precision and num_vertices entries.
  void residual(const CompactMpfrArray& b, const CompactMpfrArray& x, CompactMpfrArray& r) const;
  /// y := L x (pinned entry of y := 0).
  void apply(const Vector& x, Vector& y) const;

  /// The inner residual of the double-double correction solve (proofs/precision.md §1b), Mpfr only
  /// (Error(usage) otherwise): s := r − L d in double-double arithmetic, every vector a pair
  /// (hi, lo) of [num_vertices] doubles and every weight rounded to double-double (w_hi + w_lo),
  /// rows as in residual(): s_u = r_u + Σ_{e=(u,v)} w_e (d_v − d_u), terms in a fixed order, the
  /// pinned entry 0. Returns ||s_hi||_inf.
  double residual_double_double(const double* r_hi, const double* r_lo, const double* d_hi, const double* d_lo,
                                double* s_hi, double* s_lo) const;

  /// Bytes of T data held (weights), for memory reports.
  std::size_t weight_bytes() const;

 private:
  int num_vertices_ = 0;
  int pinned_ = 0;
  int max_degree_ = 0;
  double norm_inf_ = 0;
  std::vector<std::array<int, 2>> edges_;
  std::vector<int> row_start_;   ///< [n+1] CSR adjacency: row u is [row_start_[u], row_start_[u+1])
  std::vector<int> row_nbr_;     ///< [2m] the other endpoint
  std::vector<int> row_edge_;    ///< [2m] the edge (index into the weights)
  std::vector<T> weights_;       ///< [m] non-Mpfr scalars
  CompactMpfrArray mpfr_weights_;  ///< [m] Mpfr only
  std::vector<double> weight_hi_, weight_lo_;  ///< [m] Mpfr only: the weights as double-double
};

// ---- vector helpers shared by the refinement and CG solvers (infinity norms, power-of-two
// ---- scaling so that rounding to double neither underflows nor overflows).

/// ||v||_inf.
template <class T>
T norm_inf(const Eigen::Matrix<T, Eigen::Dynamic, 1>& v);

/// out := v * 2^-k rounded to double, where k is chosen so that ||v * 2^-k||_inf is in [1/2, 1)
/// (k = 0 when v = 0); returns k. The scaling is exact in T.
template <class T>
long scale_to_double(const Eigen::Matrix<T, Eigen::Dynamic, 1>& v, Eigen::VectorXd& out);

/// x += d * 2^k (d converted exactly to T, the sum rounded once in T).
template <class T>
void add_scaled_double(Eigen::Matrix<T, Eigen::Dynamic, 1>& x, const Eigen::VectorXd& d, long k);

/// The convergence test of proofs/precision.md §2. With an explicit tolerance tau > 0:
/// ||r||/||b|| <= tau. With tau = 0 (the default): the normwise backward error
/// ||r|| / (||L|| ||x|| + ||b||) <= 2 (d_max + 2) u_T, the rounding level of a computed residual.
template <class T>
struct ConvergenceTest {
  double tolerance = 0;   ///< explicit relative residual target, or 0
  T backward_threshold;   ///< 2 (d_max + 2) u_T
  T norm_L;               ///< ||L||_inf

  ConvergenceTest(const LaplacianOperator<T>& op, double tolerance);
  bool converged(const T& norm_r, const T& norm_b, const T& norm_x) const;
  /// The largest ||r|| that passes, for the given ||b|| and ||x||.
  T target(const T& norm_b, const T& norm_x) const;
  std::string describe() const;
};

}  // namespace pm
