#include <doctest/doctest.h>

#include "core/error.hpp"
#include "solve/cholmod_solver.hpp"
#include "solve/direct_solver.hpp"
#include "solve/scalar.hpp"
#include "solve/solver.hpp"

using namespace pm;

namespace {
// The Laplacian of a cycle of n vertices with weights 1..n, one chord with a negative weight
// small enough to keep L positive semi-definite.
template <class T>
WeightedLaplacian<T> ring(int n) {
  WeightedLaplacian<T> L;
  L.num_vertices = n;
  for (int i = 0; i < n; ++i) {
    L.edges.push_back({i, (i + 1) % n});
    L.weights.push_back(T(i + 1));
  }
  L.edges.push_back({0, n / 2});
  L.weights.push_back(T(-1) / 10);
  L.pinned = 2;
  return L;
}
}  // namespace

TEST_CASE_TEMPLATE("direct solver solves the pinned Laplacian", T, double, long double, Float128, Mpfr) {
  if constexpr (std::is_same_v<T, Mpfr>) set_mpfr_precision_bits(128);
  auto L = ring<T>(12);
  SolverOptions opt;
  opt.kind = SolverKind::direct;
  auto solver = make_spd_solver<T>(opt, L.num_vertices);
  solver->factor(L);
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> x(12, 2);
  for (int i = 0; i < 12; ++i) {
    x(i, 0) = T(i * i) / 7;
    x(i, 1) = T(3 - i);
  }
  x.row(L.pinned).setZero();
  auto b = L.apply(x);
  auto y = solver->solve(b);
  T err = 0;
  for (int i = 0; i < 12; ++i)
    for (int k = 0; k < 2; ++k)
      if (abs_s(T(y(i, k) - x(i, k))) > err) err = abs_s(T(y(i, k) - x(i, k)));
  CHECK(err < T(1000) * unit_roundoff<T>() * T(100));
  CHECK(solver->report().relative_residual < 1e-14);
}

TEST_CASE("automatic double solver: simplicial below the threshold, CHOLMOD above, both agree") {
  auto L = ring<double>(50);
  SolverOptions opt;
  auto small = make_spd_solver<double>(opt, 50);
  small->factor(L);
  CHECK(small->report().method == "simplicial-ldlt");
  opt.cholmod_threshold = 10;
  auto big = make_spd_solver<double>(opt, 50);
  big->factor(L);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(50, 1);
  b(7, 0) = 1;
  b(30, 0) = -1;
  Eigen::MatrixXd x1 = small->solve(b), x2 = big->solve(b);
  CHECK((x1 - x2).cwiseAbs().maxCoeff() < 1e-12 * x1.cwiseAbs().maxCoeff());
  if (cholmod_available()) CHECK(big->report().method == "cholmod-supernodal");
}

TEST_CASE("cholmod is refused for non-double scalars") {
  SolverOptions opt;
  opt.kind = SolverKind::cholmod;
  CHECK_THROWS_AS(make_spd_solver<long double>(opt, 10), Error);
}
