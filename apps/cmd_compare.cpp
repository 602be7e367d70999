// periodmatrix compare: are two period matrices (meshes or JSON results) Sp(2g,Z)-equivalent?
#include <iostream>

#include "cli.hpp"

namespace pm::cli {

namespace {

/// The default method's Ω of a mesh's first component, or the period matrix of a JSON result.
PeriodMatrixText period_matrix_for(const CmdArgs& a, const std::string& path) {
  if (path.size() > 5 && path.substr(path.size() - 5) == ".json") return read_period_matrix_file(path, 0);
  AnalysisOptions opt;
  opt.precision = parse_precision(a.get("--precision", "double"));
  std::vector<Surface> surfaces = load_input(a, path, false);
  Analysis r = analyze(surfaces.at(0), opt);
  const DecimalMatrix& d = r.omega_decimal(r.default_method);
  PeriodMatrixText t;
  t.re = d.re;
  t.im = d.im;
  if (t.genus() == 0)
    throw Error(ErrorCode::bad_token, "a period matrix must have 1..64 rows", "$.components[0].period_matrix.re");
  return t;
}

template <class T>
int compare_at(const CmdArgs& a, const PeriodMatrixText& ta, const PeriodMatrixText& tb) {
  const std::string tol = a.get("--tol", "1e-6");
  CompareResult<T> r = compare_period_matrix_text<T>(ta, tb, tol);
  if (a.has("--json")) {
    std::cout << to_json(r) << "\n";
  } else {
    std::cout << (r.equivalent ? (r.mirror ? "mirror-equivalent" : "equivalent") : "not equivalent") << " (distance "
              << to_decimal(r.distance) << ", tolerance " << tol << ")\n";
    if (r.transform.size() > 0) {
      std::cout << "symplectic transform M (M . Omega_A ~ Omega_B" << (r.mirror ? ", Omega_A mirrored" : "") << "):\n";
      for (Eigen::Index i = 0; i < r.transform.rows(); ++i) {
        std::cout << "  [";
        for (Eigen::Index k = 0; k < r.transform.cols(); ++k) std::cout << " " << r.transform(i, k);
        std::cout << " ]\n";
      }
    }
  }
  return r.equivalent ? 0 : 1;
}

}  // namespace

int cmd_compare(int argc, char** argv) {
  const CmdArgs a = parse_cmd_args(argc, argv, {"--json", "--quiet", "--triangulate"}, {"--tol", "--precision"});
  if (a.positional.size() != 2) throw Error(ErrorCode::usage, "compare needs two inputs (meshes or JSON results)");
  PeriodMatrixText ta = period_matrix_for(a, a.positional[0]);
  PeriodMatrixText tb = period_matrix_for(a, a.positional[1]);
  const std::string prec = a.get("--precision", "double");
  if (prec == "double") return compare_at<double>(a, ta, tb);
  if (prec == "long-double") return compare_at<long double>(a, ta, tb);
  if (prec == "float128") return compare_at<Float128>(a, ta, tb);
  Precision p = parse_precision(prec);
  if (p.kind != Precision::Kind::mpfr) throw Error(ErrorCode::unsupported_precision, "compare runs in floating point", prec);
  MpfrPrecisionScope scope(p.bits);
  return compare_at<Mpfr>(a, ta, tb);
}

}  // namespace pm::cli
