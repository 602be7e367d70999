// periodmatrix: make_spd_solver, the one place that maps SolverKind to an implementation.
#include <type_traits>

#include "core/error.hpp"
#include "solve/cg_solver.hpp"
#include "solve/cholmod_solver.hpp"
#include "solve/direct_solver.hpp"
#include "solve/refine_solver.hpp"
#include "solve/scalar.hpp"
#include "solve/solver.hpp"

namespace pm {

template <class T>
std::unique_ptr<SpdSolver<T>> make_spd_solver(const SolverOptions& options, int n) {
  constexpr bool is_double = std::is_same_v<T, double>;
  switch (options.kind) {
    case SolverKind::automatic:
      if constexpr (is_double) {
        (void)n;  // CHOLMOD above options.cholmod_threshold, SimplicialLDLT below
        return std::make_unique<CholmodSolver>(options, false);
      } else {
        // Mixed-precision refinement on a double factor, CG over T on stagnation
        // (proofs/precision.md §1–§3; validated in tests/solve/test_refine.cpp).
        return std::make_unique<RefinementSolver<T>>(options);
      }
    case SolverKind::simplicial_ldlt:
      return std::make_unique<SimplicialLdltSolver<T>>("simplicial-ldlt");
    case SolverKind::direct:
      return std::make_unique<SimplicialLdltSolver<T>>("direct(simplicial-ldlt)");
    case SolverKind::cholmod:
      if constexpr (is_double) {
        return std::make_unique<CholmodSolver>(options, true);
      } else {
        throw Error(ErrorCode::unsupported_precision,
                    "the CHOLMOD solver works in double only; use refine or direct",
                    ScalarTraits<T>::name());
      }
    case SolverKind::refine:  // solve/refine_solver.hpp (precision engineer)
      return std::make_unique<RefinementSolver<T>>(options);
    case SolverKind::cg:  // solve/cg_solver.hpp (precision engineer)
      return std::make_unique<CgSolver<T>>(options);
  }
  throw Error(ErrorCode::internal, "unknown SolverKind");
}

#define PM_X(T) \
  template std::unique_ptr<SpdSolver<T>> make_spd_solver<T>(const SolverOptions&, int);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
