// The precision study. Statements and proofs: proofs/precision.md §7.
#include "study/precision_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <utility>

#include "extrapolate/extrapolate.hpp"
#include "generate/subdivide.hpp"
#include "reduce/compare.hpp"
#include "reduce/symplectic.hpp"

namespace pm {

std::vector<StudyPrecision> parse_study_precisions(const std::string& list) {
  std::vector<StudyPrecision> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) throw Error(ErrorCode::usage, "--precisions: empty entry", list);
    StudyPrecision p{item, parse_precision(item), {}};
    if (p.precision.kind == Precision::Kind::exact)
      throw Error(ErrorCode::unsupported_precision, "--precisions: the study is about rounding; exact has none", item);
    if (2 * p.precision.bits > 4096)
      throw Error(ErrorCode::unsupported_precision, "--precisions: at most 2048 bits (the reference runs at twice the bits)", item);
    p.reference = parse_precision(std::to_string(2 * p.precision.bits));
    for (const StudyPrecision& q : out)
      if (q.precision == p.precision) throw Error(ErrorCode::usage, "--precisions: listed twice", item);
    out.push_back(p);
    if (out.size() > 16) throw Error(ErrorCode::usage, "--precisions: at most 16 entries", list);
  }
  if (out.empty()) throw Error(ErrorCode::usage, "--precisions: no precision", list);
  std::stable_sort(out.begin(), out.end(), [](const StudyPrecision& a, const StudyPrecision& b) {
    return a.precision.bits < b.precision.bits;
  });
  return out;
}

