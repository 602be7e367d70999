// periodmatrix: command-line interface on top of the typed library API (<periodmatrix/periodmatrix.hpp>).
// See README.md for the commands and the JSON schema. A subcommand is a function
// `int cmd_NAME(int argc, char** argv)` in apps/cmd_*.cpp (the arguments after its command word,
// parsed with parse_cmd_args), declared in apps/cli.hpp or apps/cmd_*.hpp and listed in kCommands.
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

#include "cli.hpp"
#include "cmd_reference.hpp"
#include "cmd_study.hpp"

namespace {

using namespace pm;
using namespace pm::cli;

const char* kUsage = R"(usage:
  periodmatrix                                   period matrix of the built-in genus-2 surface
  periodmatrix period MESH [options]             period matrix of every component of MESH
  periodmatrix topology MESH [--json]            topology, homology and symplectic basis
  periodmatrix validate MESH                     list every problem of MESH (exit status of the first)
  periodmatrix compare A B [--tol T] [--json]    are two period matrices Sp(2g,Z)-equivalent?
  periodmatrix generate KIND [params] -o FILE    write a reference surface (see README)
  periodmatrix extrapolate MESH1 MESH2 ... [--json] [--orders 2,4,6] [--subdivide K [--graded]]   limit h -> 0
  periodmatrix reference --check [--file F] [--max-faces N]   check the published reference table
  periodmatrix study MESH [--precisions 24,53,..] [--levels K] --out DIR   rounding vs discretisation error

period options:
  --method energy|gwy|all     methods shown (JSON always holds all); default energy
  --json                      print the versioned JSON result instead of the report
  --precision P               double | long-double | float128 | BITS (24..4096, MPFR) | exact ; default double
  --exact-input               parse decimal coordinates/lengths exactly (exact mode)
  --digits N                  digits printed in exact mode (default 40)
  --verify                    recompute at twice the bits and report the agreeing digits
  --certify                   rigorous interval enclosure of diag Im Omega of the polyhedral surface
  --subdivide K [--graded]    K midpoint subdivisions first (same polyhedral surface); --graded splits
                              edges at cone points above 2 pi closer to the cone (same face count)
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
  --threads N                 threads of the library's loops and BLAS (0: PM_THREADS or all cores)
  --deterministic             one fixed thread configuration: the same bits on any machine
  --quiet                     no progress messages (otherwise one line per stage after 2 s)
MESH formats: .off .obj .ply (ascii/binary) .stl (ascii/binary) .pmi (intrinsic, docs/intrinsic-format.md)
)";

struct Command {
  const char* name;
  int (*run)(int, char**);
};

/// The dispatch table: adding a subcommand is one line here (and its cmd_*.cpp).
const Command kCommands[] = {
    {"period", cmd_period},           {"topology", cmd_topology},          {"validate", cmd_validate},
    {"compare", cmd_compare},         {"generate", cmd_generate},          {"extrapolate", cmd_extrapolate},
    {"reference", cmd_reference_table}, {"study", cmd_study},
};

int dispatch(int argc, char** argv) {
  const std::string cmd = argc >= 2 ? argv[1] : "";
  if (cmd == "--help" || cmd == "help" || cmd == "-h") {
    std::cout << kUsage;
    return 0;
  }
  if (cmd.empty() || cmd.rfind("--", 0) == 0) return cmd_default(argc - 1, argv + 1);
  if (cmd == "generate" && is_generate_family(argc - 2, argv + 2)) return cmd_generate_family(argc - 2, argv + 2);
  for (const Command& c : kCommands)
    if (cmd == c.name) return c.run(argc - 2, argv + 2);
  std::string names;
  for (const Command& c : kCommands) names += (names.empty() ? "" : ", ") + std::string(c.name);
  throw Error(ErrorCode::usage, "unknown command (" + names + ")", cmd);
}

}  // namespace

/// Large blocks on transparent huge pages (issue 9): when the kernel gives huge pages only on
/// request (THP mode "madvise"), glibc's malloc asks for them with the tunable
/// glibc.malloc.hugetlb=1, which must be in the environment when the process starts; so the
/// process re-executes itself once with it (one exec, about a millisecond). It changes the page
/// faults of the large arrays (one per 2 MiB instead of one per 4 KiB), never a result.
/// Skipped when GLIBC_TUNABLES is already set (the user's choice wins) or PERIODMATRIX_NO_HUGEPAGES
/// is set. Measured in bench/RESULTS.md, "Period at 1.66M faces: huge pages". The same exec sets
/// OPENBLAS_THREAD_TIMEOUT=4 unless set (bench/RESULTS.md, "256 bits against double, session 5").
void reexec_with_huge_page_malloc(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (std::getenv("GLIBC_TUNABLES") || std::getenv("PERIODMATRIX_NO_HUGEPAGES")) return;
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  if (!std::getline(mode, line) || line.find("[madvise]") == std::string::npos) return;
  if (setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 0) != 0) return;
  setenv("OPENBLAS_THREAD_TIMEOUT", "4", 0);  // idle BLAS workers sleep at once instead of spinning
  execv("/proc/self/exe", argv);
  unsetenv("GLIBC_TUNABLES");  // exec failed: go on without it
#else
  (void)argv;
#endif
}

int main(int argc, char** argv) {
  reexec_with_huge_page_malloc(argv);
  try {
    return dispatch(argc, argv);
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
