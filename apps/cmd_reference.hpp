// periodmatrix CLI: the commands of apps/cmd_generate_family.cpp, apps/cmd_extrapolate.cpp and
// apps/cmd_reference_table.cpp. Each takes the arguments after its command word(s).
#pragma once
#include <string>

#include <periodmatrix/periodmatrix.hpp>

namespace pm::cli {

/// The default (energy) method's Ω of one surface at `precision` (parse_precision text), as the
/// decimal strings of the JSON, without the error estimate (extrapolate and reference).
PeriodMatrixText period_matrix_text(const Surface& surface, const std::string& precision);

/// True for `generate hyperelliptic ... --faces N` and `generate KIND ... --levels L` (argv
/// starts after "generate").
bool is_generate_family(int argc, char** argv);
/// generate hyperelliptic --branch "x,y;...;inf" --faces N [--levels L] -o FILE|DIR, and
/// generate torus --R --r --n --m --levels L -o DIR (argv starts at KIND).
int cmd_generate_family(int argc, char** argv);
/// extrapolate MESH1 MESH2 ... [--json] [--precision P] [--orders 2,4,6] [--subdivide K]
int cmd_extrapolate(int argc, char** argv);
/// reference --check [--file F] [--max-faces N] | reference --write DIR [--sage FILE]
int cmd_reference_table(int argc, char** argv);

}  // namespace pm::cli
