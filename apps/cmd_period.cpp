// periodmatrix period / topology / validate, and the default run on the built-in surface.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli.hpp"
#include "generate/reference_surfaces.hpp"
#include "generate/subdivide.hpp"

namespace pm::cli {

namespace {

const std::vector<std::string> kPeriodFlags = {
    "--json", "--intrinsic-delaunay", "--no-double", "--triangulate", "--punch-euclidean", "--quiet",
    "--exact-input", "--verify", "--certify", "--no-error-estimate", "--deterministic", "--graded"};
const std::vector<std::string> kPeriodValued = {
    "--method", "--precision", "--solver", "--cycles", "--dump", "--punch", "--punch-radius", "--root",
    "--digits", "--threads", "--subdivide", "--weld-tolerance"};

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

int run_period(const CmdArgs& a, const std::vector<Surface>& surfaces, const std::string& input_name) {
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

int cmd_period(int argc, char** argv) {
  const CmdArgs a = parse_cmd_args(argc, argv, kPeriodFlags, kPeriodValued);
  if (a.positional.size() != 1) throw Error(ErrorCode::usage, "period needs exactly one MESH");
  std::vector<Surface> surfaces = load_input(a, a.positional[0], false);
  const int subdivide = a.small_integer("--subdivide", 0);  // midpoint subdivision keeps the polyhedral metric
  if (subdivide < 0 || subdivide > 6) throw Error(ErrorCode::usage, "--subdivide must be in [0, 6]");
  if (a.has("--graded") && subdivide == 0) throw Error(ErrorCode::usage, "--graded needs --subdivide K");
  for (auto& s : surfaces)
    for (int k = 0; k < subdivide; ++k) s = a.has("--graded") ? graded_subdivide(s) : midpoint_subdivide(s);
  return run_period(a, surfaces, a.positional[0]);
}

int cmd_default(int argc, char** argv) {
  const CmdArgs a = parse_cmd_args(argc, argv, {"--json", "--intrinsic-delaunay", "--quiet", "--deterministic"},
                                   {"--method", "--precision", "--solver", "--dump", "--threads"});
  std::vector<Surface> surfaces{default_genus2_surface()};
  surfaces[0].notes.push_back("built-in genus-2 surface (periodmatrix generate default -o FILE writes it)");
  return run_period(a, surfaces, "built-in genus-2 surface");
}

int cmd_topology(int argc, char** argv) {
  const CmdArgs a = parse_cmd_args(argc, argv, {"--json", "--triangulate", "--quiet"}, {"--root", "--cycles", "--weld-tolerance"});
  if (a.positional.size() != 1) throw Error(ErrorCode::usage, "topology needs exactly one MESH");
  std::vector<Surface> surfaces = load_input(a, a.positional[0], true);
  AnalysisOptions opt;
  opt.root_vertex = a.small_integer("--root", 0);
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

int cmd_validate(int argc, char** argv) {
  const CmdArgs a = parse_cmd_args(argc, argv, {"--triangulate"}, {"--weld-tolerance"});
  if (a.positional.size() != 1) throw Error(ErrorCode::usage, "validate needs exactly one MESH");
  LoadOptions lo;
  lo.triangulate = a.has("--triangulate");
  lo.weld_tolerance = a.number("--weld-tolerance", 0.0);
  std::vector<Error> problems = validate_file(a.positional[0], lo);
  for (const auto& e : problems) std::cout << e.what() << "\n";
  if (problems.empty()) {
    std::cout << "ok: " << a.positional[0] << " is a valid surface mesh\n";
    return 0;
  }
  return problems.front().exit_status();
}

}  // namespace pm::cli
