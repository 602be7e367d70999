// Test helpers for the convergence tests: the energy-method period matrix of a generated surface
// in double, the Sp(2g,Z)-invariant distance of `compare`, and the observed order in h ~ F^(-1/2).
#pragma once
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "period/period_matrix.hpp"
#include "reduce/compare.hpp"
#include "topology/symplectic.hpp"

namespace pm::test {

inline ComplexMatrix<double> omega_of(const Surface& s) {
  std::vector<double> l = s.squared_lengths_double();
  for (double& x : l) x = std::sqrt(x);
  SymplecticBasis basis = compute_symplectic_basis(s.complex, l);
  auto r = compute_period_matrices<double>(s.complex, squared_lengths<double>(s), basis.dual_cochains);
  auto o = r.method("energy").omega;
  return {o.re, o.im};
}

/// compare's Sp(2g,Z)-invariant distance (search radius 0.5); requires an exact (not lower-bound)
/// distance and the same orientation.
inline double distance(const ComplexMatrix<double>& a, const ComplexMatrix<double>& b) {
  CompareOptions co;
  co.search_radius = 0.5;
  auto c = compare_period_matrices<double>(a, b, 0.5, co);
  REQUIRE(!c.distance_is_lower_bound);
  CHECK(!c.mirror);
  return c.distance;
}

/// Observed order in h ~ F^(-1/2) between errors e0 (F = f0 faces) and e1 (f1 faces).
inline double rate(double e0, double e1, long long f0, long long f1) {
  return std::log(e0 / e1) / (0.5 * std::log(double(f1) / f0));
}

}  // namespace pm::test
