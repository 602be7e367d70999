// periodmatrix: internal helpers of the mesh readers: a tokenizer over a memory buffer and
// locale-independent number parsing. Not part of the public API.
#pragma once
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace pm::mesh_detail {

/// Nearest double of a decimal token (std::from_chars, locale independent; "inf"/"nan" accepted
/// and left to validation). Returns false when the token is not a number.
inline bool parse_double(std::string_view t, double& out);
/// A decimal integer token (optional sign). False when not an integer or out of int64 range.
inline bool parse_int(std::string_view t, std::int64_t& out) {
  if (t.empty()) return false;
  std::string_view body = t;
  if (body[0] == '+') body.remove_prefix(1);
  if (body.empty() || body[0] == '+') return false;
  auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), out);
  return ec == std::errc() && ptr == body.data() + body.size();
}
/// Out-of-range decimal tokens (overflow to +-inf, underflow): strtod in the "C" locale.
double parse_double_out_of_range(std::string_view token);

inline bool parse_double(std::string_view t, double& out) {
  if (t.empty()) return false;
  std::string_view body = t;
  if (body[0] == '+') body.remove_prefix(1);
  if (body.empty() || body[0] == '+') return false;
  auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), out, std::chars_format::general);
  if (ptr != body.data() + body.size()) return false;
  if (ec == std::errc::result_out_of_range) {
    out = parse_double_out_of_range(t);
    return true;
  }
  return ec == std::errc();
}

/// Whitespace-separated tokens over a buffer. `comment` (0 for none) starts a comment running to
/// the end of the line. Tracks the 1-based line number for messages. The scanning members are
/// inline: the readers call them once per number.
class TextScanner {
 public:
  TextScanner(std::string_view data, char comment) : data_(data), comment_(comment) {}

  /// Next token on the current line, or empty at end of line / file (does not cross '\n').
  std::string_view token_on_line() {
    skip_blanks();
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !is_space(data_[pos_]) && data_[pos_] != comment_or_nul()) ++pos_;
    return data_.substr(start, pos_ - start);
  }
  /// Next token, crossing line ends; empty only at end of file.
  std::string_view token() {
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
  /// Skips the rest of the current line including its '\n'.
  void next_line() {
    const void* nl = pos_ < data_.size() ? std::memchr(data_.data() + pos_, '\n', data_.size() - pos_) : nullptr;
    if (!nl) {
      pos_ = data_.size();
      return;
    }
    pos_ = static_cast<std::size_t>(static_cast<const char*>(nl) - data_.data()) + 1;
    ++line_;
  }
  bool at_end() const { return pos_ >= data_.size(); }
  /// True when only blanks / a comment remain on the current line.
  bool at_line_end() {
    skip_blanks();
    return pos_ >= data_.size() || data_[pos_] == '\n';
  }
  int line() const { return line_; }
  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }
  std::string where() const { return "line " + std::to_string(line_); }

  /// Throws Error(bad_token) quoting the token and the line.
  [[noreturn]] void bad(std::string_view token, const std::string& expected) const;

 private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
  static bool is_space(char c) { return is_blank(c) || c == '\n'; }
  // The comment character, or a value no token character can equal when there is none: '\n'
  // (already a separator).
  char comment_or_nul() const { return comment_ ? comment_ : '\n'; }
  void skip_blanks() {  // spaces, tabs, \r, comments; stops at '\n'
    while (pos_ < data_.size()) {
      const char c = data_[pos_];
      if (is_blank(c)) {
        ++pos_;
      } else if (comment_ && c == comment_) {
        while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }
  std::string_view data_;
  char comment_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

/// Largest number of whitespace-separated tokens `bytes` bytes can hold: (bytes + 1) / 2.
inline std::uint64_t max_tokens(std::size_t bytes) { return (static_cast<std::uint64_t>(bytes) + 1) / 2; }

/// Throws Error(count_too_large, element "header") unless needed <= 2 * available.
/// `needed` is the minimal encoding of the claimed elements (bytes or tokens), so a header whose
/// counts need more than twice what the rest of the file holds is rejected before anything is
/// allocated from it, while a file cut short (up to half of its data missing, as seen from the
/// minimal encoding) still gets truncated_file naming the first missing element. Allocation
/// from a count is thereby bounded by a constant times the file size.
void check_count(unsigned __int128 needed, std::uint64_t available, const std::string& claim);

}  // namespace pm::mesh_detail
