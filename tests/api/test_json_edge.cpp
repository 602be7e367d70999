// The JSON edge (lib/json): reading period matrices from documents without losing a digit, strict
// parsing with positions, the compare result as JSON (the CLI's `compare --json`), and the published
// reference table (reference/reference.json) read and written back digit for digit.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <periodmatrix/periodmatrix.hpp>

#include "reduce/symplectic.hpp"

using namespace pm;

namespace {
/// The element of the Error(bad_token) thrown by `read()`, or "" when it reads.
template <class Read>
std::string bad_token_element(Read read) {
  try {
    read();
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::bad_token);
    return e.element();
  }
  return "";
}
/// The element of the Error thrown by reading `text`, or "" when it reads.
std::string element_of(const std::string& text) {
  return bad_token_element([&] { (void)read_period_matrix_json(text); });
}
}  // namespace

TEST_CASE("read_period_matrix_json: the three document forms, decimal text survives, bare numbers too") {
  const std::string m = R"({"re": [["0.1234567890123456789012345678901234567891", 0.5], ["0.5", -5e-1]],
                            "im": [[1.20000000000000000000000000000000000000001, "0.3"], ["0.3", 11]]})";
  PeriodMatrixText a = read_period_matrix_json(m);
  PeriodMatrixText b = read_period_matrix_json("{\"period_matrix\": " + m + "}");
  const std::string cli = "{\"components\": [{\"genus\": 1}, {\"period_matrix\": " + m + "}]}";
  PeriodMatrixText c = read_period_matrix_json(cli, 1);
  CHECK(a.re[0][0] == "0.1234567890123456789012345678901234567891");
  // Bare numbers keep their source text: no digit lost through a double.
  CHECK(a.re[0][1] == "0.5");
  CHECK(a.re[1][1] == "-5e-1");
  CHECK(a.im[0][0] == "1.20000000000000000000000000000000000000001");
  CHECK(a.im[1][1] == "11");
  CHECK(a.re == b.re);
  CHECK(a.im == c.im);
  CHECK_THROWS_AS(read_period_matrix_json(cli, 0), Error);  // component 0 has no matrix
  CHECK_THROWS_AS(read_period_matrix_json(cli, 2), Error);
  CHECK(element_of(R"({"re": [["1", "2"]], "im": [["1", "2"]]})") == "$.re[0]");
  CHECK(element_of(R"({"re": [["1"]], "im": [["1", "0"], ["0", "1"]]})") == "$");
  CHECK(element_of(R"({"period_matrix": {"re": [[true]], "im": [["1"]]}})") == "$.period_matrix.re[0][0]");
  CHECK(element_of(R"({"nothing": 1})") == "$");
}

TEST_CASE("strict JSON: malformed input is bad_token at its line and column") {
  CHECK(element_of("{\"re\": [[\"1\"]],\n \"im\": [[\"1\"]],}") == "line 2 col 16");
  CHECK(element_of("{\"re\": [[01]], \"im\": [[\"1\"]]}").rfind("line 1 col", 0) == 0);  // leading zero
  CHECK(element_of("{\"re\": [[\"1\"]], \"im\": [[NaN]]}").rfind("line 1 col", 0) == 0);
  CHECK(element_of("{\"re\": [[\"1\"]], \"im\": [[\"1\"]]} x").rfind("line 1 col", 0) == 0);
  CHECK(element_of("{\"re\": [[\"1\"]], \"re\": [[\"2\"]], \"im\": [[\"1\"]]}").rfind("line 1", 0) == 0);  // duplicate
  CHECK(element_of(std::string(300, '[') + std::string(300, ']')).rfind("line 1", 0) == 0);  // too deep
  JsonLimits small;
  small.max_bytes = 10;
  CHECK_THROWS_AS(read_period_matrix_json(R"({"re": [["1"]], "im": [["1"]]})", 0, small), Error);
}

