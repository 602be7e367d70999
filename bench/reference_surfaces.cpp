// Reference surfaces with known period matrices, through compare_period_matrices: convergence of
// the discrete period matrix (energy method, double precision) to the Sage references of
// /work/shared/reference/riemann_matrices.json, uniform and graded. Prints Markdown tables for
// bench/RESULTS.md ("Surfaces with boundary and reference surfaces").
// Usage: bench_reference_surfaces [quick]   (quick: smaller sizes, ~1 min)
// Proofs: proofs/reference-surfaces.md, proofs/real-curves.md ("Reference curves").
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "core/error.hpp"
#include "json/json.hpp"
#include "doubling/adapted_basis.hpp"
#include "doubling/doubling.hpp"
#include "forms/geometry.hpp"
#include "generate/reference_surfaces.hpp"
#include "period/period_matrix.hpp"
#include "reduce/compare.hpp"
#include "topology/symplectic.hpp"

using namespace pm;

namespace {

using Clock = std::chrono::steady_clock;

std::vector<double> lengths_of(const Surface& s) {
  std::vector<double> l = s.squared_lengths_double();
  for (double& x : l) x = std::sqrt(x);
  return l;
}

PeriodMatrix<double> omega_closed(const Surface& s) {
  SymplecticBasis basis = compute_symplectic_basis(s.complex, lengths_of(s));
  auto r = compute_period_matrices<double>(s.complex, squared_lengths<double>(s), basis.dual_cochains);
  return r.method("energy").omega;
}

ComplexMatrix<double> reference_matrix(const std::string& name) {
  for (const ReferenceCurve& c : read_reference_curves(std::string(PM_SHARED_DIR) + "/reference/riemann_matrices.json"))
    if (c.name == name) return period_matrix_from_text<double>(c.riemann_matrix);
  throw Error(ErrorCode::usage, "no such reference curve", name);
}

struct Row {
  long faces;
  double distance, seconds, j_difference;
  bool lower_bound, mirror;
};

Row measure(const Surface& s, const ComplexMatrix<double>& ref) {
  auto t0 = Clock::now();
  PeriodMatrix<double> o = omega_closed(s);
  double secs = std::chrono::duration<double>(Clock::now() - t0).count();
  CompareOptions co;
  co.search_radius = 0.5;
  CompareResult<double> c = compare_period_matrices<double>({o.re, o.im}, ref, 0.5, co);
  return {static_cast<long>(s.complex.num_faces()), double(c.distance), secs,
          c.has_j ? double(c.j_difference) : -1.0, c.distance_is_lower_bound, c.mirror};
}

/// Rate p in d ∝ h^p with h ∝ F^{-1/2}.
double rate(const Row& a, const Row& b) {
  return std::log(a.distance / b.distance) / (0.5 * std::log(double(b.faces) / double(a.faces)));
}

void print_rows(const std::string& title, const std::vector<std::string>& labels, const std::vector<Row>& rows) {
  std::printf("\n**%s**\n\n| mesh | faces | distance ρ to reference | rate (h ∝ F^-1/2) | time (s) |%s\n",
              title.c_str(), rows.empty() || rows[0].j_difference < 0 ? "" : " abs j diff |");
  std::printf("|---|---|---|---|---|%s\n", rows.empty() || rows[0].j_difference < 0 ? "" : "---|");
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    std::string rt = i == 0 ? "" : std::to_string(rate(rows[i - 1], r)).substr(0, 5);
    std::printf("| %s | %ld | %s%.3e%s | %s | %.2f |", labels[i].c_str(), r.faces, r.lower_bound ? "> " : "",
                r.distance, r.mirror ? " (mirror!)" : "", rt.c_str(), r.seconds);
    if (r.j_difference >= 0) std::printf(" %.3e |", r.j_difference);
    std::printf("\n");
    std::fflush(stdout);
  }
}

