#include "solve/refine_solver.hpp"

#include <chrono>

#include "core/error.hpp"

namespace pm {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void append_note(std::string& note, const std::string& text) {
  if (!note.empty()) note += "; ";
  note += text;
}

}  // namespace

template <class T>
RefinementSolver<T>::RefinementSolver(const SolverOptions& options) : options_(options) {}

template <class T>
RefinementSolver<T>::~RefinementSolver() = default;

template <class T>
void RefinementSolver<T>::factor(const WeightedLaplacian<T>& L) {
  auto t0 = std::chrono::steady_clock::now();
  report_ = SolveReport{};
  op_ = std::make_unique<LaplacianOperator<T>>(L);
  factor_ = std::make_unique<DoubleLaplacianFactor>();
  if (factor_->factor(L.num_vertices, op_->edges(), op_->weights_double(), L.pinned,
                      options_.cholmod_threshold)) {
    report_.method = "refine(" + factor_->method() + ")";
  } else {
    factor_.reset();
    diagonal_ = op_->diagonal();
    report_.method = std::string("cg(") + ScalarTraits<T>::name() + ", jacobi)";
    report_.note =
        "the Laplacian rounded to double is not numerically positive definite: no refinement, "
        "Jacobi-preconditioned CG over T";
  }
  report_.factor_seconds = seconds_since(t0);
}

template <class T>
typename RefinementSolver<T>::Matrix RefinementSolver<T>::solve(const Matrix& b) {
  if (!op_) throw Error(ErrorCode::usage, "RefinementSolver::solve before factor");
  if (b.rows() != op_->num_vertices())
    throw Error(ErrorCode::usage, "RefinementSolver::solve: right-hand side has the wrong number of rows");
  using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  auto t0 = std::chrono::steady_clock::now();
  const int pinned = op_->pinned();
  const ConvergenceTest<T> test(*op_, options_.tolerance);
  Matrix x = Matrix::Zero(b.rows(), b.cols());
  refinement_steps_.assign(b.cols(), 0);
  fallback_iterations_.assign(b.cols(), 0);
  report_.converged = true;

  for (Eigen::Index c = 0; c < b.cols(); ++c) {
    Vector bc = b.col(c);
    bc(pinned) = 0;
    const T norm_b = norm_inf(bc);
    Vector xc = Vector::Zero(b.rows()), r = bc, x_best = xc;
    Eigen::VectorXd d;
    T norm_r = norm_b, norm_best = norm_b;
    int steps = 0;
    bool converged = test.converged(norm_r, norm_b, T(0));
    bool stagnated = false, slow = false;
    if (factor_) {
      while (!converged && steps < options_.max_iterations) {
        long k = scale_to_double(r, d);
        factor_->solve(d);
        add_scaled_double(xc, d, k);
        ++steps;
        op_->residual(bc, xc, r);
        norm_r = norm_inf(r);
        converged = test.converged(norm_r, norm_b, norm_inf(xc));
        if (converged) break;
        if (!(norm_r * 2 <= norm_best)) {  // failed to halve the best residual: κ u_double too large
          stagnated = true;
          break;
        }
        // Converging, but too slowly to finish within the cap at the observed contraction ρ?
        using std::log;
        const T rho = norm_r / norm_best;
        const T still_needed = log(T(test.target(norm_b, norm_inf(xc)) / norm_r)) / log(rho);
        if (steps + to_double(still_needed) > options_.max_iterations) {
          slow = true;
          break;
        }
        norm_best = norm_r;
        x_best = xc;
      }
    }
    int cg_iterations = 0;
    if (!converged) {
      // Fallback: flexible PCG over T from the best iterate (§3).
      if (norm_r > norm_best) xc = x_best;
      CgPreconditionerRef<T> M{factor_.get(), &diagonal_};
      CgOutcome out = preconditioned_cg(*op_, M, bc, xc, r, test, options_.max_iterations);
      cg_iterations = out.iterations;
      norm_r = norm_inf(r);
      converged = out.converged;
      if (factor_) {
        append_note(report_.note,
                    "right-hand side " + std::to_string(c) + ": refinement " +
                        (stagnated ? "stagnated" : slow ? "converged too slowly" : "hit the iteration cap") + " after " +
                        std::to_string(steps) + " steps (κ·u_double too large); CG over " +
                        ScalarTraits<T>::name() + " preconditioned by the double factor " +
                        (converged ? "converged in " : "failed after ") +
                        std::to_string(cg_iterations) + " iterations");
      }
      if (!converged) {
        report_.converged = false;
        report_.solve_seconds += seconds_since(t0);
        throw Error(ErrorCode::numerical_failure,
                    "mixed-precision solve did not reach " + test.describe() + " (CG: " +
                        out.stop_reason + ")",
                    "right-hand side " + std::to_string(c));
      }
    }
    refinement_steps_[c] = steps;
    fallback_iterations_[c] = cg_iterations;
    double rel = norm_b == 0 ? 0.0 : to_double(T(norm_r / norm_b));
    report_.iterations = std::max(report_.iterations, steps + cg_iterations);
    report_.relative_residual = std::max(report_.relative_residual, rel);
    x.col(c) = xc;
  }
  report_.solve_seconds += seconds_since(t0);
  return x;
}

#define PM_X(T) template class RefinementSolver<T>;
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
