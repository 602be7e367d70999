// The typed pipeline: named stages from a validated Surface to a typed Analysis. No JSON here.
#include "api/analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <type_traits>

#include "doubling/adapted_basis.hpp"
#include "doubling/doubling.hpp"
#include "forms/geometry.hpp"
#include "homology/homology.hpp"
#include "period/error_estimate.hpp"
#include "period/period_matrix.hpp"
#include "pipeline/precision_analysis.hpp"
#include "doubling/real_basis.hpp"
#include "topology/symplectic.hpp"
#include "topology/walk.hpp"

namespace pm {

// ---- options --------------------------------------------------------------------------------

std::string Precision::name() const {
  switch (kind) {
    case Kind::float64: return "double";
    case Kind::long_double: return "long-double";
    case Kind::float128: return "float128";
    case Kind::mpfr: return std::to_string(bits) + "-bit MPFR";
    case Kind::exact: return "exact";
  }
  return "?";
}

Precision parse_precision(std::string_view text) {
  Precision p;
  if (text == "double") return p;
  if (text == "long-double") return {Precision::Kind::long_double, 64};
  if (text == "float128") return {Precision::Kind::float128, 113};
  if (text == "exact") return {Precision::Kind::exact, 0};
  bool digits = !text.empty() && text.size() <= 5 &&
                std::all_of(text.begin(), text.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  if (digits) {
    int b = std::stoi(std::string(text));
    if (b >= 24 && b <= 4096) return {Precision::Kind::mpfr, b};
  }
  throw Error(ErrorCode::unsupported_precision,
              "precision must be double, long-double, float128, exact or a number of bits 24..4096",
              "\"" + std::string(text) + "\"");
}

const char* method_name(Method method) {
  switch (method) {
    case Method::energy: return "energy";
    case Method::gwy: return "gwy";
    case Method::gwy_reading2: return "gwy_reading2";
  }
  return "?";
}

Method parse_method(std::string_view text) {
  if (text == "energy") return Method::energy;
  if (text == "gwy") return Method::gwy;
  if (text == "gwy_reading2" || text == "gwy-reading2") return Method::gwy_reading2;
  throw Error(ErrorCode::usage, "unknown method (energy, gwy, gwy_reading2)", std::string(text));
}

SolverKind parse_solver(std::string_view s) {
  if (s == "auto") return SolverKind::automatic;
  if (s == "direct") return SolverKind::direct;
  if (s == "cholmod") return SolverKind::cholmod;
  if (s == "refine") return SolverKind::refine;
  if (s == "cg") return SolverKind::cg;
  if (s == "simplicial" || s == "simplicial-ldlt") return SolverKind::simplicial_ldlt;
  throw Error(ErrorCode::usage, "unknown solver (auto, direct, cholmod, refine, cg)", std::string(s));
}

std::string agreeing_digits_text(double d) {
  if (d >= 1e8) return "all";
  return to_decimal(std::floor(d * 10) / 10, 3);
}

// ---- accessors ------------------------------------------------------------------------------

const MethodPeriods& Analysis::method_result(Method method) const {
  if (!orientable)
    throw Error(ErrorCode::non_orientable,
                "a non-orientable surface is not a Riemann surface and has no period matrix",
                ErrorElement::component(component));
  for (const MethodPeriods& m : methods)
    if (m.method == method) return m;
  throw Error(ErrorCode::usage, std::string("no result for the method ") + method_name(method),
              ErrorElement::component(component));
}

Eigen::MatrixXcd Analysis::omega() const { return omega(default_method); }
Eigen::MatrixXcd Analysis::omega(Method method) const { return method_result(method).omega; }
const WorkingMatrix& Analysis::omega_working(Method method) const { return method_result(method).working; }
const DecimalMatrix& Analysis::omega_decimal(Method method) const { return method_result(method).decimal; }
int Analysis::correct_digits() const { return error_estimate ? error_estimate->correct_digits : -1; }

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Reports the end of each stage to options.progress (seconds since analyze() began) and records
/// its duration in Timings::stages.
struct StageClock {
  const AnalysisOptions& options;
  Timings& timings;
  Clock::time_point start = Clock::now();
  Clock::time_point last = start;
  void done(std::string_view stage) {
    const Clock::time_point now = Clock::now();
    timings.stages.push_back({std::string(stage), std::chrono::duration<double>(now - last).count()});
    last = now;
    if (options.progress) options.progress(stage, std::chrono::duration<double>(now - start).count());
  }
};

std::int64_t input_vertex(const Surface& s, int v) { return s.input_vertex.empty() ? v : s.input_vertex[v]; }

std::vector<std::int64_t> to_input(const Surface& s, const std::vector<int>& vertices) {
  std::vector<std::int64_t> out;
  out.reserve(vertices.size());
  for (int v : vertices) out.push_back(input_vertex(s, v));
  return out;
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
                  ErrorElement::vertex(input_vertex(s, v)));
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

std::vector<double> edge_lengths(const Surface& s) {
  std::vector<double> l = s.squared_lengths_double();
  for (double& x : l) x = std::sqrt(x);
  return l;
}

/// Converts vertex walks (input numbering) to edge walks; consecutive vertices must be joined by
/// an edge (the lowest-numbered one when there are several).
std::vector<Walk> walks_from_vertex_lists(const Surface& s, const std::vector<std::vector<std::int64_t>>& lists) {
  const Complex& c = s.complex;
  std::map<std::int64_t, int> local;
  for (int v = 0; v < c.num_vertices; ++v) local[input_vertex(s, v)] = v;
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
    if (vs.size() < 1) throw Error(ErrorCode::bad_cycles, "empty cycle", ErrorElement::cycle(static_cast<std::int64_t>(i)));
    Walk w;
    for (size_t j = 0; j < vs.size(); ++j) {
      const std::int64_t from = vs[j], to = vs[(j + 1) % vs.size()];
      auto a = local.find(from), b = local.find(to);
      if (a == local.end() || b == local.end())
        throw Error(ErrorCode::bad_cycles, "vertex not in this component",
                    ErrorElement("cycle", {static_cast<std::int64_t>(i), a == local.end() ? from : to},
                                 which + ", vertex " + std::to_string(a == local.end() ? from : to)));
      auto st = step_of.find({a->second, b->second});
      if (st == step_of.end())
        throw Error(ErrorCode::bad_cycles, "consecutive vertices are not joined by an edge",
                    ErrorElement("cycle", {static_cast<std::int64_t>(i), from, to},
                                 which + ", vertices " + std::to_string(from) + " " + std::to_string(to)));
      w.push_back(st->second);
    }
    walks.push_back(std::move(w));
  }
  return walks;
}

// ---- stage: topology ------------------------------------------------------------------------

/// Counts, orientability, boundary loops and homology (no basis).
void topology_counts(const Surface& s, Topology& t) {
  const Complex& c = s.complex;
  t.component = s.component;
  t.vertices = c.num_vertices;
  t.edges = c.num_edges();
  t.faces = c.num_faces();
  t.euler_characteristic = c.euler_characteristic();
  t.orientable = c.orientable;
  std::vector<std::vector<int>> loops = any_boundary_loops(s);
  t.boundary_loops = static_cast<int>(loops.size());
  t.boundary.clear();
  for (const auto& l : loops) t.boundary.push_back(to_input(s, l));
  if (t.orientable) {
    t.genus = (2 - t.euler_characteristic - t.boundary_loops) / 2;
    t.nonorientable_genus = 0;
  } else {
    t.genus = -1;
    t.nonorientable_genus = 2 - t.euler_characteristic - t.boundary_loops;
  }
  HomologyGroups h = compute_homology(c);
  for (int k = 0; k < 3; ++k) {
    t.betti[k] = h.betti[k];
    t.torsion[k].clear();
    for (const auto& d : h.torsion[k]) t.torsion[k].push_back(d.str());
  }
  t.notes = s.notes;
}

/// The computed canonical basis, or the user's walks.
SymplecticBasis closed_basis(const Surface& s, const AnalysisOptions& options, bool dual_cochains = true) {
  if (!options.cycles.empty()) return symplectic_basis_from_walks(s.complex, walks_from_vertex_lists(s, options.cycles));
  BasisOptions bo;
  bo.root_vertex = std::min(options.root_vertex, s.complex.num_vertices - 1);
  bo.dual_cochains = dual_cochains;
  return compute_symplectic_basis(s.complex, edge_lengths(s), bo);
}

/// Cycles as vertex walks in the input numbering; on a double, also the sheet of every vertex.
void put_cycles(Topology& t, const Surface& s, const SymplecticBasis& basis, const DoubledSurface* d) {
  t.cycles.clear();
  t.cycle_sheets.clear();
  for (const Walk& w : basis.cycles) {
    std::vector<int> vs = walk_vertices(s.complex, w);
    t.cycles.push_back(to_input(s, vs));
    if (d) {
      std::vector<int> sheets;
      for (int v : vs) sheets.push_back(d->vertex_sheet[v]);
      t.cycle_sheets.push_back(std::move(sheets));
    }
  }
  t.intersection_matrix = basis.intersection;
}

// ---- stage: basis of the surface whose periods are computed ---------------------------------

struct BasisStage {
  SymplecticBasis basis;
  IntMatrix real_structure;  ///< K of a double (zero for the genus-0 adapted basis)
};

BasisStage period_basis(const Surface& s, const DoubledSurface* d, const AnalysisOptions& options,
                        std::vector<std::string>& notes) {
  BasisStage out;
  const Surface& work = d ? d->surface : s;
  if (d) out.real_structure = IntMatrix::Zero(d->double_genus, d->double_genus);
  if (!options.cycles.empty()) {
    if (d) throw Error(ErrorCode::usage, "--cycles is supported on closed surfaces only", ErrorElement::component(s.component));
    out.basis = symplectic_basis_from_walks(s.complex, walks_from_vertex_lists(s, options.cycles));
    if (!out.basis.canonical) {
      // Ω is defined for a canonical basis only; say what the given basis is instead.
      std::string c;
      const IntMatrix& m = out.basis.intersection;
      for (Eigen::Index i = 0; i < m.rows(); ++i) {
        c += c.empty() ? "[" : ", ";
        c += "[";
        for (Eigen::Index k = 0; k < m.cols(); ++k) c += (k ? " " : "") + std::to_string(m(i, k));
        c += "]";
      }
      throw Error(ErrorCode::bad_cycles,
                  "the cycles are a basis of H1 but not a canonical symplectic basis: their intersection matrix is " +
                      c + "], not J; order and combine them so that a_i.b_j = delta_ij and a.a = b.b = 0 "
                      "(`periodmatrix topology --cycles FILE` reports it too)",
                  "--cycles");
    }
  } else if (d && d->input_genus == 0) {
    out.basis = symplectic_basis_from_walks(work.complex, adapted_cycles_genus0(*d));
    notes.push_back("basis adapted to the mirror involution (a_i = boundary loops, b_i = mirror-symmetric arcs): Re Omega = 0 in exact arithmetic");
  } else if (d) {
    RealSymplecticBasis rb =
        involution_adapted_basis(*d, edge_lengths(work), std::min(options.root_vertex, work.complex.num_vertices - 1));
    out.basis = rb.basis;
    out.real_structure = rb.K;
    notes.push_back("basis adapted to the mirror involution (iota a_i = a_i, iota b_i = -b_i + sum_l K_il a_l): "
                    "Re Omega = K/2 (proofs/real-curves.md)");
  } else {
    BasisOptions bo;
    bo.root_vertex = std::min(options.root_vertex, work.complex.num_vertices - 1);
    out.basis = compute_symplectic_basis(work.complex, edge_lengths(work), bo);
  }
  return out;
}

std::vector<std::vector<std::string>> int_table(const IntMatrix& m) {
  std::vector<std::vector<std::string>> t;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    t.emplace_back();
    for (Eigen::Index k = 0; k < m.cols(); ++k) t.back().push_back(std::to_string(m(i, k)));
  }
  return t;
}

