// periodmatrix study: the conditioning study of bench/precision_vs_size on a user's own mesh.
// Levels 0..K are midpoint subdivisions of MESH (the same polyhedral surface, finer forms). At each
// level and precision p, Ω is computed by pm::analyze at p bits and at 2p bits; the rounding error
// of p is their distance. The discretisation error of each level is estimated from the levels
// themselves (pm::extrapolate: change to the next level, distance to the extrapolated limit). Every
// distance is max_ij |ΔΩ_ij| in the finest level's symplectic basis (pm::max_entry_difference).
// The criterion "53 bits stop being enough" and why the 2p-bit run measures the rounding error:
// proofs/precision.md §7.
#include "cmd_study.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cmd_args.hpp"
#include <periodmatrix/periodmatrix.hpp>

#include "extrapolate/extrapolate.hpp"
#include "generate/subdivide.hpp"
#include "reduce/compare.hpp"
#include "reduce/symplectic.hpp"

extern char** environ;

namespace pm::cli {
namespace {

const char* kStudyUsage = R"(usage: periodmatrix study MESH [--precisions 24,53,64,113,256] [--levels K] --out DIR [--quiet]

The conditioning study on your own mesh: how the rounding error of the period matrix at each precision
compares with the discretisation error, as the mesh is refined by midpoint subdivision.

  --precisions LIST   comma-separated precisions; a number p (24..2048) is MPFR with at least p bits
                      (so "53" is 53-bit arithmetic throughout, the same solver path as every other p;
                      the CSV's effective_bits says what MPFR ran, e.g. 55 for 53), or double,
                      long-double, float128 (the hardware types). Default 24,53,64,113,256.
  --levels K          levels 0..K: MESH and its K midpoint subdivisions (4x the faces each), 1..6;
                      default 2. Cost: every level runs each precision and its 2p reference.
  --out DIR           writes DIR/study.csv, DIR/study.gp and DIR/study.png (gnuplot); created if absent
  --quiet             no progress line per run on stderr

Rounding error of p at level k: max_ij |Omega_p - Omega_2p| (the same mesh at twice the bits, MPFR).
Discretisation error of level k: max_ij |Omega_k - Omega_*|, Omega_* the Richardson limit of the levels
(pm::extrapolate, 3 or more levels), else the change to the next level max_ij |Omega_k - Omega_k+1|.
Both in the finest level's symplectic basis. The last line says at which size 53 bits stop being enough
(the rounding error of 53 bits exceeds the discretisation error; proofs/precision.md section 7).
)";

/// One entry of --precisions and its reference at twice the bits.
struct StudyPrecision {
  std::string name;  ///< as typed
  Precision precision, reference;
};

std::vector<StudyPrecision> parse_precision_list(const std::string& list) {
  std::vector<StudyPrecision> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) throw Error(ErrorCode::usage, "--precisions: empty entry", list);
    StudyPrecision p{item, parse_precision(item), {}};
    if (p.precision.kind == Precision::Kind::exact)
      throw Error(ErrorCode::unsupported_precision, "--precisions: the study is about rounding; exact has none", item);
    if (2 * p.precision.bits > 4096)
      throw Error(ErrorCode::unsupported_precision, "--precisions: at most 2048 bits (the reference runs at twice the bits)", item);
    p.reference = parse_precision(std::to_string(2 * p.precision.bits));
    for (const StudyPrecision& q : out)
      if (q.precision == p.precision) throw Error(ErrorCode::usage, "--precisions: listed twice", item);
    out.push_back(p);
    if (out.size() > 16) throw Error(ErrorCode::usage, "--precisions: at most 16 entries", list);
  }
  if (out.empty()) throw Error(ErrorCode::usage, "--precisions: no precision", list);
  std::stable_sort(out.begin(), out.end(), [](const StudyPrecision& a, const StudyPrecision& b) {
    return a.precision.bits < b.precision.bits;
  });
  return out;
}

