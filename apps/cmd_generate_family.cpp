// periodmatrix generate: hyperelliptic and cyclic covers on the sphere by face count, and nested
// families.
#include <cmath>
#include <complex>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cmd_args.hpp"
#include "cmd_reference.hpp"
#include "core/error.hpp"
#include "generate/reference_surfaces.hpp"
#include "mesh/load.hpp"

namespace pm::cli {
namespace {

std::vector<SpherePoint> parse_branch(const std::string& text) {
  std::vector<SpherePoint> out;
  std::stringstream ss(text);
  std::string group;
  while (std::getline(ss, group, ';')) {
    std::string g;
    for (char ch : group)
      if (!std::isspace((unsigned char)ch)) g += (char)std::tolower((unsigned char)ch);
    if (g == "inf" || g == "infinity") {
      out.push_back({{0, 0}, true});
      continue;
    }
    auto comma = g.find(',');
    std::optional<double> x, y;
    if (comma != std::string::npos) {
      x = parse_number(g.substr(0, comma));
      y = parse_number(g.substr(comma + 1));
    }
    if (!x || !y) throw Error(ErrorCode::usage, "--branch needs \"x,y;x,y;...\" groups (or inf)", group);
    out.push_back({{*x, *y}, false});
    if (out.size() > 200) throw Error(ErrorCode::usage, "too many branch points", "--branch");
  }
  return out;
}

/// --exponents "a1,a2,...": integers (empty: the default, every exponent 1).
std::vector<int> parse_exponents(const CmdArgs& a) {
  std::vector<int> out;
  if (!a.has("--exponents")) return out;
  std::stringstream ss(a.get("--exponents"));
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    std::optional<double> v = parse_number(tok);
    if (!v || *v != std::floor(*v) || std::fabs(*v) > 1e6)
      throw Error(ErrorCode::usage, "--exponents needs comma-separated integers", tok);
    out.push_back(int(*v));
    if (out.size() > 200) throw Error(ErrorCode::usage, "too many exponents", "--exponents");
  }
  if (out.empty()) throw Error(ErrorCode::usage, "--exponents needs comma-separated integers", a.get("--exponents"));
  return out;
}

void write_one(const Surface& s, const std::string& path) {
  if (s.embedded()) write_off(path, s);
  else write_pmi(path, s);
  std::cerr << "periodmatrix: wrote " << path << " (" << s.complex.num_vertices << " vertices, "
            << s.complex.num_faces() << " faces)\n";
}

}  // namespace

bool is_generate_family(int argc, char** argv) {
  if (argc < 1) return false;
  std::string kind = argv[0];
  for (int i = 1; i < argc; ++i) {
    std::string s = argv[i];
    if (s == "--levels") return true;
    if (s == "--faces" && kind == "hyperelliptic") return true;
    if (kind == "cyclic") return true;
  }
  return false;
}

int cmd_generate_family(int argc, char** argv) {
  CmdArgs a = parse_cmd_args(argc, argv, {}, {"-o", "--branch", "--faces", "--levels", "--R", "--r", "--n", "--m", "--invert", "--sheets",
                                             "--exponents", "--level"});
  if (a.positional.size() != 1 || !a.has("-o")) throw Error(ErrorCode::usage, "generate KIND ... -o FILE|DIR");
  const std::string kind = a.positional[0], out = a.get("-o");
  const long long levels = a.integer("--levels", 1);
  if (levels < 1 || levels > 10) throw Error(ErrorCode::usage, "--levels must be in [1, 10]");
  // --level k: only the k-th member of the family, written to FILE.
  const long long only = a.integer("--level", -1);
  if (a.has("--level") && (!a.has("--levels") || only < 0 || only >= levels))
    throw Error(ErrorCode::usage, "--level k needs --levels L and 0 <= k < L", a.get("--level"));
  auto wanted = [&](int k) { return only < 0 || k == only; };
  std::vector<Surface> family;
  std::vector<std::string> names;
  if (kind == "hyperelliptic") {
    if (!a.has("--faces")) throw Error(ErrorCode::usage, "generate hyperelliptic --levels needs --faces N (the finest level)");
    std::vector<SpherePoint> b = parse_branch(a.get("--branch"));
    BranchedCoverPlan plan = plan_branched_cover(branch_point_count(b), a.integer("--faces", 0), int(levels - 1));
    for (int k = 0; k < levels; ++k) {
      if (!wanted(k)) continue;
      family.push_back(hyperelliptic_sphere_cover(b, plan.coarse_vertices, k));
      names.push_back("level" + std::to_string(k) + ".pmi");
    }
  } else if (kind == "cyclic") {
    if (!a.has("--faces")) throw Error(ErrorCode::usage, "generate cyclic needs --faces N (the finest level)");
    if (!a.has("--sheets")) throw Error(ErrorCode::usage, "generate cyclic needs --sheets N (y^N = ...)");
    CyclicCurve curve = cyclic_curve(parse_branch(a.get("--branch")), parse_exponents(a), a.small_integer("--sheets", 2));
    BranchedCoverPlan plan =
        plan_branched_cover((int)curve.points.size(), a.integer("--faces", 0), int(levels - 1), curve.sheets);
    for (int k = 0; k < levels; ++k) {
      if (!wanted(k)) continue;
      family.push_back(cyclic_sphere_cover(curve, plan.coarse_vertices, k));
      names.push_back("level" + std::to_string(k) + ".pmi");
    }
  } else if (kind == "torus") {
    double R = a.number("--R", 2.0), r = a.number("--r", 1.0);
    long long n = a.integer("--n", 16), m = a.integer("--m", 8);
    if (n < 3 || m < 3 || (n << (levels - 1)) > 20000 || (m << (levels - 1)) > 20000)
      throw Error(ErrorCode::usage, "torus family: n, m >= 3 and n 2^(levels-1), m 2^(levels-1) <= 20000");
    for (int k = 0; k < levels; ++k) {
      if (!wanted(k)) continue;
      int nk = int(n << k), mk = int(m << k);
      family.push_back(torus_of_revolution(R, r, nk, mk));
      if (a.has("--invert")) {
        std::vector<double> c = a.numbers("--invert");
        if (c.size() != 3) throw Error(ErrorCode::usage, "--invert needs x,y,z", a.get("--invert"));
        family.back() = mobius_invert(family.back(), {c[0], c[1], c[2]});
      }
      names.push_back("level" + std::to_string(k) + "_" + std::to_string(nk) + "x" + std::to_string(mk) + ".off");
    }
  } else {
    throw Error(ErrorCode::usage, "--levels is available for torus, hyperelliptic and cyclic", kind);
  }
  auto has_ext = [&](const char* e) { return out.size() > 4 && out.compare(out.size() - 4, 4, e) == 0; };
  if (only >= 0) {
    write_one(family[0], out);
    return 0;
  }
  if (levels == 1 && (kind == "hyperelliptic" || kind == "cyclic" || has_ext(".off") || has_ext(".pmi"))) {
    write_one(family[0], out);
    return 0;
  }
  std::filesystem::create_directories(out);
  for (size_t k = 0; k < family.size(); ++k) write_one(family[k], (std::filesystem::path(out) / names[k]).string());
  return 0;
}

}  // namespace pm::cli
