// periodmatrix._core: the pybind11 layer of the Python package over the typed API
// (lib/api/analysis.hpp, lib/json/json.hpp) and the lib functions the CLI calls for compare,
// Siegel reduction and generate. The user-facing API is python/periodmatrix/__init__.py; this
// module only converts values. Every computation runs with the GIL released, on copies of the
// caller's arrays. pm::Error becomes periodmatrix.Error (python/periodmatrix/_errors.py).
#include <gmp.h>
#include <mpfr.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "generate/reference_surfaces.hpp"
#include "mesh/load.hpp"
#include "periodmatrix/periodmatrix.hpp"
#include "reduce/compare.hpp"
#include "reduce/siegel.hpp"

namespace py = pybind11;

namespace {

using SurfacePtr = std::shared_ptr<pm::Surface>;
using AnalysisPtr = std::shared_ptr<pm::Analysis>;
using TopologyPtr = std::shared_ptr<pm::Topology>;

std::vector<SurfacePtr> shared(std::vector<pm::Surface>&& surfaces) {
  std::vector<SurfacePtr> out;
  out.reserve(surfaces.size());
  for (auto& s : surfaces) out.push_back(std::make_shared<pm::Surface>(std::move(s)));
  return out;
}

pm::LoadOptions load_options(bool allow_nonorientable) {
  pm::LoadOptions o;
  o.allow_nonorientable = allow_nonorientable;
  return o;
}

// ---- meshes in -------------------------------------------------------------------------------

std::vector<SurfacePtr> load_path(const std::string& path, bool allow_nonorientable) {
  std::vector<pm::Surface> s;
  {
    py::gil_scoped_release release;
    s = pm::load_surfaces(path, load_options(allow_nonorientable));
  }
  return shared(std::move(s));
}

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

void require_rows_of_3(const py::array& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::type_error(std::string(name) + " must be a 2-D array of shape (n, 3)");
}

/// (V, F) as a polygon soup: the same validation as a file (index_out_of_range, NaN, ...), the
/// input's numbering kept. The doubles are exact input (no decimal text).
std::vector<SurfacePtr> load_triangles(const DoubleArray& V, const IndexArray& F, bool allow_nonorientable) {
  require_rows_of_3(V, "V");
  require_rows_of_3(F, "F");
  pm::PolygonMesh mesh;
  const auto nv = V.shape(0), nf = F.shape(0);
  mesh.positions.resize(static_cast<size_t>(nv));
  const double* v = V.data();
  for (py::ssize_t i = 0; i < nv; ++i) mesh.positions[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
  mesh.face_vertices.assign(F.data(), F.data() + 3 * nf);
  mesh.face_start.resize(static_cast<size_t>(nf) + 1);
  for (py::ssize_t f = 0; f <= nf; ++f) mesh.face_start[f] = 3 * f;
  std::vector<pm::Surface> s;
  {
    py::gil_scoped_release release;
    s = pm::surfaces_from_polygons(mesh, load_options(allow_nonorientable));
  }
  return shared(std::move(s));
}

/// An intrinsic Δ-complex: edge k from tails[k] to heads[k] with squared length sq[k] (exact
/// text sq_text[k] in the convention of pm::IntrinsicEdge, or empty); face f = three signed
/// refs, refs[f][i] = k (edge k forward) or ~k = −k−1 (edge k reversed).
std::vector<SurfacePtr> load_intrinsic(std::int64_t num_vertices, const IndexArray& tails, const IndexArray& heads,
                                       const DoubleArray& sq, const std::vector<std::string>& sq_text,
                                       const IndexArray& refs, bool allow_nonorientable) {
  require_rows_of_3(refs, "face_edges");
  const auto ne = tails.size();
  if (heads.size() != ne || sq.size() != ne || static_cast<py::ssize_t>(sq_text.size()) != ne)
    throw py::type_error("edges and lengths must have the same length");
  pm::IntrinsicMesh mesh;
  mesh.num_vertices = num_vertices;
  mesh.edges.resize(static_cast<size_t>(ne));
  for (py::ssize_t k = 0; k < ne; ++k)
    mesh.edges[k] = pm::IntrinsicEdge{tails.data()[k], heads.data()[k], sq.data()[k], sq_text[k]};
  const auto nf = refs.shape(0);
  mesh.faces.resize(static_cast<size_t>(nf));
  const std::int64_t* r = refs.data();
  for (py::ssize_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const std::int64_t x = r[3 * f + i];
      mesh.faces[f][i] = x >= 0 ? pm::EdgeRef{x, false} : pm::EdgeRef{-(x + 1), true};
    }
  std::vector<pm::Surface> s;
  {
    py::gil_scoped_release release;
    s = pm::surfaces_from_intrinsic(mesh, load_options(allow_nonorientable));
  }
  return shared(std::move(s));
}

// ---- options and analysis ----------------------------------------------------------------------

pm::AnalysisOptions make_options(const std::string& precision, const std::string& method, const std::string& solver,
                                 bool intrinsic_delaunay, bool double_open,
                                 const std::vector<std::vector<std::int64_t>>& cycles, bool verify, bool certify,
                                 int threads) {
  pm::AnalysisOptions o;
  o.precision = pm::parse_precision(precision);
  o.method = pm::parse_method(method);
  o.solver.kind = pm::parse_solver(solver);
  o.intrinsic_delaunay = intrinsic_delaunay;
  o.double_open = double_open;
  o.cycles = cycles;
  o.verify = verify;
  o.certify = certify;
  o.threads = threads;
  return o;
}

AnalysisPtr analyze_surface(const SurfacePtr& surface, const pm::AnalysisOptions& options) {
  py::gil_scoped_release release;
  return std::make_shared<pm::Analysis>(pm::analyze(*surface, options));
}

TopologyPtr topology_surface(const SurfacePtr& surface, const pm::AnalysisOptions& options) {
  py::gil_scoped_release release;
  return std::make_shared<pm::Topology>(pm::topology(*surface, options));
}

// ---- values out --------------------------------------------------------------------------------

py::array_t<std::int64_t> int_matrix(const Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic>& m) {
  py::array_t<std::int64_t> a({m.rows(), m.cols()});
  auto w = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return a;
}

py::array_t<std::complex<double>> complex_matrix(const Eigen::MatrixXcd& m) {
  py::array_t<std::complex<double>> a({m.rows(), m.cols()});
  auto w = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return a;
}

py::array_t<double> real_matrix(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto w = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return a;
}

/// Exact binary value of an MPFR number: (mantissa as decimal text, exponent), x = m·2^e.
py::tuple mpfr_exact(const pm::Mpfr& x) {
  mpfr_srcptr p = x.backend().data();
  if (!mpfr_number_p(p)) throw pm::Error(pm::ErrorCode::numerical_failure, "period matrix entry is not finite");
  mpz_t z;
  mpz_init(z);
  const mpfr_exp_t e = mpfr_zero_p(p) ? 0 : mpfr_get_z_2exp(z, p);
  char* text = mpz_get_str(nullptr, 10, z);
  std::string s(text);
  void (*free_fn)(void*, size_t);
  mp_get_memory_functions(nullptr, nullptr, &free_fn);
  free_fn(text, std::char_traits<char>::length(text) + 1);
  mpz_clear(z);
  return py::make_tuple(s, static_cast<long long>(e));
}

py::list exact_rows(const Eigen::Matrix<pm::Mpfr, Eigen::Dynamic, Eigen::Dynamic>& m) {
  py::list rows;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    py::list row;
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.append(mpfr_exact(m(i, j)));
    rows.append(row);
  }
  return rows;
}

py::dict diagnostics_dict(const pm::MethodDiagnostics& d) {
  py::dict out;
  out["symmetry_defect"] = d.symmetry_defect;
  out["lambda_min_im"] = d.lambda_min_im;
  out["energy_identity_defect"] = d.energy_identity_defect;
  out["covariance_defect"] = d.covariance_defect;
  out["bounds_lower_margin"] = d.bounds_lower_margin;
  out["bounds_upper_margin"] = d.bounds_upper_margin;
  out["s_squared_plus_identity"] = d.s_squared_plus_identity;
  out["wedge_minus_j"] = d.wedge_minus_j;
  out["max_harmonic_residual"] = d.max_harmonic_residual;
  out["negative_weights"] = static_cast<double>(d.negative_weights);
  out["laplacian_condition_estimate"] = d.laplacian_condition_estimate;
  return out;
}

// ---- compare, Siegel reduction ---------------------------------------------------------------

pm::PeriodMatrixText matrix_text(const std::vector<std::vector<std::string>>& re,
                                 const std::vector<std::vector<std::string>>& im) {
  pm::PeriodMatrixText t;
  t.re = re;
  t.im = im;
  return t;
}

/// compare_period_matrix_text<double>: what `periodmatrix compare --json` runs on two results.
py::dict compare_text(const std::vector<std::vector<std::string>>& re_a, const std::vector<std::vector<std::string>>& im_a,
                      const std::vector<std::vector<std::string>>& re_b, const std::vector<std::vector<std::string>>& im_b,
                      const std::string& tol) {
  const pm::PeriodMatrixText a = matrix_text(re_a, im_a), b = matrix_text(re_b, im_b);
  auto check = [](const pm::PeriodMatrixText& t, const char* name) {
    const size_t g = t.re.size();
    bool ok = g > 0 && t.im.size() == g;
    for (size_t i = 0; ok && i < g; ++i) ok = t.re[i].size() == g && t.im[i].size() == g;
    if (!ok) throw py::type_error(std::string(name) + " must be a square complex matrix of size >= 1");
  };
  check(a, "a");
  check(b, "b");
  pm::CompareResult<double> r;
  std::string json;
  {
    py::gil_scoped_release release;
    r = pm::compare_period_matrix_text<double>(a, b, tol);
    json = pm::to_json(r);
  }
  py::dict out;
  out["genus"] = r.genus;
  out["equivalent"] = r.equivalent;
  out["mirror"] = r.mirror;
  out["transform"] = int_matrix(r.transform);
  out["distance"] = r.distance;
  out["distance_is_lower_bound"] = r.distance_is_lower_bound;
  out["direct_distance"] = r.direct_distance;
  out["mirror_distance"] = r.mirror_distance;
  out["json"] = json;
  return out;
}

py::tuple siegel(const DoubleArray& re, const DoubleArray& im) {
  if (re.ndim() != 2 || re.shape(0) != re.shape(1) || im.ndim() != 2 || im.shape(0) != re.shape(0) ||
      im.shape(1) != re.shape(1) || re.shape(0) < 1)
    throw py::type_error("omega must be a square complex matrix of size >= 1");
  const auto g = re.shape(0);
  pm::ComplexMatrix<double> omega;
  omega.re.resize(g, g);
  omega.im.resize(g, g);
  for (py::ssize_t i = 0; i < g; ++i)
    for (py::ssize_t j = 0; j < g; ++j) {
      omega.re(i, j) = re.data()[i * g + j];
      omega.im(i, j) = im.data()[i * g + j];
    }
  pm::SiegelResult<double> r;
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < g * g; ++i)
      if (!std::isfinite(re.data()[i]) || !std::isfinite(im.data()[i]))
        throw pm::Error(pm::ErrorCode::usage, "omega has a non-finite entry");
    r = pm::siegel_reduce<double>(omega);
  }
  return py::make_tuple(real_matrix(r.reduced.re), real_matrix(r.reduced.im), int_matrix(r.transform));
}

