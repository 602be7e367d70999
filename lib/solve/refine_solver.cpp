#include "solve/refine_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <type_traits>

#include "core/error.hpp"
#include "solve/double_double.hpp"
#include "solve/threads.hpp"
#include "solve/cholmod_solver.hpp"

namespace pm {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void append_note(std::string& note, const std::string& text) {
  if (!note.empty()) note += "; ";
  note += text;
}


/// Double-double solves per refinement step at most (each gains about -log2(κ u_double) bits).
constexpr int kMaxInnerSolves = 6;

/// Bits a double-double correction can gain at most: its residual's rounding floor is about
/// 2^-106 of the right-hand side (measured 1e-32 on the pretzels).
constexpr double kInnerFloorBits = 104;

/// Whether one more double-double solve pays (§1b): the refinement still needs `bits_needed` bits
/// from this step on; a correction worth `a` bits leaves ceil(bits_needed / a) refinement steps.
/// Another solve is expected to multiply the inner residual by its last ratio (capped at the
/// rounding floor); it pays only if it saves a refinement step (each costs a T residual).
inline bool continue_inner(double start, double before, double now, double bits_needed) {
  if (!(now > 0)) return false;
  const double a = std::log2(start / now);
  if (a >= bits_needed) return false;
  const double a_next = std::min(kInnerFloorBits, a + std::log2(before / now));
  if (!(a_next > a)) return false;
  return std::ceil(bits_needed / a_next) < std::ceil(bits_needed / a);
}

/// (hi, lo) += c in double-double.
inline void add_double(double& hi, double& lo, double c) {
  const dd::DD s = dd::add(dd::DD{hi, lo}, c);
  hi = s.hi;
  lo = s.lo;
}

/// ||v||_inf of a compact MPFR vector, as an Mpfr of v's precision.
Mpfr compact_norm_inf(const CompactMpfrArray& v) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (mpfr_cmpabs(v.ptr(i), v.ptr(best)) > 0) best = i;
  Mpfr m = v.size() ? v.get(best) : Mpfr(0);
  mpfr_abs(m.backend().data(), m.backend().data(), MPFR_RNDN);
  return m;
}

/// scale_to_double (residual.hpp) on a compact vector: out := v 2^-k in double, ||out|| in [1/2, 1).
long compact_scale_to_double(const CompactMpfrArray& v, double* out) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (mpfr_cmpabs(v.ptr(i), v.ptr(best)) > 0) best = i;
  if (v.size() == 0 || mpfr_zero_p(v.ptr(best))) {
    std::fill(out, out + v.size(), 0.0);
    return 0;
  }
  const long k = mpfr_get_exp(v.ptr(best));
  for (std::size_t i = 0; i < v.size(); ++i) {
    long e = 0;
    double f = mpfr_get_d_2exp(&e, v.ptr(i), MPFR_RNDN);
    out[i] = std::ldexp(f, static_cast<int>(e - k));
  }
  return k;
}

/// The double-double image of a compact vector: v 2^-k = hi + lo up to one rounding of each part,
/// k chosen as in compact_scale_to_double (||hi|| in [1/2, 1)); returns k. t: scratch of v's
/// precision (>= 53 bits).
long compact_scale_to_double_double(const CompactMpfrArray& v, double* hi, double* lo, mpfr_ptr t) {
  const long k = compact_scale_to_double(v, hi);
  for (std::size_t i = 0; i < v.size(); ++i) {
    mpfr_mul_2si(t, v.ptr(i), -k, MPFR_RNDN);
    mpfr_sub_d(t, t, hi[i], MPFR_RNDN);
    lo[i] = mpfr_get_d(t, MPFR_RNDN);
  }
  return k;
}

