// periodmatrix: the JSON edge. The only module that reads or writes JSON (nlohmann::ordered_json
// inside json.cpp; this header exposes strings and typed values only). Schema "periodmatrix/1",
// README.md "Reading the output". Numbers at the working precision are decimal strings.
#pragma once
#include <string>
#include <vector>

#include "api/analysis.hpp"

namespace pm {

/// The JSON schema version written as "schema" at the top level.
inline constexpr const char* kSchemaVersion = "periodmatrix/1";

/// One component's object, exactly as in the CLI's `period --json` "components" array.
std::string to_json(const Analysis& analysis);
/// The whole document {"schema", "input", "components": [...]} of `period --json`.
std::string to_json(const std::vector<Analysis>& analyses, const std::string& input);
/// One component's object of `topology --json`.
std::string to_json(const Topology& topology);
/// The whole `topology --json` document.
std::string to_json(const std::vector<Topology>& topologies, const std::string& input);

}  // namespace pm
