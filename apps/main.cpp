// periodmatrix: command-line interface. See README.md for the commands and the JSON schema.
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/json.hpp"
#include "doubling/punch.hpp"
#include "generate/reference_surfaces.hpp"
#include "cmd_reference.hpp"
#include "generate/subdivide.hpp"
#include "mesh/load.hpp"
#include "pipeline/analysis.hpp"
#include "reduce/compare.hpp"
#include "render.hpp"

namespace {

using namespace pm;

const char* kUsage = R"(usage:
  periodmatrix                                   period matrix of the built-in genus-2 surface
  periodmatrix period MESH [options]             period matrix of every component of MESH
  periodmatrix topology MESH [--json]            topology, homology and symplectic basis
  periodmatrix validate MESH                     list every problem of MESH (exit status of the first)
  periodmatrix compare A B [--tol T] [--json]    are two period matrices Sp(2g,Z)-equivalent?
  periodmatrix generate KIND [params] -o FILE    write a reference surface (see README)
  periodmatrix extrapolate MESH1 MESH2 ... [--json] [--orders 2,4,6] [--subdivide K]   limit h -> 0
  periodmatrix reference --check [--file F] [--max-faces N]   check the published reference table

period options:
  --method energy|gwy|all     methods shown (JSON always holds all); default energy
  --json                      print the versioned JSON result instead of the report
  --precision P               double | long-double | float128 | BITS (24..4096, MPFR) | exact ; default double
  --exact-input               parse decimal coordinates/lengths exactly (exact mode)
  --digits N                  digits printed in exact mode (default 40)
  --verify                    recompute at twice the bits and report the agreeing digits
  --certify                   rigorous interval enclosure of diag Im Omega of the polyhedral surface
  --no-error-estimate         skip the residual-based estimate of the correct digits
  --solver S                  auto | direct | cholmod | refine | cg ; default auto
  --intrinsic-delaunay        flip to the intrinsic Delaunay triangulation first
  --no-double                 fail on open surfaces instead of doubling them
  --cycles FILE               use your own basis: one closed vertex walk per line (input numbering)
  --dump DIR                  write H, W, S, intersection matrix, closed cochains, harmonic forms
  --triangulate               fan-triangulate polygons instead of rejecting them
  --weld-tolerance T          STL: weld corners within T in each coordinate (default 0: equal ones)
  --punch V1,V2,.. --punch-radius R [--punch-euclidean]   punch holes around vertices, then double
  --root V                    base vertex of the greedy loops
  --quiet                     no progress messages
MESH formats: .off .obj .ply (ascii/binary) .stl (ascii/binary) .pmi (intrinsic, docs/intrinsic-format.md)
)";

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  bool has(const std::string& k) const { return options.count(k) > 0; }
  std::string get(const std::string& k, const std::string& dflt = "") const {
    auto it = options.find(k);
    return it == options.end() ? dflt : it->second;
  }
};

const std::vector<std::string> kFlags = {"--json", "--intrinsic-delaunay", "--no-double", "--quiet",
                                         "--triangulate", "--punch-euclidean", "--help", "--exact-input",
                                         "--jitter-random", "--verify", "--certify", "--no-error-estimate"};

Args parse_args(int argc, char** argv, int first) {
  Args a;
  for (int i = first; i < argc; ++i) {
    std::string s = argv[i];
    if (s.rfind("--", 0) == 0 || (s.size() == 2 && s[0] == '-' && std::isalpha(static_cast<unsigned char>(s[1])))) {
      if (std::find(kFlags.begin(), kFlags.end(), s) != kFlags.end()) {
        a.options[s] = "1";
      } else {
        if (i + 1 >= argc) throw Error(ErrorCode::usage, "option needs a value", s);
        a.options[s] = argv[++i];
      }
    } else {
      a.positional.push_back(s);
    }
  }
  return a;
}

double number_arg(const Args& a, const std::string& k, double dflt) {
  if (!a.has(k)) return dflt;
  try {
    size_t pos = 0;
    double v = std::stod(a.get(k), &pos);
    if (pos != a.get(k).size()) throw std::invalid_argument("");
    return v;
  } catch (...) {
    throw Error(ErrorCode::usage, "option needs a number", k + " " + a.get(k));
  }
}
int int_arg(const Args& a, const std::string& k, int dflt) {
  double v = number_arg(a, k, dflt);
  if (v != static_cast<int>(v)) throw Error(ErrorCode::usage, "option needs an integer", k + " " + a.get(k));
  return static_cast<int>(v);
}

