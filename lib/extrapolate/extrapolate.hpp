// periodmatrix: extrapolation of period matrices of one surface at increasing resolution to the
// limit h -> 0 (Richardson), with observed orders and an error estimate. Assumptions and proofs:
// proofs/extrapolation.md.
//
// Model. Level i has F_i faces and h_i = (F_last / F_i)^(1/2) (so h_last = 1); its period matrix,
// brought into the finest level's symplectic basis, is assumed to satisfy
//     Ω_i = Ω* + Σ_{k=1..m} c_k h_i^{p_k} + R_i,   |R_i| small against the retained terms,
// with 0 < p_1 < p_2 < ... . The extrapolant of the window of levels i..i+k with k terms is the
// unique Ω with Ω_j = Ω + Σ_{l<=k} c_l h_j^{p_l} for j = i..i+k (a (k+1)×(k+1) linear system per
// entry, solved once for its weights: Ω = Σ_j w_j Ω_j).
#pragma once
#include <string>
#include <vector>

#include "reduce/symplectic.hpp"

namespace pm {

struct ExtrapolationOptions {
  /// Orders p_1 < p_2 < ... of the expansion; empty: estimated from the data (each order from the
  /// finest three members of the previous column, rounded to an integer within 0.25).
  std::vector<double> orders;
  /// Terms used when the orders are estimated (capped by the data: #levels - 2).
  int max_terms = 3;
};

template <class T>
struct ExtrapolationLevel {
  std::string input;        ///< where it came from (file name), for the report
  long long faces = 0;      ///< face count (h ∝ faces^(-1/2))
  ComplexMatrix<T> omega;   ///< period matrix in the level's own symplectic basis
  /// Optional exact change of basis into the finest level's basis (M·Ω_i is in that basis), e.g.
  /// from carrying cycles through a subdivision; empty: found by compare_period_matrices against
  /// the next finer member.
  IntMatrix transform;
};

template <class T>
struct ExtrapolatedLevel {
  std::string input;
  long long faces = 0;
  ComplexMatrix<T> omega;    ///< in the finest level's basis
  IntMatrix transform;       ///< M with M·(input Ω) = omega
  bool transform_from_compare = false;
  T distance_to_finer = 0;   ///< Sp-invariant distance to the next finer member (0 for the finest)
};

template <class T>
struct ExtrapolationResult {
  ComplexMatrix<T> omega;          ///< the extrapolated limit, in the finest level's basis
  /// max_ij |Ω_ij − Ω*_ij| estimate: the largest change of the final extrapolant against the one
  /// with one term fewer and against the window one level coarser (when every level is used: the
  /// change between the two finest windows with one term fewer, E5), plus a rounding term.
  T error_estimate = 0;
  std::vector<double> orders;      ///< the orders used
  bool orders_estimated = false;
  /// observed_orders[k][i]: order of the leading remaining term of column k (k terms already
  /// eliminated) from its members i, i+1, i+2 (∞ when the last difference vanishes).
  std::vector<std::vector<double>> observed_orders;
  /// column_changes[k]: max_ij |A_{last,k} − A_{last−1,k}| (successive extrapolants with k terms).
  std::vector<T> column_changes;
  std::vector<ExtrapolatedLevel<T>> levels;
  T weight_sum = 0;                ///< Σ|w_j| of the final extrapolant (rounding amplification)
  bool reliable = true;            ///< false when a warning below was raised
  std::vector<std::string> warnings;
  std::vector<std::string> notes;  ///< decisions that do not flag the data (an order not used, E4)
};

/// max_ij |a_ij − b_ij| (complex moduli): the measure of error_estimate, column_changes and of
/// `periodmatrix study`. Error(usage) when the sizes differ.
template <class T>
T max_entry_difference(const ComplexMatrix<T>& a, const ComplexMatrix<T>& b);

/// Extrapolates `levels` (one surface, coarse to fine: faces strictly increasing; at least 2
/// levels with given orders, 3 with estimated ones; same genus >= 1). Error(usage) on bad input;
/// Error(usage) when consecutive members are not the same surface within ρ = 0.5 or only match
/// with reversed orientation.
template <class T>
ExtrapolationResult<T> extrapolate(const std::vector<ExtrapolationLevel<T>>& levels,
                                   const ExtrapolationOptions& options = {});

}  // namespace pm