// ---- generate ----------------------------------------------------------------------------------

/// Reads the generator parameters of `periodmatrix generate` from a dict of Python values
/// (numbers; tau as exact text). Unknown keys are an Error(usage), as on the command line.
struct Params {
  py::dict d;
  std::vector<std::string> used;
  bool has(const char* k) { used.emplace_back(k); return d.contains(k); }
  double number(const char* k, double dflt) { return has(k) ? py::cast<double>(d[k]) : dflt; }
  int integer(const char* k, int dflt) {
    if (!has(k)) return dflt;
    py::object v = d[k];
    if (!py::isinstance<py::int_>(v)) throw pm::Error(pm::ErrorCode::usage, "parameter needs an integer", k);
    const py::int_ big(v);
    if (py::int_(big) > py::int_(2147483647) || py::int_(big) < py::int_(-2147483647))
      throw pm::Error(pm::ErrorCode::usage, "parameter out of range", k);
    return py::cast<int>(v);
  }
  std::string text(const char* k, const std::string& dflt) { return has(k) ? py::cast<std::string>(d[k]) : dflt; }
  void check_known() {
    for (auto item : d) {
      const std::string k = py::cast<std::string>(item.first);
      if (std::find(used.begin(), used.end(), k) == used.end())
        throw pm::Error(pm::ErrorCode::usage, "unknown parameter", k);
    }
  }
};

