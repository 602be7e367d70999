// The typed public API (<periodmatrix/periodmatrix.hpp>) against known mathematics: the flat
// torus τ, symmetry and Im Ω > 0, genus 0, non-orientable surfaces, a doubled annulus, precision
// parsing, structured errors, and thread safety of analyze() under different MPFR precisions.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <thread>

#include <periodmatrix/periodmatrix.hpp>

#include "generate/reference_surfaces.hpp"

using namespace pm;

namespace {

std::string data_dir() { return std::string(PM_TEST_DATA_DIR); }

/// τ moved into the fundamental domain of SL(2,Z) (the computed basis may differ by SL(2,Z)).
std::complex<double> reduce_tau(std::complex<double> t) {
  for (int i = 0; i < 100; ++i) {
    t -= std::round(t.real());
    if (std::abs(t) >= 1) break;
    t = -1.0 / t;
  }
  return t;
}

AnalysisOptions at(const char* precision) {
  AnalysisOptions o;
  o.precision = parse_precision(precision);
  return o;
}

}  // namespace

TEST_CASE("api: flat torus: tau exactly in exact mode, and double agrees with it") {
  Surface s = flat_torus(std::string("1/4"), std::string("3/2"), 4, 4);
  Analysis ex = analyze(s, at("exact"));
  REQUIRE(ex.exact);
  REQUIRE(ex.exact->has_tau);
  // The exact H of a flat torus gives τ in closed form; in the fundamental domain it is 1/4 + 3/2 i.
  const Eigen::MatrixXcd w = ex.omega();
  REQUIRE(w.rows() == 1);
  std::complex<double> t = reduce_tau(w(0, 0));
  CHECK(std::fabs(t.real() - 0.25) <= 1e-15);
  CHECK(std::fabs(t.imag() - 1.5) <= 1e-15);
  Analysis d = analyze(s);
  CHECK(std::abs(d.omega()(0, 0) - w(0, 0)) <= 1e-12);
  CHECK(d.omega_working().bits == 53);
  CHECK(d.correct_digits() >= 10);
}

TEST_CASE("api: genus-2 surface: symmetric, Im positive definite, precisions agree") {
  Surface s = default_genus2_surface();
  Analysis a = analyze(s);
  CHECK(a.genus == 2);
  CHECK(a.intersection_matrix.rows() == 4);
  const Eigen::MatrixXcd w = a.omega();
  REQUIRE(w.rows() == 2);
  CHECK((w - w.transpose()).cwiseAbs().maxCoeff() <= 1e-12);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(w.imag());
  CHECK(es.eigenvalues().minCoeff() > 0);
  // Every method answers; the default is the energy method.
  for (Method m : kAllMethods) CHECK(a.omega(m).rows() == 2);
  CHECK(a.omega() == a.omega(Method::energy));
  // 128 bits: the working matrix holds the bits, and double agrees to its estimated digits.
  Analysis h = analyze(s, at("128"));
  const WorkingMatrix& hw = h.omega_working();
  CHECK(hw.bits >= 128);
  CHECK(hw.re.rows() == 2);
  const double tol = 10 * std::pow(10.0, -a.correct_digits()) * w.cwiseAbs().maxCoeff();
  CHECK((h.omega() - w).cwiseAbs().maxCoeff() <= tol);
  // The decimal strings are the working matrix printed with every digit.
  CHECK(h.omega_decimal().re[0][1] == to_decimal(hw.re(0, 1)));
  CHECK(std::stod(h.omega_decimal().im[1][1]) == h.omega()(1, 1).imag());
}

TEST_CASE("api: genus 0 gives an empty matrix") {
  std::vector<Surface> s = load_surfaces(data_dir() + "/cli/octahedron.off");
  REQUIRE(s.size() == 1);
  Analysis a = analyze(s[0]);
  CHECK(a.genus == 0);
  CHECK(a.euler_characteristic == 2);
  CHECK(a.omega().size() == 0);
  CHECK(a.betti == std::array<int, 3>{1, 0, 1});
}

TEST_CASE("api: non-orientable: topology present, omega() throws non_orientable") {
  LoadOptions lo;
  lo.allow_nonorientable = true;
  std::vector<Surface> s = load_surfaces(data_dir() + "/cli/klein_bottle.off", lo);
  REQUIRE(s.size() == 1);
  Analysis a = analyze(s[0]);
  CHECK_FALSE(a.orientable);
  CHECK(a.euler_characteristic == 0);
  CHECK(a.nonorientable_genus == 2);
  // H1(Klein bottle) = Z + Z/2.
  CHECK(a.betti[1] == 1);
  CHECK(a.torsion[1] == std::vector<std::string>{"2"});
  try {
    (void)a.omega();
    FAIL("omega() did not throw");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::non_orientable);
  }
  CHECK_THROWS_AS((void)to_json(a), Error);
  Topology t = topology(s[0]);
  CHECK(t.betti == a.betti);
}

