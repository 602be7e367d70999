#include "cmd_args.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace pm::cli {

std::string CmdArgs::get(const std::string& key, const std::string& fallback) const {
  auto it = options.find(key);
  return it == options.end() ? fallback : it->second;
}

std::optional<double> parse_number(const std::string& text) {
  try {
    size_t pos = 0;
    const double v = std::stod(text, &pos);
    if (pos == text.size()) return v;
  } catch (...) {
  }
  return std::nullopt;
}

double CmdArgs::number(const std::string& key, double fallback) const {
  if (!has(key)) return fallback;
  const std::string& t = options.at(key);
  if (std::optional<double> v = parse_number(t)) return *v;
  throw Error(ErrorCode::usage, "option needs a number", key + " " + t);
}

long long CmdArgs::integer(const std::string& key, long long fallback) const {
  if (!has(key)) return fallback;
  const std::string& t = options.at(key);
  try {
    size_t pos = 0;
    const long long v = std::stoll(t, &pos, 10);
    if (pos == t.size()) return v;
  } catch (...) {
  }
  const std::optional<double> d = parse_number(t);  // "2.0", "1e3": integral decimals
  if (d && std::nearbyint(*d) == *d && std::fabs(*d) < 9.2e18) return static_cast<long long>(*d);
  throw Error(ErrorCode::usage, "option needs an integer", key + " " + t);
}

int CmdArgs::small_integer(const std::string& key, int fallback) const {
  const long long v = integer(key, fallback);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    throw Error(ErrorCode::usage, "option needs an integer", key + " " + options.at(key));
  return static_cast<int>(v);
}

std::vector<double> CmdArgs::numbers(const std::string& key) const {
  std::vector<double> out;
  if (!has(key)) return out;
  std::stringstream ss(options.at(key));
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::optional<double> v = parse_number(item);
    if (!v) throw Error(ErrorCode::usage, "option needs comma-separated numbers", key + " " + options.at(key));
    out.push_back(*v);
    if (out.size() > 64) throw Error(ErrorCode::usage, "too many numbers", key);
  }
  return out;
}

CmdArgs parse_cmd_args(int argc, char** argv, const std::vector<std::string>& flags, const std::vector<std::string>& valued) {
  CmdArgs a;
  for (int i = 0; i < argc; ++i) {
    std::string s = argv[i];
    if (s.size() >= 2 && s[0] == '-' && !(s.size() > 1 && (std::isdigit((unsigned char)s[1]) || s[1] == '.'))) {
      if (std::find(flags.begin(), flags.end(), s) != flags.end()) {
        a.options[s] = "1";
      } else if (std::find(valued.begin(), valued.end(), s) != valued.end()) {
        if (i + 1 >= argc) throw Error(ErrorCode::usage, "option needs a value", s);
        a.options[s] = argv[++i];
      } else {
        throw Error(ErrorCode::usage, "unknown option", s);
      }
    } else {
      a.positional.push_back(s);
    }
  }
  return a;
}

}  // namespace pm::cli
