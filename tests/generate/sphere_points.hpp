// Test helpers for the covers of the sphere (hyperelliptic and cyclic): branch point lists and the
// largest vertex angle defect. Header-only, shared by tests/generate and tests/convergence.
#pragma once
#include <algorithm>
#include <cmath>
#include <complex>
#include <initializer_list>
#include <numbers>
#include <vector>

#include "generate/reference_surfaces.hpp"
#include "surface_metrics.hpp"

namespace pm::test {

/// The finite points xs (and infinity last when inf).
inline std::vector<SpherePoint> points(std::initializer_list<std::complex<double>> xs, bool inf = false) {
  std::vector<SpherePoint> v;
  for (auto x : xs) v.push_back({x});
  if (inf) v.push_back({{0, 0}, true});
  return v;
}

/// The m-th roots of unity exp(2 pi i k / m), k = 0..m-1.
inline std::vector<SpherePoint> roots_of_unity(int m) {
  std::vector<SpherePoint> v;
  for (int k = 0; k < m; ++k) v.push_back({std::polar(1.0, 2 * std::numbers::pi * k / m)});
  return v;
}

/// max over vertices of |angle sum - 2 pi|.
inline double max_angle_defect(const Surface& s) {
  double m = 0;
  for (double a : angle_sums(s.complex, s.edge_sq_lengths)) m = std::max(m, std::fabs(a - 2 * std::numbers::pi));
  return m;
}

}  // namespace pm::test
