// Benchmark: end-to-end time of the period matrix at double precision on one mesh file, next to
// the cost of the sparse Cholesky it rests on. Results and how to reproduce them: bench/RESULTS.md,
// "End-to-end speed at double". Driver: bench/run_end_to_end.sh (3 runs per size, minimum).
//
//   bench_end_to_end generate <genus> <resolution> <out.ply>
//       pm::genus_surface(genus, resolution) written as binary PLY; prints V F.
//   bench_end_to_end measure <mesh file> [--no-condition]
//       One connected closed mesh, in a fresh process (so VmHWM is this mesh's peak). Stages, in
//       pipeline order, each timed (wall and process CPU):
//         read        read_file_bytes + read_ply / read_off / read_obj (polygon soup)
//         validate    surfaces_from_polygons (all checks, orientation, Δ-complex)
//         homology    compute_homology
//         basis       edge lengths + compute_symplectic_basis (greedy loops, symplectic
//                     reduction, Kronecker-dual cochains)
//         lengths     squared_lengths<double> (the numeric input)
//         geometry    compute_period_matrices' geometry stage (cotangents, weights, exact cochain
//                     checks 6W = 6J)
//         harmonic    its harmonic stage: Laplacian assembly, factorization, 2g solves, residuals,
//                     and (unless --no-condition) the condition estimate (power + inverse
//                     iteration: 12 more solves); factor_s / solve_s are the solver's own split
//         periods     H, W, S, star-wedge check, the three methods with diagnostics, bounds
//       total_s is the wall time from the first byte read to the period matrices. peak_mib is
//       VmHWM read right after, before the baseline below runs.
//       Baseline, measured in the same run on the same pinned Laplacian and right-hand sides:
//         chol_assemble  pinned_laplacian_matrix (edge list -> sparse matrix)
//         chol_analyse   CHOLMOD analyse (ordering + symbolic), via Eigen::CholmodSupernodalLLT
//         chol_factor    CHOLMOD numeric supernodal factorization
//         chol_solve     the 2g solves (one call, 2g columns)
//       and lib_factor / lib_solve: the library's CholmodSolver class (factor = assemble +
//       analyse + factor) on the same system.
//       Prints one line of key=value pairs (seconds *_s, CPU seconds *_cpu, MiB *_mib).
#include <Eigen/CholmodSupport>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "core/complex.hpp"
#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "forms/harmonic.hpp"
#include "generate/reference_surfaces.hpp"
#include "homology/homology.hpp"
#include "mesh/load.hpp"
#include "period/period_matrix.hpp"
#include "solve/cholmod_solver.hpp"
#include "solve/direct_solver.hpp"
#include "topology/symplectic.hpp"

namespace {

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/// Wall and CPU time since construction. CHOLMOD's BLAS may use both cores, so CPU can exceed
/// wall there; elsewhere the library is single-threaded and wall − CPU is time spent waiting.
struct Timer {
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  double cpu0 = process_cpu_seconds();
  double wall() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  }
  double cpu() const { return process_cpu_seconds() - cpu0; }
};

/// Peak resident set size of this process in MiB (VmHWM of /proc/self/status), or -1.
double peak_rss_mib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;  // kB
  return -1;
}

int generate(int genus, int resolution, const std::string& path) {
  const pm::Surface s = pm::genus_surface(genus, resolution);
  pm::write_ply(path, s);
  std::printf("genus=%d resolution=%d V=%d F=%d path=%s\n", genus, resolution,
              s.complex.num_vertices, s.complex.num_faces(), path.c_str());
  return 0;
}

struct Line {
  std::string text;
  void add(const char* key, double value, const char* format = "%.4f") {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, value);
    text += std::string(text.empty() ? "" : " ") + key + "=" + buf;
  }
  void add_text(const char* key, const std::string& value) {
    text += std::string(text.empty() ? "" : " ") + key + "=" + value;
  }
};

