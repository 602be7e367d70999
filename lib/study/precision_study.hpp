// periodmatrix: the precision study (the conditioning study of bench/precision_vs_size on any
// mesh). Levels 0..K are midpoint subdivisions of one surface; at each level and precision p, Ω is
// computed by pm::analyze at p bits and at 2p bits, and the rounding error of p is their distance;
// the discretisation error of each level is estimated from the levels (pm::extrapolate). Every
// distance is max_ij |ΔΩ_ij| (pm::max_entry_difference) in the finest level's symplectic basis.
// Statements and proofs: proofs/precision.md §7. The CLI front end is `periodmatrix study`.
#pragma once
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "api/analysis.hpp"

namespace pm {

/// One precision of the study and its reference at twice the bits (MPFR).
struct StudyPrecision {
  std::string name;  ///< as typed ("53", "double", ...)
  Precision precision, reference;
};

/// "24,53,double,..." (parse_precision entries): sorted by bits, ties in the given order.
/// Error(unsupported_precision) for a bad entry, exact, or more than 2048 bits; Error(usage) for an
/// empty entry, a repeated precision, or more than 16 entries.
std::vector<StudyPrecision> parse_study_precisions(const std::string& list);

/// One (level, precision) of the study.
struct StudyRow {
  int level = 0;
  long long faces = 0;
  std::string precision;  ///< StudyPrecision::name
  std::string status = "ok";  ///< "ok", the failing run's error code name, or "reference_" + it
  int bits = 0, effective_bits = 0, reference_bits = 0;
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double rounding = kNaN;        ///< max_ij |Ω_p − Ω_2p| (NaN when a run failed)
  double step = kNaN;            ///< max_ij |Ω_k − Ω_k+1| of the most precise runs (NaN at the finest level)
  double limit = kNaN;           ///< max_ij |Ω_k − Ω_*| (NaN with fewer than three levels)
  double discretisation = kNaN;  ///< limit when known, else step: what the verdict compares with
  double kappa = kNaN;           ///< the Laplacian's condition estimate (Analysis diagnostics)
  double seconds = 0, reference_seconds = 0;  ///< wall clock of analyze() at p and at 2p
  bool ok() const { return status == "ok"; }
};

/// Reported after each (level, precision): both runs done (rounding not yet known: it is measured
/// in the finest level's basis once every level is done).
struct StudyProgress {
  int level = 0, levels = 0;
  long long faces = 0;
  std::string precision, status, reference_status;
  int reference_bits = 0;
  double seconds = 0, reference_seconds = 0;
};

struct StudyOptions {
  std::vector<StudyPrecision> precisions;  ///< parse_study_precisions; must not be empty
  int levels = 2;                          ///< K in 1..6: levels 0..K
  std::function<void(const StudyProgress&)> progress;
};

struct StudyResult {
  std::vector<StudyPrecision> precisions;
  std::vector<long long> faces;  ///< per level
  /// rows[i * faces.size() + k]: precision i (options order), level k.
  std::vector<StudyRow> rows;
  bool has_limit = false;
  double limit_error_estimate = 0;  ///< ExtrapolationResult::error_estimate
  bool orders_estimated = false;
  std::vector<std::string> warnings;  ///< the extrapolation's
  const StudyRow& row(std::size_t precision, std::size_t level) const { return rows[precision * faces.size() + level]; }
};

/// The study on one connected surface. A run failing with numerical_failure is a result (its
/// status); Error(usage) for an empty period matrix (genus 0) or bad options; other errors of
/// analyze() propagate. Error(internal) if the symplectic basis differed between precisions.
StudyResult precision_study(const Surface& surface, const StudyOptions& options);

/// The verdict for the precision named `name` (`who` in the text), proofs/precision.md §7: where it
/// stops being enough (rounding error above the discretisation error, or a failed run, at the first
/// such level), or that it stays enough, with the figures and the per-level trends.
std::string study_verdict(const StudyResult& result, const std::string& name, const std::string& who);

}  // namespace pm
