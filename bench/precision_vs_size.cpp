// Benchmark: the conditioning study (issue "selectable precision and the conditioning study").
//
// One invocation measures ONE surface at several precisions, in one process, so the timings of
// different precisions are directly comparable. bench/precision_vs_size.sh drives it over the
// sizes; results, plots and findings are in bench/RESULTS.md ("Precision against size"). The
// same study on any mesh, by midpoint subdivision and through the typed API, is the command
// `periodmatrix study MESH --out DIR` (lib/study); both measure with pm::max_entry_difference.
//
//   bench_precision_vs_size torus <n_v>                 torus_of_revolution(2, 1, 2 n_v, n_v)
//   bench_precision_vs_size genus <g> <resolution>      genus_surface(g, resolution)
//   bench_precision_vs_size mesh <path>                 a mesh file (first component)
// options:
//   --bits 24,53,64,113,128,256,512,1024   precisions; 53 = double, 64 = long double,
//                          113 = float128, anything else = MPFR at that many bits. The largest is
//                          the reference Ω_ref for the rounding errors.
//   --csv FILE             append one CSV row per precision (header written if FILE is empty)
//   --omega-out FILE       write Ω_ref (60 digits) for the next, finer mesh of the same family
//   --omega-prev FILE      Ω_ref of the previous, coarser mesh: the discretisation error of a
//                          surface without a known exact value is max|Ω_ref − Ω_prev| / max|Ω_ref|
//                          (reported only when < 0.1, i.e. both meshes got the same basis)
//   --pipeline library|local   library: pm::compute_period_matrices<T> with SolverKind::refine
//                          for T != double (needs the factory to provide refine); local: the
//                          same steps here (geometry, Laplacian, RefinementSolver<T> built
//                          directly, harmonic forms, H, W, energy and gwy methods). Default:
//                          library when the factory provides refine, else local.
//   --label NAME           the CSV's surface column (default: torus / genus<g> / file name)
//
// Per precision T: squared lengths at T from the exact input (pm::squared_lengths<T>), the
// pipeline at T (double: SolverKind::automatic, i.e. CHOLMOD above 20k vertices; T != double:
// mixed-precision refinement on a double factor). The symplectic basis is computed once (it is
// integer). "seconds" is the process CPU time of the pipeline at T (the machine is shared; the
// wall time is printed in the log too). Then, at high precision:
//   rounding_error       max_ij |Ω_T − Ω_ref|_ij / max_ij |Ω_ref|_ij (complex moduli), same mesh
//   discretisation_error torus: |τ_ref − i/√3| (exact modulus for R = 2, r = 1), τ_ref taken in
//                        the (parallel, meridian) basis by an SL(2,Z) reduction;
//                        genus g: max|Ω_ref − Ω_prev| / max|Ω_ref| (successive refinements), or nan;
//                        mesh: nan (the log prints the energy/gwy method gap as a proxy)
//   kappa_laplacian      PeriodResult::condition_estimate (λmax/λmin of the pinned Laplacian,
//                        power and inverse iteration, in double)
//   kappa_extraction     ‖Qn‖₂‖Qn⁻¹‖₂ of Qn = pm::symplectic_gram(H_ref)
//   sensitivity          max over 8 seeded random symmetric δH of
//                        (max|δΩ| / max|Ω|) / (max|δH| / max|H|) for Ω = period_energy(H), at
//                        256 bits with |δH| = 1e-40 |H| (a relative condition number of H ↦ Ω)
#include "topology/symplectic.hpp"

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "core/complex.hpp"
#include "core/error.hpp"
#include "extrapolate/extrapolate.hpp"
#include "forms/geometry.hpp"
#include "forms/harmonic.hpp"
#include "forms/wedge.hpp"
#include "generate/reference_surfaces.hpp"
#include "mesh/load.hpp"
#include "period/period_matrix.hpp"
#include "solve/refine_solver.hpp"
#include "solve/scalar.hpp"
#include "solve/solver.hpp"