/// One analyze() at one precision on one level.
struct StudyRun {
  bool ok = false;
  std::string status = "ok";  ///< "ok" or the error code's name
  int effective_bits = 0;
  PeriodMatrixText omega;
  std::vector<std::vector<std::int64_t>> cycles;
  double kappa = std::nan(""), seconds = 0;
};

StudyRun run_at(const Surface& surface, const Precision& precision) {
  StudyRun run;
  AnalysisOptions options;
  options.precision = precision;
  options.error_estimate = false;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const Analysis analysis = analyze(surface, options);
    const MethodPeriods& energy = analysis.method_result(Method::energy);
    run.effective_bits = energy.working.bits;
    run.omega.re = energy.decimal.re;
    run.omega.im = energy.decimal.im;
    run.cycles = analysis.cycles;
    run.kappa = energy.diagnostics.laplacian_condition_estimate;
    run.ok = true;
  } catch (const Error& e) {
    if (e.code() != ErrorCode::numerical_failure && e.code() != ErrorCode::unsupported_precision) throw;
    run.status = error_code_name(e.code());  // a precision too low for this mesh: a result of the study
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

std::string sci(double x, int digits = 3) {
  if (!std::isfinite(x)) return "nan";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*e", digits, x);
  return buf;
}

/// A CSV row of the study (one per level and precision).
struct StudyRow {
  int level = 0;
  long long faces = 0;
  std::string precision, status;
  int bits = 0, effective_bits = 0, reference_bits = 0;
  double rounding = std::nan(""), step = std::nan(""), limit = std::nan(""), discretisation = std::nan("");
  double kappa = std::nan(""), seconds = 0, reference_seconds = 0;
  bool ok() const { return status == "ok"; }
};

/// gnuplot string literal in single quotes ('' is a quote).
std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string plot_script(const std::string& dir, const std::string& mesh, const std::vector<StudyPrecision>& precisions) {
  const std::string csv = gp_quote((std::filesystem::path(dir) / "study.csv").string());
  std::ostringstream gp;
  gp << "# periodmatrix study: rounding error per precision against faces, discretisation overlaid.\n"
     << "set datafile separator ','\nset datafile missing 'nan'\n"
     << "set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,11'\n"
     << "set output " << gp_quote((std::filesystem::path(dir) / "study.png").string()) << "\n"
     << "set logscale xy\nset grid\nset key below horizontal maxrows 4\nset format y '10^{%L}'\nset format x '10^{%L}'\n"
     << "set title " << gp_quote("periodmatrix study: " + mesh) << " noenhanced\n"
     << "set xlabel 'faces (midpoint subdivision levels)'\n"
     << "set ylabel 'max_{ij} |ΔΩ_{ij}| (finest level''s basis)'\n"
     << "col(name, c) = (strcol(3) eq name) ? column(c) : NaN\n"
     << "plot ";
  // Rows are grouped by precision (levels in order), so each line joins one precision's levels.
  for (const StudyPrecision& p : precisions)
    gp << csv << " using 2:(col(" << gp_quote(p.name) << ", 7)) with linespoints lw 1.5 title "
       << gp_quote(p.name + (p.precision.kind == Precision::Kind::mpfr ? " bits" : "") + ": rounding vs " +
                   std::to_string(p.reference.bits) + " bits")
       << ", \\\n     ";
  const std::string first = gp_quote(precisions.front().name);
  gp << csv << " using 2:(col(" << first << ", 9)) with linespoints lw 3 lc rgb 'black' dt 2 pt 7 "
     << "title 'discretisation |Ω_k − Ω_*| (extrapolated limit)', \\\n     "
     << csv << " using 2:(col(" << first << ", 8)) with linespoints lw 1.5 lc rgb 'gray40' dt 3 pt 6 "
     << "title 'change to the next level |Ω_k − Ω_{k+1}|'\n";
  return gp.str();
}

/// Runs `gnuplot SCRIPT` (no shell); Error(io) when it cannot run or fails.
void run_gnuplot(const std::string& script) {
  std::vector<char*> argv = {const_cast<char*>("gnuplot"), const_cast<char*>(script.c_str()), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv.data(), environ) != 0)
    throw Error(ErrorCode::io, "cannot run gnuplot for the plot (Debian package gnuplot-nox; the CSV is written)", script);
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error(ErrorCode::io, "gnuplot failed on the plot script (the CSV is written)", script);
}

