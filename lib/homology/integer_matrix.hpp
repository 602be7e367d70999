// periodmatrix: exact integer matrices. IntMatrix is the one fixed-width (int64) dense integer
// matrix of the library (intersection matrices, changes of basis, Sp(2g, Z)); SparseIntMatrix is
// a compact CSC type with int64 entries (chains, boundary operators); DenseIntMatrix has GMP
// entries (the big-integer matrix of the Smith stage: what is left after sparse elimination,
// materialized transforms, exact determinants).
//
// pm_homology does not link pm_solve, so it names its own GMP integer (the same Boost type as
// solve/scalar.hpp's BigInt, expression templates OFF).
#pragma once
#include <Eigen/Core>
#include <boost/multiprecision/gmp.hpp>
#include <cstdint>
#include <utility>
#include <vector>

namespace pm {

/// Arbitrary-precision integer (GMP mpz through Boost.Multiprecision, et_off).
using ExactInteger =
    boost::multiprecision::number<boost::multiprecision::gmp_int, boost::multiprecision::et_off>;

/// The one fixed-width dense integer matrix (int64 entries; Eigen, column-major). Products that
/// can overflow go through overflow-checked kernels (multiply_exact, topology's congruence), never
/// Eigen's unchecked operator*.
using IntMatrix = Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic>;
using IntVector = Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1>;

/// a == b, false (not Eigen's assertion) when the shapes differ.
inline bool same_matrix(const IntMatrix& a, const IntMatrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
}

/// Overflow-checked int64 arithmetic: false (and *out untouched) when the exact result does not
/// fit in int64.
inline bool checked_add(std::int64_t a, std::int64_t b, std::int64_t* out) {
  return !__builtin_add_overflow(a, b, out);
}
inline bool checked_mul(std::int64_t a, std::int64_t b, std::int64_t* out) {
  return !__builtin_mul_overflow(a, b, out);
}
/// Exact conversion to int64; throws Error(numerical_failure) naming `what` when it does not fit.
std::int64_t to_int64_checked(const ExactInteger& x, const char* what);

/// (row, column, value) for assembling a SparseIntMatrix; duplicates are summed.
struct IntTriplet {
  int row;
  int col;
  std::int64_t value;
};

/// A sparse vector: (index, value) pairs, indices strictly increasing, values nonzero.
using SparseIntVector = std::vector<std::pair<int, ExactInteger>>;

class DenseIntMatrix;

/// Compressed sparse column matrix, rows x cols, int64 entries. Invariant: within a column the
/// row indices are strictly increasing and every stored value is nonzero.
class SparseIntMatrix {
 public:
  SparseIntMatrix() = default;
  SparseIntMatrix(int rows, int cols);  ///< the zero matrix

  /// Sums duplicate (row, col) pairs, drops zeros. Throws Error(usage) on an index out of
  /// range and Error(numerical_failure) if a sum overflows int64. O(nnz log nnz).
  static SparseIntMatrix from_triplets(int rows, int cols, std::vector<IntTriplet> triplets);
  /// From CSC arrays (col_start [cols + 1] from 0 to nnz, row indices strictly increasing within a
  /// column, values nonzero); Error(usage) when they are not. O(nnz).
  static SparseIntMatrix from_columns(int rows, int cols, std::vector<std::int64_t> col_start,
                                      std::vector<int> row_index, std::vector<std::int64_t> value);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  std::int64_t nnz() const { return static_cast<std::int64_t>(row_index_.size()); }
  /// Entries of column c are positions col_start(c) .. col_start(c+1)-1.
  std::int64_t col_start(int c) const { return col_start_[c]; }
  int row_index(std::int64_t k) const { return row_index_[k]; }
  std::int64_t value(std::int64_t k) const { return value_[k]; }
  /// Entry (r, c), 0 when not stored. O(log nnz(column)).
  std::int64_t at(int r, int c) const;

  /// A * x exactly (x has cols() entries).
  std::vector<ExactInteger> multiply(const std::vector<ExactInteger>& x) const;
  /// A * x with every step overflow-checked; throws Error(numerical_failure) on overflow.
  std::vector<std::int64_t> multiply(const std::vector<std::int64_t>& x) const;
  /// A * x for a sparse x, exactly.
  SparseIntVector multiply(const SparseIntVector& x) const;
  /// Dense copy. Throws Error(usage) when rows*cols exceeds `max_entries`.
  DenseIntMatrix to_dense(std::int64_t max_entries = 4'000'000) const;

 private:
  int rows_ = 0;
  int cols_ = 0;
  std::vector<std::int64_t> col_start_{0};
  std::vector<int> row_index_;
  std::vector<std::int64_t> value_;
};

/// Dense rows x cols matrix of ExactInteger, row-major: the big-integer matrix of the Smith stage
/// (entries may outgrow int64 there; IntMatrix is the fixed-width one).
class DenseIntMatrix {
 public:
  DenseIntMatrix() = default;
  DenseIntMatrix(int rows, int cols) : rows_(rows), cols_(cols), data_(std::size_t(rows) * cols) {}
  static DenseIntMatrix identity(int n);
  /// From a row-major list of int64 rows (all of equal length).
  static DenseIntMatrix from_rows(const std::vector<std::vector<std::int64_t>>& rows);
  /// The same entries as m, exactly.
  static DenseIntMatrix from_int_matrix(const IntMatrix& m);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  ExactInteger& operator()(int r, int c) { return data_[std::size_t(r) * cols_ + c]; }
  const ExactInteger& operator()(int r, int c) const { return data_[std::size_t(r) * cols_ + c]; }
  std::vector<ExactInteger> column(int c) const;
  void set_column(int c, const std::vector<ExactInteger>& v);
  bool operator==(const DenseIntMatrix& o) const {
    return rows_ == o.rows_ && cols_ == o.cols_ && data_ == o.data_;
  }

 private:
  int rows_ = 0;
  int cols_ = 0;
  std::vector<ExactInteger> data_;
};

/// Exact product A * B; throws Error(usage) on a shape mismatch.
DenseIntMatrix multiply(const DenseIntMatrix& a, const DenseIntMatrix& b);
/// Exact determinant of a square matrix (fraction-free Bareiss elimination); Error(usage) if not
/// square.
ExactInteger determinant(const DenseIntMatrix& a);
/// Rank over Q (fraction-free elimination on a copy).
int rank_over_rationals(const DenseIntMatrix& a);
/// Exact determinant of a square IntMatrix (the Bareiss kernel above); Error(usage) if not square.
ExactInteger exact_determinant(const IntMatrix& m);

/// The standard symplectic matrix J = [[0, I_g], [-I_g, 0]] ([2g×2g]): the intersection matrix of
/// a canonical basis a_1..a_g, b_1..b_g (proofs/conventions.md), and the form of Sp(2g, Z).
IntMatrix symplectic_j(int genus);

}  // namespace pm