void check_known(const Args& a, const std::vector<std::string>& known) {
  for (const auto& [k, v] : a.options)
    if (std::find(known.begin(), known.end(), k) == known.end())
      throw Error(ErrorCode::usage, "unknown option", k);
}

std::vector<std::vector<std::int64_t>> read_cycles_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorCode::io, "cannot open the cycles file", path);
  std::vector<std::vector<std::int64_t>> cycles;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream is(line);
    std::vector<std::int64_t> c;
    std::string tok;
    while (is >> tok) {
      try {
        size_t pos = 0;
        long long v = std::stoll(tok, &pos);
        if (pos != tok.size() || v < 0) throw std::invalid_argument("");
        c.push_back(v);
      } catch (...) {
        throw Error(ErrorCode::bad_cycles, "not a vertex index", path + " line " + std::to_string(lineno));
      }
    }
    if (!c.empty()) cycles.push_back(std::move(c));
    if (cycles.size() > 100000) throw Error(ErrorCode::bad_cycles, "too many cycles", path);
  }
  return cycles;
}

SolverKind solver_kind(const std::string& s) {
  if (s == "auto") return SolverKind::automatic;
  if (s == "direct") return SolverKind::direct;
  if (s == "cholmod") return SolverKind::cholmod;
  if (s == "refine") return SolverKind::refine;
  if (s == "cg") return SolverKind::cg;
  if (s == "simplicial") return SolverKind::simplicial_ldlt;
  throw Error(ErrorCode::usage, "unknown solver (auto, direct, cholmod, refine, cg)", s);
}

std::vector<Surface> load_input(const Args& a, const std::string& path, bool allow_nonorientable) {
  LoadOptions lo;
  lo.triangulate = a.has("--triangulate");
  lo.allow_nonorientable = allow_nonorientable;
  lo.keep_decimal_text = a.has("--exact-input");  // exact input parses the decimal text
  lo.weld_tolerance = number_arg(a, "--weld-tolerance", 0.0);
  std::vector<Surface> surfaces = load_surfaces(path, lo);
  if (a.has("--punch")) {
    if (surfaces.size() != 1) throw Error(ErrorCode::usage, "--punch needs a mesh with one component", path);
    std::vector<int> centers;
    std::stringstream ss(a.get("--punch"));
    std::string tok;
    while (std::getline(ss, tok, ',')) centers.push_back(std::stoi(tok));
    surfaces[0] = punch_holes(surfaces[0], centers, number_arg(a, "--punch-radius", 0.0), !a.has("--punch-euclidean"));
  }
  return surfaces;
}

void print_json(const JsonValue& v) { std::cout << write_json(v, 2) << "\n"; }

void write_dump(const std::string& dir, const PeriodDump& dump) {
  std::filesystem::create_directories(dir);
  for (const auto& [name, table] : dump.tables) {
    std::string path = dir + "/" + dump.name + "_" + name + ".txt";
    std::ofstream out(path);
    if (!out) throw Error(ErrorCode::io, "cannot write the dump file", path);
    for (const auto& row : table) {
      for (size_t k = 0; k < row.size(); ++k) out << (k ? " " : "") << row[k];
      out << "\n";
    }
  }
}

