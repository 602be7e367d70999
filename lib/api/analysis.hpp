// periodmatrix: the typed public API. A pipeline from a mesh file to Ω whose every result is a
// value: no JSON below the edge (the JSON module writes and reads it; the CLI and the Python
// bindings are its only callers). Include it through <periodmatrix/periodmatrix.hpp>.
//
// Conventions (proofs/conventions.md): cycles a_1..a_g, b_1..b_g with a_i·b_j = δ_ij,
// intersection matrix J = [[0, I], [−I, 0]] (2g×2g); Ω_ij = ∫_{b_i} φ_j with ∫_{a_i} φ_j = δ_ij,
// so Ω is g×g, symmetric, Im Ω > 0. Every index is in the input file's own 0-based numbering.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/complex.hpp"
#include "core/error.hpp"
#include "mesh/load.hpp"
#include "solve/scalar.hpp"
#include "solve/solver.hpp"

namespace pm {

// ---- options --------------------------------------------------------------------------------

/// The working precision, chosen once at the API/CLI boundary.
struct Precision {
  enum class Kind { float64, long_double, float128, mpfr, exact };
  Kind kind = Kind::float64;
  int bits = 53;  ///< significand bits: 53, 64, 113, the MPFR bits asked for, 0 for exact
  /// "double", "long-double", "float128", "NNN-bit MPFR", "exact" (the JSON "precision" field).
  std::string name() const;
  bool operator==(const Precision&) const = default;
};

/// "double" | "long-double" | "float128" | "exact" | a number of bits 24..4096 (MPFR).
/// Throws Error(unsupported_precision) naming the text otherwise.
Precision parse_precision(std::string_view text);

/// The extraction of Ω from the discrete harmonic forms (proofs/period-matrix.md).
enum class Method {
  energy,        ///< default: Q(Ω) = H # (Jᵀ H⁻¹ J), symmetric, Im Ω > 0, Sp(2g,Z)-covariant
  gwy,           ///< Gu, Wang and Yau (2004), conjugates by eq. 33, normalised on the a-cycles
  gwy_reading2,  ///< the same conjugates, the g a-dual holomorphic forms renormalised
};
inline constexpr Method kAllMethods[] = {Method::energy, Method::gwy, Method::gwy_reading2};
/// "energy" | "gwy" | "gwy_reading2" (the JSON keys).
const char* method_name(Method method);
/// Inverse of method_name; also accepts "gwy-reading2". Throws Error(usage).
Method parse_method(std::string_view text);

/// "auto" | "direct" | "cholmod" | "refine" | "cg" | "simplicial-ldlt"; throws Error(usage).
SolverKind parse_solver(std::string_view text);

struct AnalysisOptions {
  Precision precision;              ///< working precision of the harmonic solves and Ω
  Method method = Method::energy;   ///< the default method: what omega() returns
  SolverOptions solver;             ///< solver.kind: automatic, direct, cholmod, refine, cg
  bool intrinsic_delaunay = false;  ///< flip to the intrinsic Delaunay triangulation first
  bool double_open = true;          ///< open surfaces are doubled; false: Error(open_surface)
  /// User cycles (--cycles): 2g closed vertex walks in the input's numbering (first vertex may be
  /// repeated at the end); empty: the computed canonical basis.
  std::vector<std::vector<std::int64_t>> cycles;
  bool error_estimate = true;  ///< residual-based estimate of the correct digits
  bool verify = false;         ///< recompute at twice the bits, report agreeing digits
  bool certify = false;        ///< rigorous enclosure of diag Im Ω of the polyhedral surface
  bool exact_input = false;    ///< exact precision: parse decimal coordinate text exactly
  int exact_digits = 40;       ///< digits of the decimals in exact mode
  int root_vertex = 0;         ///< base point of the greedy loops (component numbering)
  bool keep_forms = false;     ///< keep H, W, S and the per-edge forms (Analysis::dump)
  /// Threads of the library's own parallel loops and of BLAS: 0 = PM_THREADS (or
  /// OPENBLAS_NUM_THREADS) from the environment, else the hardware concurrency. Results of the
  /// library's own loops do not depend on it (fixed-order reductions).
  int threads = 0;
  /// Pin every library (BLAS included) to one fixed configuration: bit-identical on any machine
  /// with the same binaries, whatever the thread count asked.
  bool deterministic = false;
  /// Called at the end of every stage ("homology", "doubling", "basis", "geometry", "factor",
  /// "solves", "condition", "periods", "error_estimate", "verify", "certify", "exact"; those that
  /// run) with the seconds since analyze() began; empty: silent. Timings::stages holds the same
  /// stages with their durations.
  std::function<void(std::string_view stage, double seconds)> progress;
};

// ---- results --------------------------------------------------------------------------------

/// A g×g complex matrix at the working precision: re and im as MPFR numbers whose precision is
/// `bits` (53 for double, 64 long double, 113 float128, the effective MPFR bits, or the
/// evaluation bits of exact mode). The conversion from the working scalar is exact.
struct WorkingMatrix {
  int bits = 53;
  Eigen::Matrix<Mpfr, Eigen::Dynamic, Eigen::Dynamic> re, im;
};

/// Decimal strings of a g×g complex matrix, every digit of the working precision (what the JSON
/// "period_matrix" holds: re[i][k], im[i][k]).
struct DecimalMatrix {
  std::vector<std::vector<std::string>> re, im;
};

/// The 2g×2g diagnostics of one method (README "Reading the output"), rounded to double.
struct MethodDiagnostics {
  double symmetry_defect = 0;         ///< max |Ω − Ωᵀ| (re and im)
  double lambda_min_im = 0;           ///< smallest eigenvalue of (Y + Yᵀ)/2
  std::vector<double> im_eigenvalues; ///< eigenvalues of (Y + Yᵀ)/2, ascending
  double energy_identity_defect = 0;  ///< max_j |x_jᵀ H x_j − Y_jj| / Y_jj
  double covariance_defect = 0;       ///< max over the fixed Sp(2g,Z) test set
  double bounds_lower_margin = 0;     ///< λmin(Y − lower) (≥ 0 inside the enclosure)
  double bounds_upper_margin = 0;     ///< λmin(upper − Y)
  double s_squared_plus_identity = 0; ///< max |S² + I|, S = W⁻¹H (shared by all methods)
  double wedge_minus_j = 0;           ///< max |W − J|
  double max_harmonic_residual = 0;
  int negative_weights = 0;
  double laplacian_condition_estimate = 0;
  /// The decimal text of the fields above at the working precision, as the JSON prints them (6
  /// significant digits; im_eigenvalues every digit; cond 4 digits). Exponents beyond the range
  /// of double survive here.
  struct Text {
    std::string symmetry_defect, lambda_min_im, energy_identity_defect, covariance_defect;
    std::string bounds_lower_margin, bounds_upper_margin, s_squared_plus_identity, wedge_minus_j;
    std::string max_harmonic_residual, laplacian_condition_estimate;
    std::vector<std::string> im_eigenvalues;
  } text;
  bool present = true;  ///< false in exact mode and for genus 0 (no diagnostics computed)
};

/// One method's Ω: rounded to double, at the working precision, and as decimal strings.
struct MethodPeriods {
  Method method = Method::energy;
  Eigen::MatrixXcd omega;   ///< g×g, rounded to double
  WorkingMatrix working;    ///< g×g at the working precision
  DecimalMatrix decimal;    ///< every digit of the working precision
  MethodDiagnostics diagnostics;
};

/// The Loewner enclosure H_bb⁻¹ ≤ Im Ω_poly ≤ H_aa − H_ab H_bb⁻¹ H_ba (proofs/bounds.md).
struct Bounds {
  Eigen::MatrixXd im_lower, im_upper;  ///< g×g
  double width = 0;                    ///< λmax(upper − lower)
  std::vector<std::vector<std::string>> im_lower_text, im_upper_text;  ///< every digit
  std::string width_text;                                              ///< 6 digits
};

/// The residual-based estimate of the error of the default method's Ω (proofs/error-bounds.md).
struct ErrorEstimateSummary {
  double h_error = 0, omega_error = 0, residual_term = 0, rounding_term = 0;
  double extraction_rounding = 0, lambda2_estimate = 0;
  int correct_digits = 0;  ///< decimal digits of max|Ω| that are correct
  bool exhaustive_sensitivity = true;
  std::string how;
  /// The decimal text at the working precision (3 digits; lambda2 4), as the JSON prints it.
  std::string h_error_text, omega_error_text, residual_term_text, rounding_term_text;
  std::string extraction_rounding_text, lambda2_estimate_text;
};

/// Exact mode (--precision exact): H, W, S as exact rationals "p/q".
struct ExactPeriods {
  std::vector<std::vector<std::string>> H, W, S;
  bool W_equals_J = true;
  int evaluation_bits = 0;  ///< MPFR bits of the decimals evaluated from the exact H
  /// Genus 1: τ in closed form and its decimals.
  bool has_tau = false;
  std::string tau_text, tau_re, tau_im;
  long long factor_nonzeros = 0, max_entry_bits = 0;
};

/// Named tables kept for --dump (AnalysisOptions::keep_forms): "intersection_matrix",
/// "closed_cochains", "H", "W", "S", "harmonic_forms", each a matrix of decimal text.
struct Dump {
  std::vector<std::pair<std::string, std::vector<std::vector<std::string>>>> tables;
};

/// --verify: the same computation at twice the bits.
struct Verification {
  int bits = 0;
  std::string solver;  ///< the solver of the verification run
  /// ("H", d), ("W", d), ("energy_re", d), ("energy_im", d), ("gwy_re", d), ("gwy_im", d):
  /// d = −log10(max|A − A₂| / max|A₂|), 1e9 when identical.
  std::vector<std::pair<std::string, double>> agreeing_digits;
  double min_agreeing_digits = 0;
  std::string statement;
  double seconds = 0;
};

/// Agreeing digits as reported: "all" for d ≥ 1e8 (identical), else d rounded down to a tenth.
std::string agreeing_digits_text(double digits);

/// --certify: rigorous enclosure of diag Im Ω of the polyhedral surface.
struct Certificate {
  int bits = 0;
  std::vector<std::pair<std::string, std::string>> im_diagonal;  ///< [g] (lower, upper), outward-rounded decimals
  std::string statement;
  double seconds = 0;
};

/// What the solver did.
using SolverSummary = SolveReport;

/// One stage's wall-clock seconds (its own duration, not the time since the start).
struct StageTime {
  std::string name;  ///< "read", "validate", "homology", "basis", "geometry", "factor", ...
  double seconds = 0;
};

/// Wall-clock seconds per stage. load_s (reading + validation of the whole file, shared by its
/// components) is set by load_surfaces' caller (the CLI) or 0.
struct Timings {
  double load_s = 0, topology_s = 0, geometry_s = 0, harmonic_s = 0, periods_s = 0, total_s = 0;
  double error_estimate_s = 0, verify_s = 0, certify_s = 0;
  double analyze_s = 0;  ///< wall clock of the whole analyze() call
  /// Every stage in pipeline order: analyze() appends the stages it reports to
  /// AnalysisOptions::progress (their durations sum to analyze_s up to bookkeeping); the CLI puts
  /// the file's "read" and "validate" in front.
  std::vector<StageTime> stages;
};

/// The topology of one connected component (no numerics).
struct Topology {
  int component = 0;  ///< Surface::component: its index in load_surfaces' list
  int vertices = 0, edges = 0, faces = 0, euler_characteristic = 0;
  bool orientable = true;
  int genus = 0;               ///< of the input surface; −1 when non-orientable
  int nonorientable_genus = 0; ///< 2 − χ − boundary_loops when non-orientable, else 0
  int boundary_loops = 0;
  std::vector<std::vector<std::int64_t>> boundary;  ///< each loop's vertices
  std::array<int, 3> betti{0, 0, 0};
  std::array<std::vector<std::string>, 3> torsion;  ///< invariant factors > 1 (decimal integers)
  /// 2g closed vertex walks a_1..a_g, b_1..b_g, first vertex repeated at the end. On a doubled
  /// surface, cycle_sheets[i][k] ∈ {0, 1} is the sheet of cycles[i][k]; otherwise empty.
  std::vector<std::vector<std::int64_t>> cycles;
  std::vector<std::vector<int>> cycle_sheets;
  Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic> intersection_matrix;  ///< 2g×2g
  std::vector<std::string> notes;
};

/// Everything the pipeline computes for one component. Genus 0: empty matrices.
struct Analysis : Topology {
  Precision precision;          ///< as asked
  std::string precision_name;   ///< effective, e.g. "256-bit MPFR" (exactly the bits asked)
  Method default_method = Method::energy;
  /// Doubled open surfaces: the genus of the double, K of its real structure (Re Ω = K/2 in the
  /// adapted basis) and max |Re Ω − K/2| of the default method. double_genus = −1 when closed.
  int double_genus = -1;
  Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic> real_structure_K;
  int real_structure_K_rank_mod2 = 0;
  double max_abs_re_minus_half_K = 0;