int measure(const std::string& path, bool estimate_condition) {
  Line out;
  const Timer total;

  Timer t;
  std::vector<pm::Surface> surfaces;
  {
    pm::PolygonMesh raw;
    {
      const std::string bytes = pm::read_file_bytes(path);
      switch (pm::detect_format(path, bytes)) {
        case pm::MeshFormat::ply: raw = pm::read_ply(bytes); break;
        case pm::MeshFormat::off: raw = pm::read_off(bytes); break;
        case pm::MeshFormat::obj: raw = pm::read_obj(bytes); break;
        case pm::MeshFormat::pmi:
          throw pm::Error(pm::ErrorCode::usage, "embedded meshes only (OFF, OBJ, PLY)");
      }
    }
    out.add("read_s", t.wall());
    out.add("read_cpu", t.cpu());
    t = Timer();
    surfaces = pm::surfaces_from_polygons(raw);
  }
  out.add("validate_s", t.wall());
  out.add("validate_cpu", t.cpu());
  if (surfaces.size() != 1)
    throw pm::Error(pm::ErrorCode::usage, "one connected component expected");
  const pm::Surface& surface = surfaces[0];
  const pm::Complex& c = surface.complex;

  t = Timer();
  const pm::HomologyGroups homology = pm::compute_homology(c);
  out.add("homology_s", t.wall());
  out.add("homology_cpu", t.cpu());

  t = Timer();
  std::vector<double> lengths = surface.squared_lengths_double();
  for (double& x : lengths) x = std::sqrt(x);
  const pm::SymplecticBasis basis = pm::compute_symplectic_basis(c, lengths);
  out.add("basis_s", t.wall());
  out.add("basis_cpu", t.cpu());
  if (2 * basis.genus != homology.betti[1] || !basis.canonical)
    throw pm::Error(pm::ErrorCode::internal, "homology and basis disagree");

  t = Timer();
  const std::vector<double> sq = pm::squared_lengths<double>(surface);
  out.add("lengths_s", t.wall());

  t = Timer();
  pm::PeriodOptions options;
  options.harmonic.estimate_condition = estimate_condition;
  const pm::PeriodResult<double> r =
      pm::compute_period_matrices<double>(c, sq, basis.dual_cochains, options);
  out.add("numeric_cpu", t.cpu());
  out.add("geometry_s", r.seconds_geometry);
  out.add("harmonic_s", r.seconds_harmonic);
  out.add("factor_s", r.solve.factor_seconds);
  out.add("solve_s", r.solve.solve_seconds);
  out.add("periods_s", r.seconds_periods);
  out.add("total_s", total.wall());
  out.add("total_cpu", total.cpu());
  out.add("peak_mib", peak_rss_mib(), "%.1f");
  out.add_text("solver", r.solve.method);
  out.add("residual", r.max_harmonic_residual, "%.1e");
  const pm::PeriodMatrix<double>& omega = r.method("energy").omega;
  out.add("omega00_im", omega.im(0, 0), "%.12f");

  // ---- the CHOLMOD-only baseline on the same system -----------------------------------------
  const pm::Geometry<double> geometry = pm::compute_geometry<double>(c, sq);
  const pm::WeightedLaplacian<double> L = pm::make_laplacian<double>(c, geometry, 0);
  const Eigen::MatrixXd omega_cochains = pm::cochains_to_matrix<double>(basis.dual_cochains, c.num_edges());
  const Eigen::MatrixXd rhs = -pm::weighted_divergence<double>(c, geometry.weight, omega_cochains);
  const Eigen::MatrixXd rhs_reduced = pm::drop_pinned_row<double>(rhs, L.pinned);
  double chol_total = 0;
  {
    t = Timer();
    const Eigen::SparseMatrix<double> A = pm::pinned_laplacian_matrix<double>(L);
    out.add("chol_assemble_s", t.wall());
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
    t = Timer();
    llt.analyzePattern(A);
    out.add("chol_analyse_s", t.wall());
    chol_total += t.wall();
    t = Timer();
    llt.factorize(A);
    out.add("chol_factor_s", t.wall());
    out.add("chol_factor_cpu", t.cpu());
    chol_total += t.wall();
    if (llt.info() != Eigen::Success) throw pm::Error(pm::ErrorCode::numerical_failure, "CHOLMOD failed");
    t = Timer();
    const Eigen::MatrixXd x = llt.solve(rhs_reduced);
    out.add("chol_solve_s", t.wall());
    chol_total += t.wall();
    out.add("chol_total_s", chol_total);
    out.add("chol_residual",
            (A * x - rhs_reduced).cwiseAbs().maxCoeff() / rhs_reduced.cwiseAbs().maxCoeff(), "%.1e");
  }
  {
    pm::CholmodSolver solver;
    solver.factor(L);
    (void)solver.solve(rhs);
    out.add("lib_factor_s", solver.report().factor_seconds);
    out.add("lib_solve_s", solver.report().solve_seconds);
  }
  std::printf("status=ok V=%d E=%d F=%d genus=%d %s\n", c.num_vertices, c.num_edges(),
              c.num_faces(), basis.genus, out.text.c_str());
  return 0;
}

int usage() {
  std::fprintf(stderr,
               "usage: bench_end_to_end generate <genus> <resolution> <out.ply>\n"
               "       bench_end_to_end measure <mesh file> [--no-condition]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "generate" && argc == 5) return generate(std::atoi(argv[2]), std::atoi(argv[3]), argv[4]);
    if (mode == "measure" && (argc == 3 || argc == 4)) {
      const bool condition = !(argc == 4 && std::string(argv[3]) == "--no-condition");
      if (argc == 4 && condition) return usage();
      return measure(argv[2], condition);
    }
    return usage();
  } catch (const pm::Error& e) {
    std::fprintf(stderr, "error %s: %s [%s]\n", pm::error_code_name(e.code()), e.what(),
                 e.element().c_str());
    return e.exit_status();
  }
}
