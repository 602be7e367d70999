// periodmatrix CLI: what every subcommand shares — loading a mesh, and the typed analysis options
// of `period`. Subcommands are functions `int cmd_NAME(int argc, char** argv)` (apps/cmd_*.cpp, the
// arguments after the command word, parsed with parse_cmd_args of apps/cmd_args.hpp) listed in the
// dispatch table of apps/main.cpp.
#pragma once
#include <string>
#include <vector>

#include <periodmatrix/periodmatrix.hpp>

#include "cmd_args.hpp"

namespace pm::cli {

/// load_surfaces with --triangulate and --punch applied.
std::vector<Surface> load_input(const CmdArgs& a, const std::string& path, bool allow_nonorientable);
/// One closed vertex walk per line (input numbering; '#' comments). Error(bad_cycles).
std::vector<std::vector<std::int64_t>> read_cycles_file(const std::string& path);

/// The AnalysisOptions of `period` (--precision, --solver, --cycles, --threads, ...), with a
/// stderr progress line per stage once a component has run for 2 s (unless --quiet).
AnalysisOptions analysis_options(const CmdArgs& a, std::size_t components, const std::string& input_name);
/// analyze() on every component; a non-orientable one is Error(non_orientable). Several
/// components run in parallel (up to --threads of them), each on one thread with the BLAS pinned
/// to one: the same bits as --threads 1, whatever the thread count.
std::vector<Analysis> analyze_all(const CmdArgs& a, const std::vector<Surface>& surfaces, const AnalysisOptions& options);

/// Human-readable reports from the typed results.
std::string render_topology(const std::vector<Topology>& components);
/// The chosen methods ("energy", "gwy" or "all"), aligned matrices, Im eigenvalues, diagnostics
/// side by side, bounds and timings.
std::string render_period(const std::vector<Analysis>& components, const std::string& method);

// The subcommands (apps/cmd_*.cpp); argv starts after the command word (cmd_default: after the
// program name).
int cmd_period(int argc, char** argv);
int cmd_default(int argc, char** argv);
int cmd_topology(int argc, char** argv);
int cmd_validate(int argc, char** argv);
int cmd_compare(int argc, char** argv);
int cmd_generate(int argc, char** argv);

}  // namespace pm::cli
