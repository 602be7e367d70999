// periodmatrix study: the precision study (lib/study, proofs/precision.md §7) on a user's mesh:
// the command line, DIR/study.csv, the gnuplot script and plot, the report and its last sentence.
#include "cmd_study.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cmd_args.hpp"
#include <periodmatrix/periodmatrix.hpp>

#include "study/precision_study.hpp"

extern char** environ;

namespace pm::cli {
namespace {

const char* kStudyUsage = R"(usage: periodmatrix study MESH [--precisions 24,53,64,113,256] [--levels K] --out DIR [--quiet]

The conditioning study on your own mesh: how the rounding error of the period matrix at each precision
compares with the discretisation error, as the mesh is refined by midpoint subdivision.

  --precisions LIST   comma-separated precisions; a number p (24..2048) is MPFR at exactly p bits (so
                      "53" is 53-bit arithmetic throughout, on the same solver path as every other p),
                      or double, long-double, float128 (the hardware types). Default 24,53,64,113,256.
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

std::string sci(double x, int digits = 3) {
  if (!std::isfinite(x)) return "nan";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*e", digits, x);
  return buf;
}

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

}  // namespace

int cmd_study(int argc, char** argv) {
  CmdArgs a = parse_cmd_args(argc, argv, {"--quiet", "--help"}, {"--precisions", "--levels", "--out"});
  if (a.has("--help")) {
    std::cout << kStudyUsage;
    return 0;
  }
  if (a.positional.size() != 1) throw Error(ErrorCode::usage, "study needs one MESH (periodmatrix study --help)");
  if (!a.has("--out") || a.get("--out").empty()) throw Error(ErrorCode::usage, "study needs --out DIR (periodmatrix study --help)");
  StudyOptions options;
  options.precisions = parse_study_precisions(a.get("--precisions", "24,53,64,113,256"));
  const long long levels = a.integer("--levels", 2);
  if (levels < 1 || levels > 6) throw Error(ErrorCode::usage, "--levels must be in [1, 6]", a.get("--levels"));
  options.levels = static_cast<int>(levels);
  const std::vector<StudyPrecision>& precisions = options.precisions;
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
  if (!a.has("--quiet"))
    options.progress = [](const StudyProgress& p) {
      std::fprintf(stderr, "periodmatrix: study: level %d/%d (%lld faces), %s: %s, %.2f s (reference %d bits: %s, %.2f s)\n",
                   p.level, p.levels, p.faces, p.precision.c_str(), p.status.c_str(), p.seconds, p.reference_bits,
                   p.reference_status.c_str(), p.reference_seconds);
    };
  const StudyResult study = precision_study(comps[0], options);
  const std::vector<StudyRow>& rows = study.rows;
  const std::size_t nlevels = study.faces.size();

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
  for (size_t k = 0; k < nlevels; ++k) {
    const StudyRow& head = study.row(0, k);  // the first precision's row of level k
    std::printf("%5zu  %9lld  %9s  %14s", k, head.faces, sci(head.kappa, 2).c_str(), sci(head.discretisation, 2).c_str());
    for (size_t i = 0; i < precisions.size(); ++i) {
      const StudyRow& r = study.row(i, k);
      std::printf("  %10s", r.ok() ? sci(r.rounding, 2).c_str() : r.status.c_str());
    }
    std::printf("\n");
  }
  std::fflush(stdout);
  if (study.has_limit)
    std::cout << "extrapolated limit: error estimate " << sci(study.limit_error_estimate) << ", orders "
              << (study.orders_estimated ? "estimated" : "given") << "\n";
  for (const auto& w : study.warnings) std::cout << "warning (extrapolation): " << w << "\n";
  std::cout << "wrote " << csv_path << ", " << gp_path << "\n";
  run_gnuplot(gp_path);
  std::cout << "wrote " << (std::filesystem::path(dir) / "study.png").string() << "\n";
  std::string double_name;
  for (const StudyPrecision& p : precisions)
    if (p.precision.bits == 53 && double_name.empty()) double_name = p.name;
  for (const StudyPrecision& p : precisions)
    if (p.name != double_name)
      std::cout << study_verdict(study, p.name, p.name + (p.precision.kind == Precision::Kind::mpfr ? "-bit arithmetic" : "")) << "\n";
  std::cout << (double_name.empty() ? std::string("53 bits (double) were not among --precisions, so this study does not say when double stops being enough.")
                                    : study_verdict(study, double_name, "Double (53 bits)"))
            << "\n";
  return 0;
}

}  // namespace pm::cli
