// Period-matrix JSON extraction and the compare result as JSON (the CLI's `compare`).
#include <doctest/doctest.h>

#include "helpers.hpp"

using namespace pm;
using namespace pm::test;

TEST_CASE("read_period_matrix_json: the three document forms; decimal text survives") {
  const std::string m = R"({"re": [["0.1234567890123456789012345678901234567891", 0.5], ["0.5", "-0.5"]],
                            "im": [["1.2", "0.3"], ["0.3", "1.1"]]})";
  JsonValue bare = parse_json(m);
  JsonValue single = parse_json("{\"period_matrix\": " + m + "}");
  JsonValue cli = parse_json("{\"components\": [{\"genus\": 1}, {\"period_matrix\": " + m + "}]}");
  PeriodMatrixText a = read_period_matrix_json(bare);
  PeriodMatrixText b = read_period_matrix_json(single);
  PeriodMatrixText c = read_period_matrix_json(cli, 1);
  CHECK(a.re[0][0] == "0.1234567890123456789012345678901234567891");
  CHECK(a.re[0][1] == "0.5");
  CHECK(a.re == b.re);
  CHECK(a.im == c.im);
  CHECK_THROWS_AS(read_period_matrix_json(cli, 0), Error);  // component 0 has no matrix
  CHECK_THROWS_AS(read_period_matrix_json(cli, 2), Error);
  auto code = [](const std::string& text) {
    try {
      read_period_matrix_json(parse_json(text));
    } catch (const Error& e) {
      return e.element();
    }
    return std::string();
  };
  CHECK(code(R"({"re": [["1", "2"]], "im": [["1", "2"]]})") == "$.re[0]");
  CHECK(code(R"({"re": [["1"]], "im": [["1", "0"], ["0", "1"]]})") == "$");
  CHECK(code(R"({"period_matrix": {"re": [[true]], "im": [["1"]]}})") == "$.period_matrix.re[0][0]");
  CHECK(code(R"({"nothing": 1})") == "$");
}

TEST_CASE("compare documents end to end, and the result as JSON") {
  // τ = i and its image −1/(i + 1) = (−1 + i)/2 under a shift and an inversion.
  JsonValue a = parse_json(R"({"period_matrix": {"re": [["0"]], "im": [["1"]]}})");
  JsonValue b = parse_json(R"({"period_matrix": {"re": [["-0.5"]], "im": [["0.5"]]}})");
  JsonValue out = compare_period_matrix_documents(a, 0, b, 0, "1e-10", "double");
  CHECK(out.at("equivalent").as_bool());
  CHECK_FALSE(out.at("mirror").as_bool());
  CHECK(parse_scalar<double>(out.at("distance").as_string()) < 1e-13);
  CHECK(parse_scalar<double>(out.at("j1").as_array()[0].as_string()) ==
        doctest::Approx(1728).epsilon(1e-12));
  // The transform in the output maps Ω1 to Ω2.
  const auto& rows = out.at("transform").as_array();
  REQUIRE(rows.size() == 2);
  IntMatrix M(2, 2);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) M(i, j) = std::stoll(rows[i].as_array()[j].number_text());
  CHECK(is_symplectic(M));
  ComplexMatrix<double> image = apply_symplectic<double>(M, scalar_tau<double>(0, 1));
  CHECK(std::abs(image.re(0, 0) + 0.5) < 1e-14);
  CHECK(std::abs(image.im(0, 0) - 0.5) < 1e-14);
  // The same at MPFR; the default precision is restored afterwards.
  set_mpfr_precision_bits(128);
  JsonValue hp = compare_period_matrix_documents(a, 0, b, 0, "1e-30", "mpfr", 256);
  CHECK(hp.at("equivalent").as_bool());
  CHECK(parse_scalar<double>(hp.at("distance").as_string()) < 1e-70);
  CHECK(mpfr_precision_bits() >= 128);
  CHECK(mpfr_precision_bits() < 160);
  CHECK(parse_json(write_json(hp)) == hp);
  CHECK_THROWS_AS(compare_period_matrix_documents(a, 0, b, 0, "1e-10", "quad"), Error);
  // Different surfaces: not equivalent, distance reported as a lower bound.
  JsonValue c = parse_json(R"({"period_matrix": {"re": [["0"]], "im": [["2"]]}})");
  JsonValue no = compare_period_matrix_documents(a, 0, c, 0, "1e-10", "float128");
  CHECK_FALSE(no.at("equivalent").as_bool());
  CHECK(no.at("distance_is_lower_bound").as_bool());
}
