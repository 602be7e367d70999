// periodmatrix: the interface of the symmetric positive definite solvers used for the harmonic
// projection. A solver is given the cotan Laplacian as a weighted edge list (so high-precision
// solvers never need a SparseMatrix of MPFR numbers) with one vertex pinned, factors it once, and
// then solves for any number of right-hand sides.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace pm {

/// L = sum_e w_e (δ_u - δ_v)(δ_u - δ_v)^T over edges e = (u, v), u != v (loops contribute
/// nothing and are omitted). Weights may be negative (non-Delaunay meshes); L is still positive
/// semi-definite with the constants as its kernel on a connected surface. Row and column `pinned`
/// are removed, which makes the system positive definite (proofs/harmonic.md).
template <class T>
struct WeightedLaplacian {
  int num_vertices = 0;
  std::vector<std::array<int, 2>> edges;  ///< [m] endpoints, u != v
  std::vector<T> weights;                 ///< [m] w_e
  int pinned = 0;                         ///< the vertex whose potential is fixed to 0

  /// y = L x over all vertices (the pinned row included); x, y have num_vertices rows.
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> apply(
      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& x) const;
};

enum class SolverKind {
  automatic,        ///< double: simplicial LDLT below the CHOLMOD threshold, CHOLMOD above;
                    ///< higher precision: refinement on a double factor
  simplicial_ldlt,  ///< Eigen SimplicialLDLT over T
  cholmod,          ///< CHOLMOD supernodal (double only)
  refine,           ///< double factor, residuals and updates in T (mixed precision)
  direct,           ///< factorization over T itself (cross-checks, small meshes)
  cg,               ///< preconditioned conjugate gradients over T
};

struct SolverOptions {
  SolverKind kind = SolverKind::automatic;
  int cholmod_threshold = 20000;  ///< vertices above which `automatic` uses CHOLMOD (double)
  double tolerance = 0;           ///< relative residual target; 0 means a small multiple of T's unit roundoff
  int max_iterations = 100;       ///< refinement / CG iteration cap
  /// Threads of the numeric layer: BLAS under CHOLMOD and the library's own parallel loops
  /// (right-hand sides, MPFR residuals). 0: PM_THREADS, else OPENBLAS_NUM_THREADS, else the
  /// hardware concurrency. The library's own loops reduce in a fixed order, so their bits do not
  /// depend on it; BLAS's last bits do (see `deterministic`).
  int threads = 0;
  /// Pins every library to one fixed configuration (BLAS on one thread): the bits then do not
  /// depend on `threads`, which still parallelises the library's own loops.
  bool deterministic = false;
};

/// The thread count `options` resolves to (>= 1), and the one BLAS gets (1 when deterministic).
int resolved_threads(const SolverOptions& options);
int resolved_blas_threads(const SolverOptions& options);

/// What a solve did, for the report.
struct SolveReport {
  std::string method;              ///< e.g. "cholmod-supernodal", "simplicial-ldlt", "refine(cholmod)"
  int iterations = 0;              ///< refinement or CG iterations (0 for a plain direct solve)
  double relative_residual = 0;    ///< max over right-hand sides of ||b - A x|| / ||b|| (in T)
  bool converged = true;
  double factor_seconds = 0, solve_seconds = 0;
  std::string note;                ///< e.g. fallback messages
};

class DoubleLaplacianFactor;

template <class T>
class SpdSolver {
 public:
  using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  virtual ~SpdSolver() = default;
  /// Analyses and factors L with its pinned row/column removed. Throws Error(numerical_failure).
  virtual void factor(const WeightedLaplacian<T>& L) = 0;
  /// Solves L x = b for each column of b (num_vertices rows; the pinned entry of b is ignored and
  /// that of x is 0). Throws Error(numerical_failure) when it cannot reach the tolerance.
  virtual Matrix solve(const Matrix& b) = 0;
  virtual SolveReport report() const = 0;
  /// The double factor of the pinned Laplacian this solver rests on (refinement, CG, the double
  /// solvers), or null (direct factorizations over T). Diagnostics run on it in double.
  virtual const DoubleLaplacianFactor* double_factor() const { return nullptr; }
};

/// The solver the options ask for, for a system of n vertices.
template <class T>
std::unique_ptr<SpdSolver<T>> make_spd_solver(const SolverOptions& options, int n);

}  // namespace pm
