// Extrapolation of a nested family against a SageMath reference: every window of levels (first..last)
// and every order set, with pm::extrapolate at 128 bits (as `periodmatrix reference`), printing the
// error estimate against the actual max entry error (Sage brought into the limit's basis by
// compare's transform) and rho. Prints Markdown rows for bench/RESULTS.md ("Higher-genus limits to
// 1e-10").
// Usage: bench_limits_study SAGE_JSON CURVE_KEY ORDER_SETS LEVEL1.json LEVEL2.json ...
//   LEVELk.json: `periodmatrix period LEVEL --json` of the family's levels, coarse to fine.
//   ORDER_SETS: e.g. "e;e4;2,3;2,3,4;2,4,6" (e: estimated, max_terms 3; e4: estimated, max_terms 4).
//   PM_DUMP_ERRORS=1: also print every level's Omega - Sage in the finest basis ("E faces re im ..."
//   per upper-triangle entry), for fitting other expansions by hand.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "extrapolate/extrapolate.hpp"
#include "json/json.hpp"
#include "reduce/compare.hpp"
#include "reduce/symplectic.hpp"

using namespace pm;

namespace {

long long faces_in(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string t = ss.str();
  const auto at = t.find("\"faces\":");
  if (at == std::string::npos) throw Error(ErrorCode::usage, "no faces in", path);
  return std::stoll(t.substr(at + 8));
}

std::vector<std::string> split(const std::string& s, char c) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string x; std::getline(ss, x, c);) out.push_back(x);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 7) {
    std::fprintf(stderr, "usage: bench_limits_study SAGE_JSON CURVE_KEY ORDER_SETS LEVEL.json ... (at least 3)\n");
    return 2;
  }
  set_mpfr_precision_bits(128);
  ComplexMatrix<Mpfr> ref;
  for (const ReferenceCurve& c : read_reference_curves(argv[1]))
    if (c.name == argv[2]) ref = period_matrix_from_text<Mpfr>(c.riemann_matrix);
  if (ref.re.rows() == 0) throw Error(ErrorCode::usage, "no such reference curve", argv[2]);
  std::vector<ExtrapolationLevel<Mpfr>> all;
  for (int i = 4; i < argc; ++i)
    all.push_back({argv[i], faces_in(argv[i]), period_matrix_from_text<Mpfr>(read_period_matrix_file(argv[i])), IntMatrix()});
  const int n = (int)all.size();
  CompareOptions co;
  co.search_radius = 0.5;
  auto error_of = [&](const ComplexMatrix<Mpfr>& omega, double& rho) {
    auto c = compare_period_matrices<Mpfr>(ref, omega, Mpfr(0.5), co);
    rho = to_double(c.distance);
    return to_double(max_entry_difference<Mpfr>(apply_symplectic<Mpfr>(c.transform, ref), omega));
  };
  std::printf("| level | faces | entry error | rho |\n|---|---|---|---|\n");
  for (int i = 0; i < n; ++i) {
    double rho;
    double e = error_of(all[i].omega, rho);
    std::printf("| %d | %lld | %.3e | %.3e |\n", i, all[i].faces, e, rho);
  }
  if (std::getenv("PM_DUMP_ERRORS")) {  // every entry of Omega_i - Sage in the finest basis, for fitting by hand
    ExtrapolationOptions eo;
    eo.orders = {2};
    auto r = extrapolate<Mpfr>(all, eo);
    auto c = compare_period_matrices<Mpfr>(ref, r.levels.back().omega, Mpfr(0.5), co);
    auto refx = apply_symplectic<Mpfr>(c.transform, ref);
    for (int i = 0; i < n; ++i) {
      std::printf("E %lld", all[i].faces);
      for (int a = 0; a < ref.rows(); ++a)
        for (int b = a; b < ref.rows(); ++b)
          std::printf(" %.17e %.17e", to_double(r.levels[i].omega.re(a, b) - refx.re(a, b)), to_double(r.levels[i].omega.im(a, b) - refx.im(a, b)));
      std::printf("\n");
    }
  }
  std::printf("\n| levels | orders asked | orders used | observed col 0 / 1 / 2 | estimate | entry error | rho | est/err | flag |\n"
              "|---|---|---|---|---|---|---|---|---|\n");
  for (int last = n - 1; last >= n - 2 && last >= 2; --last)
    for (int first = 0; first + 2 <= last; ++first)
      for (const std::string& set : split(argv[3], ';')) {
        ExtrapolationOptions eo;
        if (set == "e4") eo.max_terms = 4;
        else if (set != "e")
          for (auto& p : split(set, ',')) eo.orders.push_back(std::stod(p));
        std::vector<ExtrapolationLevel<Mpfr>> lv(all.begin() + first, all.begin() + last + 1);
        ExtrapolationResult<Mpfr> r;
        try {
          r = extrapolate<Mpfr>(lv, eo);
        } catch (const Error& e) {
          std::printf("| %d..%d | %s | %s |\n", first, last, set.c_str(), e.what());
          continue;
        }
        double rho;
        double err = error_of(r.omega, rho), est = to_double(r.error_estimate);
        std::string used, obs;
        for (double p : r.orders) used += (used.empty() ? "" : ",") + std::to_string(p).substr(0, 4);
        for (size_t k = 0; k < r.observed_orders.size() && k < 3; ++k) {
          if (k) obs += " / ";
          for (size_t i = 0; i < r.observed_orders[k].size(); ++i) obs += (i ? " " : "") + std::to_string(r.observed_orders[k][i]).substr(0, 4);
        }
        std::printf("| %d..%d | %s | %s | %s | %.2e | %.2e | %.2e | %.1f | %s |\n", first, last, set.c_str(), used.c_str(), obs.c_str(), est,
                    err, rho, est / err, r.reliable ? (r.notes.empty() ? "reliable" : "reliable (note)") : r.warnings.front().c_str());
      }
}