  std::vector<MethodPeriods> methods;  ///< energy, gwy, gwy_reading2 (in this order); empty if non-orientable
  std::optional<ExactPeriods> exact;   ///< exact mode only (no bounds, solver, diagnostics then)
  Bounds bounds;
  std::optional<ErrorEstimateSummary> error_estimate;
  std::optional<Verification> verification;
  std::optional<Certificate> certificate;
  SolverSummary solver;
  bool intrinsic_delaunay = false;  ///< as asked (AnalysisOptions::intrinsic_delaunay)
  int flips = 0, negative_weights_input = 0;
  double star_wedge_defect = 0;
  std::string star_wedge_defect_text;  ///< 6 digits at the working precision
  Timings timings;
  std::optional<Dump> dump;  ///< options.keep_forms
  int threads = 1;       ///< threads of the library's loops in this run
  int blas_threads = 1;  ///< threads of the BLAS under CHOLMOD in this run
  bool deterministic = false;  ///< the run was pinned to one fixed configuration (BLAS on one thread)

  /// The default method's Ω rounded to double (g×g; 0×0 for genus 0). Throws
  /// Error(non_orientable) for a non-orientable surface.
  Eigen::MatrixXcd omega() const;
  /// Another method's Ω, rounded to double.
  Eigen::MatrixXcd omega(Method method) const;
  /// At the working precision (WorkingMatrix::bits).
  const WorkingMatrix& omega_working(Method method = Method::energy) const;
  /// Decimal strings, every digit of the working precision.
  const DecimalMatrix& omega_decimal(Method method = Method::energy) const;
  const MethodPeriods& method_result(Method method) const;
  /// Correct decimal digits of the default method's Ω from the error estimate (−1 if none).
  int correct_digits() const;
};

// ---- the pipeline ---------------------------------------------------------------------------

// std::vector<Surface> load_surfaces(const std::string& path, const LoadOptions& options = {})
// is declared in mesh/load.hpp: validated connected components, in the input's numbering.

/// The topology alone: homology with torsion, and for closed orientable surfaces of genus ≥ 1 the
/// canonical symplectic basis (or options.cycles).
Topology topology(const Surface& surface, const AnalysisOptions& options = {});

/// The whole pipeline on one connected component. Non-orientable: the topology only (omega()
/// throws). Open: doubled (Error(open_surface) when !options.double_open). Thread-safe: an MPFR
/// precision of b bits runs at exactly b bits in a per-thread scope (MpfrPrecisionScope), so
/// concurrent calls at different precisions run in parallel, give the bits of sequential calls,
/// and never change the caller's precision.
Analysis analyze(const Surface& surface, const AnalysisOptions& options = {});

}  // namespace pm