// ---- stage: periods, generic over the scalar ------------------------------------------------

template <class T>
std::vector<std::vector<std::string>> decimal_table(const PmMatrix<T>& m, int digits = 0) {
  std::vector<std::vector<std::string>> t(m.rows(), std::vector<std::string>(m.cols()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index k = 0; k < m.cols(); ++k) t[i][k] = to_decimal(m(i, k), digits);
  return t;
}

template <class T>
Eigen::MatrixXd to_double_matrix(const PmMatrix<T>& m) {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index k = 0; k < m.cols(); ++k) out(i, k) = to_double(m(i, k));
  return out;
}

/// Ω rounded to double, converted exactly to MPFR at `bits`, and printed with `digits` digits
/// (0: every digit of T) — the three views of MethodPeriods.
template <class T>
void put_periods(MethodPeriods& mp, const PeriodMatrix<T>& o, int bits, int digits = 0) {
  const Eigen::Index g = o.re.rows();
  mp.omega.resize(g, g);
  for (Eigen::Index i = 0; i < g; ++i)
    for (Eigen::Index k = 0; k < g; ++k) mp.omega(i, k) = {to_double(o.re(i, k)), to_double(o.im(i, k))};
  mp.decimal.re = decimal_table<T>(o.re, digits);
  mp.decimal.im = decimal_table<T>(o.im, digits);
  MpfrPrecisionScope scope(bits);
  mp.working.bits = bits;  // the conversion is exact: the guard's bits are >= bits
  mp.working.re = exact_mpfr_matrix<T>(o.re);
  mp.working.im = exact_mpfr_matrix<T>(o.im);
}