py::object surface_value(const pm::Surface& s) {
  const pm::Complex& c = s.complex;
  const int nf = c.num_faces();
  if (s.embedded()) {
    py::array_t<double> V({static_cast<py::ssize_t>(c.num_vertices), py::ssize_t(3)});
    py::array_t<std::int64_t> F({static_cast<py::ssize_t>(nf), py::ssize_t(3)});
    auto v = V.mutable_unchecked<2>();
    auto f = F.mutable_unchecked<2>();
    for (int i = 0; i < c.num_vertices; ++i)
      for (int k = 0; k < 3; ++k) v(i, k) = s.positions[i][k];
    for (int t = 0; t < nf; ++t)
      for (int k = 0; k < 3; ++k) f(t, k) = c.he_vertex[3 * t + k];
    return py::make_tuple(V, F);
  }
  // Intrinsic: the edges and face refs exactly as write_pmi numbers them.
  const int ne = c.num_edges();
  py::array_t<std::int64_t> tails(ne), heads(ne);
  py::array_t<double> sq(ne);
  std::vector<std::string> text(static_cast<size_t>(ne));
  py::array_t<std::int64_t> refs({static_cast<py::ssize_t>(nf), py::ssize_t(3)});
  auto r = refs.mutable_unchecked<2>();
  for (int e = 0; e < ne; ++e) {
    tails.mutable_data()[e] = c.edge_tail(e);
    heads.mutable_data()[e] = c.edge_head(e);
    sq.mutable_data()[e] = s.edge_sq_lengths[e];
    if (!s.edge_sq_length_text.empty()) text[e] = s.edge_sq_length_text[e];
  }
  for (int t = 0; t < nf; ++t)
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * t + i, e = c.he_edge[h];
      const bool forward = c.tail(h) != c.head(h) ? c.tail(h) == c.edge_tail(e) : c.sign(h) > 0;
      r(t, i) = forward ? e : -e - 1;
    }
  py::dict out;
  out["num_vertices"] = c.num_vertices;
  out["tails"] = tails;
  out["heads"] = heads;
  out["squared_lengths"] = sq;
  out["squared_length_text"] = text;
  out["face_edges"] = refs;
  return out;
}

