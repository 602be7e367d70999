// Benchmark: accuracy of the period matrix at double precision on closed surfaces with a known
// modulus, as a function of the mesh size. Results and the commands that produced them:
// bench/RESULTS.md, "Accuracy at double (closed surfaces)". Driver: bench/run_accuracy.sh.
//
//   bench_accuracy torus [max_nu]        torus of revolution R = 2, r = 1, grids n_u x n_v with
//                                        n_u = 2 n_v = 32, 64, ... up to max_nu (default 512)
//   bench_accuracy variants [max_nu]     the same torus on perturbed grids (sheared, non-uniform
//                                        v-spacing, jittered), with and without intrinsic Delaunay
//   bench_accuracy flat                  jittered / sheared flat tori (exact for every mesh)
//
// Every case runs the library's own pipeline: squared lengths at double, the computed canonical
// basis (compute_symplectic_basis), compute_period_matrices (energy, gwy, gwy reading 2, bounds).
// The computed basis is an arbitrary symplectic basis, so τ is compared after moving it to the
// SL(2, Z) fundamental domain F = {|Re τ| ≤ 1/2, |τ| ≥ 1}: the reducing matrix M is found from the
// energy τ, and H, W are transformed to the reduced basis (H' = M⁻ᵀ H M⁻¹, period_matrix.hpp), where
// all three methods and the bounds are evaluated again. So every number below is in one basis:
// the reduced one. For the torus of revolution the reduced basis is (meridian, −parallel) and the
// reduced exact modulus is i√3 (the parallel/meridian modulus i/√3 sent by τ → −1/τ); the error
// in the parallel/meridian basis is also printed ("raw", |Δτ_raw| ≈ |Δτ_reduced| / 3).
//
// Output: markdown table rows on stdout (the driver pastes them into RESULTS.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "core/complex.hpp"
#include "core/error.hpp"
#include "forms/geometry.hpp"
#include "generate/reference_surfaces.hpp"
#include "mesh/load.hpp"
#include "period/period_matrix.hpp"
#include "topology/symplectic.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
using cplx = std::complex<double>;

/// τ moved to the fundamental domain, and M ∈ SL(2, Z) in the convention of
/// pm::apply_symplectic: (a'; b') = M (a; b), M = [[A, B], [C, D]], τ' = (C + D τ)/(A + B τ).
struct Reduction {
  cplx tau;
  pm::IntMatrix M;
};

Reduction reduce_to_fundamental_domain(cplx tau) {
  pm::IntMatrix M = pm::IntMatrix::Identity(2, 2);
  for (int step = 0; step < 200; ++step) {
    const long long n = static_cast<long long>(std::floor(tau.real() + 0.5));
    if (n != 0) {  // τ → τ − n: A = 1, B = 0, C = −n, D = 1
      pm::IntMatrix T(2, 2);
      T << 1, 0, -n, 1;
      M = (T * M).eval();
      tau -= double(n);
    }
    if (std::norm(tau) < 1 - 1e-15) {  // τ → −1/τ: A = 0, B = 1, C = −1, D = 0
      pm::IntMatrix S(2, 2);
      S << 0, 1, -1, 0;
      M = (S * M).eval();
      tau = -1.0 / tau;
    } else {
      return {tau, M};
    }
  }
  throw pm::Error(pm::ErrorCode::internal, "SL(2,Z) reduction did not terminate");
}

cplx tau_of(const pm::PeriodMatrix<double>& omega) { return {omega.re(0, 0), omega.im(0, 0)}; }

struct CaseResult {
  int faces = 0;
  cplx energy, gwy, gwy2;             ///< reduced basis
  double lower = 0, upper = 0;        ///< Y bounds in the reduced basis
  int negative_weights_input = 0, negative_weights = 0, flips = 0;
  double covariance_check = 0;        ///< |energy τ recomputed from H' − M·τ| (must be ~1e-15)
  double seconds = 0;
};

CaseResult run_case(const pm::Surface& surface, bool intrinsic_delaunay) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<double> sq = pm::squared_lengths<double>(surface);
  std::vector<double> lengths(sq.size());
  for (size_t e = 0; e < sq.size(); ++e) lengths[e] = std::sqrt(sq[e]);
  const pm::SymplecticBasis basis = pm::compute_symplectic_basis(surface.complex, lengths);
  if (basis.genus != 1) throw pm::Error(pm::ErrorCode::internal, "expected a torus");
  pm::PeriodOptions options;
  options.intrinsic_delaunay = intrinsic_delaunay;
  options.harmonic.estimate_condition = false;  // a diagnostic only; not needed here
  const pm::PeriodResult<double> r =
      pm::compute_period_matrices<double>(surface.complex, sq, basis.dual_cochains, options);

  const Reduction red = reduce_to_fundamental_domain(tau_of(r.method("energy").omega));
  const pm::PmMatrix<double> H = pm::transform_gram<double>(red.M, r.H);
  const pm::PmMatrix<double> W = pm::transform_gram<double>(red.M, r.W);
  CaseResult out;
  out.faces = surface.complex.num_faces();
  out.energy = tau_of(pm::evaluate_method<double>("energy", H, W).omega);
  out.gwy = tau_of(pm::evaluate_method<double>("gwy", H, W).omega);
  out.gwy2 = tau_of(pm::evaluate_method<double>("gwy-reading2", H, W).omega);
  out.covariance_check = std::abs(out.energy - red.tau);
  const pm::PeriodBounds<double> b = pm::period_bounds<double>(H);
  out.lower = b.lower(0, 0);
  out.upper = b.upper(0, 0);
  out.negative_weights_input = r.negative_weights_input;
  out.negative_weights = r.negative_weights;
  out.flips = r.flips;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// ---- torus of revolution on (possibly perturbed) parameter grids ------------------------------