template <class T>
std::string text6(const T& x) {
  return to_decimal(x, 6);
}

template <class T>
MethodDiagnostics diagnostics_of(const PeriodDiagnostics<T>& d, const PeriodResult<T>& r) {
  pm::MethodDiagnostics out;
  out.symmetry_defect = to_double(d.symmetry_defect);
  out.lambda_min_im = to_double(d.lambda_min_im);
  for (const T& x : d.im_eigenvalues) {
    out.im_eigenvalues.push_back(to_double(x));
    out.text.im_eigenvalues.push_back(to_decimal(x));
  }
  out.energy_identity_defect = to_double(d.energy_identity_defect);
  out.covariance_defect = to_double(d.covariance_defect);
  out.bounds_lower_margin = to_double(d.bounds_lower_margin);
  out.bounds_upper_margin = to_double(d.bounds_upper_margin);
  out.s_squared_plus_identity = to_double(r.s_squared_plus_identity);
  out.wedge_minus_j = to_double(r.w_minus_j);
  out.max_harmonic_residual = to_double(r.max_harmonic_residual);
  out.negative_weights = r.negative_weights;
  out.laplacian_condition_estimate = r.condition_estimate;
  out.text.symmetry_defect = text6(d.symmetry_defect);
  out.text.lambda_min_im = text6(d.lambda_min_im);
  out.text.energy_identity_defect = text6(d.energy_identity_defect);
  out.text.covariance_defect = text6(d.covariance_defect);
  out.text.bounds_lower_margin = text6(d.bounds_lower_margin);
  out.text.bounds_upper_margin = text6(d.bounds_upper_margin);
  out.text.s_squared_plus_identity = text6(r.s_squared_plus_identity);
  out.text.wedge_minus_j = text6(r.w_minus_j);
  out.text.max_harmonic_residual = text6(r.max_harmonic_residual);
  out.text.laplacian_condition_estimate = to_decimal(r.condition_estimate, 4);
  return out;
}