std::vector<std::vector<double>> number_groups(py::handle groups, size_t per_group, const char* name) {
  std::vector<std::vector<double>> out;
  for (py::handle g : groups) {
    std::vector<double> v;
    for (py::handle x : g) v.push_back(py::cast<double>(x));
    if (v.size() != per_group)
      throw pm::Error(pm::ErrorCode::usage, "each group needs " + std::to_string(per_group) + " numbers", name);
    out.push_back(v);
    if (out.size() > 1000) throw pm::Error(pm::ErrorCode::usage, "too many groups", name);
  }
  return out;
}

/// branch=[(x, y), ...] as points of the sphere: a group (inf, 0), as Python's generate writes
/// "inf", is the point at infinity.
std::vector<pm::SpherePoint> sphere_points(Params& a, py::dict params) {
  std::vector<pm::SpherePoint> out;
  if (!a.has("branch")) return out;
  for (const auto& g : number_groups(params["branch"], 2, "branch")) {
    if (std::isinf(g[0])) out.push_back(pm::SpherePoint{{0, 0}, true});
    else out.push_back(pm::SpherePoint{{g[0], g[1]}, false});
  }
  return out;
}

/// The generators of `periodmatrix generate KIND`, with the CLI's parameter names (without the
/// dashes) and defaults. holes: [(x, y, r), ...]; branch: [(x, y), ...] (∞ as (inf, 0)); hyperelliptic with
/// faces= is the spherical cover of `generate hyperelliptic --faces`, without it the flat one of --resolution.
py::object generate(const std::string& kind, py::dict params) {
  Params a{params, {}};
  pm::Surface s;
  auto run = [&](auto&& make) {
    a.check_known();
    py::gil_scoped_release release;
    s = make();
  };
  if (kind == "flat-torus") {
    pm::FlatTorusOptions o;
    o.jitter = a.number("jitter", 0.0);
    o.seed = static_cast<std::uint64_t>(a.integer("seed", 1));
    o.shear = a.integer("shear", 0);
    const std::string d = a.text("diagonals", "uniform");
    if (d != "uniform" && d != "alternating" && d != "random")
      throw pm::Error(pm::ErrorCode::usage, "diagonals: uniform, alternating or random", d);
    o.diagonals = d == "alternating" ? pm::DiagonalPattern::alternating
                  : d == "random"    ? pm::DiagonalPattern::random
                                     : pm::DiagonalPattern::uniform;
    const std::string re = a.text("tau_re", "0"), im = a.text("tau_im", "1");
    const int n = a.integer("n", 8), m = a.integer("m", 8);
    run([&] { return pm::flat_torus(re, im, n, m, o); });
  } else if (kind == "torus") {
    const double R = a.number("R", 2.0), r = a.number("r", 1.0);
    const int n = a.integer("n", 64), m = a.integer("m", 32);
    run([&] { return pm::torus_of_revolution(R, r, n, m); });
  } else if (kind == "genus") {
    const int g = a.integer("genus", 2), res = a.integer("resolution", 10);
    run([&] { return pm::genus_surface(g, res); });
  } else if (kind == "default") {
    run([&] { return pm::default_genus2_surface(); });
  } else if (kind == "annulus") {
    const double r1 = a.number("r1", 1.0), r2 = a.number("r2", 2.0);
    const int n = a.integer("n", 16), m = a.integer("m", 64);
    run([&] { return pm::planar_annulus(r1, r2, n, m); });
  } else if (kind == "octagon") {
    const int k = a.integer("refine", 2);
    const double grading = a.number("grading", 1.0);
    run([&] { return pm::regular_octagon_surface(k, grading); });
  } else if (kind == "one-vertex-torus") {
    const std::string re = a.text("tau_re", "0"), im = a.text("tau_im", "1");
    run([&] { return pm::one_vertex_torus(re, im); });
  } else if (kind == "disk-holes") {
    std::vector<pm::DiskHole> holes;
    if (a.has("holes")) {
      for (const auto& g : number_groups(params["holes"], 3, "holes")) holes.push_back(pm::DiskHole{{g[0], g[1]}, g[2]});
    } else {
      holes = {pm::DiskHole{{-0.4, 0.0}, 0.2}, pm::DiskHole{{0.4, 0.0}, 0.2}};
    }
    const int res = a.integer("resolution", 24);
    run([&] { return pm::disk_with_holes(holes, res); });
  } else if (kind == "hyperelliptic" && a.has("faces")) {
    // The CLI's `generate hyperelliptic --branch ... --faces N`: the spherical cover (∞ allowed).
    const std::vector<pm::SpherePoint> branch = sphere_points(a, params);
    const long long faces = a.integer("faces", 0);
    run([&] { return pm::hyperelliptic_sphere_cover(branch, faces); });
  } else if (kind == "hyperelliptic") {
    std::vector<std::complex<double>> branch;
    for (const pm::SpherePoint& p : sphere_points(a, params)) {
      if (p.infinite) throw pm::Error(pm::ErrorCode::usage, "infinity as a branch point needs faces= (the spherical cover)", "branch");
      branch.push_back(p.x);
    }
    const int res = a.integer("resolution", 16);
    const double grading = a.number("grading", 1.0);
    run([&] { return pm::hyperelliptic_cover(branch, res, grading); });
  } else if (kind == "cyclic") {
    // The CLI's `generate cyclic --sheets N --branch ... [--exponents ...] --faces F`.
    if (!a.has("sheets") || !a.has("faces")) throw pm::Error(pm::ErrorCode::usage, "cyclic needs sheets= and faces=", kind);
    const int sheets = a.integer("sheets", 2);
    const long long faces = a.integer("faces", 0);
    std::vector<int> exponents;
    if (a.has("exponents")) {
      for (py::handle x : params["exponents"]) {
        if (!py::isinstance<py::int_>(x)) throw pm::Error(pm::ErrorCode::usage, "exponents need integers", "exponents");
        exponents.push_back(py::cast<int>(x));
        if (exponents.size() > 200) throw pm::Error(pm::ErrorCode::usage, "too many exponents", "exponents");
      }
    }
    const std::vector<pm::SpherePoint> branch = sphere_points(a, params);
    run([&] { return pm::cyclic_sphere_cover(pm::cyclic_curve(branch, exponents, sheets), faces); });
  } else {
    throw pm::Error(pm::ErrorCode::usage,
                    "unknown surface kind (flat-torus, one-vertex-torus, torus, genus, default, annulus, disk-holes, "
                    "octagon, hyperelliptic, cyclic)",
                    kind);
  }
  return surface_value(s);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "periodmatrix._core: bindings of the C++ library (use the package periodmatrix)";

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const pm::Error& e) {
      py::object cls = py::module_::import("periodmatrix._errors").attr("Error");
      const std::string& element = e.element();  // ErrorElement is a std::string
      py::object err = cls(std::string(e.what()), std::string(pm::error_code_name(e.code())), e.exit_status(), element);
      PyErr_SetObject(cls.ptr(), err.ptr());
    }
  });

  py::class_<pm::Surface, SurfacePtr>(m, "Surface")
      .def_property_readonly("num_vertices", [](const pm::Surface& s) { return s.complex.num_vertices; })
      .def_property_readonly("num_faces", [](const pm::Surface& s) { return s.complex.num_faces(); })
      .def_property_readonly("embedded", &pm::Surface::embedded)
      .def_property_readonly("notes", [](const pm::Surface& s) { return s.notes; });

  py::class_<pm::AnalysisOptions>(m, "Options");
  m.def("make_options", &make_options);

  py::class_<pm::Topology, TopologyPtr>(m, "Topology")
      .def_readonly("component", &pm::Topology::component)
      .def_property_readonly("intersection_matrix",
                             [](const pm::Topology& t) { return int_matrix(t.intersection_matrix); })
      .def("to_json", [](const pm::Topology& t) { return pm::to_json(t); });

  py::class_<pm::Analysis, pm::Topology, AnalysisPtr>(m, "Analysis")
      .def_readonly("precision_name", &pm::Analysis::precision_name)
      .def("omega", [](const pm::Analysis& a) { return complex_matrix(a.omega()); })
      .def("method_names", [](const pm::Analysis& a) {
        std::vector<std::string> names;
        for (const auto& mp : a.methods) names.emplace_back(pm::method_name(mp.method));
        return names;
      })
      .def("method_omega", [](const pm::Analysis& a, const std::string& name) {
        return complex_matrix(a.omega(pm::parse_method(name)));
      })
      .def("default_method", [](const pm::Analysis& a) { return std::string(pm::method_name(a.default_method)); })
      .def("decimal", [](const pm::Analysis& a) {
        const pm::DecimalMatrix& d = a.omega_decimal(a.default_method);
        return py::make_tuple(d.re, d.im);
      })
      .def("working", [](const pm::Analysis& a) {
        const pm::WorkingMatrix& w = a.omega_working(a.default_method);
        return py::make_tuple(w.bits, exact_rows(w.re), exact_rows(w.im));
      })
      .def("diagnostics", [](const pm::Analysis& a) {
        if (a.methods.empty() || a.omega().size() == 0) return py::dict();  // genus 0: none computed
        return diagnostics_dict(a.method_result(a.default_method).diagnostics);
      })
      .def("bounds", [](const pm::Analysis& a) {
        return py::make_tuple(real_matrix(a.bounds.im_lower), real_matrix(a.bounds.im_upper), a.bounds.width);
      })
      .def("correct_digits", &pm::Analysis::correct_digits)
      .def("to_json", [](const pm::Analysis& a) { return pm::to_json(a); });

  m.def("load_path", &load_path, py::arg("path"), py::arg("allow_nonorientable"));
  m.def("load_triangles", &load_triangles, py::arg("V"), py::arg("F"), py::arg("allow_nonorientable"));
  m.def("load_intrinsic", &load_intrinsic);
  m.def("analyze", &analyze_surface);
  m.def("topology", &topology_surface);
  m.def("compare_text", &compare_text);
  m.def("siegel_reduce", &siegel);
  m.def("generate", &generate);
  m.def("error_code_names", [] {
    py::dict out;
    for (int c = 0; c <= 64; ++c) {
      const char* n = pm::error_code_name(static_cast<pm::ErrorCode>(c));
      if (n && std::string(n) != "unknown") out[py::int_(c)] = n;
    }
    return out;
  });
}
