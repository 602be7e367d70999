// bench_export_param: exports the conformal parameterisations of the holomorphic 1-forms and the
// canonical basis loops of a mesh in standard viewer formats (seed Figures 6.1, 6.3, 6.4).
//
//   bench_export_param MESH --out DIR [--method energy|gwy] [--checks K | --squares N]
//                      [--punch V1,V2,.. --punch-radius R [--punch-euclidean]] [--root V]
//
// Writes into DIR:
//   form<j>.obj     the mesh (input faces; for an open input its sheet 0 of the double) with one
//                   texture coordinate per corner: vt = (K/2) · (Re, Im) of ∫φ_j over the cut
//                   surface (lib/pipeline/parameterize.hpp); with the 2×2-square tile
//                   checker.png repeated, a square is 1/K of the a-period; `mtllib checker.mtl`.
//                   --squares N instead picks K per form so that about N squares cover the
//                   form's UV area (K = sqrt(N / area), area = Y_jj for the energy method).
//   checker.mtl     material referencing checker.png (tools/render.py checker-png writes one).
//   cycles.ply      the 2g basis loops as PLY polylines (vertex x y z, sheet; edge vertex1
//                   vertex2 loop), loops 0..g−1 = a-cycles, g..2g−1 = b-cycles. On a double,
//                   sheet-1 vertices are placed at their mirror's position (the same point).
//   summary.json    genus, doubled, method, Omega (re, im), per-form distortion statistics.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include <nlohmann/json.hpp>
#include "doubling/punch.hpp"
#include "mesh/load.hpp"
#include "pipeline/parameterize.hpp"
#include "solve/scalar.hpp"

using namespace pm;

namespace {

using Json = nlohmann::ordered_json;

Json num_text(double x) { return Json(x); }

Json matrix_json(const PmMatrix<double>& m) {
  Json rows = Json::array();
  for (int i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (int k = 0; k < m.cols(); ++k) row.push_back(num_text(m(i, k)));
    rows.push_back(std::move(row));
  }
  return rows;
}

std::ofstream open_out(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error(ErrorCode::io, "cannot write", path);
  out.precision(17);
  return out;
}

int run(int argc, char** argv) {
  std::map<std::string, std::string> opt;
  std::string mesh;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--punch-euclidean") opt[a] = "1";
    else if (a.rfind("--", 0) == 0) {
      if (i + 1 >= argc) throw Error(ErrorCode::usage, "option needs a value", a);
      opt[a] = argv[++i];
    } else mesh = a;
  }
  if (mesh.empty() || !opt.count("--out"))
    throw Error(ErrorCode::usage,
                "usage: bench_export_param MESH --out DIR [--method energy|gwy] [--checks K] "
                "[--punch V1,V2 --punch-radius R [--punch-euclidean]] [--root V]");
  const std::string dir = opt["--out"];
  std::filesystem::create_directories(dir);
  std::vector<Surface> surfaces = load_surfaces(mesh);
  if (surfaces.size() != 1) throw Error(ErrorCode::usage, "the mesh must have one component", mesh);
  Surface s = surfaces[0];
  if (opt.count("--punch")) {
    std::vector<int> centers;
    std::stringstream ss(opt["--punch"]);
    std::string tok;
    while (std::getline(ss, tok, ',')) centers.push_back(std::stoi(tok));
    s = punch_holes(s, centers, std::stod(opt.count("--punch-radius") ? opt["--punch-radius"] : "0"),
                    !opt.count("--punch-euclidean"));
  }
  if (!s.embedded()) throw Error(ErrorCode::usage, "the mesh needs vertex positions to be drawn", mesh);
  ParameterizeOptions po;
  const std::string method = opt.count("--method") ? opt["--method"] : "energy";
  if (method == "gwy") po.method = HolomorphicMethod::gwy;
  else if (method != "energy") throw Error(ErrorCode::usage, "unknown method (energy, gwy)", method);
  if (opt.count("--root")) po.root_vertex = std::stoi(opt["--root"]);
  const double fixed_checks = opt.count("--checks") ? std::stod(opt["--checks"]) : 8.0;
  const double squares = opt.count("--squares") ? std::stod(opt["--squares"]) : 0.0;

  SurfaceParameterization<double> p = parameterize_surface<double>(s, po);
  const int g = p.basis.genus;
  const int F = s.complex.num_faces();  // input faces = faces 0..F-1 of the double
  const int V = s.complex.num_vertices;