int run_period(const Args& a, const std::vector<Surface>& surfaces, const std::string& input_name) {
  AnalysisOptions opt;
  opt.precision = PrecisionSpec::parse(a.get("--precision", "double"));
  opt.intrinsic_delaunay = a.has("--intrinsic-delaunay");
  opt.allow_double = !a.has("--no-double");
  opt.exact_input = a.has("--exact-input");
  opt.verify = a.has("--verify");
  opt.certify = a.has("--certify");
  opt.error_estimate = !a.has("--no-error-estimate");
  opt.exact_digits = int_arg(a, "--digits", 40);
  opt.solver.kind = solver_kind(a.get("--solver", "auto"));
  opt.root_vertex = int_arg(a, "--root", 0);
  if (a.has("--cycles")) {
    if (surfaces.size() != 1) throw Error(ErrorCode::usage, "--cycles needs a mesh with one component", input_name);
    opt.user_cycles = read_cycles_file(a.get("--cycles"));
  }
  std::string method = a.get("--method", "energy");
  if (method != "energy" && method != "gwy" && method != "all")
    throw Error(ErrorCode::usage, "unknown method (energy, gwy, all)", method);
  const bool dumping = a.has("--dump");
  opt.keep_forms = dumping;
  JsonValue::Array comps;
  for (size_t i = 0; i < surfaces.size(); ++i) {
    if (!a.has("--quiet") && surfaces[i].complex.num_faces() > 200000)
      std::cerr << "periodmatrix: component " << i << ": " << surfaces[i].complex.num_faces() << " faces...\n";
    PeriodDump dump;
    dump.name = "component" + std::to_string(i);
    comps.push_back(period_json(surfaces[i], static_cast<int>(i), opt, dumping ? &dump : nullptr));
    if (dumping) write_dump(a.get("--dump"), dump);
  }
  JsonValue doc = result_document(input_name, std::move(comps));
  if (a.has("--json")) print_json(doc);
  else std::cout << "periodmatrix: " << input_name << "\n" << cli::render_period(doc, method);
  return 0;
}

int cmd_period(const Args& a) {
  check_known(a, {"--method", "--json", "--precision", "--solver", "--intrinsic-delaunay", "--no-double", "--cycles",
                  "--dump", "--triangulate", "--punch", "--punch-radius", "--punch-euclidean", "--root", "--quiet",
                  "--exact-input", "--verify", "--certify", "--no-error-estimate", "--digits", "--subdivide",
                  "--weld-tolerance"});
  if (a.positional.size() != 1) throw Error(ErrorCode::usage, "period needs exactly one MESH");
  std::vector<Surface> surfaces = load_input(a, a.positional[0], false);
  const int subdivide = int_arg(a, "--subdivide", 0);  // midpoint subdivision keeps the polyhedral metric
  if (subdivide < 0 || subdivide > 6) throw Error(ErrorCode::usage, "--subdivide must be in [0, 6]");
  for (auto& s : surfaces)
    for (int k = 0; k < subdivide; ++k) s = midpoint_subdivide(s);
  return run_period(a, surfaces, a.positional[0]);
}

int cmd_topology(const Args& a) {
  check_known(a, {"--json", "--triangulate", "--root", "--quiet", "--cycles", "--weld-tolerance"});
  if (a.positional.size() != 1) throw Error(ErrorCode::usage, "topology needs exactly one MESH");
  std::vector<Surface> surfaces = load_input(a, a.positional[0], true);
  AnalysisOptions opt;
  opt.root_vertex = int_arg(a, "--root", 0);
  if (a.has("--cycles")) opt.user_cycles = read_cycles_file(a.get("--cycles"));
  JsonValue::Array comps;
  for (size_t i = 0; i < surfaces.size(); ++i) comps.push_back(topology_json(surfaces[i], static_cast<int>(i), opt));
  JsonValue doc = result_document(a.positional[0], std::move(comps));
  if (a.has("--json")) print_json(doc);
  else std::cout << "periodmatrix: " << a.positional[0] << "\n" << cli::render_topology(doc);
  return 0;
}

int cmd_validate(const Args& a) {
  check_known(a, {"--triangulate", "--weld-tolerance"});
  if (a.positional.size() != 1) throw Error(ErrorCode::usage, "validate needs exactly one MESH");
  LoadOptions lo;
  lo.triangulate = a.has("--triangulate");
  lo.weld_tolerance = number_arg(a, "--weld-tolerance", 0.0);
  std::vector<Error> problems = validate_file(a.positional[0], lo);
  for (const auto& e : problems) std::cout << e.what() << "\n";
  if (problems.empty()) {
    std::cout << "ok: " << a.positional[0] << " is a valid surface mesh\n";
    return 0;
  }
  return problems.front().exit_status();
}

JsonValue document_for(const Args& a, const std::string& path) {
  if (path.size() > 5 && path.substr(path.size() - 5) == ".json") return read_json_file(path);
  AnalysisOptions opt;
  opt.precision = PrecisionSpec::parse(a.get("--precision", "double"));
  std::vector<Surface> surfaces = load_input(a, path, false);
  JsonValue::Array comps;
  comps.push_back(period_json(surfaces.at(0), 0, opt));
  return result_document(path, std::move(comps));
}

