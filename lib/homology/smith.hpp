// periodmatrix: exact Smith normal form of integer matrices with implicit unimodular transforms.
//
// For an m x n integer matrix A, a SmithForm holds unimodular U (m x m) and V (n x n) with
//     U * A * V = D,   D = diag(d_1, ..., d_r, 0, ...) (m x n),   d_i > 0,   d_1 | d_2 | ... | d_r,
// r = rank A. U and V are never stored as matrices: they are the recorded sequences of elementary
// row operations (U = R_N ... R_2 R_1, R_1 applied to A first) and column operations
// (V = C_1 C_2 ... C_M). See proofs/homology.md, sections "Smith normal form" and "Elimination".
#pragma once
#include <cstdint>
#include <vector>

#include "homology/integer_matrix.hpp"

namespace pm {

/// One elementary operation on the lines (rows for U, columns for V) of a matrix.
///  * swap:          exchange lines `target` and `source`.
///  * add_multiple:  line target += factor * line source   (target != source).
///  * negate:        line target *= -1.
///  * permute:       new line k = old line perm[k], perm = SmithForm::permutations[target].
/// All are unimodular, so every product of them is.
struct ElementaryOperation {
  enum class Kind : std::uint8_t { swap, add_multiple, negate, permute };
  Kind kind = Kind::swap;
  int target = 0;
  int source = 0;
  std::int64_t factor = 0;  ///< add_multiple: the multiplier when big_factor < 0
  int big_factor = -1;      ///< add_multiple: index into SmithForm::big_factors, or -1
};

/// Smith normal form U A V = D with implicit U, V (conventions at the top of this file).
struct SmithForm {
  int rows = 0;  ///< m
  int cols = 0;  ///< n
  /// d_1 .. d_r: the nonzero diagonal of D (positive, each dividing the next); r = rank A.
  std::vector<ExactInteger> diagonal;
  /// How many of the leading d_i = 1 came from sparse unit-pivot elimination (the rest of D came
  /// from the dense routine). Informational (benchmarks, tests).
  int num_unit_pivots = 0;
  /// Size of the block handed to the dense routine after sparse elimination.
  int dense_block_rows = 0;
  int dense_block_cols = 0;

  std::vector<ElementaryOperation> row_ops;  ///< R_1, R_2, ...: U = R_N ... R_1
  std::vector<ElementaryOperation> col_ops;  ///< C_1, C_2, ...: V = C_1 ... C_M
  std::vector<ExactInteger> big_factors;     ///< multipliers that do not fit in int64
  std::vector<std::vector<int>> permutations;

  int rank() const { return static_cast<int>(diagonal.size()); }
  /// The invariant factors d_i > 1 (the torsion of coker A).
  std::vector<ExactInteger> nontrivial_invariant_factors() const;

  /// U x, U^{-1} x (x has `rows` entries); V x, V^{-1} x (x has `cols` entries). O(#ops + size).
  std::vector<ExactInteger> apply_U(std::vector<ExactInteger> x) const;
  std::vector<ExactInteger> apply_U_inverse(std::vector<ExactInteger> x) const;
  std::vector<ExactInteger> apply_V(std::vector<ExactInteger> x) const;
  std::vector<ExactInteger> apply_V_inverse(std::vector<ExactInteger> x) const;
  /// int64 versions: computed exactly, then converted; Error(numerical_failure) if a result entry
  /// does not fit in int64.
  std::vector<std::int64_t> apply_U(const std::vector<std::int64_t>& x) const;
  std::vector<std::int64_t> apply_U_inverse(const std::vector<std::int64_t>& x) const;
  std::vector<std::int64_t> apply_V(const std::vector<std::int64_t>& x) const;
  std::vector<std::int64_t> apply_V_inverse(const std::vector<std::int64_t>& x) const;
  /// The same maps applied to every column of M: U M, U^{-1} M (M has `rows` rows), V M, V^{-1} M.
  DenseIntMatrix apply_U(const DenseIntMatrix& m) const;
  DenseIntMatrix apply_U_inverse(const DenseIntMatrix& m) const;
  DenseIntMatrix apply_V(const DenseIntMatrix& m) const;
  DenseIntMatrix apply_V_inverse(const DenseIntMatrix& m) const;

  /// Columns first .. rows-1 of U^{-1}, as sparse vectors. Only operations that influence those
  /// columns are replayed, so after sparse elimination with first >= num_unit_pivots this costs
  /// O(#dense ops * fill + rows), not O(#ops * columns) (proofs/homology.md, Lemma E3).
  std::vector<SparseIntVector> U_inverse_columns(int first) const;

  /// U and V as matrices, for small problems only: Error(usage) if rows (resp. cols) exceeds
  /// max_dimension.
  DenseIntMatrix materialize_U(int max_dimension = 2000) const;
  DenseIntMatrix materialize_V(int max_dimension = 2000) const;

  /// The D of U A V = D (rows x cols), Error(usage) above max_dimension like materialize_*.
  DenseIntMatrix materialize_D(int max_dimension = 2000) const;
};

/// Exact Smith normal form of a sparse matrix. Phase 1 eliminates on unit pivots (+-1) without
/// fill and in linear time: singleton rows and columns (leaf elimination), and, when none is left,
/// one column of every closed +-1 block made zero by the signed sum of the block's columns (on a
/// closed orientable surface's d2 that is the sum of the consistently oriented faces), after which
/// the peeling resumes; on a surface's boundary operators this is dual-tree face peeling from the
/// boundary or from one face. What it leaves (a closed non-orientable block, non-unit entries)
/// goes to a Markowitz elimination with fill: repeatedly the row or column with the fewest
/// nonzeros, and in it the unit entry whose crossing line has the fewest nonzeros, lines of equal
/// count served first-queued-first from a bucket queue. Phase 2 runs dense_smith_form's algorithm
/// on the remaining nonzero block (GMP entries). Throws Error(numerical_failure) if that block
/// exceeds max_dense_entries entries, Error(count_too_large) above 2^31-1 nonzeros.
/// Deterministic. See proofs/homology.md ("Elimination", Lemma E4).
SmithForm compute_smith_form(const SparseIntMatrix& a, std::int64_t max_dense_entries = 4'000'000);

/// The D of the Smith form U A V = D alone (rank and invariant factors), by the same elimination
/// as compute_smith_form without recording U and V: O(nnz) memory beside the input on a surface.
struct SmithInvariants {
  int rank = 0;                          ///< r
  int unit_factors = 0;                  ///< how many d_i are 1 (the leading ones)
  std::vector<ExactInteger> nontrivial;  ///< the d_i > 1, each dividing the next
  int unit_pivots = 0;                   ///< how many came from sparse unit pivots (informational)
  int dense_block_rows = 0;              ///< size of the block left to the dense routine
  int dense_block_cols = 0;
};
SmithInvariants smith_invariants(const SparseIntMatrix& a, std::int64_t max_dense_entries = 4'000'000);

/// Exact Smith normal form of a dense matrix by the classic gcd (Euclidean) algorithm: the
/// smallest nonzero entry is moved to the pivot, its row and column are reduced by division with
/// remainder, and divisibility of the rest is restored by adding rows. Exact GMP arithmetic.
SmithForm dense_smith_form(const DenseIntMatrix& a);

}  // namespace pm
