// Cyclic covers on the sphere (pm::cyclic_sphere_cover; hyperelliptic: n = 2): convergence of the
// discrete period matrix (energy method, double) to the Sage references, over nested
// subdivision levels of one coarse mesh, with observed orders in h ~ F^(-1/2). Prints Markdown
// rows for bench/RESULTS.md ("Reference values: branched covers and extrapolation", "Cyclic
// covers: the genus-3 quartics").
// Usage: bench_sphere_covers REFERENCE_JSON CURVE COARSE KMIN KMAX [--extrapolate]
//   --extrapolate: also pm::extrapolate the levels (in double; `periodmatrix reference` uses 128 bits)
//   with estimated orders and with orders 2,3,4 / 2,4,6, and print the estimate against the
//   entry error (Sage brought into the limit's basis) and rho.
//   CURVE: x6m1 | bolza | x4m1 | x3m1 | legendre2 (y^2) | fermat (y^4 = 1 - x^4) |
//          klein (y^7 = x (x - 1)^2)
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "extrapolate/extrapolate.hpp"
#include "reduce/symplectic.hpp"
#include "json/json.hpp"
#include "generate/reference_surfaces.hpp"
#include "period/period_matrix.hpp"
#include "reduce/compare.hpp"
#include "topology/symplectic.hpp"

using namespace pm;

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: bench_sphere_covers REFERENCE_JSON CURVE COARSE KMIN KMAX\n");
    return 2;
  }
  std::string curve = argv[2];
  int coarse = std::atoi(argv[3]), kmin = std::atoi(argv[4]), kmax = std::atoi(argv[5]);
  using C = std::complex<double>;
  std::vector<SpherePoint> b;
  std::vector<int> exponents;
  int sheets = 2;
  std::string ref;
  const double pi = 3.14159265358979323846;
  if (curve == "x6m1") {
    for (int k = 0; k < 6; ++k) b.push_back({std::polar(1.0, pi * k / 3)});
    ref = "g2_x6_minus_1";
  } else if (curve == "bolza") {
    for (C x : {C(0, 0), C(1, 0), C(-1, 0), C(0, 1), C(0, -1)}) b.push_back({x});
    ref = "g2_bolza";
  } else if (curve == "x4m1") {
    for (C x : {C(1, 0), C(-1, 0), C(0, 1), C(0, -1)}) b.push_back({x});
    ref = "g1_x3_minus_x";
  } else if (curve == "x3m1") {
    for (int k = 0; k < 3; ++k) b.push_back({std::polar(1.0, 2 * pi * k / 3)});
    ref = "g1_x3_minus_1";
  } else if (curve == "legendre2") {
    for (C x : {C(0, 0), C(1, 0), C(2, 0)}) b.push_back({x});
    ref = "g1_legendre_2";
  } else if (curve == "fermat") {
    for (C x : {C(1, 0), C(0, 1), C(-1, 0), C(0, -1)}) b.push_back({x});
    sheets = 4;
    ref = "g3_fermat_quartic";
  } else if (curve == "klein") {
    for (C x : {C(0, 0), C(1, 0)}) b.push_back({x});
    exponents = {1, 2};
    sheets = 7;
    ref = "g3_klein_quartic";
  } else {
    std::fprintf(stderr, "unknown curve\n");
    return 2;
  }
  ComplexMatrix<double> refm;
  for (const ReferenceCurve& c : read_reference_curves(argv[1]))
    if (c.name == ref) refm = period_matrix_from_text<double>(c.riemann_matrix);
  if (refm.re.rows() == 0) throw Error(ErrorCode::usage, "no such reference curve", ref);
  const bool extrapolation = argc > 6 && std::string(argv[6]) == "--extrapolate";
  std::vector<ExtrapolationLevel<double>> levels;
  double prev = 0;
  long prevF = 0;
  for (int K = kmin; K <= kmax; ++K) {
    auto t0 = std::chrono::steady_clock::now();
    Surface s = cyclic_sphere_cover(cyclic_curve(b, exponents, sheets), coarse, K);
    std::vector<double> l = s.squared_lengths_double();
    for (double& x : l) x = std::sqrt(x);
    SymplecticBasis basis = compute_symplectic_basis(s.complex, l);
    auto r = compute_period_matrices<double>(s.complex, squared_lengths<double>(s), basis.dual_cochains);
    auto o = r.method("energy").omega;
    CompareOptions co;
    co.search_radius = 0.5;
    auto c = compare_period_matrices<double>({o.re, o.im}, refm, 0.5, co);
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    long F = s.complex.num_faces();
    double d = double(c.distance);
    std::printf("| %s | %d | %d | %ld | %.3e | %s | %.1f |\n", curve.c_str(), coarse, K, F, d,
                prevF ? std::to_string(std::log(prev / d) / (0.5 * std::log(double(F) / prevF))).substr(0, 5).c_str() : "",
                secs);
    std::fflush(stdout);
    prev = d;
    prevF = F;
    if (extrapolation) {
      levels.push_back({"K" + std::to_string(K), F, {o.re, o.im}, IntMatrix()});
    }
  }
  if (!extrapolation) return 0;
  const ComplexMatrix<double>& refx = refm;
  for (std::vector<double> orders : {std::vector<double>{}, {2, 3, 4}, {2, 4, 6}, {2, 3}, {2, 4}}) {
    ExtrapolationOptions eo;
    eo.orders = orders;
    ExtrapolationResult<double> r;
    try {
      r = extrapolate<double>(levels, eo);
    } catch (const Error& e) {
      std::printf("| extrapolated (%s) | %s |\n", orders.empty() ? "estimated" : "given", e.what());
      continue;
    }
    CompareOptions co;
    co.search_radius = 0.5;
    auto c = compare_period_matrices<double>(refx, r.omega, 0.5, co);
    double entry = max_entry_difference<double>(apply_symplectic<double>(c.transform, refx), r.omega);
    std::string os;
    for (double p : r.orders) os += (os.empty() ? "" : ",") + std::to_string(p).substr(0, 4);
    std::printf("| extrapolated (%s%s) | estimate %.2e | entry error %.2e | rho %.2e | %s |\n", orders.empty() ? "estimated: " : "", os.c_str(),
                double(r.error_estimate), entry, double(c.distance), r.reliable ? "reliable" : r.warnings.front().c_str());
  }
}