std::vector<std::complex<double>> bolza_branch_points() {
  const double a = std::sqrt(2.0 + std::sqrt(3.0)), pi = std::acos(-1.0);
  std::vector<std::complex<double>> e;
  for (int k = 0; k < 3; ++k) {
    e.push_back(std::polar(a, 2 * pi * k / 3));
    e.push_back(std::polar(1 / a, 2 * pi * k / 3 + pi / 3));
  }
  return e;
}

std::vector<std::complex<double>> sixth_roots() {
  const double pi = std::acos(-1.0);
  std::vector<std::complex<double>> e;
  for (int k = 0; k < 6; ++k) e.push_back(std::polar(1.0, pi * k / 3));
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "quick") == 0;
  if (!std::filesystem::exists(PM_SHARED_DIR)) {
    std::printf("skipped: %s not found\n", PM_SHARED_DIR);
    return 0;
  }
  ComplexMatrix<double> bolza = reference_matrix("g2_bolza");
  ComplexMatrix<double> x6 = reference_matrix("g2_x6_minus_1");
  ComplexMatrix<double> g1 = reference_matrix("g1_x3_minus_x");
  ComplexMatrix<double> g1b = reference_matrix("g1_x3_minus_1");

  // Regular octagon -> Bolza.
  const int max_ref = quick ? 4 : 6;
  for (double grading : {1.0, 3.0}) {
    std::vector<std::string> labels;
    std::vector<Row> rows;
    for (int r = 1; r <= max_ref; ++r) {
      labels.push_back("refinement " + std::to_string(r));
      rows.push_back(measure(regular_octagon_surface(r, grading), bolza));
    }
    char t[128];
    std::snprintf(t, sizeof t, "Regular octagon vs g2_bolza, grading %.0f", grading);
    print_rows(t, labels, rows);
  }

  // Hyperelliptic covers, genus 2.
  const std::vector<int> resolutions = quick ? std::vector<int>{4, 8, 16} : std::vector<int>{4, 8, 16, 32};
  for (auto [name, pts, ref] : {std::tuple{std::string("y^2 = x^6 - 1 vs g2_x6_minus_1"), sixth_roots(), x6},
                                std::tuple{std::string("Bolza (octahedron rotated off infinity) vs g2_bolza"),
                                           bolza_branch_points(), bolza}}) {
    for (double grading : {1.0, 2.0}) {
      std::vector<std::string> labels;
      std::vector<Row> rows;
      for (int res : resolutions) {
        if (grading > 1 && res > 16 && quick) break;
        try {
          rows.push_back(measure(hyperelliptic_cover(pts, res, grading), ref));
          labels.push_back("resolution " + std::to_string(res));
        } catch (const Error& e) {
          std::printf("(resolution %d skipped: %s)\n", res, e.what());
        }
      }
      print_rows(name + (grading > 1 ? ", graded (2)" : ", uniform"), labels, rows);
    }
  }

  // Genus 1 through j.
  {
    std::vector<std::complex<double>> square{{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    // y^2 = x^3 - 1 moved by x -> 1/(x + 1): branch points 1/2, -w, -w^2, 0 (w = e^{2 pi i/3}).
    const double s3 = std::sqrt(3.0) / 2;
    std::vector<std::complex<double>> tri{{0.5, 0}, {0.5, -s3}, {0.5, s3}, {0, 0}};
    for (auto [name, pts, ref] : {std::tuple{std::string("y^2 = x^4 - 1 vs g1_x3_minus_x (j = 1728)"), square, g1},
                                  std::tuple{std::string("y^2 = x^3 - 1 via x -> 1/(x+1) vs g1_x3_minus_1 (j = 0)"), tri, g1b}}) {
      for (double grading : {1.0, 2.0}) {
        std::vector<std::string> labels;
        std::vector<Row> rows;
        for (int res : resolutions) {
          try {
            rows.push_back(measure(hyperelliptic_cover(pts, res, grading), ref));
            labels.push_back("resolution " + std::to_string(res));
          } catch (const Error& e) {
            std::printf("(resolution %d skipped: %s)\n", res, e.what());
          }
        }
        print_rows(name + (grading > 1 ? ", graded (2)" : ", uniform"), labels, rows);
      }
    }
  }
  return 0;
}
