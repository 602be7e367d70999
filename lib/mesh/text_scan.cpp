#include "mesh/text_scan.hpp"

#include <charconv>
#include <clocale>
#include <cstdlib>
#include <limits>
#include <locale.h>
#include <vector>

namespace pm::mesh_detail {

namespace {
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool is_space(char c) { return is_blank(c) || c == '\n'; }

// strtod in the "C" locale, for the rare tokens from_chars reports out of range (overflow to
// +-inf, underflow to the nearest subnormal or zero): strtod rounds those correctly.
double strtod_c_locale(std::string_view token) {
  static locale_t c_locale = newlocale(LC_ALL_MASK, "C", static_cast<locale_t>(nullptr));
  std::string s(token);
  return strtod_l(s.c_str(), nullptr, c_locale);
}
}  // namespace

bool parse_double(std::string_view t, double& out) {
  if (t.empty()) return false;
  std::string_view body = t;
  if (body[0] == '+') body.remove_prefix(1);
  if (body.empty() || body[0] == '+') return false;
  auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), out, std::chars_format::general);
  if (ptr != body.data() + body.size()) return false;
  if (ec == std::errc::result_out_of_range) {
    out = strtod_c_locale(t);
    return true;
  }
  return ec == std::errc();
}

bool parse_int(std::string_view t, std::int64_t& out) {
  if (t.empty()) return false;
  std::string_view body = t;
  if (body[0] == '+') body.remove_prefix(1);
  if (body.empty() || body[0] == '+') return false;
  auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), out);
  return ec == std::errc() && ptr == body.data() + body.size();
}

void TextScanner::skip_blanks() {
  while (pos_ < data_.size()) {
    char c = data_[pos_];
    if (is_blank(c)) {
      ++pos_;
    } else if (comment_ && c == comment_) {
      while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
}

std::string_view TextScanner::token_on_line() {
  skip_blanks();
  std::size_t start = pos_;
  while (pos_ < data_.size() && !is_space(data_[pos_]) && !(comment_ && data_[pos_] == comment_)) ++pos_;
  return data_.substr(start, pos_ - start);
}

std::string_view TextScanner::token() {
  for (;;) {
    skip_blanks();
    if (pos_ < data_.size() && data_[pos_] == '\n') {
      ++pos_;
      ++line_;
      continue;
    }
    return token_on_line();
  }
}

void TextScanner::next_line() {
  while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
  if (pos_ < data_.size()) {
    ++pos_;
    ++line_;
  }
}

bool TextScanner::at_line_end() {
  skip_blanks();
  return pos_ >= data_.size() || data_[pos_] == '\n';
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