namespace {

using pm::Mpfr;

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/// Decimal digits that represent a `bits`-bit binary number to well below its own rounding.
int text_digits(int bits) { return static_cast<int>(std::ceil(bits * 0.30103)) + 6; }

/// A g×g complex matrix as decimal text (row-major), so precisions can be compared later at a
/// common, higher MPFR precision.
struct OmegaText {
  int g = 0;
  std::vector<std::string> re, im;
};

template <class T>
OmegaText omega_text(const pm::PeriodMatrix<T>& omega, int digits) {
  OmegaText out;
  out.g = static_cast<int>(omega.re.rows());
  for (int i = 0; i < out.g; ++i)
    for (int j = 0; j < out.g; ++j) {
      out.re.push_back(pm::to_decimal(T(omega.re(i, j)), digits));
      out.im.push_back(pm::to_decimal(T(omega.im(i, j)), digits));
    }
  return out;
}

/// What one precision produced.
struct PrecisionRun {
  int bits = 0;           ///< as requested (53, 64, 113 or MPFR bits)
  int effective_bits = 0; ///< MPFR: what set_mpfr_precision_bits gave
  bool ok = false;
  std::string failure;    ///< error code and message when !ok
  OmegaText energy, gwy;
  std::vector<std::string> H;  ///< 2g×2g, row-major
  double cpu = 0, wall = 0;
  pm::SolveReport solve;
  int negative_weights = 0;
};

struct Config {
  bool library_pipeline = false;
};

/// Harmonic forms with RefinementSolver<T> (T != double) or the automatic double solver, exactly
/// the steps of pm::harmonic_projection (used when the factory does not provide refine yet).
template <class T>
pm::DenseMatrixT<T> local_harmonic_forms(const pm::Complex& complex, const pm::Geometry<T>& geometry,
                                         const std::vector<std::vector<std::int64_t>>& cochains,
                                         pm::SolveReport& report) {
  const int E = complex.num_edges();
  pm::DenseMatrixT<T> forms = pm::cochains_to_matrix<T>(cochains, E);
  pm::WeightedLaplacian<T> L = pm::make_laplacian(complex, geometry, 0);
  std::unique_ptr<pm::SpdSolver<T>> solver;
  if constexpr (std::is_same_v<T, double>)
    solver = pm::make_spd_solver<double>(pm::SolverOptions{}, complex.num_vertices);
  else
    solver = std::make_unique<pm::RefinementSolver<T>>(pm::SolverOptions{});
  solver->factor(L);
  pm::DenseMatrixT<T> rhs = -pm::weighted_divergence<T>(complex, geometry.weight, forms);
  pm::DenseMatrixT<T> potentials = solver->solve(rhs);
  for (int e = 0; e < E; ++e) {
    int u = complex.edge_tail(e), v = complex.edge_head(e);
    for (Eigen::Index k = 0; k < forms.cols(); ++k) forms(e, k) += potentials(v, k) - potentials(u, k);
  }
  report = solver->report();
  return forms;
}

template <class T>
PrecisionRun run_precision(const pm::Surface& surface, const pm::SymplecticBasis& basis, int bits,
                           const Config& config) {
  PrecisionRun run;
  run.bits = bits;
  run.effective_bits = bits;
  if constexpr (std::is_same_v<T, Mpfr>) run.effective_bits = pm::set_mpfr_precision_bits(bits);
  const int digits = text_digits(run.effective_bits);
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_seconds();
  try {
    std::vector<T> sq = pm::squared_lengths<T>(surface);
    pm::PmMatrix<T> H, W;
    pm::PeriodMatrix<T> energy, gwy;
    if (config.library_pipeline) {
      pm::PeriodOptions options;
      options.harmonic.estimate_condition = false;  // measured once, in double, untimed
      if constexpr (!std::is_same_v<T, double>) options.harmonic.solver.kind = pm::SolverKind::refine;
      pm::PeriodResult<T> result =
          pm::compute_period_matrices<T>(surface.complex, sq, basis.dual_cochains, options);
      H = result.H;
      energy = result.method("energy").omega;
      gwy = result.method("gwy").omega;
      run.solve = result.solve;
      run.negative_weights = result.negative_weights;
    } else {
      pm::Geometry<T> geometry = pm::compute_geometry<T>(surface.complex, sq);
      run.negative_weights = geometry.negative_weights;
      pm::DenseMatrixT<T> forms = local_harmonic_forms<T>(surface.complex, geometry, basis.dual_cochains, run.solve);
      H = pm::energy_matrix<T>(geometry.weight, forms);
      W = pm::wedge_matrix<T>(surface.complex, forms);
      energy = pm::evaluate_method<T>("energy", H, W).omega;
      gwy = pm::evaluate_method<T>("gwy", H, W).omega;
    }
    run.cpu = process_cpu_seconds() - cpu0;
    run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    run.energy = omega_text(energy, digits);
    run.gwy = omega_text(gwy, digits);
    for (int i = 0; i < H.rows(); ++i)
      for (int j = 0; j < H.cols(); ++j) run.H.push_back(pm::to_decimal(T(H(i, j)), digits));
    run.ok = true;
  } catch (const pm::Error& e) {
    run.cpu = process_cpu_seconds() - cpu0;
    run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    run.failure = std::string(pm::error_code_name(e.code())) + ": " + e.what() +
                  (e.element().empty() ? "" : " (" + e.element() + ")");
  }
  return run;
}

PrecisionRun run_bits(const pm::Surface& surface, const pm::SymplecticBasis& basis, int bits,
                      const Config& config) {
  if (bits == 53) return run_precision<double>(surface, basis, bits, config);
  if (bits == 64) return run_precision<long double>(surface, basis, bits, config);
  if (bits == 113) return run_precision<pm::Float128>(surface, basis, bits, config);
  return run_precision<Mpfr>(surface, basis, bits, config);
}

// ---- high-precision comparisons (all at the current MPFR precision) -------------------------

using MpMatrix = pm::PmMatrix<Mpfr>;

pm::PeriodMatrix<Mpfr> parse_omega(const OmegaText& text) {
  pm::PeriodMatrix<Mpfr> omega{MpMatrix(text.g, text.g), MpMatrix(text.g, text.g)};
  for (int i = 0; i < text.g; ++i)
    for (int j = 0; j < text.g; ++j) {
      omega.re(i, j) = pm::parse_scalar<Mpfr>(text.re[i * text.g + j]);
      omega.im(i, j) = pm::parse_scalar<Mpfr>(text.im[i * text.g + j]);
    }
  return omega;
}

MpMatrix parse_square(const std::vector<std::string>& text) {
  const int n = static_cast<int>(std::lround(std::sqrt(double(text.size()))));
  MpMatrix m(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m(i, j) = pm::parse_scalar<Mpfr>(text[i * n + j]);
  return m;
}

/// max_ij |A_ij − B_ij| with complex moduli: the library's measure (also `periodmatrix study`'s).
Mpfr max_modulus_difference(const pm::PeriodMatrix<Mpfr>& a, const pm::PeriodMatrix<Mpfr>& b) {
  return pm::max_entry_difference<Mpfr>(pm::ComplexMatrix<Mpfr>{a.re, a.im}, pm::ComplexMatrix<Mpfr>{b.re, b.im});
}

/// max_ij |A_ij| with complex moduli.
Mpfr max_modulus(const pm::PeriodMatrix<Mpfr>& a) {
  return max_modulus_difference(a, {MpMatrix::Zero(a.re.rows(), a.re.cols()), MpMatrix::Zero(a.re.rows(), a.re.cols())});
}

Mpfr max_abs(const MpMatrix& a) {
  Mpfr m = 0;
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j)
      if (pm::abs_s(Mpfr(a(i, j))) > m) m = pm::abs_s(Mpfr(a(i, j)));
  return m;
}

/// max|A − B| / max|B|.
double relative_difference(const pm::PeriodMatrix<Mpfr>& a, const pm::PeriodMatrix<Mpfr>& b) {
  return pm::to_double(Mpfr(max_modulus_difference(a, b) / max_modulus(b)));
}

/// The relative sensitivity of H ↦ period_energy(H): max over `samples` seeded symmetric δH.
double extraction_sensitivity(const MpMatrix& H, int samples) {
  const pm::PeriodMatrix<Mpfr> omega = pm::period_energy<Mpfr>(H);
  const Mpfr omega_max = max_modulus(omega), h_max = max_abs(H);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;  // fixed seed, splitmix64
  auto next_unit = [&state]() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return double(z >> 11) * 0x1.0p-53 * 2.0 - 1.0;  // uniform in [-1, 1)
  };
  double worst = 0;
  const Mpfr scale = h_max * pm::parse_scalar<Mpfr>("1e-40");
  for (int s = 0; s < samples; ++s) {
    MpMatrix dH(H.rows(), H.cols());
    for (int i = 0; i < H.rows(); ++i)
      for (int j = i; j < H.cols(); ++j) {
        dH(i, j) = scale * Mpfr(next_unit());
        dH(j, i) = dH(i, j);
      }
    MpMatrix perturbed = H + dH;
    pm::PeriodMatrix<Mpfr> moved = pm::period_energy<Mpfr>(perturbed);
    double ratio = pm::to_double(Mpfr((max_modulus_difference(moved, omega) / omega_max) / (max_abs(dH) / h_max)));
    if (ratio > worst) worst = ratio;
  }
  return worst;
}