enum class Grid { regular, sheared, nonuniform_v, jittered };

const char* grid_name(Grid g) {
  switch (g) {
    case Grid::regular: return "regular";
    case Grid::sheared: return "sheared";
    case Grid::nonuniform_v: return "non-uniform v";
    case Grid::jittered: return "jittered";
  }
  return "?";
}

/// The torus of revolution R = 2, r = 1 with vertex (i, j) at parameters (u_ij, v_ij) and the
/// faces of pm::torus_of_revolution (cells split along (i,j)-(i+1,j+1), counter-clockwise for the
/// outward normal). Every vertex lies on the smooth torus, so the limit surface and its modulus are
/// the same for every grid:
///   regular:       u = 2πi/n_u, v = 2πj/n_v (bitwise pm::torus_of_revolution's positions);
///   sheared:       u = 2πi/n_u + 0.75 sin v: rows slide by up to 1.5 cells per row, so on half of
///                  the torus the fixed diagonal is the long one of a leaning cell (obtuse angles);
///   non-uniform v: v = t + 0.6 sin t, t = 2πj/n_v (cell heights vary by a factor 4);
///   jittered:      u, v moved by up to 0.15 cell in each direction (mt19937_64, seed 20240601);
///                  0.15 keeps every face positively oriented.
pm::Surface torus_grid(int n_u, int n_v, Grid grid) {
  const double R = 2, r = 1;
  std::vector<std::array<double, 3>> pos(static_cast<size_t>(n_u) * n_v);
  auto id = [&](int i, int j) { return (j % n_v) * n_u + (i % n_u); };
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  for (int j = 0; j < n_v; ++j)
    for (int i = 0; i < n_u; ++i) {
      double u = 2 * kPi * i / n_u, v = 2 * kPi * j / n_v;
      if (grid == Grid::nonuniform_v) v += 0.6 * std::sin(v);
      if (grid == Grid::sheared) u += 0.75 * std::sin(v);
      if (grid == Grid::jittered) {
        u += jitter(rng) * 2 * kPi / n_u;
        v += jitter(rng) * 2 * kPi / n_v;
      }
      const double rho = R + r * std::cos(v);
      pos[id(i, j)] = {rho * std::cos(u), rho * std::sin(u), r * std::sin(v)};
    }
  std::vector<std::array<int, 3>> faces;
  faces.reserve(2 * pos.size());
  for (int j = 0; j < n_v; ++j)
    for (int i = 0; i < n_u; ++i) {
      faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  std::vector<pm::Surface> s = pm::surfaces_from_triangles(pos, faces);
  if (s.size() != 1) throw pm::Error(pm::ErrorCode::internal, "torus grid is not connected");
  return std::move(s[0]);
}

const cplx kTorusTauReduced(0.0, std::sqrt(3.0));  // reduced modulus of R = 2, r = 1: i√3

std::string order_text(double coarse_error, double fine_error) {
  if (coarse_error <= 0 || fine_error <= 0) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", std::log2(coarse_error / fine_error));
  return buf;
}

int torus(int max_nu) {
  std::printf("| n_u × n_v | faces | \\|Δτ\\| energy | order | \\|Δτ\\| gwy | \\|Δτ\\| gwy-r2 | "
              "gap energy−gwy | gap energy−gwy-r2 | \\|Δτ_raw\\| energy | Y lower (H_bb⁻¹) | "
              "Y upper (Schur) | width | √3 inside | neg. weights | time (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  double previous = 0;
  for (int n_u = 32; n_u <= max_nu; n_u *= 2) {
    const int n_v = n_u / 2;
    const CaseResult c = run_case(pm::torus_of_revolution(2, 1, n_u, n_v), false);
    const double e = std::abs(c.energy - kTorusTauReduced);
    const double raw = std::abs(-1.0 / c.energy - (-1.0 / kTorusTauReduced));
    const double s3 = std::sqrt(3.0);
    std::printf("| %d × %d | %d | %.3e | %s | %.3e | %.3e | %.2e | %.2e | %.3e | %.9f | %.9f | %.3e | "
                "%s | %d | %.2f |\n",
                n_u, n_v, c.faces, e, previous > 0 ? order_text(previous, e).c_str() : "–",
                std::abs(c.gwy - kTorusTauReduced), std::abs(c.gwy2 - kTorusTauReduced),
                std::abs(c.energy - c.gwy), std::abs(c.energy - c.gwy2), raw, c.lower, c.upper,
                c.upper - c.lower, (c.lower <= s3 && s3 <= c.upper) ? "yes" : "**no**",
                c.negative_weights_input, c.seconds);
    std::fprintf(stderr, "torus %dx%d energy tau = %.15f + %.15f i, covariance check %.1e\n", n_u,
                 n_v, c.energy.real(), c.energy.imag(), c.covariance_check);
    std::fflush(stdout);
    previous = e;
  }
  return 0;
}

int variants(int max_nu) {
  std::printf("| grid | n_u × n_v | faces | neg. weights (input) | \\|Δτ\\| energy | order | "
              "\\|Δτ\\| gwy | flips | neg. weights (after) | \\|Δτ\\| energy, iDT | order | "
              "\\|Δτ\\| gwy, iDT | √3 in bounds (input / iDT) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const double s3 = std::sqrt(3.0);
  for (Grid grid : {Grid::regular, Grid::sheared, Grid::nonuniform_v, Grid::jittered}) {
    double prev_plain = 0, prev_idt = 0;
    for (int n_u = 32; n_u <= max_nu; n_u *= 2) {
      const int n_v = n_u / 2;
      const pm::Surface s = torus_grid(n_u, n_v, grid);
      const CaseResult plain = run_case(s, false);
      const CaseResult idt = run_case(s, true);
      const double ep = std::abs(plain.energy - kTorusTauReduced);
      const double ei = std::abs(idt.energy - kTorusTauReduced);
      auto inside = [&](const CaseResult& c) { return c.lower <= s3 && s3 <= c.upper ? "yes" : "no"; };
      std::printf("| %s | %d × %d | %d | %d | %.3e | %s | %.3e | %d | %d | %.3e | %s | %.3e | %s / %s |\n",
                  grid_name(grid), n_u, n_v, plain.faces, plain.negative_weights_input, ep,
                  prev_plain > 0 ? order_text(prev_plain, ep).c_str() : "–",
                  std::abs(plain.gwy - kTorusTauReduced), idt.flips, idt.negative_weights, ei,
                  prev_idt > 0 ? order_text(prev_idt, ei).c_str() : "–",
                  std::abs(idt.gwy - kTorusTauReduced), inside(plain), inside(idt));
      std::fflush(stdout);
      prev_plain = ep;
      prev_idt = ei;
    }
  }
  return 0;
}

int flat() {
  // τ = 0.3 + 1.1 i lies in the fundamental domain, so the reduced exact modulus is τ itself.
  const cplx exact(0.3, 1.1);
  std::printf("| flat torus τ = 0.3 + 1.1i | n × n | faces | neg. weights | flips | \\|Δτ\\| energy | "
              "\\|Δτ\\| gwy | \\|Δτ\\| gwy-r2 | Y lower | Y upper | width |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  struct Spec {
    const char* name;
    pm::FlatTorusOptions options;
    bool idt;
  };
  pm::FlatTorusOptions jittered;
  jittered.jitter = 0.1;
  jittered.seed = 7;
  jittered.diagonals = pm::DiagonalPattern::random;
  pm::FlatTorusOptions sheared;
  sheared.shear = 2;
  const Spec specs[] = {{"jitter 0.1, random diagonals", jittered, false},
                        {"shear 2 (obtuse)", sheared, false},
                        {"shear 2, intrinsic Delaunay", sheared, true}};
  for (const Spec& spec : specs)
    for (int n : {8, 32, 128, 512}) {
      const CaseResult c = run_case(pm::flat_torus(0.3, 1.1, n, n, spec.options), spec.idt);
      std::printf("| %s | %d × %d | %d | %d | %d | %.2e | %.2e | %.2e | %.15f | %.15f | %.1e |\n",
                  spec.name, n, n, c.faces, c.negative_weights_input, c.flips,
                  std::abs(c.energy - exact), std::abs(c.gwy - exact), std::abs(c.gwy2 - exact),
                  c.lower, c.upper, c.upper - c.lower);
      std::fflush(stdout);
    }
  return 0;
}

int usage() {
  std::fprintf(stderr, "usage: bench_accuracy torus [max_nu] | variants [max_nu] | flat\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    const int max_nu = argc > 2 ? std::atoi(argv[2]) : 512;
    if (mode == "torus") return torus(max_nu);
    if (mode == "variants") return variants(max_nu);
    if (mode == "flat") return flat();
    return usage();
  } catch (const pm::Error& e) {
    std::fprintf(stderr, "error %s: %s [%s]\n", pm::error_code_name(e.code()), e.what(),
                 e.element().c_str());
    return e.exit_status();
  }
}