TEST_CASE("api: open annulus is doubled: Re tau = K/2 = 0, Im tau = log(r2/r1)/pi") {
  const double pi = std::acos(-1.0);
  Surface s = planar_annulus(0.25, 1.0, 8, static_cast<int>(std::lround(2 * pi * 8 / std::log(4.0))));
  Analysis a = analyze(s);
  CHECK(a.boundary_loops == 2);
  CHECK(a.double_genus == 1);
  REQUIRE(a.omega().rows() == 1);
  CHECK(a.max_abs_re_minus_half_K <= 1e-12);
  CHECK(std::fabs(a.omega()(0, 0).real()) <= 1e-12);
  CHECK(std::fabs(a.omega()(0, 0).imag() - std::log(4.0) / pi) <= 1e-2 * std::log(4.0) / pi);
  AnalysisOptions closed_only;
  closed_only.double_open = false;
  try {
    (void)analyze(s, closed_only);
    FAIL("no error for an open surface");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::open_surface);
    CHECK(e.element().kind == "component");
  }
}

TEST_CASE("api: parse_precision") {
  CHECK(parse_precision("double") == Precision{Precision::Kind::float64, 53});
  CHECK(parse_precision("long-double").bits == 64);
  CHECK(parse_precision("float128").bits == 113);
  CHECK(parse_precision("exact").kind == Precision::Kind::exact);
  CHECK(parse_precision("256") == Precision{Precision::Kind::mpfr, 256});
  for (const char* bad : {"7", "23", "4097", "abc", "", "-64", "1e3", "float"}) {
    CAPTURE(bad);
    try {
      (void)parse_precision(bad);
      FAIL("accepted");
    } catch (const Error& e) {
      CHECK(e.code() == ErrorCode::unsupported_precision);
      CHECK(e.exit_status() == static_cast<int>(ErrorCode::unsupported_precision));
    }
  }
  CHECK(parse_method("gwy_reading2") == Method::gwy_reading2);
  CHECK(std::string(method_name(parse_method("gwy"))) == "gwy");
  CHECK_THROWS_AS((void)parse_method("nope"), Error);
}

TEST_CASE("api: the error element is structured, renumbering uses the indices") {
  Error e(ErrorCode::non_manifold_edge, "three faces", ErrorElement::edge(3, 17));
  CHECK(std::string(e.what()) == "non_manifold_edge: three faces [edge (3, 17)]");
  CHECK(e.element().kind == "edge");
  CHECK(e.element().indices == std::vector<std::int64_t>{3, 17});
  CHECK(e.element() == "edge (3, 17)");
  CHECK(e.message() == "three faces");
  ErrorElement f = ErrorElement::face(4).with_indices({40});
  CHECK(f == "face 40");
  CHECK(f.indices[0] == 40);
  // Free text has no kind.
  Error g(ErrorCode::usage, "m", "--cycles");
  CHECK(g.element().kind.empty());
  CHECK(std::string(g.what()) == "usage: m [--cycles]");
}

TEST_CASE("api: a failing face is named in the input's numbering") {
  // A flat torus whose first face is degenerate in exact arithmetic: exact mode names its input face.
  Surface s = flat_torus(std::string("0"), std::string("1"), 3, 3);
  // Renumber the faces of the input: face k of the complex is input face 100 + k.
  for (std::size_t k = 0; k < s.input_face.size(); ++k) s.input_face[k] = static_cast<std::int64_t>(100 + k);
  // Irrational lengths: exact mode rejects the first face whose 4A is not rational.
  s.edge_sq_lengths.assign(s.complex.num_edges(), 2.0);
  s.edge_sq_length_text.assign(s.complex.num_edges(), "2");
  s.edge_sq_length_text[0] = "3";
  s.edge_sq_lengths[0] = 3.0;
  s.positions.clear();
  s.position_text.clear();
  const auto in_input_numbering = [&](const Error& e) {
    CAPTURE(e.what());
    CHECK(e.element().kind == "face");
    REQUIRE(e.element().indices.size() == 1);
    CHECK(e.element().indices[0] >= 100);
    CHECK(e.element().indices[0] < 100 + s.complex.num_faces());
    CHECK(e.element() == "face " + std::to_string(e.element().indices[0]));
  };
  try {
    (void)analyze(s, at("exact"));
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::not_rational);
    in_input_numbering(e);
  }
  // A degenerate face (sides 1, 1, 2) found by the floating-point geometry: renumbered by analyze.
  s.edge_sq_lengths.assign(s.complex.num_edges(), 1.0);
  s.edge_sq_length_text.assign(s.complex.num_edges(), "1");
  s.edge_sq_lengths[0] = 4.0;
  s.edge_sq_length_text[0] = "4";
  try {
    (void)analyze(s);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == ErrorCode::degenerate_face);
    in_input_numbering(e);
  }
}

