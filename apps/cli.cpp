#include "cli.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "doubling/punch.hpp"

namespace pm::cli {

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
        throw Error(ErrorCode::bad_cycles, "not a vertex index",
                    ErrorElement("line", {lineno}, path + " line " + std::to_string(lineno)));
      }
    }
    if (!c.empty()) cycles.push_back(std::move(c));
    if (cycles.size() > 100000) throw Error(ErrorCode::bad_cycles, "too many cycles", path);
  }
  return cycles;
}

std::vector<Surface> load_input(const CmdArgs& a, const std::string& path, bool allow_nonorientable) {
  LoadOptions lo;
  lo.triangulate = a.has("--triangulate");
  lo.allow_nonorientable = allow_nonorientable;
  lo.keep_decimal_text = a.has("--exact-input");  // exact input parses the decimal text
  lo.weld_tolerance = a.number("--weld-tolerance", 0.0);
  std::vector<Surface> surfaces = load_surfaces(path, lo);
  if (a.has("--punch")) {
    if (surfaces.size() != 1) throw Error(ErrorCode::usage, "--punch needs a mesh with one component", path);
    std::vector<int> centers;
    for (double v : a.numbers("--punch")) {
      if (v < 0 || v != std::floor(v) || v > std::numeric_limits<int>::max())
        throw Error(ErrorCode::usage, "--punch needs vertex indices", a.get("--punch"));
      centers.push_back(static_cast<int>(v));
    }
    surfaces[0] = punch_holes(surfaces[0], centers, a.number("--punch-radius", 0.0), !a.has("--punch-euclidean"));
  }
  return surfaces;
}

AnalysisOptions analysis_options(const CmdArgs& a, std::size_t components, const std::string& input_name) {
  AnalysisOptions opt;
  opt.precision = parse_precision(a.get("--precision", "double"));
  opt.intrinsic_delaunay = a.has("--intrinsic-delaunay");
  opt.double_open = !a.has("--no-double");
  opt.exact_input = a.has("--exact-input");
  opt.verify = a.has("--verify");
  opt.certify = a.has("--certify");
  opt.error_estimate = !a.has("--no-error-estimate");
  opt.exact_digits = a.small_integer("--digits", 40);
  opt.solver.kind = parse_solver(a.get("--solver", "auto"));
  opt.root_vertex = a.small_integer("--root", 0);
  opt.threads = a.small_integer("--threads", 0);
  if (opt.threads < 0) throw Error(ErrorCode::usage, "--threads must be >= 0", a.get("--threads"));
  opt.deterministic = a.has("--deterministic");
  if (a.has("--cycles")) {
    if (components != 1) throw Error(ErrorCode::usage, "--cycles needs a mesh with one component", input_name);
    opt.cycles = read_cycles_file(a.get("--cycles"));
  }
  opt.keep_forms = a.has("--dump");
  return opt;
}

std::vector<Analysis> analyze_all(const CmdArgs& a, const std::vector<Surface>& surfaces, const AnalysisOptions& options) {
  std::vector<Analysis> out;
  const bool quiet = a.has("--quiet");
  for (size_t i = 0; i < surfaces.size(); ++i) {
    if (!quiet && surfaces[i].complex.num_faces() > 200000)
      std::cerr << "periodmatrix: component " << i << ": " << surfaces[i].complex.num_faces() << " faces...\n";
    AnalysisOptions o = options;
    if (!quiet)
      o.progress = [i](std::string_view stage, double seconds) {
        if (seconds >= 2.0)
          std::fprintf(stderr, "periodmatrix: component %zu: %.*s done at %.1f s\n", i, static_cast<int>(stage.size()),
                       stage.data(), seconds);
      };
    Analysis r = analyze(surfaces[i], o);
    if (!r.orientable)
      throw Error(ErrorCode::non_orientable,
                  "a non-orientable surface is not a Riemann surface and has no period matrix "
                  "(`periodmatrix topology` reports its homology)",
                  ErrorElement::component(static_cast<std::int64_t>(i)));
    r.component = static_cast<int>(i);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace pm::cli