int cmd_compare(const Args& a) {
  check_known(a, {"--tol", "--json", "--precision", "--quiet", "--triangulate"});
  if (a.positional.size() != 2) throw Error(ErrorCode::usage, "compare needs two inputs (meshes or JSON results)");
  JsonValue da = document_for(a, a.positional[0]);
  JsonValue db = document_for(a, a.positional[1]);
  std::string prec = a.get("--precision", "double");
  std::string scalar = prec;
  int bits = 256;
  if (prec != "double" && prec != "long-double" && prec != "float128") {
    PrecisionSpec p = PrecisionSpec::parse(prec);
    if (p.kind != PrecisionSpec::Kind::mpfr) throw Error(ErrorCode::unsupported_precision, "compare runs in floating point", prec);
    scalar = "mpfr";
    bits = p.bits;
  }
  JsonValue r = compare_period_matrix_documents(da, 0, db, 0, a.get("--tol", "1e-6"), scalar, bits);
  if (a.has("--json")) {
    print_json(r);
  } else {
    bool eq = r.at("equivalent").as_bool(), mirror = r.at("mirror").as_bool();
    std::cout << (eq ? (mirror ? "mirror-equivalent" : "equivalent") : "not equivalent")
              << " (distance " << r.at("distance").as_string() << ", tolerance " << a.get("--tol", "1e-6") << ")\n";
    const auto& m = r.at("transform").as_array();
    if (!m.empty()) {
      std::cout << "symplectic transform M (M . Omega_A ~ Omega_B" << (mirror ? ", Omega_A mirrored" : "") << "):\n";
      for (const auto& row : m) {
        std::cout << "  [";
        for (const auto& x : row.as_array()) std::cout << " " << x.number_text();
        std::cout << " ]\n";
      }
    }
  }
  return r.at("equivalent").as_bool() ? 0 : 1;
}

/// "a,b;c,d;..." -> groups of numbers (for --holes and --branch).
std::vector<std::vector<double>> number_groups(const std::string& option, const std::string& text, size_t per_group) {
  std::vector<std::vector<double>> groups;
  std::stringstream ss(text);
  std::string group;
  while (std::getline(ss, group, ';')) {
    std::vector<double> g;
    std::stringstream gs(group);
    std::string tok;
    while (std::getline(gs, tok, ',')) {
      try {
        size_t pos = 0;
        g.push_back(std::stod(tok, &pos));
        if (pos != tok.size()) throw std::invalid_argument("");
      } catch (...) {
        throw Error(ErrorCode::usage, "not a number", option + " " + tok);
      }
    }
    if (g.size() != per_group)
      throw Error(ErrorCode::usage, "each group needs " + std::to_string(per_group) + " comma-separated numbers",
                  option + " " + group);
    groups.push_back(g);
    if (groups.size() > 1000) throw Error(ErrorCode::usage, "too many groups", option);
  }
  return groups;
}

void write_surface(const Surface& s, const std::string& path) { write_mesh(path, s); }

