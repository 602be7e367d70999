// periodmatrix: internal helpers of the mesh readers: a tokenizer over a memory buffer and
// locale-independent number parsing. Not part of the public API.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace pm::mesh_detail {

/// Nearest double of a decimal token (std::from_chars, locale independent; "inf"/"nan" accepted
/// and left to validation). Returns false when the token is not a number.
bool parse_double(std::string_view token, double& out);
/// A decimal integer token (optional sign). False when not an integer or out of int64 range.
bool parse_int(std::string_view token, std::int64_t& out);

/// Whitespace-separated tokens over a buffer. `comment` (0 for none) starts a comment running to
/// the end of the line. Tracks the 1-based line number for messages.
class TextScanner {
 public:
  TextScanner(std::string_view data, char comment) : data_(data), comment_(comment) {}

  /// Next token on the current line, or empty at end of line / file (does not cross '\n').
  std::string_view token_on_line();
  /// Next token, crossing line ends; empty only at end of file.
  std::string_view token();
  /// Skips the rest of the current line including its '\n'.
  void next_line();
  bool at_end() const { return pos_ >= data_.size(); }
  /// True when only blanks / a comment remain on the current line.
  bool at_line_end();
  int line() const { return line_; }
  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }
  std::string where() const { return "line " + std::to_string(line_); }

  /// Throws Error(bad_token) quoting the token and the line.
  [[noreturn]] void bad(std::string_view token, const std::string& expected) const;

 private:
  void skip_blanks();  // spaces, tabs, \r, comments; stops at '\n'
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