TEST_CASE("api: analyze from two threads at different MPFR precisions gives the sequential bits") {
  std::vector<Surface> surfaces = {flat_torus(0.25, 1.5, 5, 5), default_genus2_surface(),
                                   torus_of_revolution(2.0, 1.0, 12, 8), planar_annulus(0.5, 1.0, 4, 16)};
  const char* precisions[2] = {"96", "200"};
  set_mpfr_precision_bits(300);
  const int caller_bits = mpfr_precision_bits();
  std::vector<std::vector<DecimalMatrix>> sequential(2, std::vector<DecimalMatrix>(surfaces.size()));
  for (int p = 0; p < 2; ++p)
    for (std::size_t i = 0; i < surfaces.size(); ++i) sequential[p][i] = analyze(surfaces[i], at(precisions[p])).omega_decimal();
  CHECK(mpfr_precision_bits() == caller_bits);
  std::vector<std::vector<DecimalMatrix>> parallel(2, std::vector<DecimalMatrix>(surfaces.size()));
  auto work = [&](int p) {
    for (std::size_t i = 0; i < surfaces.size(); ++i) parallel[p][i] = analyze(surfaces[i], at(precisions[p])).omega_decimal();
  };
  std::thread t0(work, 0), t1(work, 1);
  t0.join();
  t1.join();
  for (int p = 0; p < 2; ++p)
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      CAPTURE(p);
      CAPTURE(i);
      CHECK(parallel[p][i].re == sequential[p][i].re);
      CHECK(parallel[p][i].im == sequential[p][i].im);
    }
  // Different precisions really differ (the test would not notice a shared precision otherwise).
  CHECK(sequential[0][1].re[0][0] != sequential[1][1].re[0][0]);
  CHECK(mpfr_precision_bits() == caller_bits);
}

TEST_CASE("api: an MPFR precision of b bits runs at exactly b bits") {
  for (const char* bits : {"96", "200", "256"}) {
    Analysis a = analyze(flat_torus(0.25, 1.5, 4, 4), at(bits));
    CHECK(a.precision_name == std::string(bits) + "-bit MPFR");
  }
}

TEST_CASE("api: options.progress reports every stage once, in pipeline order, with growing times") {
  std::vector<std::string> stages;
  std::vector<double> times;
  AnalysisOptions options = at("double");
  options.progress = [&](std::string_view stage, double seconds) {
    stages.emplace_back(stage);
    times.push_back(seconds);
  };
  Analysis a = analyze(default_genus2_surface(), options);
  CHECK(a.genus == 2);
  auto position = [&](const char* name) {
    auto it = std::find(stages.begin(), stages.end(), name);
    CHECK_MESSAGE(it != stages.end(), "stage " << name << " not reported");
    CHECK(std::count(stages.begin(), stages.end(), name) == 1);
    return it - stages.begin();
  };
  const auto homology = position("homology"), basis = position("basis"), geometry = position("geometry"),
             factor = position("factor"), solves = position("solves"), periods = position("periods");
  CHECK(homology < basis);
  CHECK(basis < geometry);
  CHECK(geometry < factor);
  CHECK(factor < solves);
  CHECK(solves < periods);
  for (std::size_t i = 1; i < times.size(); ++i) CHECK(times[i] >= times[i - 1]);
  // Timings::stages: the same stages, in the same order, with durations that add up to the run.
  REQUIRE(a.timings.stages.size() == stages.size());
  double sum = 0;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    CHECK(a.timings.stages[i].name == stages[i]);
    CHECK(a.timings.stages[i].seconds >= 0);
    sum += a.timings.stages[i].seconds;
  }
  CHECK(sum == doctest::Approx(times.back()).epsilon(1e-9));
  CHECK(sum <= a.timings.analyze_s);
  // No callback: silent, same result.
  CHECK(analyze(default_genus2_surface(), at("double")).omega_decimal().re == a.omega_decimal().re);
}

TEST_CASE("api: to_json is the CLI's component object, the document wraps it") {
  Surface s = flat_torus(0.25, 1.5, 4, 4);
  Analysis a = analyze(s);
  std::string one = to_json(a);
  std::string doc = to_json(std::vector<Analysis>{a}, "flat");
  CHECK(doc.find("\"schema\": \"periodmatrix/1\"") != std::string::npos);
  // The component object appears in the document, indented one level deeper.
  std::string indented;
  for (char c : one) {
    indented += c;
    if (c == '\n') indented += "    ";
  }
  CHECK(doc.find(indented) != std::string::npos);
  // Ω's decimals are in it, and reading the document back gives them digit for digit.
  PeriodMatrixText back = read_period_matrix_json(doc, 0);
  CHECK(back.re == a.omega_decimal().re);
  CHECK(back.im == a.omega_decimal().im);
}
