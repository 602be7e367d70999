// periodmatrix CLI: a small argument parser for the commands in apps/cmd_*.cpp, independent of
// main.cpp's so they can be dispatched with (argc, argv) alone.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace pm::cli {

struct CmdArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;  ///< valued options and flags ("1")

  bool has(const std::string& key) const { return options.count(key) > 0; }
  std::string get(const std::string& key, const std::string& fallback = "") const;
  double number(const std::string& key, double fallback) const;      ///< Error(usage) if not a number
  long long integer(const std::string& key, long long fallback) const;  ///< Error(usage) if not an integer
  /// Comma-separated numbers ("2,4,6"); Error(usage) on a bad entry or more than 64 entries.
  std::vector<double> numbers(const std::string& key) const;
};

/// Parses argv[0..argc): `flags` take no value, `valued` take the next argument; any other
/// "--x" is Error(usage).
CmdArgs parse_cmd_args(int argc, char** argv, const std::vector<std::string>& flags,
                       const std::vector<std::string>& valued);

}  // namespace pm::cli
