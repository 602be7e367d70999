// Generated flat tori through the whole pipeline: the modulus given as exact text ("0.17",
// "-15/149") and as a double describe the same torus, and analyze returns it (flat tori are
// reproduced to rounding, proofs/flat-torus.md), compared SL(2, Z)-reduced because the basis is
// the program's choice. Decimal text with a leading zero is decimal (not octal).
#include <cmath>
#include <complex>

#include "generate/reference_surfaces.hpp"
#include "integration_util.hpp"

using namespace pm;
using namespace integration;

namespace {

std::complex<double> reduced(std::complex<double> t) {
  for (int k = 0; k < 1000; ++k) {
    t -= std::round(t.real());
    if (std::abs(t) < 1 - 1e-15) t = -1.0 / t;
    else return t;
  }
  FAIL("no SL(2,Z) reduction");
  return t;
}

std::complex<double> tau_of(const Surface& s, const std::string& method) {
  Analysis c = analyse(s);
  REQUIRE(c.genus == 1);
  Omega o = omega_of(c, method);
  return {o.re(0, 0), o.im(0, 0)};
}

}  // namespace

TEST_CASE("flat tori from text and from doubles: the stated tau, energy and gwy") {
  struct Case {
    const char* re;
    const char* im;
    double re_value, im_value;
  };
  for (const Case& c : {Case{"0.3", "1.7", 0.3, 1.7}, Case{"0", "0.17", 0.0, 0.17}, Case{"0.08", "1.25", 0.08, 1.25},
                        Case{"0.25", "0.9", 0.25, 0.9}, Case{"-0.0625", "1.0e0", -0.0625, 1.0},
                        Case{"-15/149", "85/149", -15.0 / 149, 85.0 / 149}}) {
    const std::string label = std::string(c.re) + " + i " + c.im;
    CAPTURE(label);
    const std::complex<double> want = reduced({c.re_value, c.im_value});
    FlatTorusOptions o;
    o.jitter = 0.05;
    for (const char* method : {"energy", "gwy"}) {
      CAPTURE(std::string(method));
      std::complex<double> from_text = 0, from_double = 0;
      try {
        from_text = reduced(tau_of(flat_torus(std::string(c.re), std::string(c.im), 5, 4, o), method));
      } catch (const Error& e) {
        FAIL_CHECK("flat_torus(text) threw: " << std::string(e.what()));
      } catch (const std::exception& e) {
        FAIL_CHECK("flat_torus(text) threw a non-pm exception (not a pm::Error): " << std::string(e.what()));
      }
      from_double = reduced(tau_of(flat_torus(c.re_value, c.im_value, 5, 4, o), method));
      CHECK(std::abs(from_double - want) < 1e-12);
      CHECK(std::abs(from_text - want) < 1e-12);
    }
  }
}