template <class T>
ErrorEstimateSummary summary_of(const ErrorEstimate<T>& e) {
  ErrorEstimateSummary s;
  s.h_error = to_double(e.h_error);
  s.omega_error = to_double(e.omega_error);
  s.residual_term = to_double(e.residual_term);
  s.rounding_term = to_double(e.rounding_term);
  s.extraction_rounding = to_double(e.omega_rounding);
  s.lambda2_estimate = e.lambda2;
  s.correct_digits = e.correct_digits;
  s.exhaustive_sensitivity = e.exhaustive_sensitivity;
  s.h_error_text = to_decimal(e.h_error, 3);
  s.omega_error_text = to_decimal(e.omega_error, 3);
  s.residual_term_text = to_decimal(e.residual_term, 3);
  s.rounding_term_text = to_decimal(e.rounding_term, 3);
  s.extraction_rounding_text = to_decimal(e.omega_rounding, 3);
  s.lambda2_estimate_text = to_decimal(e.lambda2, 4);
  s.how =
      "residual bound ||r_k|| ||r_l|| / lambda_2 (estimated) plus the rounding of weights, forms "
      "and H, propagated by the sensitivity of Omega to H";
  s.how += e.exhaustive_sensitivity ? " (all directions, first order)" : " (8 sampled directions x4, first order)";
  s.how += "; an estimate, not a proof: lambda_2 is estimated by Lanczos steps on the double factor (inverse "
           "iteration when the factorization is over the working scalar only; proofs/error-bounds.md)";
  return s;
}

