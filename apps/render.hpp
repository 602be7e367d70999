// periodmatrix CLI: human-readable rendering of the pipeline's JSON results.
#pragma once
#include <string>

#include "core/json.hpp"

namespace pm::cli {

/// Topology of every component, one block each.
std::string render_topology(const JsonValue& document);
/// Period matrices: the chosen methods ("energy", "gwy" or "all"), aligned matrices, Im
/// eigenvalues, diagnostics side by side, bounds and timings.
std::string render_period(const JsonValue& document, const std::string& method);

}  // namespace pm::cli
