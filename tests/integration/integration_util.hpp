// Helpers of the integration tests: the whole library through its public API
// (<periodmatrix/periodmatrix.hpp>); Ω is read back from the decimal strings the CLI prints, so the
// tests see exactly the printed digits.
#pragma once
#include <doctest/doctest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/complex.hpp"
#include "core/error.hpp"
#include <periodmatrix/periodmatrix.hpp>

namespace integration {

using Omega = pm::ComplexMatrix<double>;

/// The energy (default) period matrix of an analysis, or that of `method`, from its decimals.
inline Omega omega_of(const pm::Analysis& component, const std::string& method = "energy") {
  const pm::DecimalMatrix& d = component.omega_decimal(pm::parse_method(method));
  pm::PeriodMatrixText t;
  t.re = d.re;
  t.im = d.im;
  return pm::period_matrix_from_text<double>(t);
}

inline double max_abs(const Omega& a) {
  return std::max(a.re.cwiseAbs().maxCoeff(), a.im.cwiseAbs().maxCoeff());
}

/// max over entries of |a - b| (complex modulus), relative to max |b|.
inline double relative_difference(const Omega& a, const Omega& b) {
  REQUIRE(a.rows() == b.rows());
  double d = 0;
  for (int i = 0; i < a.rows(); ++i)
    for (int k = 0; k < a.rows(); ++k)
      d = std::max(d, std::hypot(a.re(i, k) - b.re(i, k), a.im(i, k) - b.im(i, k)));
  return d / max_abs(b);
}

/// Smallest eigenvalue of the symmetric part of Im Ω.
inline double lambda_min_im(const Omega& a) {
  Eigen::MatrixXd y = (a.im + a.im.transpose()) / 2;
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(y).eigenvalues().minCoeff();
}

/// max |Ω - Ωᵀ| relative to max |Ω|.
inline double symmetry_defect(const Omega& a) {
  double d = std::max((a.re - a.re.transpose()).cwiseAbs().maxCoeff(),
                      (a.im - a.im.transpose()).cwiseAbs().maxCoeff());
  return d / max_abs(a);
}

/// The cycles of a component as vertex lists (input numbering).
inline std::vector<std::vector<std::int64_t>> cycles_of(const pm::Analysis& component) { return component.cycles; }

/// intersection_matrix == J = [[0, I], [-I, 0]] of size 2g.
inline bool intersection_is_j(const pm::Topology& component, int g) {
  const auto& m = component.intersection_matrix;
  if (m.rows() != 2 * g || m.cols() != 2 * g) return false;
  for (int i = 0; i < 2 * g; ++i)
    for (int k = 0; k < 2 * g; ++k) {
      long long want = (k == i + g) ? 1 : (i == k + g) ? -1 : 0;
      if (m(i, k) != want) return false;
    }
  return true;
}

/// The energy matrices of two components compared with the Sp(2g, Z) search of reduce/compare.
inline pm::CompareResult<double> compare_energy(const pm::Analysis& a, const pm::Analysis& b, double tol = 1e-8) {
  return pm::compare_period_matrices<double>(omega_of(a), omega_of(b), tol);
}

/// The triangles (component numbering, counter-clockwise) and positions of an embedded surface.
struct TriangleSoup {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<int, 3>> faces;
};

inline TriangleSoup soup_of(const pm::Surface& s) {
  TriangleSoup t;
  t.positions = s.positions;
  const pm::Complex& c = s.complex;
  for (int f = 0; f < c.num_faces(); ++f) t.faces.push_back({c.he_vertex[3 * f], c.he_vertex[3 * f + 1], c.he_vertex[3 * f + 2]});
  return t;
}

/// A uniformly random permutation of 0..n-1 (Fisher-Yates on std::mt19937_64 with a fixed seed;
/// the engine's output is specified by the standard, so the permutation is the same everywhere).
inline std::vector<int> fixed_permutation(int n, std::uint64_t seed) {
  std::vector<int> p(n);
  for (int i = 0; i < n; ++i) p[i] = i;
  std::mt19937_64 rng(seed);
  for (int i = n - 1; i > 0; --i) {
    int k = static_cast<int>(rng() % static_cast<std::uint64_t>(i + 1));
    std::swap(p[i], p[k]);
  }
  return p;
}

inline bool shared_meshes_present() {
  return std::filesystem::is_directory(std::string(PM_SHARED_DIR) + "/meshes");
}

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// pm::analyze of the only component of `s` with the given options.
inline pm::Analysis analyse(const pm::Surface& s, const pm::AnalysisOptions& o = {}) { return pm::analyze(s, o); }

}  // namespace integration
