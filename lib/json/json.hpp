// periodmatrix: the JSON edge. The only module that reads or writes JSON (nlohmann::ordered_json
// inside json.cpp; this header exposes strings and typed values only, so consumers need no JSON
// library). Schema "periodmatrix/1", README.md "Reading the output". Numbers at the working
// precision are decimal strings; bare numbers read from input keep their source text.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "api/analysis.hpp"
#include "extrapolate/extrapolate.hpp"
#include "reduce/compare.hpp"

namespace pm {

/// The JSON schema version written as "schema" at the top level.
inline constexpr const char* kSchemaVersion = "periodmatrix/1";

/// One component's object, exactly as in the CLI's `period --json` "components" array.
/// A non-orientable component has no period object: Error(non_orientable).
std::string to_json(const Analysis& analysis);
/// The whole document {"schema", "input", "components": [...]} of `period --json`.
std::string to_json(const std::vector<Analysis>& analyses, const std::string& input);
/// One component's object of `topology --json`.
std::string to_json(const Topology& topology);
/// The whole `topology --json` document.
std::string to_json(const std::vector<Topology>& topologies, const std::string& input);

/// `compare --json`: {"equivalent", "mirror", "transform", "distance", ..., "scalar",
/// "precision_bits", and for genus 1 "j1", "j2", "j_difference", "mirror_j_difference"}.
/// Decimal strings have `digits` significant digits (0: round-trip digits of T).
template <class T>
std::string to_json(const CompareResult<T>& result, int digits = 0);

/// `extrapolate --json`: {"schema", "kind": "extrapolation", "precision", "period_matrix",
/// "error_estimate", "orders", "orders_estimated", "observed_orders", "reliable", "warnings",
/// "weight_sum", "levels": [{"input", "faces", "period_matrix", "transform", "transform_from",
/// "distance_to_finer"}]}; matrices with `digits` digits, orders rounded to 3 decimals.
std::string to_json(const ExtrapolationResult<Mpfr>& result, const std::string& precision, int digits);

// ---- reading ----------------------------------------------------------------------------------

/// Limits of the reader: nesting depth and input size (nothing is allocated in proportion to a
/// count read from the input).
struct JsonLimits {
  int max_depth = 256;
  std::size_t max_bytes = std::size_t(1) << 28;  ///< 256 MiB
};

/// Extracts a period matrix from the JSON text of a document of one of these forms:
///   {"period_matrix": {"re": [[..]], "im": [[..]]}, ...}
///   {"components": [{"period_matrix": {...}}, ...], ...}   (the CLI's result; `component`-th)
///   {"re": [[..]], "im": [[..]]}
/// Entries are strings of decimal text or JSON numbers (their source text is kept, no digit is
/// lost through a double). Throws Error(bad_token, ..., "line L col C") for malformed JSON
/// (strict RFC 8259; duplicate keys rejected), Error(bad_token, ..., "<json path>") when the
/// shape is wrong (not square, re/im mismatch, g = 0 or g > 64, non-numeric entry) and
/// Error(usage) for a component out of range.
PeriodMatrixText read_period_matrix_json(const std::string& text, int component = 0,
                                         const JsonLimits& limits = {});
/// The same for a file; Error(io) when it cannot be read, positions prefixed by the path.
PeriodMatrixText read_period_matrix_file(const std::string& path, int component = 0,
                                         const JsonLimits& limits = {});

/// One curve of a reference file {"curves": {name: {"genus", "riemann_matrix": {"re", "im"},
/// "j_invariant_exact"?}}} (e.g. ../shared/reference/riemann_matrices.json), in file order.
struct ReferenceCurve {
  std::string name;
  int genus = 0;
  PeriodMatrixText riemann_matrix;
  std::string j_invariant_exact;  ///< decimal text, or empty
};
std::vector<ReferenceCurve> read_reference_curves(const std::string& path);

/// The published reference table (reference/reference.json), written by `periodmatrix reference
/// --write` and read back by `reference --check`. Matrices are decimal text, kept digit for digit.
inline constexpr const char* kReferenceSchemaVersion = "periodmatrix-reference/1";
struct ReferenceTableEntry {
  std::string id, description;
  int genus = 0;
  std::vector<std::string> command;  ///< generate ... (without -o)
  std::string command_text;
  long long faces = 0;
  int precision_bits = 0;   ///< "discrete": the mesh's period matrix at this precision
  int verified_digits = 0;
  PeriodMatrixText discrete;
  struct Limit {
    std::vector<std::vector<std::string>> family;  ///< generate commands, coarse to fine
    std::vector<long long> faces;
    std::vector<long long> orders;
    PeriodMatrixText period_matrix;
    std::string error_estimate;
    bool reliable = false;
    std::vector<std::string> warnings;
    std::string error_vs_exact;  ///< empty: no exact value
  };
  std::optional<Limit> limit;
  struct Exact {
    std::string source;
    PeriodMatrixText period_matrix;
    std::string distance_discrete_exact;
  };
  std::optional<Exact> exact;
};
struct ReferenceTable {
  std::string conventions;
  std::vector<ReferenceTableEntry> entries;
};
/// {"schema", "conventions", "entries": [{"id", "description", "genus", "command", "command_text",
/// "faces", "discrete": {"precision_bits", "verified_digits", "period_matrix"}, "limit"?: {"family",
/// "faces", "orders", "period_matrix", "error_estimate", "reliable", "warnings", "error_vs_exact"?},
/// "exact"?: {"source", "period_matrix"}, "distance_discrete_exact"?}]}
std::string to_json(const ReferenceTable& table);
/// Reads what to_json(ReferenceTable) writes; Error(io) when it cannot be read, Error(bad_token,
/// ..., "<path> <json path>") for malformed JSON, a wrong schema, or a missing or mistyped member.
ReferenceTable read_reference_table(const std::string& path);

}  // namespace pm