/// Where the precision `name` (`who` in the text) stops being enough, or that it stays enough
/// (levels in order; proofs/precision.md §7).
std::string verdict(const std::vector<StudyRow>& rows, const std::string& name, const std::string& who) {
  const StudyRow* last = nullptr;
  for (const StudyRow& r : rows) {
    if (r.precision != name) continue;
    const std::string where = " at level " + std::to_string(r.level) + " (" + std::to_string(r.faces) + " faces)";
    if (!r.ok()) return who + " stops being enough for this mesh" + where + ": the run failed (" + r.status + ").";
    if (!std::isfinite(r.discretisation)) continue;
    if (!(r.rounding <= r.discretisation))
      return who + " stops being enough for this mesh" + where + ": its rounding error " + sci(r.rounding, 2) +
             " exceeds the discretisation error " + sci(r.discretisation, 2) + ".";
    last = &r;
  }
  if (!last) return "No level has a discretisation estimate, so this study cannot say whether " + who + " is enough.";
  const double ratio = last->discretisation / std::max(last->rounding, 1e-300);
  // The trends per level (least squares of log10 over the levels): a heuristic, not a bound.
  auto slope = [&](double StudyRow::*field) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const StudyRow& r : rows)
      if (r.precision == name && std::isfinite(r.*field) && r.*field > 0) {
        const double x = r.level, y = std::log10(r.*field);
        n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
      }
    return n >= 2 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : std::nan("");
  };
  const double se = slope(&StudyRow::rounding), sd = slope(&StudyRow::discretisation);
  std::string trend;
  if (std::isfinite(se) && std::isfinite(sd)) {
    trend = "; per level the rounding error changes by a factor " + sci(std::pow(10.0, se), 1) +
            " and the discretisation error by " + sci(std::pow(10.0, sd), 1);
    if (se > sd)
      trend += ", so at these trends they would meet near " +
               sci(double(last->faces) * std::pow(4.0, std::log10(ratio) / (se - sd)), 0) + " faces";
    else
      trend += ", so at these trends they do not meet";
  }
  const bool finest = &*std::find_if(rows.rbegin(), rows.rend(), [&](const StudyRow& r) { return r.precision == name; }) == last;
  return who + " stays enough for this mesh up to " +
         std::string(finest ? "the largest size tried, " : "the largest size with a discretisation estimate, ") +
         std::to_string(last->faces) + " faces (level " + std::to_string(last->level) + "): its rounding error " +
         sci(last->rounding, 2) + " is " + sci(ratio, 1) + " times below the discretisation error " +
         sci(last->discretisation, 2) + trend + ".";
}

}  // namespace

