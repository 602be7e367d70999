// Benchmark: fill-reducing orderings for the pinned cotan Laplacian (bench/RESULTS.md, "Orderings
// and the CHOLMOD baseline"). One mesh file, one process; each ordering in turn factors the same
// matrix with DoubleLaplacianFactor (direct CSC assembly from the edge list, CHOLMOD supernodal),
// then solves the 2g right-hand sides in one block. The baseline is what a libigl / Eigen user
// writes: 12F triplets (4 per half-edge: cot/2 on ii, jj and -cot/2 on ij, ji) with setFromTriplets,
// then CholmodSupernodalLLT with default settings (analyse, factor, one 2g-column solve).
//
//   bench_orderings MESH [REPEATS] [all|baseline|amd|metis|nesdis|cholmod_default|bfs_nd]
//   (baseline: only the triplet baseline; an ordering's name: only that ordering)
// prints one key=value line per (ordering, repeat): assemble_s analyse_s factor_s solve_s total_s
// lnz flops.
#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "forms/harmonic.hpp"
#include "mesh/load.hpp"
#include "solve/double_factor.hpp"
#include "solve/threads.hpp"
#include "topology/symplectic.hpp"

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Process CPU seconds (all threads: BLAS may use both cores).
double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_orderings MESH [REPEATS]\n");
    return 2;
  }
  try {
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 1;
    const std::string which = argc > 3 ? argv[3] : "all";  // all | baseline | one ordering's name
    const bool only_baseline = which == "baseline";
    std::vector<pm::Surface> surfaces = pm::load_surfaces(argv[1]);
    const pm::Surface& s = surfaces.at(0);
    const pm::Complex& c = s.complex;
    std::vector<double> len = s.squared_lengths_double();
    for (double& x : len) x = std::sqrt(x);
    const pm::SymplecticBasis basis = pm::compute_symplectic_basis(c, len);
    const pm::Geometry<double> g = pm::compute_geometry<double>(c, pm::squared_lengths<double>(s));
    const pm::WeightedLaplacian<double> L = pm::make_laplacian<double>(c, g, 0);
    const Eigen::MatrixXd omega = pm::cochains_to_matrix<double>(basis.dual_cochains, c.num_edges());
    const Eigen::MatrixXd rhs = -pm::weighted_divergence<double>(c, g.weight, omega);
    const int n = c.num_vertices, m = n - 1;
    std::printf("V=%d E=%d F=%d blas_threads=%d\n", n, c.num_edges(), c.num_faces(), pm::blas_threads());
    const struct {
      const char* name;
      pm::FillOrdering ord;
    } orders[] = {{"amd", pm::FillOrdering::amd},
                  {"metis", pm::FillOrdering::metis},
                  {"nesdis", pm::FillOrdering::nesdis},
                  {"cholmod_default", pm::FillOrdering::cholmod_default},
                  {"bfs_nd", pm::FillOrdering::bfs_nd}};
    for (int rep = 0; rep < repeats; ++rep) {
      if (which == "all" || which == "baseline") {  // the baseline
        double t0 = now(), c0 = cpu_now();
        std::vector<Eigen::Triplet<double, int>> trip;
        trip.reserve(12 * static_cast<size_t>(c.num_faces()));
        auto red = [](int v) { return v - 1; };  // vertex 0 pinned
        for (int h = 0; h < c.num_halfedges(); ++h) {
          const int e = c.he_edge[h], u = c.edge_tail(e), v = c.edge_head(e);
          if (u == v) continue;
          const double w = g.cot[h] / 2;
          if (u != 0) trip.emplace_back(red(u), red(u), w);
          if (v != 0) trip.emplace_back(red(v), red(v), w);
          if (u != 0 && v != 0) {
            trip.emplace_back(red(u), red(v), -w);
            trip.emplace_back(red(v), red(u), -w);
          }
        }
        Eigen::SparseMatrix<double> A(m, m);
        A.setFromTriplets(trip.begin(), trip.end());
        trip = {};
        double t1 = now();
        Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
        llt.analyzePattern(A);
        double t2 = now();
        llt.factorize(A);
        double t3 = now();
        Eigen::MatrixXd b = rhs.bottomRows(m);
        Eigen::MatrixXd x = llt.solve(b);
        double t4 = now();
        std::printf("ordering=baseline_triplets repeat=%d assemble_s=%.3f analyse_s=%.3f factor_s=%.3f solve_s=%.3f total_s=%.3f total_cpu=%.3f lnz=%.0f flops=%.3e\n",
                    rep, t1 - t0, t2 - t1, t3 - t2, t4 - t3, t4 - t0, cpu_now() - c0, llt.cholmod().lnz, llt.cholmod().fl);
      }
      for (const auto& o : orders) {
        if (only_baseline) break;
        if (which != "all" && which != o.name) continue;
        double t0 = now(), c0 = cpu_now();
        pm::DoubleLaplacianFactor f;
        pm::DoubleFactorOptions fo;
        fo.cholmod_threshold = 0;
        fo.ordering = o.ord;
        if (!f.factor(n, L.edges, L.weights, L.pinned, fo)) throw pm::Error(pm::ErrorCode::numerical_failure, "factor");
        double t1 = now();
        Eigen::MatrixXd x = rhs;
        f.solve(x);
        double t2 = now();
        std::printf("ordering=%s chosen=%s repeat=%d assemble_s=%.3f analyse_s=%.3f factor_s=%.3f solve_s=%.3f total_s=%.3f total_cpu=%.3f lnz=%ld flops=%.3e\n",
                    o.name, f.ordering().c_str(), rep, f.assemble_seconds(), f.analyse_seconds(), f.numeric_seconds(),
                    t2 - t1, t2 - t0, cpu_now() - c0, f.factor_nonzeros(), f.factor_flops());
      }
    }
  } catch (const pm::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return e.exit_status();
  }
  return 0;
}
