#include "json_value.hpp"

#include "reduce/compare.hpp"

#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace pm {

namespace {

const char* kind_name(JsonValue::Kind k) {
  switch (k) {
    case JsonValue::Kind::null: return "null";
    case JsonValue::Kind::boolean: return "boolean";
    case JsonValue::Kind::number: return "number";
    case JsonValue::Kind::string: return "string";
    case JsonValue::Kind::array: return "array";
    case JsonValue::Kind::object: return "object";
  }
  return "?";
}

[[noreturn]] void wrong_kind(JsonValue::Kind want, JsonValue::Kind got) {
  throw Error(ErrorCode::bad_token,
              std::string("JSON: expected ") + kind_name(want) + ", found " + kind_name(got));
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Length of the longest prefix of s[pos..] that is a JSON number, or 0 when none. Sets `ok` to
// false when the prefix is malformed (e.g. "01", "1.", "1e", "-").
std::size_t scan_number(const std::string& s, std::size_t pos, bool& ok, std::size_t& bad_at) {
  std::size_t i = pos;
  ok = true;
  auto fail = [&](std::size_t at) {
    ok = false;
    bad_at = at;
    return i - pos;
  };
  if (i < s.size() && s[i] == '-') ++i;
  if (i >= s.size() || !is_digit(s[i])) return fail(i);
  if (s[i] == '0') {
    ++i;
    if (i < s.size() && is_digit(s[i])) return fail(i);  // leading zero
  } else {
    while (i < s.size() && is_digit(s[i])) ++i;
  }
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (i >= s.size() || !is_digit(s[i])) return fail(i);
    while (i < s.size() && is_digit(s[i])) ++i;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (i >= s.size() || !is_digit(s[i])) return fail(i);
    while (i < s.size() && is_digit(s[i])) ++i;
  }
  return i - pos;
}

void append_utf8(std::string& out, unsigned cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

class Parser {
 public:
  Parser(const std::string& text, const LegacyJsonLimits& limits) : s_(text), limits_(limits) {}

  JsonValue parse_document() {
    if (s_.size() > limits_.max_bytes)
      throw Error(ErrorCode::bad_token,
                  "JSON: input of " + std::to_string(s_.size()) + " bytes exceeds the limit of " +
                      std::to_string(limits_.max_bytes),
                  "line 1 col 1");
    skip_ws();
    if (pos_ >= s_.size()) fail("JSON: empty input");
    JsonValue v = parse_value(0);
    skip_ws();
    if (pos_ < s_.size()) fail("JSON: unexpected text after the value");
    return v;
  }

 private:
  const std::string& s_;
  LegacyJsonLimits limits_;
  std::size_t pos_ = 0;

  std::string where(std::size_t at) const {
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < at && i < s_.size(); ++i) {
      if (s_[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    return "line " + std::to_string(line) + " col " + std::to_string(col);
  }
  [[noreturn]] void fail(const std::string& what) const { fail_at(what, pos_); }
  [[noreturn]] void fail_at(const std::string& what, std::size_t at) const {
    throw Error(ErrorCode::bad_token, what, where(at));
  }

  void skip_ws() {
    while (pos_ < s_.size() &&
           (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r'))
      ++pos_;
  }

  void expect_literal(const char* lit) {
    std::size_t start = pos_;
    for (const char* p = lit; *p; ++p, ++pos_)
      if (pos_ >= s_.size() || s_[pos_] != *p) fail_at("JSON: invalid literal", start);
  }

  JsonValue parse_value(int depth) {
    if (pos_ >= s_.size()) fail("JSON: unexpected end of input, expected a value");
    char c = s_[pos_];
    switch (c) {
      case '{': return parse_object(depth + 1);
      case '[': return parse_array(depth + 1);
      case '"': return JsonValue::make_string(parse_string());
      case 't': expect_literal("true"); return JsonValue::make_bool(true);
      case 'f': expect_literal("false"); return JsonValue::make_bool(false);
      case 'n': expect_literal("null"); return JsonValue();
      default: break;
    }
    if (c == '-' || is_digit(c)) {
      bool ok = true;
      std::size_t bad_at = pos_;
      std::size_t len = scan_number(s_, pos_, ok, bad_at);
      if (!ok) fail_at("JSON: malformed number", bad_at);
      std::size_t start = pos_;
      pos_ += len;
      return JsonValue::make_number(s_.substr(start, len));
    }
    fail(std::string("JSON: unexpected character '") + (c >= 32 && c < 127 ? std::string(1, c) : "?") +
         "'");
  }

  void check_depth(int depth) const {
    if (depth > limits_.max_depth)
      fail("JSON: nesting deeper than " + std::to_string(limits_.max_depth) + " levels");
  }

  JsonValue parse_array(int depth) {
    check_depth(depth);
    ++pos_;  // '['
    JsonValue out = JsonValue::make_array();
    skip_ws();
    if (pos_ < s_.size() && s_[pos_] == ']') {
      ++pos_;
      return out;
    }
    for (;;) {
      skip_ws();
      out.push_back(parse_value(depth));
      skip_ws();
      if (pos_ >= s_.size()) fail("JSON: unexpected end of input in an array");
      if (s_[pos_] == ',') {
        ++pos_;
        skip_ws();
        if (pos_ < s_.size() && s_[pos_] == ']') fail("JSON: trailing comma in an array");
        continue;
      }
      if (s_[pos_] == ']') {
        ++pos_;
        return out;
      }
      fail("JSON: expected ',' or ']' in an array");
    }
  }

  JsonValue parse_object(int depth) {
    check_depth(depth);
    ++pos_;  // '{'
    JsonValue out = JsonValue::make_object();
    skip_ws();
    if (pos_ < s_.size() && s_[pos_] == '}') {
      ++pos_;
      return out;
    }
    for (;;) {
      skip_ws();
      if (pos_ >= s_.size()) fail("JSON: unexpected end of input in an object");
      if (s_[pos_] != '"') fail("JSON: expected a string key in an object");
      std::size_t key_at = pos_;
      std::string key = parse_string();
      if (out.find(key)) fail_at("JSON: duplicate key \"" + key + "\"", key_at);
      skip_ws();
      if (pos_ >= s_.size() || s_[pos_] != ':') fail("JSON: expected ':' after an object key");
      ++pos_;
      skip_ws();
      out.as_object().emplace_back(std::move(key), parse_value(depth));
      skip_ws();
      if (pos_ >= s_.size()) fail("JSON: unexpected end of input in an object");
      if (s_[pos_] == ',') {
        ++pos_;
        skip_ws();
        if (pos_ < s_.size() && s_[pos_] == '}') fail("JSON: trailing comma in an object");
        continue;
      }
      if (s_[pos_] == '}') {
        ++pos_;
        return out;
      }
      fail("JSON: expected ',' or '}' in an object");
    }
  }

  unsigned parse_hex4() {
    if (pos_ + 4 > s_.size()) fail("JSON: truncated \\u escape");
    unsigned v = 0;
    for (int k = 0; k < 4; ++k) {
      char c = s_[pos_];
      unsigned d;
      if (c >= '0' && c <= '9') d = static_cast<unsigned>(c - '0');
      else if (c >= 'a' && c <= 'f') d = static_cast<unsigned>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') d = static_cast<unsigned>(c - 'A' + 10);
      else fail("JSON: invalid hex digit in a \\u escape");
      v = v * 16 + d;
      ++pos_;
    }
    return v;
  }

  std::string parse_string() {
    ++pos_;  // opening quote
    std::string out;
    for (;;) {
      if (pos_ >= s_.size()) fail("JSON: unterminated string");
      unsigned char c = static_cast<unsigned char>(s_[pos_]);
      if (c == '"') {
        ++pos_;
        return out;
      }
      if (c < 0x20) fail("JSON: control character in a string");
      if (c != '\\') {
        out += static_cast<char>(c);
        ++pos_;
        continue;
      }
      std::size_t esc_at = pos_;
      ++pos_;
      if (pos_ >= s_.size()) fail("JSON: unterminated escape");
      char e = s_[pos_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = parse_hex4();
          if (cp >= 0xDC00 && cp <= 0xDFFF) fail_at("JSON: lone low surrogate", esc_at);
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (pos_ + 2 > s_.size() || s_[pos_] != '\\' || s_[pos_ + 1] != 'u')
              fail_at("JSON: high surrogate without a low surrogate", esc_at);
            pos_ += 2;
            unsigned lo = parse_hex4();
            if (lo < 0xDC00 || lo > 0xDFFF)
              fail_at("JSON: high surrogate without a low surrogate", esc_at);
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          append_utf8(out, cp);
          break;
        }
        default: fail_at("JSON: invalid escape", esc_at);
      }
    }
  }
};

void write_string(std::string& out, const std::string& s) {
  out += '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          const char* hex = "0123456789abcdef";
          out += "\\u00";
          out += hex[c >> 4];
          out += hex[c & 15];
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += '"';
}

void write_value(std::string& out, const JsonValue& v, int indent, int level) {
  auto newline = [&](int lvl) {
    if (indent < 0) return;
    out += '\n';
    out.append(static_cast<std::size_t>(indent) * static_cast<std::size_t>(lvl), ' ');
  };
  switch (v.kind()) {
    case JsonValue::Kind::null: out += "null"; return;
    case JsonValue::Kind::boolean: out += v.as_bool() ? "true" : "false"; return;
    case JsonValue::Kind::number: out += v.number_text(); return;
    case JsonValue::Kind::string: write_string(out, v.as_string()); return;
    case JsonValue::Kind::array: {
      const auto& a = v.as_array();
      if (a.empty()) {
        out += "[]";
        return;
      }
      // Pretty mode keeps an array of scalars on one line ("[1, 2, 3]"), so matrices read
      // as one row per line.
      bool flat = indent >= 0;
      for (const auto& item : a) flat = flat && !item.is_array() && !item.is_object();
      out += '[';
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (i) out += flat ? ", " : ",";
        if (flat) {
          write_value(out, a[i], indent, level + 1);
          continue;
        }
        newline(level + 1);
        write_value(out, a[i], indent, level + 1);
      }
      if (!flat) newline(level);
      out += ']';
      return;
    }
    case JsonValue::Kind::object: {
      const auto& o = v.as_object();
      if (o.empty()) {
        out += "{}";
        return;
      }
      out += '{';
      for (std::size_t i = 0; i < o.size(); ++i) {
        if (i) out += ',';
        newline(level + 1);
        write_string(out, o[i].first);
        out += indent < 0 ? ":" : ": ";
        write_value(out, o[i].second, indent, level + 1);
      }
      newline(level);
      out += '}';
      return;
    }
  }
}

}  // namespace

JsonValue JsonValue::make_bool(bool b) {
  JsonValue v;
  v.kind_ = Kind::boolean;
  v.bool_ = b;
  return v;
}

JsonValue JsonValue::make_number(const std::string& text) {
  bool ok = true;
  std::size_t bad_at = 0;
  std::size_t len = scan_number(text, 0, ok, bad_at);
  if (!ok || len != text.size())
    throw Error(ErrorCode::bad_token, "JSON: not a number", "\"" + text + "\"");
  JsonValue v;
  v.kind_ = Kind::number;
  v.text_ = text;
  return v;
}

JsonValue JsonValue::make_number(long long n) { return make_number(std::to_string(n)); }

JsonValue JsonValue::make_string(std::string s) {
  JsonValue v;
  v.kind_ = Kind::string;
  v.text_ = std::move(s);
  return v;
}

JsonValue JsonValue::make_array(Array items) {
  JsonValue v;
  v.kind_ = Kind::array;
  v.array_ = std::move(items);
  return v;
}

JsonValue JsonValue::make_object(Object members) {
  JsonValue v;
  v.kind_ = Kind::object;
  v.object_ = std::move(members);
  return v;
}

bool JsonValue::as_bool() const {
  if (kind_ != Kind::boolean) wrong_kind(Kind::boolean, kind_);
  return bool_;
}
const std::string& JsonValue::number_text() const {
  if (kind_ != Kind::number) wrong_kind(Kind::number, kind_);
  return text_;
}
const std::string& JsonValue::as_string() const {
  if (kind_ != Kind::string) wrong_kind(Kind::string, kind_);
  return text_;
}
const JsonValue::Array& JsonValue::as_array() const {
  if (kind_ != Kind::array) wrong_kind(Kind::array, kind_);
  return array_;
}
JsonValue::Array& JsonValue::as_array() {
  if (kind_ != Kind::array) wrong_kind(Kind::array, kind_);
  return array_;
}
const JsonValue::Object& JsonValue::as_object() const {
  if (kind_ != Kind::object) wrong_kind(Kind::object, kind_);
  return object_;
}
JsonValue::Object& JsonValue::as_object() {
  if (kind_ != Kind::object) wrong_kind(Kind::object, kind_);
  return object_;
}

const JsonValue* JsonValue::find(const std::string& key) const {
  if (kind_ != Kind::object) return nullptr;
  for (const auto& m : object_)
    if (m.first == key) return &m.second;
  return nullptr;
}

const JsonValue& JsonValue::at(const std::string& key) const {
  if (kind_ != Kind::object) wrong_kind(Kind::object, kind_);
  const JsonValue* v = find(key);
  if (!v) throw Error(ErrorCode::bad_token, "JSON: missing member", "\"" + key + "\"");
  return *v;
}

void JsonValue::set(const std::string& key, JsonValue value) {
  if (kind_ != Kind::object) wrong_kind(Kind::object, kind_);
  for (auto& m : object_)
    if (m.first == key) {
      m.second = std::move(value);
      return;
    }
  object_.emplace_back(key, std::move(value));
}

void JsonValue::push_back(JsonValue value) {
  if (kind_ != Kind::array) wrong_kind(Kind::array, kind_);
  array_.push_back(std::move(value));
}

bool JsonValue::operator==(const JsonValue& o) const {
  if (kind_ != o.kind_) return false;
  switch (kind_) {
    case Kind::null: return true;
    case Kind::boolean: return bool_ == o.bool_;
    case Kind::number:
    case Kind::string: return text_ == o.text_;
    case Kind::array: return array_ == o.array_;
    case Kind::object: return object_ == o.object_;
  }
  return false;
}

JsonValue parse_json(const std::string& text, const LegacyJsonLimits& limits) {
  return Parser(text, limits).parse_document();
}

JsonValue read_json_file(const std::string& path, const LegacyJsonLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::io, "cannot open the JSON file", path);
  in.seekg(0, std::ios::end);
  std::streamoff size = in.tellg();
  if (size < 0) throw Error(ErrorCode::io, "cannot read the JSON file", path);
  if (static_cast<unsigned long long>(size) > limits.max_bytes)
    throw Error(ErrorCode::bad_token,
                "JSON: file of " + std::to_string(size) + " bytes exceeds the limit of " +
                    std::to_string(limits.max_bytes),
                path);
  in.seekg(0, std::ios::beg);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (!in && !in.eof()) throw Error(ErrorCode::io, "cannot read the JSON file", path);
  try {
    return parse_json(buffer.str(), limits);
  } catch (const Error& e) {
    // Re-throw with the file named next to the position: "<path> line L col C".
    std::string message = e.what();
    std::string prefix = std::string(error_code_name(e.code())) + ": ";
    if (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
    std::string suffix = " [" + e.element() + "]";
    if (message.size() >= suffix.size() &&
        message.compare(message.size() - suffix.size(), suffix.size(), suffix) == 0)
      message.erase(message.size() - suffix.size());
    throw Error(e.code(), message, path + " " + e.element());
  }
}

std::string write_json(const JsonValue& value, int indent) {
  std::string out;
  write_value(out, value, indent, 0);
  return out;
}

namespace {

std::vector<std::vector<std::string>> read_square(const JsonValue& v, const std::string& path) {
  if (!v.is_array()) throw Error(ErrorCode::bad_token, "expected an array of rows", path);
  const auto& rows = v.as_array();
  const std::size_t g = rows.size();
  if (g == 0 || g > 64)
    throw Error(ErrorCode::bad_token, "a period matrix must have 1..64 rows", path);
  std::vector<std::vector<std::string>> out;
  for (std::size_t i = 0; i < g; ++i) {
    std::string rp = path + "[" + std::to_string(i) + "]";
    if (!rows[i].is_array()) throw Error(ErrorCode::bad_token, "expected a row array", rp);
    const auto& row = rows[i].as_array();
    if (row.size() != g) throw Error(ErrorCode::bad_token, "the matrix is not square", rp);
    std::vector<std::string> r;
    for (std::size_t j = 0; j < g; ++j) {
      std::string ep = rp + "[" + std::to_string(j) + "]";
      if (row[j].is_string()) r.push_back(row[j].as_string());
      else if (row[j].is_number()) r.push_back(row[j].number_text());
      else throw Error(ErrorCode::bad_token, "expected a decimal string or number", ep);
    }
    out.push_back(std::move(r));
  }
  return out;
}

PeriodMatrixText read_re_im(const JsonValue& pm, const std::string& path) {
  if (!pm.is_object()) throw Error(ErrorCode::bad_token, "expected an object {re, im}", path);
  const JsonValue* re = pm.find("re");
  const JsonValue* im = pm.find("im");
  if (!re || !im) throw Error(ErrorCode::bad_token, "missing \"re\" or \"im\"", path);
  PeriodMatrixText t;
  t.re = read_square(*re, path + ".re");
  t.im = read_square(*im, path + ".im");
  if (t.re.size() != t.im.size())
    throw Error(ErrorCode::bad_token, "\"re\" and \"im\" have different sizes", path);
  return t;
}

}  // namespace

PeriodMatrixText read_period_matrix_json(const JsonValue& doc, int component) {
  if (!doc.is_object()) throw Error(ErrorCode::bad_token, "expected a JSON object", "$");
  if (const JsonValue* pm = doc.find("period_matrix")) {
    if (component != 0)
      throw Error(ErrorCode::usage, "the document holds a single period matrix",
                  "component " + std::to_string(component));
    return read_re_im(*pm, "$.period_matrix");
  }
  if (const JsonValue* comps = doc.find("components")) {
    if (!comps->is_array())
      throw Error(ErrorCode::bad_token, "\"components\" must be an array", "$.components");
    const auto& list = comps->as_array();
    if (component < 0 || static_cast<std::size_t>(component) >= list.size())
      throw Error(ErrorCode::usage,
                  "component out of range (the document has " + std::to_string(list.size()) + ")",
                  "component " + std::to_string(component));
    std::string path = "$.components[" + std::to_string(component) + "]";
    const JsonValue* pm = list[component].find("period_matrix");
    if (!pm) throw Error(ErrorCode::bad_token, "missing \"period_matrix\"", path);
    return read_re_im(*pm, path + ".period_matrix");
  }
  if (doc.find("re") && doc.find("im")) {
    if (component != 0)
      throw Error(ErrorCode::usage, "the document holds a single period matrix",
                  "component " + std::to_string(component));
    return read_re_im(doc, "$");
  }
  throw Error(ErrorCode::bad_token,
              "no \"period_matrix\", \"components\" or {\"re\", \"im\"} in the document", "$");
}

}  // namespace pm