/// x += d 2^k, d converted exactly, one rounding per entry (t: scratch of >= 53 bits).
void compact_add_scaled_double(CompactMpfrArray& x, const double* d, long k, mpfr_ptr t) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (d[i] == 0) continue;
    mpfr_set_d(t, d[i], MPFR_RNDN);
    mpfr_mul_2si(t, t, k, MPFR_RNDN);
    mpfr_add(x.ptr(i), x.ptr(i), t, MPFR_RNDN);
  }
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
                      double_factor_options(options_))) {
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
  if constexpr (std::is_same_v<T, Mpfr>)
    if (factor_) return solve_mpfr_block(b);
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

template <class T>
typename RefinementSolver<T>::Matrix RefinementSolver<T>::solve_mpfr_block(const Matrix& b) {
  if constexpr (!std::is_same_v<T, Mpfr>) {
    (void)b;
    throw Error(ErrorCode::internal, "solve_mpfr_block on a non-MPFR scalar");
  } else {
    // The refinement of solve() for all columns at once: one block double solve per step, the
    // MPFR work (conversion, update, residual) of each column on one thread, columns shared out
    // over the threads. A column's arithmetic never depends on the others or on the thread count.
    using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
    auto t0 = std::chrono::steady_clock::now();
    const int n = op_->num_vertices(), pinned = op_->pinned();
    const int K = static_cast<int>(b.cols());
    const mpfr_prec_t prec = static_cast<mpfr_prec_t>(mpfr_precision_bits());
    const ConvergenceTest<T> test(*op_, options_.tolerance);
    const int threads = resolved_threads(options_);
    struct Column {
      CompactMpfrArray b, x, r;
      T norm_b, norm_r, norm_best, target;
      long k = 0;
      int steps = 0;
      bool converged = false, stagnated = false, slow = false, active = true;
      // The correction solve L d = r 2^-k in double-double (proofs/precision.md §1b).
      std::vector<double> r_hi, r_lo, d_hi, d_lo, s_hi, s_lo;
      double inner_start = 0, inner_norm = 0, inner_bits_needed = 0;
      bool inner_active = false;
    };
    std::vector<Column> col(K);
    refinement_steps_.assign(K, 0);
    fallback_iterations_.assign(K, 0);
    report_.converged = true;
    parallel_for(K, threads, [&](int c) {
      Column& s = col[c];
      s.b = CompactMpfrArray(n, prec);
      s.x = CompactMpfrArray(n, prec);
      s.r = CompactMpfrArray(n, prec);
      for (int i = 0; i < n; ++i)
        if (i != pinned) mpfr_set(s.b.ptr(i), b(i, c).backend().data(), MPFR_RNDN);
      for (int i = 0; i < n; ++i) mpfr_set(s.r.ptr(i), s.b.ptr(i), MPFR_RNDN);
      s.norm_b = compact_norm_inf(s.b);
      s.norm_r = s.norm_b;
      s.norm_best = s.norm_b;
      s.converged = test.converged(s.norm_r, s.norm_b, T(0));
      s.target = test.target(s.norm_b, T(0));
      s.active = !s.converged;
    });
    Eigen::MatrixXd D;
    std::vector<int> active;
    for (;;) {
      active.clear();
      for (int c = 0; c < K; ++c)
        if (col[c].active && col[c].steps < options_.max_iterations) active.push_back(c);
        else col[c].active = false;
      if (active.empty()) break;
      // The correction: refinement in double-double on the double factor (§1b), stopped when its
      // residual fails to halve (the last correction is taken back), when one more solve would not
      // save a refinement step (continue_inner), or after kMaxInnerSolves solves.
      parallel_for(static_cast<int>(active.size()), threads, [&](int j) {
        Column& s = col[active[j]];
        for (auto* v : {&s.r_hi, &s.r_lo, &s.s_hi, &s.s_lo}) v->resize(n);
        s.d_hi.assign(n, 0.0);
        s.d_lo.assign(n, 0.0);
        mpfr_t t;
        mpfr_init2(t, prec < 53 ? 53 : prec);
        s.k = compact_scale_to_double_double(s.r, s.r_hi.data(), s.r_lo.data(), t);
        mpfr_clear(t);
        s.s_hi = s.r_hi;
        s.inner_start = 0;
        for (double v : s.r_hi) s.inner_start = std::max(s.inner_start, std::fabs(v));
        s.inner_norm = s.inner_start;
        T scaled_target = s.target;  // the T target relative to r 2^-k (0 below double's range)
        mpfr_mul_2si(scaled_target.backend().data(), scaled_target.backend().data(), -s.k, MPFR_RNDN);
        const double target = to_double(scaled_target) / 16;
        s.inner_bits_needed = target > 0 ? std::log2(s.inner_start / target) : 1e4;
        s.inner_active = s.inner_start > 0;
      });
      std::vector<int> inner;
      for (int pass = 0;; ++pass) {
        inner.clear();
        for (int c : active)
          if (col[c].inner_active) inner.push_back(c);
        if (inner.empty()) break;
        D.resize(n, static_cast<Eigen::Index>(inner.size()));
        for (std::size_t j = 0; j < inner.size(); ++j)
          std::copy(col[inner[j]].s_hi.begin(), col[inner[j]].s_hi.end(), D.col(static_cast<Eigen::Index>(j)).data());
        factor_->solve(D);
        parallel_for(static_cast<int>(inner.size()), threads, [&](int j) {
          Column& s = col[inner[j]];
          const double* c = D.col(j).data();
          for (int i = 0; i < n; ++i) add_double(s.d_hi[i], s.d_lo[i], c[i]);
          if (pass + 1 == kMaxInnerSolves) {
            s.inner_active = false;
            return;
          }
          const double norm = op_->residual_double_double(s.r_hi.data(), s.r_lo.data(), s.d_hi.data(),
                                                           s.d_lo.data(), s.s_hi.data(), s.s_lo.data());
          if (!(norm * 2 <= s.inner_norm)) {  // no progress: take the correction back
            for (int i = 0; i < n; ++i) add_double(s.d_hi[i], s.d_lo[i], -c[i]);
            s.inner_active = false;
            return;
          }
          s.inner_active = continue_inner(s.inner_start, s.inner_norm, norm, s.inner_bits_needed);
          s.inner_norm = norm;
        });
      }
      parallel_for(static_cast<int>(active.size()), threads, [&](int j) {
        Column& s = col[active[j]];
        mpfr_t t;
        mpfr_init2(t, prec < 53 ? 53 : prec);
        compact_add_scaled_double(s.x, s.d_hi.data(), s.k, t);
        compact_add_scaled_double(s.x, s.d_lo.data(), s.k, t);
        ++s.steps;
        op_->residual(s.b, s.x, s.r);
        s.norm_r = compact_norm_inf(s.r);
        const T norm_x = compact_norm_inf(s.x);
        s.converged = test.converged(s.norm_r, s.norm_b, norm_x);
        if (s.converged) {
          s.active = false;
        } else if (!(s.norm_r * 2 <= s.norm_best)) {  // failed to halve: κ u_double too large
          s.stagnated = true;
          s.active = false;
          // Back to the best iterate (up to rounding: any start serves the CG fallback).
          for (int i = 0; i < n; ++i) {
            s.d_hi[i] = -s.d_hi[i];
            s.d_lo[i] = -s.d_lo[i];
          }
          compact_add_scaled_double(s.x, s.d_hi.data(), s.k, t);
          compact_add_scaled_double(s.x, s.d_lo.data(), s.k, t);
        } else {
          using std::log;
          const T rho = s.norm_r / s.norm_best;
          const T still_needed = log(T(test.target(s.norm_b, norm_x) / s.norm_r)) / log(rho);
          if (s.steps + to_double(still_needed) > options_.max_iterations) {
            s.slow = true;
            s.active = false;
          }
          s.norm_best = s.norm_r;
        }
        s.target = test.target(s.norm_b, norm_x);
        mpfr_clear(t);
      });
    }
    for (Column& s : col)
      for (auto* v : {&s.r_hi, &s.r_lo, &s.d_hi, &s.d_lo, &s.s_hi, &s.s_lo}) std::vector<double>().swap(*v);
    // Converged columns need only x from here: free b and r before the Boost result exists.
    for (Column& s : col)
      if (s.converged) {
        s.b = CompactMpfrArray();
        s.r = CompactMpfrArray();
      }
    Matrix x = Matrix::Zero(n, K);
    for (int c = 0; c < K; ++c) {
      Column& s = col[c];
      int cg_iterations = 0;
      if (!s.converged) {
        // Fallback: flexible PCG over T from the best iterate (§3).
        Vector bc(n), xc(n), r;
        for (int i = 0; i < n; ++i) {
          bc(i) = s.b.get(i);
          xc(i) = s.x.get(i);
        }
        CgPreconditionerRef<T> M{factor_.get(), &diagonal_};
        CgOutcome out = preconditioned_cg(*op_, M, bc, xc, r, test, options_.max_iterations);
        cg_iterations = out.iterations;
        s.norm_r = norm_inf(r);
        s.converged = out.converged;
        append_note(report_.note,
                    "right-hand side " + std::to_string(c) + ": refinement " +
                        (s.stagnated ? "stagnated" : s.slow ? "converged too slowly" : "hit the iteration cap") +
                        " after " + std::to_string(s.steps) + " steps (κ·u_double too large); CG over " +
                        ScalarTraits<T>::name() + " preconditioned by the double factor " +
                        (s.converged ? "converged in " : "failed after ") + std::to_string(cg_iterations) +
                        " iterations");
        if (!s.converged) {
          report_.converged = false;
          report_.solve_seconds += seconds_since(t0);
          throw Error(ErrorCode::numerical_failure,
                      "mixed-precision solve did not reach " + test.describe() + " (CG: " + out.stop_reason + ")",
                      "right-hand side " + std::to_string(c));
        }
        for (int i = 0; i < n; ++i) x(i, c) = xc(i);
      } else {
        for (int i = 0; i < n; ++i) mpfr_set(x(i, c).backend().data(), s.x.ptr(i), MPFR_RNDN);
        s.x = CompactMpfrArray();
      }
      refinement_steps_[c] = s.steps;
      fallback_iterations_[c] = cg_iterations;
      double rel = s.norm_b == 0 ? 0.0 : to_double(T(s.norm_r / s.norm_b));
      report_.iterations = std::max(report_.iterations, s.steps + cg_iterations);
      report_.relative_residual = std::max(report_.relative_residual, rel);
    }
    report_.solve_seconds += seconds_since(t0);
    return x;
  }
}

#define PM_X(T) template class RefinementSolver<T>;
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
