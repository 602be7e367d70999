#include "pipeline/analysis.hpp"

#include "pipeline/precision_analysis.hpp"
#include "pipeline/real_basis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "doubling/adapted_basis.hpp"
#include "doubling/doubling.hpp"
#include "forms/geometry.hpp"
#include "homology/homology.hpp"
#include "period/period_matrix.hpp"
#include "solve/scalar.hpp"
#include "topology/symplectic.hpp"
#include "topology/walk.hpp"

namespace pm {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

JsonValue num(long long v) { return JsonValue::make_number(v); }
JsonValue str(const std::string& s) { return JsonValue::make_string(s); }
JsonValue boolean(bool b) { return JsonValue::make_bool(b); }

JsonValue int_matrix_json(const std::vector<std::vector<std::int64_t>>& m) {
  JsonValue rows = JsonValue::make_array();
  for (const auto& r : m) {
    JsonValue row = JsonValue::make_array();
    for (auto x : r) row.push_back(num(x));
    rows.push_back(std::move(row));
  }
  return rows;
}

JsonValue strings_json(const std::vector<std::string>& v) {
  JsonValue a = JsonValue::make_array();
  for (const auto& s : v) a.push_back(str(s));
  return a;
}

/// Boundary loops of any complex (orientable or not) as vertex lists: orientable complexes use
/// the oriented loops of doubling/, others follow boundary edges vertex to vertex.
std::vector<std::vector<int>> any_boundary_loops(const Surface& s) {
  const Complex& c = s.complex;
  if (c.orientable) return boundary_loops(c);
  std::vector<std::vector<int>> adj(c.num_vertices);
  for (int e = 0; e < c.num_edges(); ++e)
    if (c.is_boundary_edge(e)) {
      adj[c.edge_tail(e)].push_back(e);
      adj[c.edge_head(e)].push_back(e);
    }
  std::vector<char> used(c.num_edges(), 0);
  std::vector<std::vector<int>> loops;
  for (int v = 0; v < c.num_vertices; ++v) {
    if (adj[v].size() > 2)
      throw Error(ErrorCode::boundary_not_simple, "boundary is pinched at a vertex",
                  "vertex " + std::to_string(s.input_vertex.empty() ? v : s.input_vertex[v]));
    for (int e0 : adj[v]) {
      if (used[e0]) continue;
      std::vector<int> loop;
      int u = v, e = e0;
      while (!used[e]) {
        used[e] = 1;
        loop.push_back(u);
        u = c.edge_tail(e) == u ? c.edge_head(e) : c.edge_tail(e);
        for (int f : adj[u])
          if (!used[f]) { e = f; break; }
      }
      loops.push_back(loop);
    }
  }
  return loops;
}

std::vector<std::int64_t> to_input(const Surface& s, const std::vector<int>& vertices) {
  std::vector<std::int64_t> out;
  out.reserve(vertices.size());
  for (int v : vertices) out.push_back(s.input_vertex.empty() ? v : s.input_vertex[v]);
  return out;
}

JsonValue vertex_list_json(const std::vector<std::int64_t>& v) {
  JsonValue a = JsonValue::make_array();
  for (auto x : v) a.push_back(num(x));
  return a;
}

std::vector<double> edge_lengths(const Surface& s) {
  std::vector<double> l = s.squared_lengths_double();
  for (double& x : l) x = std::sqrt(x);
  return l;
}

/// Converts vertex walks (input numbering) to edge walks; consecutive vertices must be joined by
/// an edge (the lowest-numbered one when there are several).
std::vector<Walk> walks_from_vertex_lists(const Surface& s,
                                          const std::vector<std::vector<std::int64_t>>& lists) {
  const Complex& c = s.complex;
  std::map<std::int64_t, int> local;
  for (int v = 0; v < c.num_vertices; ++v) local[s.input_vertex.empty() ? v : s.input_vertex[v]] = v;
  std::map<std::pair<int, int>, WalkStep> step_of;
  for (int e = c.num_edges() - 1; e >= 0; --e) {
    step_of[{c.edge_tail(e), c.edge_head(e)}] = WalkStep{e, 1};
    step_of[{c.edge_head(e), c.edge_tail(e)}] = WalkStep{e, -1};
  }
  std::vector<Walk> walks;
  for (size_t i = 0; i < lists.size(); ++i) {
    auto vs = lists[i];
    const std::string which = "cycle " + std::to_string(i);
    if (vs.size() >= 2 && vs.front() == vs.back()) vs.pop_back();
    if (vs.size() < 1) throw Error(ErrorCode::bad_cycles, "empty cycle", which);
    Walk w;
    for (size_t j = 0; j < vs.size(); ++j) {
      auto a = local.find(vs[j]), b = local.find(vs[(j + 1) % vs.size()]);
      if (a == local.end() || b == local.end())
        throw Error(ErrorCode::bad_cycles, "vertex not in this component",
                    which + ", vertex " + std::to_string(a == local.end() ? vs[j] : vs[(j + 1) % vs.size()]));
      auto st = step_of.find({a->second, b->second});
      if (st == step_of.end())
        throw Error(ErrorCode::bad_cycles, "consecutive vertices are not joined by an edge",
                    which + ", vertices " + std::to_string(vs[j]) + " " + std::to_string(vs[(j + 1) % vs.size()]));
      w.push_back(st->second);
    }
    walks.push_back(std::move(w));
  }
  return walks;
}

struct Topology {
  int V = 0, E = 0, F = 0, chi = 0, boundary = 0;
  bool orientable = true;
  std::vector<std::vector<int>> loops;
  HomologyGroups homology;
};

Topology compute_topology(const Surface& s) {
  Topology t;
  const Complex& c = s.complex;
  t.V = c.num_vertices;
  t.E = c.num_edges();
  t.F = c.num_faces();
  t.chi = c.euler_characteristic();
  t.orientable = c.orientable;
  t.loops = any_boundary_loops(s);
  t.boundary = static_cast<int>(t.loops.size());
  t.homology = compute_homology(c);
  return t;
}

void put_topology(JsonValue& j, const Surface& s, const Topology& t) {
  j.set("vertices", num(t.V));
  j.set("edges", num(t.E));
  j.set("faces", num(t.F));
  j.set("euler_characteristic", num(t.chi));
  j.set("orientable", boolean(t.orientable));
  if (t.orientable) {
    j.set("genus", num((2 - t.chi - t.boundary) / 2));
  } else {
    j.set("genus", JsonValue());
    j.set("nonorientable_genus", num(2 - t.chi - t.boundary));
  }
  j.set("boundary_loops", num(t.boundary));
  JsonValue loops = JsonValue::make_array();
  for (const auto& l : t.loops) loops.push_back(vertex_list_json(to_input(s, l)));
  j.set("boundary", std::move(loops));
  JsonValue betti = JsonValue::make_array();
  for (int b : t.homology.betti) betti.push_back(num(b));
  j.set("betti", std::move(betti));
  JsonValue torsion = JsonValue::make_array();
  for (const auto& tk : t.homology.torsion) {
    JsonValue a = JsonValue::make_array();
    for (const auto& d : tk) a.push_back(JsonValue::make_number(d.str()));
    torsion.push_back(std::move(a));
  }
  j.set("torsion", std::move(torsion));
}

/// Cycles of a basis as JSON vertex lists; on a double, [vertex, sheet] pairs.
JsonValue cycles_json(const Surface& s, const SymplecticBasis& basis, const DoubledSurface* d) {
  JsonValue all = JsonValue::make_array();
  for (const Walk& w : basis.cycles) {
    std::vector<int> vs = walk_vertices(s.complex, w);
    JsonValue a = JsonValue::make_array();
    for (int v : vs) {
      if (d) {
        JsonValue pair = JsonValue::make_array();
        pair.push_back(num(s.input_vertex[v]));
        pair.push_back(num(d->vertex_sheet[v]));
        a.push_back(std::move(pair));
      } else {
        a.push_back(num(s.input_vertex.empty() ? v : s.input_vertex[v]));
      }
    }
    all.push_back(std::move(a));
  }
  return all;
}

// ---- numeric part, generic over the scalar ------------------------------------------------

template <class T>
JsonValue matrix_json(const PmMatrix<T>& m) {
  JsonValue rows = JsonValue::make_array();
  for (int i = 0; i < m.rows(); ++i) {
    JsonValue row = JsonValue::make_array();
    for (int k = 0; k < m.cols(); ++k) row.push_back(str(to_decimal(m(i, k))));
    rows.push_back(std::move(row));
  }
  return rows;
}

template <class T>
std::vector<std::vector<std::string>> matrix_table(const PmMatrix<T>& m) {
  std::vector<std::vector<std::string>> t(m.rows(), std::vector<std::string>(m.cols()));
  for (int i = 0; i < m.rows(); ++i)
    for (int k = 0; k < m.cols(); ++k) t[i][k] = to_decimal(m(i, k));
  return t;
}

template <class T>
JsonValue omega_json(const PeriodMatrix<T>& o) {
  JsonValue j = JsonValue::make_object();
  j.set("re", matrix_json<T>(o.re));
  j.set("im", matrix_json<T>(o.im));
  return j;
}

template <class T>
JsonValue scalar_json(const T& x) {
  return str(to_decimal(x, 6));
}

template <class T>
JsonValue diagnostics_json(const MethodDiagnostics<T>& d, const PeriodResult<T>& r) {
  JsonValue j = JsonValue::make_object();
  j.set("symmetry_defect", scalar_json(d.symmetry_defect));
  j.set("lambda_min_im", scalar_json(d.lambda_min_im));
  JsonValue ev = JsonValue::make_array();
  for (const T& x : d.im_eigenvalues) ev.push_back(str(to_decimal(x)));
  j.set("im_eigenvalues", std::move(ev));
  j.set("energy_identity_defect", scalar_json(d.energy_identity_defect));
  j.set("covariance_defect", scalar_json(d.covariance_defect));
  j.set("bounds_lower_margin", scalar_json(d.bounds_lower_margin));
  j.set("bounds_upper_margin", scalar_json(d.bounds_upper_margin));
  j.set("s_squared_plus_identity", scalar_json(r.s_squared_plus_identity));
  j.set("wedge_minus_j", scalar_json(r.w_minus_j));
  j.set("max_harmonic_residual", scalar_json(r.max_harmonic_residual));
  j.set("negative_weights", num(r.negative_weights));
  j.set("laplacian_condition_estimate", str(to_decimal(r.condition_estimate, 4)));
  return j;
}

template <class T>
void compute_numeric(const Surface& input, const DoubledSurface* d, const Complex& complex,
                     const std::vector<T>& sq, const SymplecticBasis& basis,
                     const AnalysisOptions& options, double topology_seconds, PeriodDump* dump,
                     JsonValue& j) {
  PeriodOptions po;
  po.harmonic.solver = options.solver;
  po.intrinsic_delaunay = options.intrinsic_delaunay;
  po.keep_harmonic_forms = (options.keep_forms && dump != nullptr) || options.error_estimate;
  auto t0 = Clock::now();
  PeriodResult<T> r = compute_period_matrices<T>(complex, sq, basis.dual_cochains, po);
  double total = seconds_since(t0);
  const MethodResult<T>& energy = r.method("energy");
  j.set("period_matrix", omega_json<T>(energy.omega));
  JsonValue methods = JsonValue::make_object();
  for (const auto& m : r.methods) {
    JsonValue mj = JsonValue::make_object();
    mj.set("period_matrix", omega_json<T>(m.omega));
    mj.set("diagnostics", diagnostics_json<T>(m.diagnostics, r));
    std::string key = m.name == "gwy-reading2" ? "gwy_reading2" : m.name;
    methods.set(key, std::move(mj));
  }
  j.set("methods", std::move(methods));
  JsonValue bounds = JsonValue::make_object();
  bounds.set("im_lower", matrix_json<T>(r.bounds.lower));
  bounds.set("im_upper", matrix_json<T>(r.bounds.upper));
  bounds.set("width", scalar_json(r.bounds.width));
  bounds.set("statement", str("H_bb^-1 <= Im Omega_poly <= H_aa - H_ab H_bb^-1 H_ba (Loewner order)"));
  j.set("bounds", std::move(bounds));
  JsonValue solve = JsonValue::make_object();
  solve.set("method", str(r.solve.method));
  solve.set("iterations", num(r.solve.iterations));
  solve.set("relative_residual", str(to_decimal(r.solve.relative_residual, 3)));
  solve.set("converged", boolean(r.solve.converged));
  if (!r.solve.note.empty()) solve.set("note", str(r.solve.note));
  j.set("solver", std::move(solve));
  JsonValue disc = JsonValue::make_object();
  disc.set("negative_weights_input", num(r.negative_weights_input));
  disc.set("intrinsic_delaunay", boolean(options.intrinsic_delaunay));
  disc.set("flips", num(r.flips));
  disc.set("star_wedge_defect", scalar_json(r.star_wedge_defect));
  j.set("discretisation", std::move(disc));
  if (options.error_estimate)
    j.set("error_estimate", error_estimate_fields<T>(complex, sq, basis.dual_cochains, po, r));
  if (options.verify) j.set("verify", verify_fields<T>(input, d, basis.dual_cochains, po, r));
  if (options.certify) j.set("certify", certify_fields(input, d, basis.dual_cochains, options.exact_input));
  JsonValue timing = JsonValue::make_object();
  timing.set("topology_s", str(to_decimal(topology_seconds, 3)));
  timing.set("geometry_s", str(to_decimal(r.seconds_geometry, 3)));
  timing.set("harmonic_s", str(to_decimal(r.seconds_harmonic, 3)));
  timing.set("periods_s", str(to_decimal(r.seconds_periods, 3)));
  timing.set("total_s", str(to_decimal(total, 3)));
  j.set("timings", std::move(timing));
  if (dump) {
    dump->tables.push_back({"H", matrix_table<T>(r.H)});
    dump->tables.push_back({"W", matrix_table<T>(r.W)});
    dump->tables.push_back({"S", matrix_table<T>(r.S)});
    if (options.keep_forms) dump->tables.push_back({"harmonic_forms", matrix_table<T>(r.harmonic_forms)});
  }
}

/// Re-throws an error naming an internal face ("face k") with the input file's face number.
[[noreturn]] void rethrow_in_input_numbering(const Error& e, const Surface& input, const DoubledSurface* d) {
  const std::string& el = e.element();
  if (el.rfind("face ", 0) == 0) {
    try {
      long long k = std::stoll(el.substr(5));
      if (d && k >= 0 && k < static_cast<long long>(d->face_origin.size())) k = d->face_origin[k];
      if (k >= 0 && k < static_cast<long long>(input.input_face.size())) {
        std::string msg = e.what();
        auto colon = msg.find(": ");
        msg = colon == std::string::npos ? msg : msg.substr(colon + 2);
        auto bracket = msg.rfind(" [");
        if (bracket != std::string::npos) msg.resize(bracket);
        throw Error(e.code(), msg, "face " + std::to_string(input.input_face[k]));
      }
    } catch (const std::invalid_argument&) {
    } catch (const std::out_of_range&) {
    }
  }
  throw e;
}

template <class T>
void numeric_for(const Surface& input, const DoubledSurface* d, const SymplecticBasis& basis,
                 const AnalysisOptions& options, double topology_seconds, PeriodDump* dump,
                 JsonValue& j) {
  try {
    std::vector<T> sq = squared_lengths<T>(input);
    if (d) sq = pull_back_edge_values(*d, sq);
    const Complex& complex = d ? d->surface.complex : input.complex;
    compute_numeric<T>(input, d, complex, sq, basis, options, topology_seconds, dump, j);
  } catch (const Error& e) {
    rethrow_in_input_numbering(e, input, d);
  }
}

}  // namespace