/// ‖Qn‖₂‖Qn⁻¹‖₂ for the SPD Qn = symplectic_gram(H).
double extraction_condition(const MpMatrix& H) {
  MpMatrix Q = pm::symplectic_gram<Mpfr>(H);
  Eigen::MatrixXd Qd(Q.rows(), Q.cols());
  for (int i = 0; i < Q.rows(); ++i)
    for (int j = 0; j < Q.cols(); ++j) Qd(i, j) = pm::to_double(Mpfr(Q(i, j)));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Qd);
  return eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
}

void write_omega_file(const std::string& path, const OmegaText& omega) {
  std::ofstream out(path);
  out << omega.g << "\n";
  for (std::size_t k = 0; k < omega.re.size(); ++k) out << omega.re[k] << " " << omega.im[k] << "\n";
}

bool read_omega_file(const std::string& path, OmegaText& omega) {
  std::ifstream in(path);
  if (!in || !(in >> omega.g)) return false;
  omega.re.assign(omega.g * omega.g, "");
  omega.im.assign(omega.g * omega.g, "");
  for (int k = 0; k < omega.g * omega.g; ++k)
    if (!(in >> omega.re[k] >> omega.im[k])) return false;
  return true;
}

std::vector<int> parse_bits(const std::string& list) {
  std::vector<int> bits;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) bits.push_back(std::stoi(item));
  return bits;
}