  {
    std::ofstream mtl = open_out(dir + "/checker.mtl");
    mtl << "newmtl checker\nKa 1 1 1\nKd 1 1 1\nmap_Kd checker.png\n";
  }
  Json forms = Json::array();
  for (int j = 0; j < g; ++j) {
    const auto& uv = p.uv[j];
    FaceDistortion<double> d = face_distortion<double>(p.complex, p.sq_lengths, uv);
    double area = 0;
    for (int f = 0; f < p.complex.num_faces(); ++f) area += d.signed_area[f];
    const double checks = squares > 0 ? std::sqrt(squares / std::fabs(area)) : fixed_checks;
    std::ofstream obj = open_out(dir + "/form" + std::to_string(j) + ".obj");
    obj << "# holomorphic form phi_" << j << " (" << method << "), vt = " << checks
        << "/2 * integral of phi over the cut surface\nmtllib checker.mtl\n";
    for (int v = 0; v < V; ++v)
      obj << "v " << s.positions[v][0] << " " << s.positions[v][1] << " " << s.positions[v][2] << "\n";
    for (int h = 0; h < 3 * F; ++h) obj << "vt " << checks / 2 * uv.u[h] << " " << checks / 2 * uv.v[h] << "\n";
    obj << "usemtl checker\n";
    for (int f = 0; f < F; ++f) {
      obj << "f";
      for (int i = 0; i < 3; ++i) obj << " " << s.complex.he_vertex[3 * f + i] + 1 << "/" << 3 * f + i + 1;
      obj << "\n";
    }
    std::vector<double> mu(d.beltrami_abs.begin(), d.beltrami_abs.begin() + F);
    std::sort(mu.begin(), mu.end());
    int negative = 0;
    for (int f = 0; f < p.complex.num_faces(); ++f) negative += d.signed_area[f] <= 0;
    Json fj = Json::object();
    fj["form"] = Json(j);
    fj["checks_per_unit"] = num_text(checks);
    fj["median_beltrami"] = num_text(mu[mu.size() / 2]);
    fj["p95_beltrami"] = num_text(mu[mu.size() * 95 / 100]);
    fj["nonpositive_faces"] = Json(negative);
    fj["uv_area"] = num_text(area);
    fj["closedness_defect"] = num_text(uv.max_closedness_defect);
    forms.push_back(std::move(fj));
  }
  {
    std::ofstream ply = open_out(dir + "/cycles.ply");
    size_t nv = 0, ne = 0;
    for (const auto& c : p.cycle_vertices) {
      nv += c.size();
      ne += c.size() - 1;
    }
    ply << "ply\nformat ascii 1.0\ncomment basis loops: a-cycles 0.." << g - 1 << ", b-cycles " << g << ".."
        << 2 * g - 1 << "\nelement vertex " << nv << "\nproperty double x\nproperty double y\nproperty double z\n"
        << "property int sheet\nelement edge " << ne << "\nproperty int vertex1\nproperty int vertex2\n"
        << "property int loop\nend_header\n";
    for (const auto& c : p.cycle_vertices)
      for (int v : c) {
        int origin = p.doubled ? p.double_surface.vertex_origin[v] : v;
        int sheet = p.doubled ? p.double_surface.vertex_sheet[v] : 0;
        const auto& x = s.positions[origin];
        ply << x[0] << " " << x[1] << " " << x[2] << " " << sheet << "\n";
      }
    size_t base = 0;
    for (size_t k = 0; k < p.cycle_vertices.size(); ++k) {
      const auto& c = p.cycle_vertices[k];
      for (size_t i = 0; i + 1 < c.size(); ++i) ply << base + i << " " << base + i + 1 << " " << k << "\n";
      base += c.size();
    }
  }
  Json sum = Json::object();
  sum["mesh"] = Json(mesh);
  sum["genus"] = Json(g);
  sum["doubled"] = Json(p.doubled);
  sum["method"] = Json(method);
  Json om = Json::object();
  om["re"] = matrix_json(p.holomorphic.omega.re);
  om["im"] = matrix_json(p.holomorphic.omega.im);
  sum["omega"] = std::move(om);
  sum["forms"] = std::move(forms);
  Json notes = Json::array();
  for (const auto& n : s.notes) notes.push_back(Json(n));
  sum["notes"] = std::move(notes);
  std::ofstream js = open_out(dir + "/summary.json");
  js << sum.dump(2) << "\n";
  std::cerr << "bench_export_param: genus " << g << (p.doubled ? " (double)" : "") << ", wrote " << dir << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const Error& e) {
    std::cerr << "bench_export_param: " << e.what() << (e.element().empty() ? "" : " (" + e.element() + ")") << "\n";
    return e.exit_status();
  }
}
