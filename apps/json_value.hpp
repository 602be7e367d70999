// periodmatrix CLI (legacy, `reference` only): the former hand-written JSON value type, kept for
// apps/cmd_reference_table.cpp until it is ported to the JSON edge (lib/json). Not part of the
// library; nothing under lib/ uses it.
//
// A small JSON value type with a strict parser and a deterministic writer.
//
// * Numbers are kept as their source text (validated against the RFC 8259 grammar), so
//   high-precision decimal strings such as 40-digit period matrices survive a round trip; convert
//   them with pm::parse_scalar<T>(value.number_text()) at the precision you need.
// * Objects keep their members in input (or insertion) order; duplicate keys are rejected.
// * The parser is strict RFC 8259: no comments, no trailing commas, no NaN/Infinity, no leading
//   zeros, no control characters in strings, valid \u escapes (surrogate pairs joined) and
//   nothing but whitespace after the value. Every failure throws Error(bad_token, what, "line L
//   col C") with 1-based line and column (columns count bytes).
// * Limits: nesting depth and input size are bounded (LegacyJsonLimits); nothing is allocated in
//   proportion to a count read from the input — containers grow only as elements are parsed.
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace pm {

class JsonValue {
 public:
  enum class Kind { null, boolean, number, string, array, object };
  using Array = std::vector<JsonValue>;
  using Member = std::pair<std::string, JsonValue>;
  using Object = std::vector<Member>;

  JsonValue() = default;  ///< null
  static JsonValue make_bool(bool b);
  /// A number from its decimal text; throws Error(bad_token) if `text` is not a JSON number.
  static JsonValue make_number(const std::string& text);
  static JsonValue make_number(long long n);
  static JsonValue make_string(std::string s);
  static JsonValue make_array(Array items = {});
  static JsonValue make_object(Object members = {});

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::null; }
  bool is_bool() const { return kind_ == Kind::boolean; }
  bool is_number() const { return kind_ == Kind::number; }
  bool is_string() const { return kind_ == Kind::string; }
  bool is_array() const { return kind_ == Kind::array; }
  bool is_object() const { return kind_ == Kind::object; }

  /// Accessors; each throws Error(bad_token) naming the expected kind when the kind differs.
  bool as_bool() const;
  const std::string& number_text() const;
  const std::string& as_string() const;
  const Array& as_array() const;
  Array& as_array();
  const Object& as_object() const;
  Object& as_object();

  /// Object member by key, or nullptr (also for non-objects).
  const JsonValue* find(const std::string& key) const;
  /// Object member by key; throws Error(bad_token, ..., key) when absent or not an object.
  const JsonValue& at(const std::string& key) const;
  /// Appends a member to an object (replacing an existing key in place).
  void set(const std::string& key, JsonValue value);
  /// Appends to an array.
  void push_back(JsonValue value);

  bool operator==(const JsonValue& other) const;

 private:
  Kind kind_ = Kind::null;
  bool bool_ = false;
  std::string text_;  ///< number text or string contents (UTF-8)
  Array array_;
  Object object_;
};

struct LegacyJsonLimits {
  int max_depth = 256;                        ///< arrays/objects nested deeper are rejected
  std::size_t max_bytes = std::size_t(1) << 28;  ///< 256 MiB of input at most
};

/// Parses one JSON document. Throws Error(bad_token, message, "line L col C").
JsonValue parse_json(const std::string& text, const LegacyJsonLimits& limits = {});

/// Reads and parses a file; Error(io) when it cannot be read.
JsonValue read_json_file(const std::string& path, const LegacyJsonLimits& limits = {});

/// Serialises deterministically (members in stored order, strings escaped minimally: ", \\,
/// control characters as \n \t ... or \u00XX; other UTF-8 passed through).
/// indent < 0: compact, no whitespace. indent >= 0: pretty, `indent` spaces per level, one
/// member / element per line, except that an array holding only scalars is written on one line
/// as [a, b, c] (matrices print one row per line); empty containers as [] / {}; no trailing
/// newline.
std::string write_json(const JsonValue& value, int indent = 2);

/// The former reduce/compare reader: {"period_matrix": {re, im}} | {"components": [...]} | {re, im}.
struct PeriodMatrixText;
PeriodMatrixText read_period_matrix_json(const JsonValue& document, int component = 0);

}  // namespace pm
