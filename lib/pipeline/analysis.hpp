// periodmatrix: the whole pipeline for one connected component — topology, symplectic basis,
// doubling of open surfaces, harmonic forms and period matrices at a chosen precision — with its
// results as a JSON object of the documented schema (README.md, "JSON output"). The CLI prints
// these objects, or renders them for humans (pipeline/render.hpp).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/complex.hpp"
#include "core/json.hpp"
#include "solve/solver.hpp"

namespace pm {

/// The JSON schema version written as "schema" at the top level.
inline constexpr const char* kSchemaVersion = "periodmatrix/1";

/// The working precision, chosen once at the API/CLI boundary.
struct PrecisionSpec {
  enum class Kind { float64, long_double, float128, mpfr, exact };
  Kind kind = Kind::float64;
  int bits = 53;  ///< requested bits (mpfr); the effective ones are reported
  /// "double" | "long-double" | "float128" | "exact" | BITS (24..4096). Error(unsupported_precision).
  static PrecisionSpec parse(const std::string& text);
  std::string name() const;
};

struct AnalysisOptions {
  PrecisionSpec precision;
  bool intrinsic_delaunay = false;  ///< flip to the intrinsic Delaunay triangulation first
  bool allow_double = true;         ///< open surfaces are doubled; false: Error(open_surface)
  bool exact_input = false;         ///< parse decimal text coordinates exactly (exact precision)
  SolverOptions solver;
  /// User cycles (--cycles): closed vertex walks in the input's numbering; empty: computed basis.
  std::vector<std::vector<std::int64_t>> user_cycles;
  bool keep_forms = false;  ///< keep the per-edge harmonic forms and matrices (for --dump)
  bool error_estimate = true;  ///< residual-based estimate of the correct digits (proofs/error-bounds.md)
  bool verify = false;         ///< --verify: recompute at twice the bits, report agreeing digits
  bool certify = false;        ///< --certify: rigorous enclosure of diag Im Ω of the polyhedral surface
  int exact_digits = 40;       ///< digits printed in exact mode
  int root_vertex = 0;      ///< base point of the greedy loops (component numbering)
};

/// Topology of one component: V, E, F, χ, orientability, genus, boundary loops, homology with
/// torsion, and — for closed orientable surfaces of genus ≥ 1 — the canonical symplectic basis
/// (cycles as vertex lists in the input numbering, first vertex repeated) and its intersection
/// matrix (J). Non-orientable surfaces get "genus": null and "nonorientable_genus".
JsonValue topology_json(const Surface& surface, int component_index, const AnalysisOptions& options = {});

/// Matrices kept for --dump (text tables written by the CLI).
struct PeriodDump {
  std::string name;                           ///< e.g. "component0"
  std::vector<std::pair<std::string, std::vector<std::vector<std::string>>>> tables;
};

/// Everything topology_json reports plus the period matrix (default method, energy), both methods
/// with diagnostics, the bounds, precision, solver report and timings. Open surfaces are doubled
/// (Error(open_surface) when options.allow_double is false); genus 0 gives an empty matrix and a
/// note. Throws Error(non_orientable) for a non-orientable component.
JsonValue period_json(const Surface& surface, int component_index, const AnalysisOptions& options,
                      PeriodDump* dump = nullptr);

/// The top-level document {"schema": ..., "components": [...]} around per-component objects.
JsonValue result_document(const std::string& input, JsonValue::Array components,
                          const std::vector<std::string>& notes = {});

}  // namespace pm
