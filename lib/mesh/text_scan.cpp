#include "mesh/text_scan.hpp"

#include <charconv>
#include <clocale>
#include <cstdlib>
#include <limits>
#include <locale.h>
#include <vector>

namespace pm::mesh_detail {

// strtod in the "C" locale, for the rare tokens from_chars reports out of range (overflow to
// +-inf, underflow to the nearest subnormal or zero): strtod rounds those correctly.
double parse_double_out_of_range(std::string_view token) {
  static locale_t c_locale = newlocale(LC_ALL_MASK, "C", static_cast<locale_t>(nullptr));
  std::string s(token);
  return strtod_l(s.c_str(), nullptr, c_locale);
}

void TextScanner::bad(std::string_view token, const std::string& expected) const {
  std::string shown(token.substr(0, 40));
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  throw Error(ErrorCode::bad_token, "expected " + expected + ", found '" + shown + "'", where());
}

void check_count(unsigned __int128 needed, std::uint64_t available, const std::string& claim) {
  if (needed > 2 * static_cast<unsigned __int128>(available))
    throw Error(ErrorCode::count_too_large,
                "header claims " + claim + ", more than twice what the remaining " + std::to_string(available) +
                    " bytes/tokens can hold in their shortest form",
                "header");
}

}  // namespace pm::mesh_detail
