// periodmatrix reference: the published reference table (reference/reference.json and
// reference/README.md). --write computes it; --check regenerates every mesh with its published
// command and checks every digit the table claims. Proofs: proofs/extrapolation.md (limits),
// proofs/reference-surfaces.md (meshes and exact values).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cmd_args.hpp"
#include "cmd_reference.hpp"
#include <periodmatrix/periodmatrix.hpp>

#include "extrapolate/extrapolate.hpp"

namespace pm::cli {
namespace {

using Command = std::vector<std::string>;

struct Exact {
  std::string source;    ///< how it is known
  std::string kind;      ///< "tau" (genus 1, tau = re + i im with im from `formula`) or "sage"
  std::string re = "0";  ///< tau: exact real part (decimal)
  std::string formula;   ///< tau: "inv_sqrt:N" (1/sqrt N), "log2_over_pi", "decimal:X"; sage: curve key
};

struct Entry {
  std::string id, description;
  Command command;               ///< generate ... (without -o)
  std::vector<Command> family;   ///< levels coarse to fine for the limit (may be empty)
  std::vector<double> orders;    ///< extrapolation orders (empty: estimated)
  Exact exact;                   ///< kind empty: none
};

const char* kBranchX6 = "1,0;0.5,0.8660254037844386;-0.5,0.8660254037844386;-1,0;-0.5,-0.8660254037844386;0.5,-0.8660254037844386";
const char* kBranchBolza = "0,0;1,0;-1,0;0,1;0,-1;inf";
const char* kBranchFermat = "1,0;0,1;-1,0;0,-1";

std::vector<Entry> table() {
  std::vector<Entry> t;
  auto torus = [](const std::string& R, int n, int m, const std::string& invert) {
    Command c = {"generate", "torus", "--R", R, "--r", "1", "--n", std::to_string(n), "--m", std::to_string(m), "--levels", "1"};
    if (!invert.empty()) c.insert(c.end(), {"--invert", invert});
    return c;
  };
  auto torus_family = [&](const std::string& R, const std::string& invert) {
    std::vector<Command> f;
    for (int k = 0; k < 5; ++k) f.push_back(torus(R, 16 << k, 8 << k, invert));
    return f;
  };
  auto cover = [](const std::string& branch, long long faces) {
    return Command{"generate", "hyperelliptic", "--branch", branch, "--faces", std::to_string(faces)};
  };
  auto cover_family = [](const std::string& branch, long long faces, int levels = 5) {
    std::vector<Command> f;
    for (int k = 0; k < levels; ++k)
      f.push_back({"generate", "hyperelliptic", "--branch", branch, "--faces", std::to_string(faces), "--levels", std::to_string(levels),
                   "--level", std::to_string(k)});
    return f;
  };
  t.push_back({"flat-torus-0.3+1.1i", "flat torus C/(Z + tau Z), tau = 0.3 + 1.1i, 6x6 grid, jitter 0.1, random diagonals",
               {"generate", "flat-torus", "--tau-re", "0.3", "--tau-im", "1.1", "--n", "6", "--m", "6", "--jitter", "0.1", "--seed", "3", "--diagonals", "random"},
               {}, {}, {"exact for every triangulation of the flat metric (proofs/flat-torus.md)", "tau", "0.3", "decimal:1.1"}});
  t.push_back({"flat-torus-1/2+i", "flat torus, tau = 1/2 + i from exact text, 5x4 grid, alternating diagonals",
               {"generate", "flat-torus", "--tau-re", "1/2", "--tau-im", "1", "--n", "5", "--m", "4", "--diagonals", "alternating"},
               {}, {}, {"exact for every triangulation of the flat metric (proofs/flat-torus.md)", "tau", "0.5", "decimal:1"}});
  t.push_back({"torus-R2-r1", "torus of revolution R = 2, r = 1, 16x8 grid", torus("2", 16, 8, ""), torus_family("2", ""), {},
               {"tau = i r / sqrt(R^2 - r^2) (proofs/reference-surfaces.md section 2)", "tau", "0", "inv_sqrt:3"}});
  t.push_back({"torus-R3-r1", "torus of revolution R = 3, r = 1, 16x8 grid", torus("3", 16, 8, ""), torus_family("3", ""), {},
               {"tau = i r / sqrt(R^2 - r^2)", "tau", "0", "inv_sqrt:8"}});
  t.push_back({"torus-R2-r1-inverted", "the R = 2 torus inverted in the unit sphere about (2.5, 0.5, 1.5), 16x8 grid",
               torus("2", 16, 8, "2.5,0.5,1.5"), torus_family("2", "2.5,0.5,1.5"), {},
               {"inversion is conformal: tau as for R = 2, r = 1", "tau", "0", "inv_sqrt:3"}});
  {
    std::vector<Command> fam;
    for (int k = 0; k < 5; ++k)
      fam.push_back({"generate", "annulus", "--r1", "1", "--r2", "2", "--n", std::to_string(4 << k), "--m", std::to_string(32 << k)});
    t.push_back({"annulus-doubled", "planar annulus 1 <= |z| <= 2 (4 x 32), doubled", fam[0], fam, {},
                 {"tau = i log(r2/r1) / pi (proofs/reference-surfaces.md section 3)", "tau", "0", "log2_over_pi"}});
  }
  t.push_back({"octagon-bolza", "regular octagon, opposite sides glued (Bolza curve), refinement 2",
               {"generate", "octagon", "--refine", "2"}, {}, {},
               {"conformally y^2 = x^5 - x; SageMath 9.5 RiemannSurface, 40 digits", "sage", "", "g2_bolza"}});
  // The genus-2 and genus-3 limits to 1e-10: six levels (1172 .. 1.2M faces; the first five are the
  // 300k family's, same coarse mesh), bench/RESULTS.md "Higher-genus limits to 1e-10".
  t.push_back({"cover-x6-1", "y^2 = x^6 - 1, sphere cover, 2000 faces", cover(kBranchX6, 2000), cover_family(kBranchX6, 1200000, 6), {},
               {"SageMath 9.5 RiemannSurface, 40 digits", "sage", "", "g2_x6_minus_1"}});
  t.push_back({"cover-bolza", "y^2 = x^5 - x (inf a branch point), sphere cover, 2000 faces", cover(kBranchBolza, 2000),
               cover_family(kBranchBolza, 1200000, 6), {}, {"SageMath 9.5 RiemannSurface, 40 digits", "sage", "", "g2_bolza"}});
  t.push_back({"cover-legendre-2", "y^2 = x(x - 1)(x - 2), sphere cover, 2000 faces", cover("0,0;1,0;2,0", 2000),
               cover_family("0,0;1,0;2,0", 40000), {}, {"SageMath 9.5 RiemannSurface, 40 digits", "sage", "", "g1_legendre_2"}});
  // Cyclic covers (genus 3): y^4 = 1 - x^4 and y^7 = x (x - 1)^2. Orders 2, 3, 4: the Fermat family's
  // observed orders (1.51 .. 1.98, then 3.7, 3.2, 3.4 after eliminating h^2: estimated orders would use
  // 3.36; six levels, bench/RESULTS.md "Higher-genus limits to 1e-10"); the Klein
  // quartic's discrete Omega is exact on every mesh (proofs/reference-surfaces.md §9 C5), so its
  // levels differ by rounding only and the orders cannot be estimated from them.
  auto cyclic = [](const std::string& sheets, const std::string& branch, const std::string& exponents, long long faces) {
    Command c = {"generate", "cyclic", "--sheets", sheets, "--branch", branch};
    if (!exponents.empty()) c.insert(c.end(), {"--exponents", exponents});
    c.insert(c.end(), {"--faces", std::to_string(faces)});
    return c;
  };
  auto cyclic_family = [&](const std::string& sheets, const std::string& branch, const std::string& exponents, long long faces,
                           int levels = 5) {
    std::vector<Command> f;
    for (int k = 0; k < levels; ++k) {
      Command c = cyclic(sheets, branch, exponents, faces);
      c.insert(c.end(), {"--levels", std::to_string(levels), "--level", std::to_string(k)});
      f.push_back(c);
    }
    return f;
  };
  t.push_back({"cover-fermat-quartic", "Fermat quartic y^4 = 1 - x^4 (x^4 + y^4 = 1), 4-sheeted sphere cover, 2000 faces",
               cyclic("4", kBranchFermat, "", 2000), cyclic_family("4", kBranchFermat, "", 1200000, 6), {2, 3, 4},
               {"SageMath 9.5 RiemannSurface, 40 digits", "sage", "", "g3_fermat_quartic"}});
  t.push_back({"cover-klein-quartic", "Klein quartic y^7 = x (x - 1)^2 (x^3 y + y^3 + x = 0), 7-sheeted sphere cover, 2000 faces",
               cyclic("7", "0,0;1,0", "1,2", 2000), cyclic_family("7", "0,0;1,0", "1,2", 300000), {2, 3},
               {"SageMath 9.5 RiemannSurface, 40 digits", "sage", "", "g3_klein_quartic"}});
  t.push_back({"cover-clustered", "y^2 = x(x - 1)(x - 2)(x - 3)(x - 5) (inf a branch point), sphere cover, 2000 faces",
               cover("0,0;1,0;2,0;3,0;5,0", 2000), cover_family("0,0;1,0;2,0;3,0;5,0", 300000), {}, {}});
  for (int g : {2, 3}) {
    std::vector<Command> fam;
    for (int res : {6, 12, 24, 48}) fam.push_back({"generate", "genus", "--genus", std::to_string(g), "--resolution", std::to_string(res)});
    t.push_back({"genus" + std::to_string(g) + "-slab", "embedded genus-" + std::to_string(g) + " rounded slab, resolution 4",
                 {"generate", "genus", "--genus", std::to_string(g), "--resolution", "4"}, fam, {}, {}});
  }
  return t;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string self_path() {
  char buf[4096];
  ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw Error(ErrorCode::internal, "reference: cannot locate the periodmatrix binary");
  buf[n] = 0;
  return buf;
}

std::string command_text(const Command& c) {
  std::string s = "periodmatrix";
  for (const auto& a : c) s += " " + (a.find_first_of(" ;,") != std::string::npos || a.empty() ? shell_quote(a) : a);
  return s;
}

/// Runs the published generate command (with its --level k selecting one member of a --levels
/// family) into a temporary directory and loads the mesh.
Surface regenerate(const Command& c, const std::string& tmp) {
  Command run;
  int level = -1;
  for (size_t i = 0; i < c.size(); ++i) {
    if (c[i] == "--level" && i + 1 < c.size()) {
      level = std::stoi(c[++i]);
      continue;
    }
    run.push_back(c[i]);
  }
  std::filesystem::remove_all(tmp);
  std::filesystem::create_directories(tmp);
  const bool family = std::find(run.begin(), run.end(), "--levels") != run.end() && level >= 0;
  std::string out = family ? tmp + "/family" : tmp + "/mesh" + std::string(c.size() > 1 && c[1] == "torus" ? ".off" : ".pmi");
  if (!family && c.size() > 1 && (c[1] == "genus" || c[1] == "annulus")) out = tmp + "/mesh.off";
  std::string cmd = shell_quote(self_path()) + " generate";
  for (size_t i = 1; i < run.size(); ++i) cmd += " " + shell_quote(run[i]);
  cmd += " -o " + shell_quote(out) + " 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) throw Error(ErrorCode::internal, "reference: the generate command failed", command_text(c));
  std::string path = out;
  if (family) {
    for (auto& e : std::filesystem::directory_iterator(out))
      if (e.path().filename().string().rfind("level" + std::to_string(level), 0) == 0) path = e.path().string();
  }
  std::vector<Surface> s = load_surfaces(path);
  if (s.size() != 1) throw Error(ErrorCode::internal, "reference: the mesh is not connected", command_text(c));
  return s[0];
}


PeriodMatrixText to_text(const ComplexMatrix<Mpfr>& m, int digits) {
  PeriodMatrixText t;
  for (int i = 0; i < m.rows(); ++i) {
    t.re.emplace_back();
    t.im.emplace_back();
    for (int j = 0; j < m.rows(); ++j) {
      t.re.back().push_back(to_decimal(m.re(i, j), digits));
      t.im.back().push_back(to_decimal(m.im(i, j), digits));
    }
  }
  return t;
}

Mpfr max_abs(const ComplexMatrix<Mpfr>& a) {
  Mpfr m = 0;
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.rows(); ++j) m = std::max(m, sqrt_s(a.re(i, j) * a.re(i, j) + a.im(i, j) * a.im(i, j)));
  return m;
}

Mpfr max_diff(const ComplexMatrix<Mpfr>& a, const ComplexMatrix<Mpfr>& b) {
  return max_abs(ComplexMatrix<Mpfr>{a.re - b.re, a.im - b.im});
}

/// Exact matrix of an entry (Mpfr at the current precision), or 0x0.
ComplexMatrix<Mpfr> exact_matrix(const Exact& e, const std::vector<ReferenceCurve>& sage) {
  ComplexMatrix<Mpfr> m;
  if (e.kind == "tau") {
    m.re = RealMatrix<Mpfr>(1, 1);
    m.im = RealMatrix<Mpfr>(1, 1);
    m.re(0, 0) = parse_scalar<Mpfr>(e.re);
    if (e.formula.rfind("inv_sqrt:", 0) == 0) m.im(0, 0) = Mpfr(1) / sqrt_s(parse_scalar<Mpfr>(e.formula.substr(9)));
    else if (e.formula == "log2_over_pi") m.im(0, 0) = boost::multiprecision::log(Mpfr(2)) / boost::multiprecision::acos(Mpfr(-1));
    else m.im(0, 0) = parse_scalar<Mpfr>(e.formula.substr(8));
  } else if (e.kind == "sage") {
    auto curve = std::find_if(sage.begin(), sage.end(), [&](const ReferenceCurve& c) { return c.name == e.formula; });
    if (curve == sage.end()) throw Error(ErrorCode::bad_token, "missing curve in the SageMath reference file", "$.curves." + e.formula);
    m = period_matrix_from_text<Mpfr>(curve->riemann_matrix);
  }
  return m;
}

/// Entry error of `omega` against `exact` brought into omega's basis (compare's transform).
Mpfr aligned_error(const ComplexMatrix<Mpfr>& exact, const ComplexMatrix<Mpfr>& omega) {
  CompareOptions co;
  co.search_radius = 0.5;
  auto c = compare_period_matrices<Mpfr>(exact, omega, Mpfr(0.5), co);
  if (c.transform.size() == 0 || c.mirror) return Mpfr(1);
  return max_diff(apply_symplectic<Mpfr>(c.transform, exact), omega);
}

int agreeing_digits(const ComplexMatrix<Mpfr>& a, const ComplexMatrix<Mpfr>& b) {
  Mpfr d = max_diff(a, b), s = max_abs(b);
  if (d == 0) return 70;
  return std::clamp((int)std::floor(-std::log10(to_double(d / s))), 0, 70);
}

long long faces_of_command(const Command& c) {
  for (size_t i = 0; i + 1 < c.size(); ++i)
    if (c[i] == "--faces") return std::stoll(c[i + 1]);
  return 0;
}

struct Limit {
  ExtrapolationResult<Mpfr> result;
  std::vector<long long> faces;
};

Limit compute_limit(const Entry& e, const std::string& tmp) {
  std::vector<ExtrapolationLevel<Mpfr>> levels;
  std::vector<PeriodMatrixText> texts;
  std::vector<long long> faces;
  for (const auto& c : e.family) {
    Surface s = regenerate(c, tmp);
    texts.push_back(period_matrix_text(s, "double"));
    faces.push_back(s.complex.num_faces());
  }
  set_mpfr_precision_bits(128);
  for (size_t i = 0; i < texts.size(); ++i) levels.push_back({command_text(e.family[i]), faces[i], period_matrix_from_text<Mpfr>(texts[i]), IntMatrix()});
  ExtrapolationOptions o;
  o.orders = e.orders;
  return {extrapolate<Mpfr>(levels, o), faces};
}

std::string tmp_dir() {
  return (std::filesystem::temp_directory_path() / ("pm_reference." + std::to_string(getpid()))).string();
}

int write_table(const CmdArgs& a) {
  const std::string dir = a.get("--write");
  const std::string sage_path = a.get("--sage", "../shared/reference/riemann_matrices.json");
  const std::vector<ReferenceCurve> sage = read_reference_curves(sage_path);
  const std::string tmp = tmp_dir();
  ReferenceTable doc;
  std::ostringstream md;
  md << "# Reference period matrices (periodmatrix-reference/1)\n\n"
        "Written by `periodmatrix reference --write reference`; checked by `periodmatrix reference --check` (which\n"
        "regenerates every mesh with its command and checks every digit claimed). Values: `reference.json`.\n\n"
        "* **discrete**: the cotan period matrix (energy method) of the mesh the command writes, at 256 bits, in the\n"
        "  canonical basis periodmatrix computes for it; *digits* = significant digits (relative to max|Ω|) on which\n"
        "  the 256- and 320-bit computations agree. Any other cotan implementation must reproduce them (up to Sp(2g,Z)).\n"
        "* **limit**: Richardson extrapolation (`periodmatrix extrapolate`, orders estimated) of the family's levels at\n"
        "  double precision, in the finest level's basis, with its error estimate (max entry error).\n"
        "* **exact**: the known value (exact formula or SageMath); *limit error vs exact* = max entry error of the limit\n"
        "  against the exact matrix brought into its basis; ρ = the Sp(2g,Z)-invariant distance of `compare`.\n\n"
        "| id | genus | faces | discrete digits | limit error estimate | limit error vs exact | ρ(discrete, exact) | exact |\n"
        "|---|---|---|---|---|---|---|---|\n";
  std::ostringstream commands;
  for (const Entry& e : table()) {
    std::cerr << "periodmatrix reference: " << e.id << "\n";
    Surface s = regenerate(e.command, tmp);
    PeriodMatrixText d256 = period_matrix_text(s, "256"), d320 = period_matrix_text(s, "320");
    set_mpfr_precision_bits(320);
    auto m256 = period_matrix_from_text<Mpfr>(d256), m320 = period_matrix_from_text<Mpfr>(d320);
    const int digits = std::max(0, agreeing_digits(m256, m320) - 1);
    ReferenceTableEntry o;
    o.id = e.id;
    o.description = e.description;
    o.genus = static_cast<int>(m256.rows());
    o.command = e.command;
    o.command_text = command_text(e.command) + " -o FILE";
    o.faces = static_cast<long long>(s.complex.num_faces());
    o.precision_bits = 256;
    o.verified_digits = digits;
    o.discrete = d256;
    ComplexMatrix<Mpfr> exact = exact_matrix(e.exact, sage);
    std::string lim_est = "–", rho_lim = "–", rho_disc = "–";
    if (!e.family.empty()) {
      Limit L = compute_limit(e, tmp);
      set_mpfr_precision_bits(128);
      ReferenceTableEntry::Limit lim;
      lim.family = e.family;
      lim.faces = L.faces;
      for (double p : L.result.orders) lim.orders.push_back(static_cast<int>(p));
      lim.period_matrix = to_text(L.result.omega, 20);
      lim.error_estimate = to_decimal(L.result.error_estimate, 3);
      lim.reliable = L.result.reliable;
      lim.warnings = L.result.warnings;
      lim_est = to_decimal(L.result.error_estimate, 2) + (L.result.reliable ? "" : " (flagged)");
      if (exact.rows() > 0) {
        Mpfr err = aligned_error(exact, L.result.omega);
        lim.error_vs_exact = to_decimal(err, 3);
        rho_lim = to_decimal(err, 2);
      }
      o.limit = std::move(lim);
    }
    if (exact.rows() > 0) {
      set_mpfr_precision_bits(320);
      exact = exact_matrix(e.exact, sage);
      ReferenceTableEntry::Exact ex;
      ex.source = e.exact.source;
      ex.period_matrix = to_text(exact, e.exact.kind == "sage" ? 40 : 60);
      CompareOptions co;
      co.search_radius = 0.5;
      rho_disc = to_decimal(compare_period_matrices<Mpfr>(exact, m256, Mpfr(0.5), co).distance, 2);
      ex.distance_discrete_exact = rho_disc;
      o.exact = std::move(ex);
    }
    doc.entries.push_back(std::move(o));
    md << "| `" << e.id << "` | " << m256.rows() << " | " << s.complex.num_faces() << " | " << digits << " | " << lim_est << " | "
       << rho_lim << " | " << rho_disc << " | " << (e.exact.kind.empty() ? "–" : e.exact.source) << " |\n";
    commands << "* `" << e.id << "`: " << e.description << ". Mesh: `" << command_text(e.command) << " -o FILE`";
    if (!e.family.empty()) commands << "; limit family: " << e.family.size() << " levels, finest `" << command_text(e.family.back()) << "`";
    commands << ".\n";
  }
  std::filesystem::remove_all(tmp);
  doc.conventions = "Omega_ij = integral over b_i of phi_j, integral over a_i of phi_j = delta_ij; a_i . b_j = delta_ij; each matrix in the basis periodmatrix computes for its mesh (discrete) or the family's finest level (limit); compare across bases with periodmatrix compare";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/reference.json") << to_json(doc) << "\n";
  md << "\nCommands (a `--level k` entry means: the k-th file of that `--levels` family):\n\n" << commands.str();
  std::ofstream(dir + "/README.md") << md.str();
  std::cerr << "periodmatrix: wrote " << dir << "/reference.json and README.md\n";
  return 0;
}

int check_table(const CmdArgs& a) {
  const std::string path = a.get("--file", "reference/reference.json");
  const long long max_faces = a.integer("--max-faces", 1LL << 40);
  const ReferenceTable doc = read_reference_table(path);
  const std::string tmp = tmp_dir();
  int failures = 0, checked = 0;
  const std::vector<Entry> defs = table();
  for (const ReferenceTableEntry& je : doc.entries) {
    const std::string& id = je.id;
    const Entry* def = nullptr;
    for (const auto& d : defs)
      if (d.id == id) def = &d;
    if (je.faces > max_faces) {
      std::cout << "skip " << id << " (" << je.faces << " faces)\n";
      continue;
    }
    Surface s = regenerate(je.command, tmp);
    bool ok = static_cast<long long>(s.complex.num_faces()) == je.faces;
    PeriodMatrixText t = period_matrix_text(s, "256");
    set_mpfr_precision_bits(256);
    auto now = period_matrix_from_text<Mpfr>(t);
    auto stored = period_matrix_from_text<Mpfr>(je.discrete);
    const int digits = je.verified_digits;
    const int have = agreeing_digits(now, stored);
    ok = ok && now.rows() == stored.rows() && have >= digits;
    std::cout << (ok ? "ok   " : "FAIL ") << id << ": discrete Omega at 256 bits, " << digits << " digits claimed, " << have << " agree\n";
    failures += !ok;
    ++checked;
    if (je.limit && def && !def->family.empty()) {
      const ReferenceTableEntry::Limit& lim = *je.limit;
      long long finest = 0;
      for (long long f : lim.faces) finest = std::max(finest, f);
      if (finest > max_faces) {
        std::cout << "skip " << id << ": limit (finest level " << finest << " faces)\n";
        continue;
      }
      Limit L = compute_limit(*def, tmp);
      set_mpfr_precision_bits(128);
      auto stored_lim = period_matrix_from_text<Mpfr>(lim.period_matrix);
      Mpfr est = parse_scalar<Mpfr>(lim.error_estimate);
      Mpfr diff = max_diff(L.result.omega, stored_lim);
      bool lok = diff <= est;
      std::string vs;
      if (je.exact) {
        auto exact = period_matrix_from_text<Mpfr>(je.exact->period_matrix);
        Mpfr err = aligned_error(exact, stored_lim);
        lok = lok && err <= est;
        vs = ", error against the exact value " + to_decimal(err, 2);
      }
      std::cout << (lok ? "ok   " : "FAIL ") << id << ": limit reproduced to " << to_decimal(diff, 2) << " <= estimate "
                << to_decimal(est, 2) << vs << "\n";
      failures += !lok;
    }
  }
  std::filesystem::remove_all(tmp);
  std::cout << checked << " entries checked, " << failures << " failure(s)\n";
  if (failures) throw Error(ErrorCode::numerical_failure, "reference --check: digits not reproduced", std::to_string(failures) + " failure(s)");
  return 0;
}

}  // namespace

int cmd_reference_table(int argc, char** argv) {
  CmdArgs a = parse_cmd_args(argc, argv, {"--check"}, {"--write", "--file", "--max-faces", "--sage"});
  if (a.has("--write")) return write_table(a);
  if (a.has("--check")) return check_table(a);
  throw Error(ErrorCode::usage, "reference --check [--file reference/reference.json] [--max-faces N] | reference --write DIR [--sage FILE]");
}

PeriodMatrixText period_matrix_text(const Surface& surface, const std::string& precision) {
  AnalysisOptions options;
  options.precision = parse_precision(precision);
  options.error_estimate = false;
  const Analysis analysis = analyze(surface, options);
  const DecimalMatrix& d = analysis.omega_decimal();
  PeriodMatrixText t;
  t.re = d.re;
  t.im = d.im;
  return t;
}

}  // namespace pm::cli