int cmd_study(int argc, char** argv) {
  CmdArgs a = parse_cmd_args(argc, argv, {"--quiet", "--help"}, {"--precisions", "--levels", "--out"});
  if (a.has("--help")) {
    std::cout << kStudyUsage;
    return 0;
  }
  if (a.positional.size() != 1) throw Error(ErrorCode::usage, "study needs one MESH (periodmatrix study --help)");
  if (!a.has("--out") || a.get("--out").empty()) throw Error(ErrorCode::usage, "study needs --out DIR (periodmatrix study --help)");
  const std::vector<StudyPrecision> precisions = parse_precision_list(a.get("--precisions", "24,53,64,113,256"));
  const long long levels = a.integer("--levels", 2);
  if (levels < 1 || levels > 6) throw Error(ErrorCode::usage, "--levels must be in [1, 6]", a.get("--levels"));
  const bool quiet = a.has("--quiet");
  const std::string mesh = a.positional[0], dir = a.get("--out");

  // The output directory first: an unwritable DIR fails before any computation.
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string csv_path = (std::filesystem::path(dir) / "study.csv").string();
  {
    std::ofstream probe(csv_path);
    if (!probe) throw Error(ErrorCode::io, "cannot write the study's output directory", dir);
  }

  std::vector<Surface> comps = load_surfaces(mesh);
  if (comps.size() != 1) throw Error(ErrorCode::usage, "study needs a connected mesh (one component)", mesh);
  std::vector<Surface> surfaces = {comps[0]};
  for (long long k = 1; k <= levels; ++k) surfaces.push_back(midpoint_subdivide(surfaces.back()));

  // Every run: runs[k][bits of the Precision and its kind].
  std::vector<std::map<std::pair<int, int>, StudyRun>> runs(surfaces.size());
  auto run_cached = [&](size_t k, const Precision& p) -> const StudyRun& {
    auto key = std::make_pair(static_cast<int>(p.kind), p.bits);
    auto it = runs[k].find(key);
    if (it == runs[k].end()) it = runs[k].emplace(key, run_at(surfaces[k], p)).first;
    return it->second;
  };
  int max_bits = 0;
  for (size_t k = 0; k < surfaces.size(); ++k)
    for (const StudyPrecision& p : precisions) {
      const StudyRun& ref = run_cached(k, p.reference);
      const StudyRun& run = run_cached(k, p.precision);
      if ((ref.ok && ref.omega.genus() == 0) || (run.ok && run.omega.genus() == 0))
        throw Error(ErrorCode::usage, "study needs a non-empty period matrix (genus >= 1, or an open surface whose double has genus >= 1)", mesh);
      max_bits = std::max({max_bits, ref.effective_bits, run.effective_bits});
      if (run.ok && ref.ok && run.cycles != ref.cycles)
        throw Error(ErrorCode::internal, "the symplectic basis changed with the precision", p.name);
      if (!quiet)
        std::fprintf(stderr, "periodmatrix: study: level %zu/%lld (%d faces), %s: %s, %.2f s (reference %d bits: %s, %.2f s)\n", k,
                     levels, surfaces[k].complex.num_faces(), p.name.c_str(), run.status.c_str(), run.seconds,
                     ref.effective_bits, ref.status.c_str(), ref.seconds);
    }
  if (max_bits == 0) throw Error(ErrorCode::numerical_failure, "no run of the study succeeded", mesh);

  // All comparisons well above every working precision.
  MpfrPrecisionScope scope(std::min(4096, max_bits + 64));
  // Each level's most precise successful Ω, into the extrapolation (which also finds each level's
  // transform into the finest level's basis).
  std::vector<ExtrapolationLevel<Mpfr>> chain;
  for (size_t k = 0; k < surfaces.size(); ++k) {
    const StudyRun* best = nullptr;
    for (const auto& [key, run] : runs[k])
      if (run.ok && (!best || run.effective_bits > best->effective_bits)) best = &run;
    if (!best) throw Error(ErrorCode::numerical_failure, "no precision succeeded on a level", "level " + std::to_string(k));
    chain.push_back({"level " + std::to_string(k), surfaces[k].complex.num_faces(), period_matrix_from_text<Mpfr>(best->omega), IntMatrix()});
  }
  ExtrapolationOptions eo;
  if (chain.size() < 3) eo.orders = {2};  // two levels: only the transforms and the change are used
  const ExtrapolationResult<Mpfr> ex = extrapolate<Mpfr>(chain, eo);
  const bool has_limit = chain.size() >= 3;

  std::vector<StudyRow> rows;
  for (const StudyPrecision& p : precisions)
    for (size_t k = 0; k < surfaces.size(); ++k) {
      const StudyRun& run = run_cached(k, p.precision);
      const StudyRun& ref = run_cached(k, p.reference);
      const IntMatrix& M = ex.levels[k].transform;
      StudyRow r;
      r.level = static_cast<int>(k);
      r.faces = surfaces[k].complex.num_faces();
      r.precision = p.name;
      r.bits = p.precision.bits;
      r.effective_bits = run.effective_bits;
      r.reference_bits = ref.effective_bits;
      r.status = run.ok && !ref.ok ? "reference_" + ref.status : run.status;
      if (run.ok && ref.ok)
        r.rounding = to_double(max_entry_difference(apply_symplectic<Mpfr>(M, period_matrix_from_text<Mpfr>(run.omega)),
                                                    apply_symplectic<Mpfr>(M, period_matrix_from_text<Mpfr>(ref.omega))));
      if (k + 1 < surfaces.size()) r.step = to_double(max_entry_difference(ex.levels[k].omega, ex.levels[k + 1].omega));
      if (has_limit) r.limit = to_double(max_entry_difference(ex.levels[k].omega, ex.omega));
      r.discretisation = has_limit ? r.limit : r.step;
      r.kappa = run.ok ? run.kappa : ref.kappa;
      r.seconds = run.seconds;
      r.reference_seconds = ref.seconds;
      rows.push_back(r);
    }

  {
    std::ofstream csv(csv_path);
    csv << "level,faces,precision,bits,effective_bits,reference_bits,rounding_error,step_to_next_level,"
           "distance_to_limit,discretisation_error,kappa_laplacian,seconds,reference_seconds,status\n";
    for (const StudyRow& r : rows)
      csv << r.level << "," << r.faces << "," << r.precision << "," << r.bits << "," << r.effective_bits << ","
          << r.reference_bits << "," << sci(r.rounding) << "," << sci(r.step) << "," << sci(r.limit) << ","
          << sci(r.discretisation) << "," << sci(r.kappa) << "," << sci(r.seconds) << "," << sci(r.reference_seconds)
          << "," << r.status << "\n";
    if (!csv) throw Error(ErrorCode::io, "cannot write", csv_path);
  }
  const std::string gp_path = (std::filesystem::path(dir) / "study.gp").string();
  {
    std::ofstream gp(gp_path);
    gp << plot_script(dir, mesh, precisions);
    if (!gp) throw Error(ErrorCode::io, "cannot write", gp_path);
  }

  // The report: one line per level, then the answer.
  std::cout << "study of " << mesh << ": levels 0.." << levels << " by midpoint subdivision; max_ij |dOmega_ij| in the finest level's basis\n";
  std::printf("%5s  %9s  %9s  %14s", "level", "faces", "kappa", "discretisation");
  for (const StudyPrecision& p : precisions) std::printf("  %10s", p.name.c_str());
  std::printf("\n");
  for (size_t k = 0; k < surfaces.size(); ++k) {
    const StudyRow& head = rows[k];  // the first precision's row of level k
    std::printf("%5zu  %9lld  %9s  %14s", k, head.faces, sci(head.kappa, 2).c_str(), sci(head.discretisation, 2).c_str());
    for (size_t i = 0; i < precisions.size(); ++i) {
      const StudyRow& r = rows[i * surfaces.size() + k];
      std::printf("  %10s", r.ok() ? sci(r.rounding, 2).c_str() : r.status.c_str());
    }
    std::printf("\n");
  }
  std::fflush(stdout);
  if (has_limit)
    std::cout << "extrapolated limit: error estimate " << to_decimal(ex.error_estimate, 3) << ", orders "
              << (ex.orders_estimated ? "estimated" : "given") << "\n";
  for (const auto& w : ex.warnings) std::cout << "warning (extrapolation): " << w << "\n";
  std::cout << "wrote " << csv_path << ", " << gp_path << "\n";
  run_gnuplot(gp_path);
  std::cout << "wrote " << (std::filesystem::path(dir) / "study.png").string() << "\n";
  std::string double_name;
  for (const StudyPrecision& p : precisions)
    if (p.precision.bits == 53 && double_name.empty()) double_name = p.name;
  for (const StudyPrecision& p : precisions)
    if (p.name != double_name)
      std::cout << verdict(rows, p.name, p.name + (p.precision.kind == Precision::Kind::mpfr ? "-bit arithmetic" : "")) << "\n";
  std::cout << (double_name.empty() ? std::string("53 bits (double) were not among --precisions, so this study does not say when double stops being enough.")
                                    : verdict(rows, double_name, "Double (53 bits)"))
            << "\n";
  return 0;
}

}  // namespace pm::cli