int cmd_generate(const Args& a) {
  check_known(a, {"-o", "--tau-re", "--tau-im", "--n", "--m", "--jitter", "--seed", "--shear", "--R", "--r", "--genus",
                  "--resolution", "--r1", "--r2", "--refine", "--grading", "--diagonals", "--holes", "--branch"});
  if (a.positional.size() != 1 || !a.has("-o"))
    throw Error(ErrorCode::usage, "generate KIND -o FILE (KIND: flat-torus, torus, genus, default, annulus, octagon)");
  const std::string kind = a.positional[0];
  Surface s;
  if (kind == "flat-torus") {
    FlatTorusOptions o;
    o.jitter = number_arg(a, "--jitter", 0.0);
    o.seed = static_cast<std::uint64_t>(int_arg(a, "--seed", 1));
    o.shear = int_arg(a, "--shear", 0);
    std::string d = a.get("--diagonals", "uniform");
    o.diagonals = d == "alternating" ? DiagonalPattern::alternating : d == "random" ? DiagonalPattern::random : DiagonalPattern::uniform;
    s = flat_torus(a.get("--tau-re", "0"), a.get("--tau-im", "1"), int_arg(a, "--n", 8), int_arg(a, "--m", 8), o);
  } else if (kind == "torus") {
    s = torus_of_revolution(number_arg(a, "--R", 2.0), number_arg(a, "--r", 1.0), int_arg(a, "--n", 64), int_arg(a, "--m", 32));
  } else if (kind == "genus") {
    s = genus_surface(int_arg(a, "--genus", 2), int_arg(a, "--resolution", 10));
  } else if (kind == "default") {
    s = default_genus2_surface();
  } else if (kind == "annulus") {
    s = planar_annulus(number_arg(a, "--r1", 1.0), number_arg(a, "--r2", 2.0), int_arg(a, "--n", 16), int_arg(a, "--m", 64));
  } else if (kind == "octagon") {
    s = regular_octagon_surface(int_arg(a, "--refine", 2), number_arg(a, "--grading", 1.0));
  } else if (kind == "one-vertex-torus") {
    s = one_vertex_torus(a.get("--tau-re", "0"), a.get("--tau-im", "1"));
  } else if (kind == "disk-holes") {
    std::vector<DiskHole> holes;
    for (const auto& g : number_groups("--holes", a.get("--holes", "-0.4,0,0.2;0.4,0,0.2"), 3))
      holes.push_back(DiskHole{{g[0], g[1]}, g[2]});
    s = disk_with_holes(holes, int_arg(a, "--resolution", 24));
  } else if (kind == "hyperelliptic") {
    std::vector<std::complex<double>> branch;
    for (const auto& g : number_groups("--branch", a.get("--branch", ""), 2)) branch.emplace_back(g[0], g[1]);
    s = hyperelliptic_cover(branch, int_arg(a, "--resolution", 16), number_arg(a, "--grading", 1.0));
  } else {
    throw Error(ErrorCode::usage,
                "unknown surface kind (flat-torus, one-vertex-torus, torus, genus, default, annulus, disk-holes, "
                "octagon, hyperelliptic)",
                kind);
  }
  write_surface(s, a.get("-o"));
  std::cerr << "periodmatrix: wrote " << a.get("-o") << " (" << s.complex.num_vertices << " vertices, "
            << s.complex.num_faces() << " faces)\n";
  return 0;
}

int cmd_default(const Args& a) {
  std::vector<Surface> surfaces{default_genus2_surface()};
  surfaces[0].notes.push_back("built-in genus-2 surface (periodmatrix generate default -o FILE writes it)");
  return run_period(a, surfaces, "built-in genus-2 surface");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "help" || std::string(argv[1]) == "-h")) {
      std::cout << kUsage;
      return 0;
    }
    std::string cmd = argc >= 2 ? argv[1] : "";
    if (cmd.empty() || cmd.rfind("--", 0) == 0) {
      Args a = parse_args(argc, argv, 1);
      check_known(a, {"--method", "--json", "--precision", "--solver", "--intrinsic-delaunay", "--quiet", "--dump"});
      return cmd_default(a);
    }
    if (cmd == "generate" && pm::cli::is_generate_family(argc - 2, argv + 2)) return pm::cli::cmd_generate_family(argc - 2, argv + 2);
    if (cmd == "extrapolate") return pm::cli::cmd_extrapolate(argc - 2, argv + 2);
    if (cmd == "reference") return pm::cli::cmd_reference_table(argc - 2, argv + 2);
    Args a = parse_args(argc, argv, 2);
    if (cmd == "period") return cmd_period(a);
    if (cmd == "topology") return cmd_topology(a);
    if (cmd == "validate") return cmd_validate(a);
    if (cmd == "compare") return cmd_compare(a);
    if (cmd == "generate") return cmd_generate(a);
    throw Error(ErrorCode::usage, "unknown command (period, topology, validate, compare, generate)", cmd);
  } catch (const pm::Error& e) {
    std::cerr << "periodmatrix: error: " << e.what() << "\n";
    if (e.code() == pm::ErrorCode::usage) std::cerr << kUsage;
    return e.exit_status();
  } catch (const std::bad_alloc&) {
    std::cerr << "periodmatrix: error: out of memory\n";
    return static_cast<int>(pm::ErrorCode::internal);
  } catch (const std::exception& e) {
    std::cerr << "periodmatrix: internal error: " << e.what() << "\n";
    return static_cast<int>(pm::ErrorCode::internal);
  }
}
