// periodmatrix period / topology / validate, and the default run on the built-in surface.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli.hpp"
#include "generate/reference_surfaces.hpp"
#include "generate/subdivide.hpp"

namespace pm::cli {

namespace {

const std::vector<std::string> kPeriodOptions = {
    "--method", "--json", "--precision", "--solver", "--intrinsic-delaunay", "--no-double", "--cycles",
    "--dump", "--triangulate", "--punch", "--punch-radius", "--punch-euclidean", "--root", "--quiet",
    "--exact-input", "--verify", "--certify", "--no-error-estimate", "--digits", "--threads", "--deterministic", "--subdivide", "--weld-tolerance"};

void write_dump(const std::string& dir, const std::string& name, const Dump& dump) {
  std::filesystem::create_directories(dir);
  for (const auto& [table_name, table] : dump.tables) {
    std::string path = dir + "/" + name + "_" + table_name + ".txt";
    std::ofstream out(path);
    if (!out) throw Error(ErrorCode::io, "cannot write the dump file", path);
    for (const auto& row : table) {
      for (size_t k = 0; k < row.size(); ++k) out << (k ? " " : "") << row[k];
      out << "\n";
    }
  }
}

int run_period(const Args& a, const std::vector<Surface>& surfaces, const std::string& input_name) {
  AnalysisOptions opt = analysis_options(a, surfaces.size(), input_name);
  std::string method = a.get("--method", "energy");
  if (method != "energy" && method != "gwy" && method != "all")
    throw Error(ErrorCode::usage, "unknown method (energy, gwy, all)", method);
  std::vector<Analysis> results = analyze_all(a, surfaces, opt);
  if (a.has("--dump"))
    for (const Analysis& r : results)
      if (r.dump) write_dump(a.get("--dump"), "component" + std::to_string(r.component), *r.dump);
  if (a.has("--json")) std::cout << to_json(results, input_name) << "\n";
  else std::cout << "periodmatrix: " << input_name << "\n" << render_period(results, method);
  return 0;
}

}  // namespace

int cmd_period(const Args& a) {
  check_known(a, kPeriodOptions);
  if (a.positional.size() != 1) throw Error(ErrorCode::usage, "period needs exactly one MESH");
  std::vector<Surface> surfaces = load_input(a, a.positional[0], false);
  const int subdivide = int_arg(a, "--subdivide", 0);  // midpoint subdivision keeps the polyhedral metric
  if (subdivide < 0 || subdivide > 6) throw Error(ErrorCode::usage, "--subdivide must be in [0, 6]");
  for (auto& s : surfaces)
    for (int k = 0; k < subdivide; ++k) s = midpoint_subdivide(s);
  return run_period(a, surfaces, a.positional[0]);
}

int cmd_default(const Args& a) {
  check_known(a, {"--method", "--json", "--precision", "--solver", "--intrinsic-delaunay", "--quiet", "--dump",
                  "--threads", "--deterministic"});
  std::vector<Surface> surfaces{default_genus2_surface()};
  surfaces[0].notes.push_back("built-in genus-2 surface (periodmatrix generate default -o FILE writes it)");
  return run_period(a, surfaces, "built-in genus-2 surface");
}

int cmd_topology(const Args& a) {
  check_known(a, {"--json", "--triangulate", "--root", "--quiet", "--cycles", "--weld-tolerance"});
  if (a.positional.size() != 1) throw Error(ErrorCode::usage, "topology needs exactly one MESH");
  std::vector<Surface> surfaces = load_input(a, a.positional[0], true);
  AnalysisOptions opt;
  opt.root_vertex = int_arg(a, "--root", 0);
  if (a.has("--cycles")) opt.cycles = read_cycles_file(a.get("--cycles"));
  std::vector<Topology> comps;
  for (size_t i = 0; i < surfaces.size(); ++i) {
    comps.push_back(topology(surfaces[i], opt));
    comps.back().component = static_cast<int>(i);
  }
  if (a.has("--json")) std::cout << to_json(comps, a.positional[0]) << "\n";
  else std::cout << "periodmatrix: " << a.positional[0] << "\n" << render_topology(comps);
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

}  // namespace pm::cli
