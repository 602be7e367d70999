// periodmatrix: the one exception type. Every failure carries a code (which is also the CLI's
// exit status) and the offending element, in the input's own numbering.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pm {

/// Error codes. The numeric value is the CLI exit status; each problem has its own.
enum class ErrorCode : int {
  internal = 1,            ///< a bug: an invariant of the library was violated
  usage = 2,               ///< bad command line or API arguments
  io = 3,                  ///< the file cannot be opened or read
  unsupported_format = 4,  ///< unknown extension or magic
  empty_file = 10,
  truncated_file = 11,
  bad_token = 12,
  index_out_of_range = 13,
  non_triangular_face = 14,
  repeated_index = 15,
  duplicate_face = 16,
  non_finite_coordinate = 17,
  degenerate_face = 18,    ///< zero area (or a violated triangle inequality for intrinsic lengths)
  non_manifold_edge = 19,
  non_manifold_vertex = 20,
  non_orientable = 21,
  count_too_large = 22,    ///< a header claims more elements than the file can hold
  invalid_length = 23,     ///< an intrinsic edge length that is not positive and finite
  bad_cycles = 30,         ///< a user-supplied cycle file that is not a set of closed walks / basis
  not_rational = 31,       ///< exact mode: a face whose 16A^2 is not a rational square
  boundary_not_simple = 32,
  open_surface = 33,       ///< an open mesh where a closed one is required (e.g. --no-double)
  numerical_failure = 34,  ///< a solve or factorization failed or did not reach its tolerance
  unsupported_precision = 35,
};

/// Short stable name of a code ("non_manifold_edge"), used in messages and JSON.
const char* error_code_name(ErrorCode code);

/// The offending element of an Error: a kind ("face", "vertex", "edge", "line", "component",
/// "cycle"; empty for free text) with its indices, and its text ("face 12", "edge (3, 17)").
/// The element IS its text (a std::string), so it prints and compares as before; renumbering
/// into the input's numbering reads `kind` and `indices`, never the text.
struct ErrorElement : std::string {
  std::string kind;
  std::vector<std::int64_t> indices;

  ErrorElement() = default;
  ErrorElement(std::string text) : std::string(std::move(text)) {}  // NOLINT: free text
  ErrorElement(const char* text) : std::string(text) {}             // NOLINT: free text
  ErrorElement(std::string kind, std::vector<std::int64_t> indices, std::string text);

  const std::string& text() const noexcept { return *this; }
  /// The same kind with other indices (the text rebuilt), e.g. a face renumbered.
  ErrorElement with_indices(std::vector<std::int64_t> indices) const;

  static ErrorElement face(std::int64_t f);
  static ErrorElement vertex(std::int64_t v);
  static ErrorElement edge(std::int64_t u, std::int64_t v);  ///< "edge (u, v)"
  static ErrorElement line(std::int64_t n);
  static ErrorElement component(std::int64_t c);
  static ErrorElement cycle(std::int64_t i);
};

/// The library's only exception. `element()` names the offending element (ErrorElement); it may
/// be empty when there is none. The message is "<code name>: <message> [<element text>]".
class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, std::string message, ErrorElement element = {});
  ErrorCode code() const noexcept { return code_; }
  const ErrorElement& element() const noexcept { return element_; }
  /// The message without the code prefix and the element suffix.
  const std::string& message() const noexcept { return message_; }
  int exit_status() const noexcept { return static_cast<int>(code_); }

 private:
  ErrorCode code_;
  std::string message_;
  ErrorElement element_;
};

}  // namespace pm