/// The numeric stages at scalar T: periods, error estimate, verify, certify.
template <class T>
void numeric_stages(const Surface& input, const DoubledSurface* d, const SymplecticBasis& basis,
                    const AnalysisOptions& options, StageClock& clock, Analysis& a) {
  std::vector<T> sq = squared_lengths<T>(input);
  if (d) sq = pull_back_edge_values(*d, sq);
  const Complex& complex = d ? d->surface.complex : input.complex;
  PeriodOptions po;
  po.harmonic.solver = options.solver;
  if (options.threads != 0) po.harmonic.solver.threads = options.threads;
  po.harmonic.solver.deterministic = po.harmonic.solver.deterministic || options.deterministic;
  a.threads = resolved_threads(po.harmonic.solver);
  a.blas_threads = resolved_blas_threads(po.harmonic.solver);
  a.deterministic = po.harmonic.solver.deterministic;
  po.intrinsic_delaunay = options.intrinsic_delaunay;
  po.keep_harmonic_forms = options.keep_forms;
  po.estimate_inputs = options.error_estimate;
  // The geometry and harmonic stages (geometry, factor, solves, condition) reach the clock.
  po.harmonic.progress = [&clock](std::string_view stage, double) { clock.done(stage); };
  auto t0 = Clock::now();
  PeriodResult<T> r = compute_period_matrices<T>(complex, sq, basis.dual_cochains, po);
  po.harmonic.progress = nullptr;  // the checks below (error estimate, verify) report as one stage each
  a.timings.total_s = seconds_since(t0);
  a.timings.geometry_s = r.seconds_geometry;
  a.timings.harmonic_s = r.seconds_harmonic;
  a.timings.periods_s = r.seconds_periods;
  clock.done("periods");
  const int bits = ScalarTraits<T>::bits();
  for (const auto& m : r.methods) {
    MethodPeriods mp;
    mp.method = parse_method(m.name);
    put_periods<T>(mp, m.omega, bits);
    mp.diagnostics = diagnostics_of<T>(m.diagnostics, r);
    a.methods.push_back(std::move(mp));
  }
  a.bounds.im_lower = to_double_matrix<T>(r.bounds.lower);
  a.bounds.im_upper = to_double_matrix<T>(r.bounds.upper);
  a.bounds.width = to_double(r.bounds.width);
  a.bounds.im_lower_text = decimal_table<T>(r.bounds.lower);
  a.bounds.im_upper_text = decimal_table<T>(r.bounds.upper);
  a.bounds.width_text = text6(r.bounds.width);
  a.solver = r.solve;
  a.flips = r.flips;
  a.negative_weights_input = r.negative_weights_input;
  a.star_wedge_defect = to_double(r.star_wedge_defect);
  a.star_wedge_defect_text = text6(r.star_wedge_defect);
  if (options.error_estimate) {
    auto te = Clock::now();
    a.error_estimate = summary_of<T>(estimate_period_error<T>(r));
    a.timings.error_estimate_s = r.seconds_estimate_inputs + seconds_since(te);
    clock.done("error_estimate");
  }
  if (options.verify) {
    a.verification = verify_periods<T>(input, d, basis.dual_cochains, po, r);
    a.timings.verify_s = a.verification->seconds;
    clock.done("verify");
  }
  if (options.certify) {
    a.certificate = certify_periods(input, d, basis.dual_cochains, options.exact_input);
    a.timings.certify_s = a.certificate->seconds;
    clock.done("certify");
  }
  if (a.dump) {
    a.dump->tables.push_back({"H", decimal_table<T>(r.H)});
    a.dump->tables.push_back({"W", decimal_table<T>(r.W)});
    a.dump->tables.push_back({"S", decimal_table<T>(r.S)});
    if (options.keep_forms) a.dump->tables.push_back({"harmonic_forms", decimal_table<T>(r.harmonic_forms)});
  }
}

