// The precision study (lib/study): proofs/precision.md §7.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "extrapolate/extrapolate.hpp"
#include "generate/reference_surfaces.hpp"
#include "generate/subdivide.hpp"
#include "reduce/compare.hpp"
#include "study/precision_study.hpp"

using namespace pm;

namespace {

/// Ω of `surface` at `precision` (energy method) as MPFR numbers at the current precision.
ComplexMatrix<Mpfr> omega_at(const Surface& surface, const std::string& precision) {
  AnalysisOptions options;
  options.precision = parse_precision(precision);
  options.error_estimate = false;
  const Analysis a = analyze(surface, options);
  PeriodMatrixText t;
  t.re = a.omega_decimal().re;
  t.im = a.omega_decimal().im;
  return period_matrix_from_text<Mpfr>(t);
}

StudyRow row(int level, const std::string& name, double rounding, double discretisation, std::string status = "ok") {
  StudyRow r;
  r.level = level;
  r.faces = 100LL << (2 * level);
  r.precision = name;
  r.rounding = rounding;
  r.discretisation = discretisation;
  r.status = std::move(status);
  return r;
}

}  // namespace

TEST_CASE("study: the rounding error is the distance of two analyze runs, and against 4p bits it is the same (Claim 1)") {
  const Surface torus = torus_of_revolution(2.0, 1.0, 16, 8);
  StudyOptions options;
  options.precisions = parse_study_precisions("53,double,24");
  options.levels = 1;
  const StudyResult study = precision_study(torus, options);
  REQUIRE(study.faces == std::vector<long long>{256, 1024});
  REQUIRE(study.rows.size() == 6);
  CHECK(study.precisions[0].name == "24");
  CHECK(study.precisions[1].name == "53");      // equal bits keep the order given
  CHECK(study.precisions[2].name == "double");
  CHECK_FALSE(study.has_limit);                  // two levels: the change to the next level only
  CHECK(std::isnan(study.row(0, 1).discretisation));
  CHECK(study.row(0, 0).discretisation == study.row(0, 0).step);

  // The finest level is in its own basis: the study's figure is max_ij |Ω_p − Ω_2p| computed here.
  const Surface fine = midpoint_subdivide(torus);
  MpfrPrecisionScope scope(512);
  struct Case {
    std::size_t index;
    const char *p, *twice, *four_times;
  };
  for (const Case& c : {Case{0, "24", "48", "96"}, Case{1, "53", "106", "212"}, Case{2, "double", "106", "212"}}) {
    CAPTURE(c.p);
    const StudyRow& r = study.row(c.index, 1);
    REQUIRE(r.ok());
    const ComplexMatrix<Mpfr> omega_p = omega_at(fine, c.p);
    const double direct = to_double(max_entry_difference(omega_p, omega_at(fine, c.twice)));
    CHECK(r.rounding == doctest::Approx(direct).epsilon(1e-12));
    // Claim 1: e_2p ≤ θ e_p with θ ≈ 2^-p, so the distance to 4p bits differs by at most 2θ e_p.
    const double against_4p = to_double(max_entry_difference(omega_p, omega_at(fine, c.four_times)));
    CHECK(std::fabs(r.rounding - against_4p) <= 1e-6 * against_4p);
  }
  // Hardware double and MPFR at exactly 53 bits: rounding errors of one size.
  CHECK(study.row(2, 1).rounding < 10 * study.row(1, 1).rounding);
  CHECK(study.row(1, 1).rounding < 10 * study.row(2, 1).rounding);
  CHECK(study.row(0, 1).rounding > 1e6 * study.row(1, 1).rounding);
}

TEST_CASE("study: the verdict is the first level where the rounding error exceeds the discretisation error (Claim 2)") {
  StudyResult r;
  r.faces = {100, 400, 1600};
  r.rows = {row(0, "53", 1e-16, 1e-14), row(1, "53", 1e-15, 1e-15), row(2, "53", 1e-14, 1e-16)};
  CHECK(study_verdict(r, "53", "Double (53 bits)") ==
        "Double (53 bits) stops being enough for this mesh at level 2 (1600 faces): its rounding error 1.00e-14 "
        "exceeds the discretisation error 1.00e-16.");
  // Rounding ×10 and discretisation ×0.1 per level, a factor 100 apart at level 2: they meet one
  // level (4× the faces) later.
  r.rows = {row(0, "53", 1e-16, 1e-10), row(1, "53", 1e-15, 1e-11), row(2, "53", 1e-14, 1e-12)};
  CHECK(study_verdict(r, "53", "Double (53 bits)") ==
        "Double (53 bits) stays enough for this mesh up to the largest size tried, 1600 faces (level 2): its rounding "
        "error 1.00e-14 is 1.0e+02 times below the discretisation error 1.00e-12; per level the rounding error changes "
        "by a factor 1.0e+01 and the discretisation error by 1.0e-01, so at these trends they would meet near 6e+03 "
        "faces.");
  r.rows[2] = row(2, "53", 1e-14, StudyRow::kNaN);  // no estimate at the finest level
  CHECK(study_verdict(r, "53", "Double (53 bits)").rfind(
            "Double (53 bits) stays enough for this mesh up to the largest size with a discretisation estimate, 400 "
            "faces (level 1)",
            0) == 0);
  r.rows[1] = row(1, "53", StudyRow::kNaN, 1e-15, "numerical_failure");
  CHECK(study_verdict(r, "53", "53-bit arithmetic") ==
        "53-bit arithmetic stops being enough for this mesh at level 1 (400 faces): the run failed (numerical_failure).");
  CHECK_THROWS_AS(study_verdict(r, "64", "64 bits"), Error);
}

TEST_CASE("study: parse_study_precisions sorts by bits and rejects bad lists with their codes") {
  const auto list = parse_study_precisions("113,24,long-double,53");
  REQUIRE(list.size() == 4);
  CHECK(list[0].name == "24");
  CHECK(list[0].reference.bits == 48);
  CHECK(list[2].name == "long-double");
  CHECK(list[2].reference == Precision{Precision::Kind::mpfr, 128});
  CHECK(list[3].reference.bits == 226);
  auto code = [](const std::string& text) {
    try {
      parse_study_precisions(text);
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::internal;
  };
  CHECK(code("24,,53") == ErrorCode::usage);
  CHECK(code("") == ErrorCode::usage);
  CHECK(code("53,053") == ErrorCode::usage);
  CHECK(code("24,abc") == ErrorCode::unsupported_precision);
  CHECK(code("exact") == ErrorCode::unsupported_precision);
  CHECK(code("4000") == ErrorCode::unsupported_precision);
}

TEST_CASE("study: a genus-0 surface is refused") {
  StudyOptions options;
  options.precisions = parse_study_precisions("53");
  CHECK_THROWS_AS(precision_study(genus_surface(0, 3), options), Error);
}
