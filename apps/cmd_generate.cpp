// periodmatrix generate: write a reference surface.
#include <complex>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "generate/reference_surfaces.hpp"

namespace pm::cli {

namespace {

/// "a,b;c,d;..." -> groups of numbers (for --holes and --branch).
std::vector<std::vector<double>> number_groups(const std::string& option, const std::string& text, size_t per_group) {
  std::vector<std::vector<double>> groups;
  std::stringstream ss(text);
  std::string group;
  while (std::getline(ss, group, ';')) {
    std::vector<double> g;
    std::stringstream gs(group);
    std::string tok;
    while (std::getline(gs, tok, ',')) {
      std::optional<double> v = parse_number(tok);
      if (!v) throw Error(ErrorCode::usage, "not a number", option + " " + tok);
      g.push_back(*v);
    }
    if (g.size() != per_group)
      throw Error(ErrorCode::usage, "each group needs " + std::to_string(per_group) + " comma-separated numbers",
                  option + " " + group);
    groups.push_back(g);
    if (groups.size() > 1000) throw Error(ErrorCode::usage, "too many groups", option);
  }
  return groups;
}

void write_surface(const Surface& s, const std::string& path) { write_mesh(path, s); }

}  // namespace

int cmd_generate(int argc, char** argv) {
  const CmdArgs a = parse_cmd_args(argc, argv, {},
                                   {"-o", "--tau-re", "--tau-im", "--n", "--m", "--jitter", "--seed", "--shear", "--R",
                                    "--r", "--genus", "--resolution", "--r1", "--r2", "--refine", "--grading",
                                    "--diagonals", "--holes", "--branch"});
  if (a.positional.size() != 1 || !a.has("-o"))
    throw Error(ErrorCode::usage, "generate KIND -o FILE (KIND: flat-torus, torus, genus, default, annulus, octagon)");
  const std::string kind = a.positional[0];
  Surface s;
  if (kind == "flat-torus") {
    FlatTorusOptions o;
    o.jitter = a.number("--jitter", 0.0);
    o.seed = static_cast<std::uint64_t>(a.small_integer("--seed", 1));
    o.shear = a.small_integer("--shear", 0);
    std::string d = a.get("--diagonals", "uniform");
    o.diagonals = d == "alternating" ? DiagonalPattern::alternating : d == "random" ? DiagonalPattern::random : DiagonalPattern::uniform;
    s = flat_torus(a.get("--tau-re", "0"), a.get("--tau-im", "1"), a.small_integer("--n", 8), a.small_integer("--m", 8), o);
  } else if (kind == "torus") {
    s = torus_of_revolution(a.number("--R", 2.0), a.number("--r", 1.0), a.small_integer("--n", 64), a.small_integer("--m", 32));
  } else if (kind == "genus") {
    s = genus_surface(a.small_integer("--genus", 2), a.small_integer("--resolution", 10));
  } else if (kind == "default") {
    s = default_genus2_surface();
  } else if (kind == "annulus") {
    s = planar_annulus(a.number("--r1", 1.0), a.number("--r2", 2.0), a.small_integer("--n", 16), a.small_integer("--m", 64));
  } else if (kind == "octagon") {
    s = regular_octagon_surface(a.small_integer("--refine", 2), a.number("--grading", 1.0));
  } else if (kind == "one-vertex-torus") {
    s = one_vertex_torus(a.get("--tau-re", "0"), a.get("--tau-im", "1"));
  } else if (kind == "disk-holes") {
    std::vector<DiskHole> holes;
    for (const auto& g : number_groups("--holes", a.get("--holes", "-0.4,0,0.2;0.4,0,0.2"), 3))
      holes.push_back(DiskHole{{g[0], g[1]}, g[2]});
    s = disk_with_holes(holes, a.small_integer("--resolution", 24));
  } else if (kind == "hyperelliptic") {
    std::vector<std::complex<double>> branch;
    for (const auto& g : number_groups("--branch", a.get("--branch", ""), 2)) branch.emplace_back(g[0], g[1]);
    s = hyperelliptic_cover(branch, a.small_integer("--resolution", 16), a.number("--grading", 1.0));
  } else {
    throw Error(ErrorCode::usage,
                "unknown surface kind (flat-torus, one-vertex-torus, torus, genus, default, annulus, disk-holes, "
                "octagon, hyperelliptic, cyclic)",
                kind);
  }
  write_surface(s, a.get("-o"));
  std::cerr << "periodmatrix: wrote " << a.get("-o") << " (" << s.complex.num_vertices << " vertices, "
            << s.complex.num_faces() << " faces)\n";
  return 0;
}

}  // namespace pm::cli