TEST_CASE("compare end to end, and the result as JSON") {
  // τ = i and its image −1/(i + 1) = (−1 + i)/2 under a shift and an inversion.
  PeriodMatrixText a = read_period_matrix_json(R"({"period_matrix": {"re": [["0"]], "im": [["1"]]}})");
  PeriodMatrixText b = read_period_matrix_json(R"({"period_matrix": {"re": [["-0.5"]], "im": [["0.5"]]}})");
  CompareResult<double> r = compare_period_matrix_text<double>(a, b, "1e-10");
  CHECK(r.equivalent);
  CHECK_FALSE(r.mirror);
  CHECK(r.distance < 1e-13);
  REQUIRE(r.has_j);
  CHECK(r.j1.re == doctest::Approx(1728).epsilon(1e-12));
  // The transform maps Ω1 to Ω2, and the JSON prints it.
  REQUIRE(r.transform.rows() == 2);
  CHECK(is_symplectic(r.transform));
  const std::string j = to_json(r);
  CHECK(j.find("\"equivalent\": true") != std::string::npos);
  CHECK(j.find("\"transform\": [\n    [" + std::to_string(r.transform(0, 0)) + ", ") != std::string::npos);
  CHECK(j.find("\"scalar\": \"double\"") != std::string::npos);
  // The same at MPFR; the caller's default precision is unchanged afterwards.
  set_mpfr_precision_bits(128);
  const int before = mpfr_precision_bits();
  {
    MpfrPrecisionScope scope(256);
    CompareResult<Mpfr> hp = compare_period_matrix_text<Mpfr>(a, b, "1e-30");
    CHECK(hp.equivalent);
    CHECK(hp.distance < Mpfr("1e-70"));
    CHECK(to_json(hp).find("\"precision_bits\": " + std::to_string(mpfr_precision_bits())) != std::string::npos);
  }
  CHECK(mpfr_precision_bits() == before);
  // Different surfaces: not equivalent, distance reported as a lower bound.
  PeriodMatrixText c = read_period_matrix_json(R"({"period_matrix": {"re": [["0"]], "im": [["2"]]}})");
  CompareResult<Float128> no = compare_period_matrix_text<Float128>(a, c, "1e-10");
  CHECK_FALSE(no.equivalent);
  CHECK(no.distance_is_lower_bound);
}

namespace {
std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
/// The element of the Error thrown by read_reference_table on `text`, or "" when it reads.
std::string reference_table_error(const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / "pm_test_reference_table.json").string();
  std::ofstream(path, std::ios::binary) << text;
  return bad_token_element([&] { (void)read_reference_table(path); });
}
}  // namespace

TEST_CASE("the published reference table reads and writes back byte for byte, flat tori match their exact tau") {
  const std::string path = std::string(PM_TEST_DATA_DIR) + "/../../reference/reference.json";
  const std::string text = file_text(path);
  REQUIRE(!text.empty());
  const ReferenceTable table = read_reference_table(path);
  REQUIRE(table.entries.size() >= 2);
  // Every digit survives: to_json of what was read is the file (which ends in one newline).
  CHECK(to_json(table) + "\n" == text);
  int flat = 0;
  for (const ReferenceTableEntry& e : table.entries) {
    CHECK(e.precision_bits == 256);
    CHECK(static_cast<int>(e.discrete.re.size()) == e.genus);
    if (e.id.rfind("flat-torus", 0) != 0) continue;
    // The cotan period of a flat torus is its tau for every triangulation (proofs/flat-torus.md):
    // the 256-bit discrete value read back agrees with the exact value to the claimed digits.
    REQUIRE(e.exact);
    ++flat;
    MpfrPrecisionScope scope(256);
    const ComplexMatrix<Mpfr> d = period_matrix_from_text<Mpfr>(e.discrete);
    const ComplexMatrix<Mpfr> x = period_matrix_from_text<Mpfr>(e.exact->period_matrix);
    const Mpfr err = abs(d.re(0, 0) - x.re(0, 0)) + abs(d.im(0, 0) - x.im(0, 0));
    CHECK(e.verified_digits >= 60);
    CHECK(err < pow(Mpfr(10), -(e.verified_digits - 1)));
  }
  CHECK(flat == 2);
}

TEST_CASE("read_reference_table: a wrong schema or a missing member is bad_token at its JSON path") {
  const std::string entry = R"({"id": "t", "description": "d", "genus": 1, "command": ["generate"], "command_text": "c",
      "faces": 2, "discrete": {"precision_bits": 256, "verified_digits": 3, "period_matrix": {"re": [["0.5"]], "im": [["1"]]}}})";
  const std::string head = R"({"schema": "periodmatrix-reference/1", "conventions": "c", "entries": [)";
  CHECK(reference_table_error(head + entry + "]}") == "");
  CHECK(reference_table_error(R"({"schema": "periodmatrix/1", "conventions": "c", "entries": []})").find("$.schema") !=
        std::string::npos);
  std::string no_faces = entry;
  no_faces.replace(no_faces.find("\"faces\": 2,"), 11, "");
  CHECK(reference_table_error(head + entry + "," + no_faces + "]}").find("$.entries[1]") != std::string::npos);
  std::string bad_digits = entry;
  bad_digits.replace(bad_digits.find("3,"), 1, "\"3\"");
  CHECK(reference_table_error(head + bad_digits + "]}").find("$.entries[0].discrete.verified_digits") != std::string::npos);
  std::string bad_matrix = entry;
  bad_matrix.replace(bad_matrix.find("[[\"0.5\"]]"), 9, "[[true]]");
  CHECK(reference_table_error(head + bad_matrix + "]}").find("$.entries[0].discrete.period_matrix.re[0][0]") !=
        std::string::npos);
  CHECK(reference_table_error(head + entry).find("line") != std::string::npos);  // truncated: position
}