/// Re-throws an error naming an internal face with the input file's face number.
[[noreturn]] void rethrow_in_input_numbering(const Error& e, const Surface& input, const DoubledSurface* d) {
  const ErrorElement& el = e.element();
  if (el.kind == "face" && el.indices.size() == 1) {
    std::int64_t k = el.indices[0];
    if (d && k >= 0 && k < static_cast<std::int64_t>(d->face_origin.size())) k = d->face_origin[k];
    if (k >= 0 && k < static_cast<std::int64_t>(input.input_face.size()))
      throw Error(e.code(), e.message(), el.with_indices({input.input_face[k]}));
  }
  throw e;
}

template <class T>
void numeric_in_input_numbering(const Surface& input, const DoubledSurface* d, const SymplecticBasis& basis,
                                const AnalysisOptions& options, StageClock& clock, Analysis& a) {
  try {
    numeric_stages<T>(input, d, basis, options, clock, a);
  } catch (const Error& e) {
    rethrow_in_input_numbering(e, input, d);
  }
}

/// Exact mode: H, W, S exactly, Ω of every method at the evaluation bits.
void exact_stage(const Surface& input, const DoubledSurface* d, const SymplecticBasis& basis,
                 const AnalysisOptions& options, Analysis& a) {
  std::vector<Rational> sq = exact_lengths_for(input, options.exact_input);
  if (d) sq = pull_back_edge_values(*d, sq);
  const Complex& complex = d ? d->surface.complex : input.complex;
  ExactPeriodResult r = exact_period_data(complex, sq, basis.dual_cochains, options.exact_digits);
  for (size_t i = 0; i < r.methods.size(); ++i) {
    MethodPeriods mp;
    mp.method = kAllMethods[i];
    put_periods<Mpfr>(mp, r.methods[i], r.exact.evaluation_bits, options.exact_digits);
    mp.diagnostics.present = false;
    a.methods.push_back(std::move(mp));
  }
  a.exact = std::move(r.exact);
}

/// max |Re Ω − K/2| of the default method (Re Ω = K/2 exactly in the involution-adapted basis).
double real_structure_defect(const Analysis& a) {
  if (a.methods.empty()) return 0;
  const Eigen::MatrixXcd& o = a.method_result(a.default_method).omega;
  double m = 0;
  for (Eigen::Index i = 0; i < o.rows(); ++i)
    for (Eigen::Index k = 0; k < o.cols(); ++k)
      m = std::max(m, std::fabs(o(i, k).real() - 0.5 * static_cast<double>(a.real_structure_K(i, k))));
  return m;
}

void empty_methods(Analysis& a) {
  for (Method m : kAllMethods) {
    MethodPeriods mp;
    mp.method = m;
    mp.diagnostics.present = false;
    a.methods.push_back(std::move(mp));
  }
}

}  // namespace

