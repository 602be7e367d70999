// The JSON value type, strict parser and writer (lib/core/json.hpp).
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "core/json.hpp"

using namespace pm;

namespace {

// The parse error, or "" when the text parses.
std::string error_element(const std::string& text, const JsonLimits& limits = {}) {
  try {
    parse_json(text, limits);
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::bad_token);
    return e.element();
  }
  return "";
}

}  // namespace

TEST_CASE("round trip: parse, write, parse gives the same value; numbers keep their text") {
  const std::string text = R"({"a": [1, -2.5e-3, 0, 1.000000000000000000000000000000000000001E+40],
    "b": {"nested": [true, false, null, [], {}]}, "s": "q\"\\\/\b\f\n\r\t\u00e9\ud83d\ude00",
    "order": {"z": 1, "a": 2}})";
  JsonValue v = parse_json(text);
  CHECK(v.at("a").as_array()[3].number_text() == "1.000000000000000000000000000000000000001E+40");
  CHECK(v.at("s").as_string() == "q\"\\/\b\f\n\r\t\xc3\xa9\xf0\x9f\x98\x80");
  // Member order is kept.
  CHECK(v.at("order").as_object()[0].first == "z");
  for (int indent : {-1, 0, 2, 4}) {
    std::string out = write_json(v, indent);
    CHECK(parse_json(out) == v);
    CHECK(write_json(parse_json(out), indent) == out);  // deterministic
  }
  CHECK(write_json(parse_json("[1,{\"k\":[]}]"), -1) == "[1,{\"k\":[]}]");
  CHECK(write_json(parse_json("{\"k\": [1, 2]}"), 2) == "{\n  \"k\": [1, 2]\n}");
  CHECK(write_json(parse_json("[[1,2],[3,4]]"), 2) == "[\n  [1, 2],\n  [3, 4]\n]");
  CHECK(write_json(JsonValue::make_string(std::string("\x01", 1)), -1) == "\"\\u0001\"");
}

TEST_CASE("malformed inputs: each is bad_token with its line and column") {
  CHECK(error_element("") == "line 1 col 1");
  CHECK(error_element("{\"a\": 1,}") == "line 1 col 9");
  CHECK(error_element("[1, 2,]") == "line 1 col 7");
  CHECK(error_element("{\"a\" 1}") == "line 1 col 6");
  CHECK(error_element("[1,\n 2\n x]") == "line 3 col 2");
  CHECK(error_element("01") == "line 1 col 2");
  CHECK(error_element("1.") == "line 1 col 3");
  CHECK(error_element("-") == "line 1 col 2");
  CHECK(error_element("1e+") == "line 1 col 4");
  CHECK(error_element("NaN") == "line 1 col 1");
  CHECK(error_element("tru") == "line 1 col 1");
  CHECK(error_element("\"abc") == "line 1 col 5");
  CHECK(error_element("\"a\tb\"") == "line 1 col 3");
  CHECK(error_element("\"\\x\"") == "line 1 col 2");
  CHECK(error_element("\"\\u12G4\"") == "line 1 col 6");
  CHECK(error_element("\"\\udc00\"") == "line 1 col 2");
  CHECK(error_element("\"\\ud800x\"") == "line 1 col 2");
  CHECK(error_element("{\"a\": 1, \"a\": 2}") == "line 1 col 10");
  CHECK(error_element("[1] 2") == "line 1 col 5");
  CHECK(error_element("{1: 2}") == "line 1 col 2");
  CHECK(error_element("[1 2]") == "line 1 col 4");
  CHECK(error_element("// comment\n1") == "line 1 col 1");
  CHECK(error_element("  \n  ") == "line 2 col 3");
}

TEST_CASE("limits: nesting depth and size") {
  auto nested = [](int depth) { return std::string(depth, '[') + std::string(depth, ']'); };
  CHECK(error_element(nested(256)) == "");
  CHECK(error_element(nested(257)) == "line 1 col 257");
  CHECK(error_element(nested(100000)) == "line 1 col 257");  // no stack overflow
  JsonLimits small;
  small.max_depth = 3;
  CHECK(error_element("{\"a\": {\"b\": [[1]]}}", small) != "");
  CHECK(error_element("{\"a\": {\"b\": [1]}}", small) == "");
  JsonLimits tiny;
  tiny.max_bytes = 4;
  CHECK(error_element("[1,2]", tiny) == "line 1 col 1");
  CHECK(error_element("[12]", tiny) == "");
}

TEST_CASE("accessors check kinds; set replaces in place") {
  JsonValue v = parse_json("{\"n\": 3, \"s\": \"x\"}");
  CHECK_THROWS_AS(v.at("n").as_string(), Error);
  CHECK_THROWS_AS(v.at("missing"), Error);
  CHECK(v.find("missing") == nullptr);
  v.set("n", JsonValue::make_number(4));
  CHECK(v.as_object()[0].second.number_text() == "4");
  CHECK_THROWS_AS(JsonValue::make_number("1.e5"), Error);
  CHECK(JsonValue::make_number("-0.5e-7").number_text() == "-0.5e-7");
}

TEST_CASE("the reference file parses (shared data)") {
  std::string path = std::string(PM_SHARED_DIR) + "/reference/riemann_matrices.json";
  if (!std::filesystem::exists(path)) {
    MESSAGE("skipped: " << path << " not found");
    return;
  }
  JsonValue doc = read_json_file(path);
  CHECK(doc.at("curves").as_object().size() >= 5);
  CHECK(parse_json(write_json(doc, 1)) == doc);
  CHECK_THROWS_AS(read_json_file(path + ".does-not-exist"), Error);
}
