// periodmatrix CLI: the one argument parser. Every subcommand (apps/cmd_*.cpp) declares its flags
// and valued options and parses the arguments after its command word; typed readers check values.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pm::cli {

struct CmdArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;  ///< valued options and flags ("1")

  bool has(const std::string& key) const { return options.count(key) > 0; }
  std::string get(const std::string& key, const std::string& fallback = "") const;
  double number(const std::string& key, double fallback) const;  ///< Error(usage) if not a number
  /// Error(usage) unless an integer ("12"; an integral decimal such as "12.0" or "1.2e1" is one too).
  long long integer(const std::string& key, long long fallback) const;
  /// integer() that also fits an int (Error(usage) otherwise).
  int small_integer(const std::string& key, int fallback) const;
  /// Comma-separated numbers ("2,4,6"); Error(usage) on a bad entry or more than 64 entries.
  std::vector<double> numbers(const std::string& key) const;
};

/// The number `text` spells in full (std::stod syntax), or nullopt: the one number reader of the CLI.
std::optional<double> parse_number(const std::string& text);

/// Parses argv[0..argc): `flags` take no value, `valued` take the next argument; any other
/// "-x" or "--x" (but not a negative number such as "-1" or "-.5") is Error(usage, "unknown option").
CmdArgs parse_cmd_args(int argc, char** argv, const std::vector<std::string>& flags,
                       const std::vector<std::string>& valued);

}  // namespace pm::cli