PrecisionSpec PrecisionSpec::parse(const std::string& text) {
  PrecisionSpec p;
  if (text == "double") return p;
  if (text == "long-double") { p.kind = Kind::long_double; p.bits = 64; return p; }
  if (text == "float128") { p.kind = Kind::float128; p.bits = 113; return p; }
  if (text == "exact") { p.kind = Kind::exact; p.bits = 0; return p; }
  bool digits = !text.empty() && text.size() <= 5 &&
                std::all_of(text.begin(), text.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  if (digits) {
    int b = std::stoi(text);
    if (b >= 24 && b <= 4096) { p.kind = Kind::mpfr; p.bits = b; return p; }
  }
  throw Error(ErrorCode::unsupported_precision,
              "precision must be double, long-double, float128, exact or a number of bits 24..4096",
              "\"" + text + "\"");
}

std::string PrecisionSpec::name() const {
  switch (kind) {
    case Kind::float64: return "double";
    case Kind::long_double: return "long-double";
    case Kind::float128: return "float128";
    case Kind::mpfr: return std::to_string(bits) + "-bit MPFR";
    case Kind::exact: return "exact";
  }
  return "?";
}

JsonValue topology_json(const Surface& s, int index, const AnalysisOptions& options) {
  JsonValue j = JsonValue::make_object();
  j.set("index", num(index));
  Topology t = compute_topology(s);
  put_topology(j, s, t);
  bool closed = t.boundary == 0;
  int genus = t.orientable ? (2 - t.chi - t.boundary) / 2 : 0;
  if (t.orientable && closed && genus > 0) {
    BasisOptions bo;
    bo.root_vertex = std::min(options.root_vertex, s.complex.num_vertices - 1);
    SymplecticBasis basis = options.user_cycles.empty()
                                ? compute_symplectic_basis(s.complex, edge_lengths(s), bo)
                                : symplectic_basis_from_walks(s.complex, walks_from_vertex_lists(s, options.user_cycles));
    j.set("cycles", cycles_json(s, basis, nullptr));
    j.set("intersection_matrix", int_matrix_json(basis.intersection));
  } else {
    j.set("cycles", JsonValue::make_array());
    j.set("intersection_matrix", JsonValue::make_array());
  }
  j.set("notes", strings_json(s.notes));
  return j;
}

JsonValue period_json(const Surface& s, int index, const AnalysisOptions& options, PeriodDump* dump) {
  JsonValue j = JsonValue::make_object();
  j.set("index", num(index));
  Topology t = compute_topology(s);
  put_topology(j, s, t);
  std::vector<std::string> notes = s.notes;
  if (!t.orientable)
    throw Error(ErrorCode::non_orientable,
                "a non-orientable surface is not a Riemann surface and has no period matrix "
                "(`periodmatrix topology` reports its homology)",
                "component " + std::to_string(index));
  auto t0 = Clock::now();
  DoubledSurface doubled;
  const DoubledSurface* d = nullptr;
  if (t.boundary > 0) {
    if (!options.allow_double)
      throw Error(ErrorCode::open_surface,
                  "the surface has " + std::to_string(t.boundary) +
                      " boundary loop(s); it would be doubled, but --no-double was given",
                  "component " + std::to_string(index));
    doubled = double_surface(s);
    d = &doubled;
    j.set("double_genus", num(doubled.double_genus));
    notes.push_back("open surface: doubled along " + std::to_string(t.boundary) +
                    " boundary loop(s); the period matrix is that of the double (genus " +
                    std::to_string(doubled.double_genus) + ")");
  }
  const Surface& work = d ? d->surface : s;
  const int genus = d ? d->double_genus : (2 - t.chi) / 2;
  j.set("precision", str(options.precision.name()));
  if (genus == 0) {
    notes.push_back("genus 0: the period matrix is empty (0x0)");
    j.set("cycles", JsonValue::make_array());
    j.set("intersection_matrix", JsonValue::make_array());
    JsonValue empty = JsonValue::make_object();
    empty.set("re", JsonValue::make_array());
    empty.set("im", JsonValue::make_array());
    j.set("period_matrix", empty);
    JsonValue methods = JsonValue::make_object();
    for (const char* m : {"energy", "gwy", "gwy_reading2"}) {
      JsonValue mj = JsonValue::make_object();
      mj.set("period_matrix", empty);
      mj.set("diagnostics", JsonValue::make_object());
      methods.set(m, std::move(mj));
    }
    j.set("methods", std::move(methods));
    j.set("notes", strings_json(notes));
    return j;
  }
  SymplecticBasis basis;
  // K of the real structure of a double (zero for the genus-0 adapted basis): Re Ω = K/2.
  IntRowMatrix real_structure;
  if (d) real_structure.assign(doubled.double_genus, std::vector<std::int64_t>(doubled.double_genus, 0));
  if (!options.user_cycles.empty()) {
    if (d) throw Error(ErrorCode::usage, "--cycles is supported on closed surfaces only", "component " + std::to_string(index));
    basis = symplectic_basis_from_walks(s.complex, walks_from_vertex_lists(s, options.user_cycles));
    if (!basis.canonical) {
      // Ω is defined for a canonical basis only; say what the given basis is instead.
      std::string c;
      for (const auto& row : basis.intersection) {
        c += c.empty() ? "[" : ", ";
        c += "[";
        for (size_t k = 0; k < row.size(); ++k) c += (k ? " " : "") + std::to_string(row[k]);
        c += "]";
      }
      throw Error(ErrorCode::bad_cycles,
                  "the cycles are a basis of H1 but not a canonical symplectic basis: their intersection matrix is " +
                      c + "], not J; order and combine them so that a_i.b_j = delta_ij and a.a = b.b = 0 "
                      "(`periodmatrix topology --cycles FILE` reports it too)",
                  "--cycles");
    }
  } else if (d && doubled.input_genus == 0) {
    std::vector<Walk> walks;
    for (const auto& w : adapted_cycles_genus0(doubled)) {
      Walk ww;
      for (auto [e, dir] : w) ww.push_back(WalkStep{e, dir});
      walks.push_back(std::move(ww));
    }
    basis = symplectic_basis_from_walks(work.complex, walks);
    notes.push_back("basis adapted to the mirror involution (a_i = boundary loops, b_i = mirror-symmetric arcs): Re Omega = 0 in exact arithmetic");
  } else if (d) {
    RealSymplecticBasis rb = involution_adapted_basis(doubled, edge_lengths(work),
                                                      std::min(options.root_vertex, work.complex.num_vertices - 1));
    basis = rb.basis;
    real_structure = rb.K;
    notes.push_back("basis adapted to the mirror involution (iota a_i = a_i, iota b_i = -b_i + sum_l K_il a_l): "
                    "Re Omega = K/2 (proofs/real-curves.md)");
  } else {
    BasisOptions bo;
    bo.root_vertex = std::min(options.root_vertex, work.complex.num_vertices - 1);
    basis = compute_symplectic_basis(work.complex, edge_lengths(work), bo);
  }
  double topo_seconds = seconds_since(t0);
  if (d) {
    j.set("real_structure_K", int_matrix_json(real_structure));
    j.set("real_structure_K_rank_mod2", num(rank_mod2(real_structure)));
  }
  j.set("cycles", cycles_json(work, basis, d));
  j.set("intersection_matrix", int_matrix_json(basis.intersection));
  if (dump) {
    std::vector<std::vector<std::string>> c;
    for (const auto& row : basis.intersection) {
      c.emplace_back();
      for (auto x : row) c.back().push_back(std::to_string(x));
    }
    dump->tables.push_back({"intersection_matrix", c});
    std::vector<std::vector<std::string>> h(work.complex.num_edges(), std::vector<std::string>(basis.dual_cochains.size()));
    for (size_t k = 0; k < basis.dual_cochains.size(); ++k)
      for (int e = 0; e < work.complex.num_edges(); ++e) h[e][k] = std::to_string(basis.dual_cochains[k][e]);
    dump->tables.push_back({"closed_cochains", h});
  }
  switch (options.precision.kind) {
    case PrecisionSpec::Kind::float64: numeric_for<double>(s, d, basis, options, topo_seconds, dump, j); break;
    case PrecisionSpec::Kind::long_double: numeric_for<long double>(s, d, basis, options, topo_seconds, dump, j); break;
    case PrecisionSpec::Kind::float128: numeric_for<Float128>(s, d, basis, options, topo_seconds, dump, j); break;
    case PrecisionSpec::Kind::mpfr: {
      int eff = set_mpfr_precision_bits(options.precision.bits);
      j.set("precision", str(std::to_string(eff) + "-bit MPFR"));
      numeric_for<Mpfr>(s, d, basis, options, topo_seconds, dump, j);
      break;
    }
    case PrecisionSpec::Kind::exact: {
      std::vector<Rational> sq = exact_lengths_for(s, options.exact_input);
      if (d) sq = pull_back_edge_values(*d, sq);
      JsonValue fields = exact_period_fields(work.complex, sq, basis.dual_cochains, options.exact_digits);
      for (auto& [key, value] : fields.as_object()) j.set(key, std::move(value));
      JsonValue timing = JsonValue::make_object();
      timing.set("topology_s", str(to_decimal(topo_seconds, 3)));
      j.set("timings", std::move(timing));
      break;
    }
  }
  if (d) {
    // Re Ω of the double in the involution-adapted basis is K/2 exactly (0 for genus-0 inputs):
    // report max |Re Ω − K/2| of the default method as the discrete defect.
    const JsonValue& re = j.at("period_matrix").at("re");
    double m = 0;
    const auto& rows = re.as_array();
    for (size_t i = 0; i < rows.size(); ++i)
      for (size_t k = 0; k < rows[i].as_array().size(); ++k)
        m = std::max(m, std::fabs(std::stod(rows[i].as_array()[k].as_string()) - 0.5 * real_structure[i][k]));
    j.set("max_abs_re_minus_half_K", str(to_decimal(m, 3)));
  }
  j.set("notes", strings_json(notes));
  return j;
}

JsonValue result_document(const std::string& input, JsonValue::Array components,
                          const std::vector<std::string>& notes) {
  JsonValue doc = JsonValue::make_object();
  doc.set("schema", str(kSchemaVersion));
  doc.set("input", str(input));
  doc.set("components", JsonValue::make_array(std::move(components)));
  if (!notes.empty()) doc.set("notes", strings_json(notes));
  return doc;
}

}  // namespace pm
