// periodmatrix extrapolate: Richardson extrapolation of one surface's period matrices at increasing
// resolution (lib/extrapolate; proofs/extrapolation.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cmd_args.hpp"
#include "cmd_reference.hpp"
#include <periodmatrix/periodmatrix.hpp>

#include "extrapolate/extrapolate.hpp"
#include "generate/subdivide.hpp"

namespace pm::cli {
namespace {

/// The period matrix (energy method) of a closed or doubled surface at `precision`, as text.
PeriodMatrixText level_period_matrix(const Surface& surface, const std::string& precision) {
  PeriodMatrixText t = period_matrix_text(surface, precision);
  if (t.genus() == 0) throw Error(ErrorCode::bad_token, "a period matrix must have 1..64 rows", "$.period_matrix.re");
  return t;
}

std::string order_text(double p) {
  if (!std::isfinite(p)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", p);
  return buf;
}

void print_matrix(const char* name, const RealMatrix<Mpfr>& x, int digits) {
  std::cout << name << "\n";
  for (int i = 0; i < x.rows(); ++i) {
    std::cout << "  ";
    for (int j = 0; j < x.cols(); ++j) std::cout << (j ? "  " : "") << to_decimal(x(i, j), digits);
    std::cout << "\n";
  }
}

}  // namespace

int cmd_extrapolate(int argc, char** argv) {
  CmdArgs a = parse_cmd_args(argc, argv, {"--json", "--quiet", "--graded"}, {"--precision", "--orders", "--subdivide", "--max-terms"});
  if (a.positional.empty()) throw Error(ErrorCode::usage, "extrapolate MESH1 MESH2 ... [--json] [--precision P] [--orders 2,4,6] [--subdivide K]");
  const std::string precision = a.get("--precision", "double");
  const long long subdivide = a.integer("--subdivide", 0);
  if (subdivide < 0 || subdivide > 6) throw Error(ErrorCode::usage, "--subdivide must be in [0, 6]");
  if (a.has("--graded") && subdivide == 0) throw Error(ErrorCode::usage, "--graded needs --subdivide K");
  // Midpoint or graded subdivision: either keeps the polyhedral surface (proofs/extrapolation.md §5).
  auto subdivided = [&](const Surface& s) { return a.has("--graded") ? graded_subdivide(s) : midpoint_subdivide(s); };
  ExtrapolationOptions options;
  options.orders = a.numbers("--orders");
  options.max_terms = (int)a.integer("--max-terms", 3);
  if (options.max_terms < 1 || options.max_terms > 8) throw Error(ErrorCode::usage, "--max-terms must be in [1, 8]");

  // Levels: the inputs, or one input and its subdivisions.
  std::vector<std::pair<std::string, Surface>> inputs;
  for (const auto& path : a.positional) {
    std::vector<Surface> comps = load_surfaces(path);
    if (comps.size() != 1) throw Error(ErrorCode::usage, "extrapolate needs connected meshes (one component)", path);
    if (a.positional.size() == 1) {
      inputs.push_back({path, comps[0]});
      for (long long k = 1; k <= subdivide; ++k)
        inputs.push_back({path + " (subdivided " + std::to_string(k) + "x)", subdivided(inputs.back().second)});
    } else {
      Surface s = comps[0];
      for (long long k = 1; k <= subdivide; ++k) s = subdivided(s);
      inputs.push_back({subdivide ? path + " (subdivided " + std::to_string(subdivide) + "x)" : path, std::move(s)});
    }
  }
  std::vector<PeriodMatrixText> texts;
  std::vector<long long> faces;
  for (auto& [name, s] : inputs) {
    if (!a.has("--quiet") && !a.has("--json")) std::cerr << "periodmatrix: " << name << " (" << s.complex.num_faces() << " faces)\n";
    texts.push_back(level_period_matrix(s, precision));
    faces.push_back(s.complex.num_faces());
  }
  // The extrapolation itself at twice the working bits (at least 128).
  const int bits = std::max(128, 2 * parse_precision(precision).bits);
  MpfrPrecisionScope scope(bits);
  std::vector<ExtrapolationLevel<Mpfr>> levels;
  for (size_t i = 0; i < inputs.size(); ++i)
    levels.push_back({inputs[i].first, faces[i], period_matrix_from_text<Mpfr>(texts[i]), IntMatrix()});
  ExtrapolationResult<Mpfr> r = extrapolate<Mpfr>(levels, options);
  const int digits = std::max(17, (int)std::ceil(parse_precision(precision).bits * 0.30103) + 2);

  if (a.has("--json")) {
    std::cout << to_json(r, precision, digits) << "\n";
    return 0;
  }
  std::cout << "levels (in the finest level's symplectic basis):\n";
  for (const auto& L : r.levels) {
    std::cout << "  " << L.input << ": " << L.faces << " faces";
    if (L.transform_from_compare) std::cout << ", transform from compare, distance to finer " << to_decimal(L.distance_to_finer, 3);
    std::cout << "\n";
  }
  std::cout << "orders " << (r.orders_estimated ? "estimated from the data" : "given") << ":";
  for (double p : r.orders) std::cout << " " << order_text(p);
  std::cout << "\nobserved orders (column k: after eliminating k terms):\n";
  for (size_t k = 0; k < r.observed_orders.size(); ++k) {
    std::cout << "  column " << k << ":";
    for (double p : r.observed_orders[k]) std::cout << " " << order_text(p);
    std::cout << "\n";
  }
  print_matrix("Re Omega (extrapolated)", r.omega.re, digits);
  print_matrix("Im Omega (extrapolated)", r.omega.im, digits);
  std::cout << "error estimate (max |Omega_ij - limit|): " << to_decimal(r.error_estimate, 3) << "\n";
  for (const auto& w : r.warnings) std::cout << "warning: " << w << "\n";
  for (const auto& w : r.notes) std::cout << "note: " << w << "\n";
  return 0;
}

}  // namespace pm::cli