namespace {

/// One analyze() at one precision on one level.
struct StudyRun {
  bool ok = false;
  std::string status = "ok";  ///< "ok" or the error code's name
  int effective_bits = 0;
  PeriodMatrixText omega;
  std::vector<std::vector<std::int64_t>> cycles;
  double kappa = StudyRow::kNaN, seconds = 0;
};

StudyRun run_at(const Surface& surface, const Precision& precision) {
  StudyRun run;
  AnalysisOptions options;
  options.precision = precision;
  options.error_estimate = false;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const Analysis analysis = analyze(surface, options);
    const MethodPeriods& energy = analysis.method_result(Method::energy);
    run.effective_bits = energy.working.bits;
    run.omega.re = energy.decimal.re;
    run.omega.im = energy.decimal.im;
    run.cycles = analysis.cycles;
    run.kappa = energy.diagnostics.laplacian_condition_estimate;
    run.ok = true;
  } catch (const Error& e) {
    if (e.code() != ErrorCode::numerical_failure) throw;
    run.status = error_code_name(e.code());  // a precision too low for this mesh: a result of the study
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

std::string sci(double x, int digits) {
  if (!std::isfinite(x)) return "nan";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*e", digits, x);
  return buf;
}

}  // namespace

StudyResult precision_study(const Surface& surface, const StudyOptions& options) {
  if (options.precisions.empty()) throw Error(ErrorCode::usage, "the study needs at least one precision");
  if (options.levels < 1 || options.levels > 6)
    throw Error(ErrorCode::usage, "--levels must be in [1, 6]", std::to_string(options.levels));
  StudyResult result;
  result.precisions = options.precisions;
  std::vector<Surface> surfaces = {surface};
  for (int k = 1; k <= options.levels; ++k) surfaces.push_back(midpoint_subdivide(surfaces.back()));
  for (const Surface& s : surfaces) result.faces.push_back(s.complex.num_faces());

  // Every run: runs[k][(kind, bits)], shared when a reference is also a listed precision.
  std::vector<std::map<std::pair<int, int>, StudyRun>> runs(surfaces.size());
  auto run_cached = [&](size_t k, const Precision& p) -> const StudyRun& {
    auto key = std::make_pair(static_cast<int>(p.kind), p.bits);
    auto it = runs[k].find(key);
    if (it == runs[k].end()) it = runs[k].emplace(key, run_at(surfaces[k], p)).first;
    return it->second;
  };
  int max_bits = 0;
  for (size_t k = 0; k < surfaces.size(); ++k)
    for (const StudyPrecision& p : options.precisions) {
      const StudyRun& ref = run_cached(k, p.reference);
      const StudyRun& run = run_cached(k, p.precision);
      if ((ref.ok && ref.omega.genus() == 0) || (run.ok && run.omega.genus() == 0))
        throw Error(ErrorCode::usage, "study needs a non-empty period matrix (genus >= 1, or an open surface whose double has genus >= 1)");
      max_bits = std::max({max_bits, ref.effective_bits, run.effective_bits});
      if (run.ok && ref.ok && run.cycles != ref.cycles)
        throw Error(ErrorCode::internal, "the symplectic basis changed with the precision", p.name);
      if (options.progress)
        options.progress({static_cast<int>(k), options.levels, result.faces[k], p.name, run.status, ref.status,
                          ref.effective_bits, run.seconds, ref.seconds});
    }

  // All comparisons well above every working precision.
  MpfrPrecisionScope scope(std::min(4096, max_bits + 64));
  // Each level's most precise successful Ω goes into the extrapolation, which also finds each
  // level's transform into the finest level's basis.
  std::vector<ExtrapolationLevel<Mpfr>> chain;
  for (size_t k = 0; k < surfaces.size(); ++k) {
    const StudyRun* best = nullptr;
    for (const auto& [key, run] : runs[k])
      if (run.ok && (!best || run.effective_bits > best->effective_bits)) best = &run;
    if (!best) throw Error(ErrorCode::numerical_failure, "no precision of the study succeeded on a level", "level " + std::to_string(k));
    chain.push_back({"level " + std::to_string(k), result.faces[k], period_matrix_from_text<Mpfr>(best->omega), IntMatrix()});
  }
  ExtrapolationOptions eo;
  if (chain.size() < 3) eo.orders = {2};  // two levels: only the transforms and the change are used
  const ExtrapolationResult<Mpfr> ex = extrapolate<Mpfr>(chain, eo);
  result.has_limit = chain.size() >= 3;
  result.limit_error_estimate = result.has_limit ? to_double(ex.error_estimate) : StudyRow::kNaN;
  result.orders_estimated = ex.orders_estimated;
  result.warnings = ex.warnings;

  for (const StudyPrecision& p : options.precisions)
    for (size_t k = 0; k < surfaces.size(); ++k) {
      const StudyRun& run = run_cached(k, p.precision);
      const StudyRun& ref = run_cached(k, p.reference);
      const IntMatrix& M = ex.levels[k].transform;
      StudyRow r;
      r.level = static_cast<int>(k);
      r.faces = result.faces[k];
      r.precision = p.name;
      r.bits = p.precision.bits;
      r.effective_bits = run.effective_bits;
      r.reference_bits = ref.effective_bits;
      r.status = run.ok && !ref.ok ? "reference_" + ref.status : run.status;
      if (run.ok && ref.ok)
        r.rounding = to_double(max_entry_difference(apply_symplectic<Mpfr>(M, period_matrix_from_text<Mpfr>(run.omega)),
                                                    apply_symplectic<Mpfr>(M, period_matrix_from_text<Mpfr>(ref.omega))));
      if (k + 1 < surfaces.size()) r.step = to_double(max_entry_difference(ex.levels[k].omega, ex.levels[k + 1].omega));
      if (result.has_limit) r.limit = to_double(max_entry_difference(ex.levels[k].omega, ex.omega));
      r.discretisation = result.has_limit ? r.limit : r.step;
      r.kappa = run.ok ? run.kappa : ref.kappa;
      r.seconds = run.seconds;
      r.reference_seconds = ref.seconds;
      result.rows.push_back(r);
    }
  return result;
}

std::string study_verdict(const StudyResult& result, const std::string& name, const std::string& who) {
  const StudyRow* last = nullptr;
  const StudyRow* finest = nullptr;
  for (const StudyRow& r : result.rows) {
    if (r.precision != name) continue;
    finest = &r;
    const std::string where = " at level " + std::to_string(r.level) + " (" + std::to_string(r.faces) + " faces)";
    if (!r.ok()) return who + " stops being enough for this mesh" + where + ": the run failed (" + r.status + ").";
    if (!std::isfinite(r.discretisation)) continue;
    if (!(r.rounding <= r.discretisation))
      return who + " stops being enough for this mesh" + where + ": its rounding error " + sci(r.rounding, 2) +
             " exceeds the discretisation error " + sci(r.discretisation, 2) + ".";
    last = &r;
  }
  if (!finest) throw Error(ErrorCode::usage, "not a precision of this study", name);
  if (!last) return "No level has a discretisation estimate, so this study cannot say whether " + who + " is enough.";
  const double ratio = last->discretisation / std::max(last->rounding, 1e-300);
  // The trends per level (least squares of log10 over the levels): a heuristic, not a bound.
  auto slope = [&](double StudyRow::*field) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const StudyRow& r : result.rows)
      if (r.precision == name && std::isfinite(r.*field) && r.*field > 0) {
        const double x = r.level, y = std::log10(r.*field);
        n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
      }
    return n >= 2 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : StudyRow::kNaN;
  };
  const double se = slope(&StudyRow::rounding), sd = slope(&StudyRow::discretisation);
  std::string trend;
  if (std::isfinite(se) && std::isfinite(sd)) {
    trend = "; per level the rounding error changes by a factor " + sci(std::pow(10.0, se), 1) +
            " and the discretisation error by " + sci(std::pow(10.0, sd), 1);
    if (se > sd)
      trend += ", so at these trends they would meet near " +
               sci(double(last->faces) * std::pow(4.0, std::log10(ratio) / (se - sd)), 0) + " faces";
    else
      trend += ", so at these trends they do not meet";
  }
  return who + " stays enough for this mesh up to " +
         std::string(finest == last ? "the largest size tried, " : "the largest size with a discretisation estimate, ") +
         std::to_string(last->faces) + " faces (level " + std::to_string(last->level) + "): its rounding error " +
         sci(last->rounding, 2) + " is " + sci(ratio, 1) + " times below the discretisation error " +
         sci(last->discretisation, 2) + trend + ".";
}

}  // namespace pm