std::string sci(double x) {
  if (!std::isfinite(x)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4e", x);
  return buf;
}

int usage() {
  std::fprintf(stderr,
               "usage: bench_precision_vs_size torus <n_v> | genus <g> <res> | mesh <path>\n"
               "       [--bits 24,53,...] [--csv FILE] [--omega-out FILE] [--omega-prev FILE]\n"
               "       [--pipeline library|local] [--label NAME]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string kind = argv[1];
  int arg = 2;
  pm::Surface surface;
  std::string label;
  bool torus = false;
  try {
    if (kind == "torus") {
      const int n_v = std::atoi(argv[arg++]);
      surface = pm::torus_of_revolution(2.0, 1.0, 2 * n_v, n_v);
      label = "torus";
      torus = true;
    } else if (kind == "genus") {
      if (argc < 4) return usage();
      const int g = std::atoi(argv[arg++]);
      const int res = std::atoi(argv[arg++]);
      surface = pm::genus_surface(g, res);
      label = "genus" + std::to_string(g);
    } else if (kind == "mesh") {
      const std::string path = argv[arg++];
      std::ifstream probe(path);
      if (!probe) {
        std::printf("skipped: %s is absent\n", path.c_str());
        return 0;
      }
      surface = pm::load_surfaces(path).at(0);
      label = path.substr(path.find_last_of('/') + 1);
    } else {
      return usage();
    }
  } catch (const pm::Error& e) {
    std::fprintf(stderr, "cannot build the surface: %s\n", e.what());
    return 1;
  }
  std::vector<int> bits = {24, 53, 64, 113, 128, 256, 512, 1024};
  std::string csv_path, omega_out, omega_prev, pipeline = "auto";
  for (; arg < argc; ++arg) {
    std::string a = argv[arg];
    if (arg + 1 >= argc) return usage();
    if (a == "--bits") bits = parse_bits(argv[++arg]);
    else if (a == "--csv") csv_path = argv[++arg];
    else if (a == "--omega-out") omega_out = argv[++arg];
    else if (a == "--omega-prev") omega_prev = argv[++arg];
    else if (a == "--pipeline") pipeline = argv[++arg];
    else if (a == "--label") label = argv[++arg];
    else return usage();
  }
  int reference_bits = 0;
  for (int b : bits) reference_bits = std::max(reference_bits, b);

  Config config;
  if (pipeline == "library") {
    config.library_pipeline = true;
  } else if (pipeline == "auto") {
    try {  // does the factory provide the refinement solver?
      pm::SolverOptions probe;
      probe.kind = pm::SolverKind::refine;
      config.library_pipeline = pm::make_spd_solver<pm::Float128>(probe, 4) != nullptr;
    } catch (const pm::Error&) {
      config.library_pipeline = false;
    }
  }
  const pm::Complex& complex = surface.complex;
  const int faces = complex.num_faces();
  std::printf("surface=%s V=%d E=%d F=%d genus=%d pipeline=%s\n", label.c_str(), complex.num_vertices,
              complex.num_edges(), faces, (2 - complex.euler_characteristic()) / 2,
              config.library_pipeline ? "library" : "local");
  std::fflush(stdout);

  // The symplectic basis, once (integer, independent of the precision).
  std::vector<double> lengths = surface.squared_lengths_double();
  for (double& l : lengths) l = std::sqrt(l);
  const double basis_cpu0 = process_cpu_seconds();
  const pm::SymplecticBasis basis = pm::compute_symplectic_basis(complex, lengths);
  std::printf("basis_cpu=%.3f\n", process_cpu_seconds() - basis_cpu0);

  // κ of the Laplacian, once, in double (untimed).
  double kappa_laplacian = std::nan("");
  {
    pm::HarmonicOptions options;
    options.estimate_condition = true;
    std::vector<double> sq = pm::squared_lengths<double>(surface);
    pm::Geometry<double> geometry = pm::compute_geometry<double>(complex, sq);
    pm::HarmonicForms<double> hf = pm::harmonic_projection<double>(complex, geometry, basis.dual_cochains, options);
    kappa_laplacian = hf.condition_estimate;
    std::printf("kappa_laplacian=%.4e lambda_min=%.4e lambda_max=%.4e negative_weights=%d\n",
                kappa_laplacian, hf.lambda_min, hf.lambda_max, geometry.negative_weights);
  }

  std::vector<PrecisionRun> runs;
  for (int b : bits) {
    runs.push_back(run_bits(surface, basis, b, config));
    const PrecisionRun& r = runs.back();
    std::printf("bits=%d effective=%d ok=%d cpu=%.3f wall=%.3f method=%s iterations=%d residual=%.3e%s%s\n",
                r.bits, r.effective_bits, r.ok ? 1 : 0, r.cpu, r.wall, r.solve.method.c_str(),
                r.solve.iterations, r.solve.relative_residual,
                r.solve.note.empty() ? "" : " note=", r.solve.note.c_str());
    if (!r.ok) std::printf("  failure: %s\n", r.failure.c_str());
    std::fflush(stdout);
  }
  const PrecisionRun* reference = nullptr;
  for (const PrecisionRun& r : runs)
    if (r.ok && r.bits == reference_bits) reference = &r;
  if (!reference) {
    std::printf("no reference result at %d bits\n", reference_bits);
    return 1;
  }

  // Comparisons at more than the reference precision.
  pm::set_mpfr_precision_bits(reference_bits + 64);
  const pm::PeriodMatrix<Mpfr> omega_ref = parse_omega(reference->energy);
  double discretisation = std::nan("");
  if (torus) {
    // Exact τ = i r / sqrt(R² − r²) = i / sqrt 3 in the basis (parallel, meridian); the greedy
    // basis may be another one, τ_ref = γ·τ. Reduce τ_ref to the fundamental domain (γ' τ_ref,
    // reduced τ_exact = S τ_exact = i sqrt 3) and map back by S⁻¹: z = −1 / (γ' τ_ref) is τ_ref
    // seen in the (parallel, meridian) basis, compared with i / sqrt 3.
    Mpfr x = omega_ref.re(0, 0), y = omega_ref.im(0, 0);
    for (int step = 0; step < 200; ++step) {
      Mpfr shift = boost::multiprecision::round(x);
      x -= shift;
      Mpfr norm = x * x + y * y;
      if (norm >= 1) break;
      x = -x / norm;
      y = y / norm;
    }
    Mpfr norm = x * x + y * y;
    Mpfr zx = -x / norm, zy = y / norm;  // −1/(x + iy)
    Mpfr dx = zx, dy = zy - Mpfr(1) / pm::sqrt_s(Mpfr(3));
    discretisation = pm::to_double(Mpfr(pm::sqrt_s(Mpfr(dx * dx + dy * dy))));
    std::printf("tau_ref=%s + %s i  in the (parallel, meridian) basis: %s + %s i\n",
                pm::to_decimal(Mpfr(omega_ref.re(0, 0)), 20).c_str(),
                pm::to_decimal(Mpfr(omega_ref.im(0, 0)), 20).c_str(), pm::to_decimal(zx, 20).c_str(),
                pm::to_decimal(zy, 20).c_str());
  } else if (!omega_prev.empty()) {
    OmegaText prev_text;
    if (read_omega_file(omega_prev, prev_text) && prev_text.g == reference->energy.g) {
      // Successive meshes of genus_surface get their greedy bases from the same construction;
      // a relative difference far below 1 shows they are the same basis (a different
      // symplectic basis moves Ω by O(1)). Otherwise nothing is reported.
      const double diff = relative_difference(omega_ref, parse_omega(prev_text));
      std::printf("successive_rel_diff=%.4e\n", diff);
      if (diff < 0.1) discretisation = diff;
      else std::printf("  the previous mesh's basis differs: no successive-refinement error\n");
    } else {
      std::printf("no usable previous Ω in %s\n", omega_prev.c_str());
    }
  }
  const double method_gap = relative_difference(parse_omega(reference->gwy), omega_ref);
  std::printf("method_gap_energy_gwy=%.4e\n", method_gap);

  const MpMatrix H_ref = parse_square(reference->H);
  const double kappa_extraction = extraction_condition(H_ref);
  double sensitivity;
  {
    pm::set_mpfr_precision_bits(256);
    MpMatrix H256 = parse_square(reference->H);
    sensitivity = extraction_sensitivity(H256, 8);
    pm::set_mpfr_precision_bits(reference_bits + 64);
  }
  std::printf("kappa_extraction=%.4e sensitivity=%.4e\n", kappa_extraction, sensitivity);

  const PrecisionRun *run256 = nullptr, *run512 = nullptr, *run53 = nullptr;
  for (const PrecisionRun& r : runs) {
    if (!r.ok) continue;
    if (r.bits == 256) run256 = &r;
    if (r.bits == 512) run512 = &r;
    if (r.bits == 53) run53 = &r;
  }
  if (run256 && run512) {
    double rel = relative_difference(parse_omega(run256->energy), parse_omega(run512->energy));
    std::printf("agreement_256_512_digits=%.2f\n", rel > 0 ? -std::log10(rel) : 999.0);
  }
  if (run256 && run53)
    std::printf("cost_ratio_256_over_double=%.2f (cpu %.3f / %.3f)\n", run256->cpu / run53->cpu,
                run256->cpu, run53->cpu);

  std::ostringstream rows;
  for (const PrecisionRun& r : runs) {
    double rounding = std::nan("");
    if (r.ok && &r != reference) rounding = relative_difference(parse_omega(r.energy), omega_ref);
    std::printf("row bits=%d rounding_error=%s\n", r.bits, sci(rounding).c_str());
    rows << label << "," << faces << "," << r.bits << "," << sci(rounding) << "," << sci(discretisation)
         << "," << sci(kappa_laplacian) << "," << sci(kappa_extraction) << "," << sci(sensitivity) << ","
         << (r.ok ? sci(r.cpu) : "nan") << "\n";
  }
  if (!csv_path.empty()) {
    bool empty = true;
    {
      std::ifstream in(csv_path);
      empty = !in || in.peek() == std::ifstream::traits_type::eof();
    }
    std::ofstream out(csv_path, std::ios::app);
    if (empty)
      out << "surface,faces,bits,rounding_error,discretisation_error,kappa_laplacian,kappa_extraction,"
             "sensitivity,seconds\n";
    out << rows.str();
  }
  if (!omega_out.empty()) {
    OmegaText saved = reference->energy;
    pm::set_mpfr_precision_bits(reference_bits);
    for (auto& s : saved.re) s = pm::to_decimal(pm::parse_scalar<Mpfr>(s), 60);
    for (auto& s : saved.im) s = pm::to_decimal(pm::parse_scalar<Mpfr>(s), 60);
    write_omega_file(omega_out, saved);
  }
  std::printf("%s", rows.str().c_str());
  return 0;
}
