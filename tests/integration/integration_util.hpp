// Helpers of the integration tests: the whole library through its public API (pipeline/analysis.hpp
// produces the JSON the CLI prints; reduce/compare.hpp reads its period matrices back, so the
// tests see exactly the printed decimal strings).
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
#include "core/json.hpp"
#include "mesh/load.hpp"
#include "pipeline/analysis.hpp"
#include "reduce/compare.hpp"

namespace integration {

using Omega = pm::ComplexMatrix<double>;

/// The energy (default) period matrix of a period_json component, or that of `method`.
inline Omega omega_of(const pm::JsonValue& component, const std::string& method = "energy") {
  const pm::JsonValue& m = component.at("methods").at(method);
  return pm::period_matrix_from_text<double>(pm::read_period_matrix_json(m));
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

inline double decimal(const pm::JsonValue& v) { return std::stod(v.is_string() ? v.as_string() : v.number_text()); }

/// The JSON cycles of a component as vertex lists (input numbering).
inline std::vector<std::vector<std::int64_t>> cycles_of(const pm::JsonValue& component) {
  std::vector<std::vector<std::int64_t>> out;
  for (const auto& c : component.at("cycles").as_array()) {
    out.emplace_back();
    for (const auto& v : c.as_array()) out.back().push_back(std::stoll(v.number_text()));
  }
  return out;
}

/// intersection_matrix == J = [[0, I], [-I, 0]] of size 2g.
inline bool intersection_is_j(const pm::JsonValue& component, int g) {
  const auto& rows = component.at("intersection_matrix").as_array();
  if (static_cast<int>(rows.size()) != 2 * g) return false;
  for (int i = 0; i < 2 * g; ++i) {
    const auto& r = rows[i].as_array();
    if (static_cast<int>(r.size()) != 2 * g) return false;
    for (int k = 0; k < 2 * g; ++k) {
      long long want = (k == i + g) ? 1 : (i == k + g) ? -1 : 0;
      if (std::stoll(r[k].number_text()) != want) return false;
    }
  }
  return true;
}

/// The energy matrices of two components compared with the Sp(2g, Z) search of reduce/compare.
inline pm::CompareResult<double> compare_energy(const pm::JsonValue& a, const pm::JsonValue& b, double tol = 1e-8) {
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

/// period_json of the only component of `s` with the given options.
inline pm::JsonValue analyse(const pm::Surface& s, const pm::AnalysisOptions& o = {}) {
  return pm::period_json(s, 0, o);
}

}  // namespace integration
