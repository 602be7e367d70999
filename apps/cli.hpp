// periodmatrix CLI: what every subcommand shares — the parsed arguments, typed option readers,
// loading a mesh, and the typed analysis options of `period`. Subcommands are functions
// `int cmd_NAME(const Args&)` (apps/cmd_*.cpp) listed in the dispatch table of apps/main.cpp.
#pragma once
#include <map>
#include <string>
#include <vector>

#include <periodmatrix/periodmatrix.hpp>

namespace pm::cli {

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  bool has(const std::string& k) const { return options.count(k) > 0; }
  std::string get(const std::string& k, const std::string& dflt = "") const {
    auto it = options.find(k);
    return it == options.end() ? dflt : it->second;
  }
};

/// Options that take no value (everything else starting with "--" or "-x" takes one).
Args parse_args(int argc, char** argv, int first);
/// Error(usage, "unknown option") for any option not in `known`.
void check_known(const Args& a, const std::vector<std::string>& known);
double number_arg(const Args& a, const std::string& k, double dflt);
int int_arg(const Args& a, const std::string& k, int dflt);

/// load_surfaces with --triangulate and --punch applied.
std::vector<Surface> load_input(const Args& a, const std::string& path, bool allow_nonorientable);
/// One closed vertex walk per line (input numbering; '#' comments). Error(bad_cycles).
std::vector<std::vector<std::int64_t>> read_cycles_file(const std::string& path);

/// The AnalysisOptions of `period` (--precision, --solver, --cycles, --threads, ...), with a
/// stderr progress line per stage once a component has run for 2 s (unless --quiet).
AnalysisOptions analysis_options(const Args& a, std::size_t components, const std::string& input_name);
/// analyze() on every component; a non-orientable one is Error(non_orientable).
std::vector<Analysis> analyze_all(const Args& a, const std::vector<Surface>& surfaces, const AnalysisOptions& options);

/// Human-readable reports from the typed results.
std::string render_topology(const std::vector<Topology>& components);
/// The chosen methods ("energy", "gwy" or "all"), aligned matrices, Im eigenvalues, diagnostics
/// side by side, bounds and timings.
std::string render_period(const std::vector<Analysis>& components, const std::string& method);

// The subcommands (apps/cmd_*.cpp).
int cmd_period(const Args& a);
int cmd_default(const Args& a);
int cmd_topology(const Args& a);
int cmd_validate(const Args& a);
int cmd_compare(const Args& a);
int cmd_generate(const Args& a);

}  // namespace pm::cli