// ---- the pipeline ---------------------------------------------------------------------------

Topology topology(const Surface& s, const AnalysisOptions& options) {
  Topology t;
  topology_counts(s, t);
  if (t.orientable && t.boundary_loops == 0 && t.genus > 0) put_cycles(t, s, closed_basis(s, options, false), nullptr);
  return t;
}

Analysis analyze(const Surface& s, const AnalysisOptions& options) {
  Analysis a;
  StageClock clock{options, a.timings};
  a.precision = options.precision;
  a.precision_name = options.precision.name();
  a.default_method = options.method;
  a.intrinsic_delaunay = options.intrinsic_delaunay;
  topology_counts(s, a);
  clock.done("homology");
  std::vector<std::string> notes = s.notes;
  if (!a.orientable) {
    a.timings.analyze_s = seconds_since(clock.start);
    return a;
  }
  auto t0 = Clock::now();
  DoubledSurface doubled;
  const DoubledSurface* d = nullptr;
  if (a.boundary_loops > 0) {
    if (!options.double_open)
      throw Error(ErrorCode::open_surface,
                  "the surface has " + std::to_string(a.boundary_loops) +
                      " boundary loop(s); it would be doubled, but --no-double was given",
                  ErrorElement::component(s.component));
    doubled = double_surface(s);
    d = &doubled;
    a.double_genus = doubled.double_genus;
    notes.push_back("open surface: doubled along " + std::to_string(a.boundary_loops) +
                    " boundary loop(s); the period matrix is that of the double (genus " +
                    std::to_string(doubled.double_genus) + ")");
    clock.done("doubling");
  }
  const Surface& work = d ? d->surface : s;
  const int genus = d ? d->double_genus : (2 - a.euler_characteristic) / 2;
  if (genus == 0) {
    notes.push_back("genus 0: the period matrix is empty (0x0)");
    empty_methods(a);
    a.notes = notes;
    a.timings.analyze_s = seconds_since(clock.start);
    return a;
  }
  BasisStage b = period_basis(s, d, options, notes);
  a.timings.topology_s = seconds_since(t0);
  if (d) {
    a.real_structure_K = b.real_structure;
    a.real_structure_K_rank_mod2 = rank_mod2(b.real_structure);
  }
  put_cycles(a, work, b.basis, d);
  clock.done("basis");
  if (options.keep_forms) {
    a.dump.emplace();
    a.dump->tables.push_back({"intersection_matrix", int_table(b.basis.intersection)});
    std::vector<std::vector<std::string>> h(work.complex.num_edges(), std::vector<std::string>(b.basis.dual_cochains.size()));
    for (size_t k = 0; k < b.basis.dual_cochains.size(); ++k)
      for (int e = 0; e < work.complex.num_edges(); ++e) h[e][k] = std::to_string(b.basis.dual_cochains[k][e]);
    a.dump->tables.push_back({"closed_cochains", h});
  }
  switch (options.precision.kind) {
    case Precision::Kind::float64: numeric_in_input_numbering<double>(s, d, b.basis, options, clock, a); break;
    case Precision::Kind::long_double: numeric_in_input_numbering<long double>(s, d, b.basis, options, clock, a); break;
    case Precision::Kind::float128: numeric_in_input_numbering<Float128>(s, d, b.basis, options, clock, a); break;
    case Precision::Kind::mpfr: {
      MpfrPrecisionScope scope(options.precision.bits);
      a.precision_name = std::to_string(mpfr_precision_bits()) + "-bit MPFR";
      numeric_in_input_numbering<Mpfr>(s, d, b.basis, options, clock, a);
      break;
    }
    case Precision::Kind::exact:
      exact_stage(s, d, b.basis, options, a);
      clock.done("exact");
      break;
  }
  if (d) a.max_abs_re_minus_half_K = real_structure_defect(a);
  a.notes = notes;
  a.timings.analyze_s = seconds_since(clock.start);
  return a;
}

}  // namespace pm
