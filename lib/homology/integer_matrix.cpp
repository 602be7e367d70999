#include "homology/integer_matrix.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace pm {

std::int64_t to_int64_checked(const ExactInteger& x, const char* what) {
  static const ExactInteger lo(std::numeric_limits<std::int64_t>::min());
  static const ExactInteger hi(std::numeric_limits<std::int64_t>::max());
  if (x < lo || x > hi)
    throw Error(ErrorCode::numerical_failure, std::string(what) + ": integer does not fit in 64 bits");
  return x.convert_to<std::int64_t>();
}

SparseIntMatrix::SparseIntMatrix(int rows, int cols)
    : rows_(rows), cols_(cols), col_start_(std::size_t(cols) + 1, 0) {
  if (rows < 0 || cols < 0) throw Error(ErrorCode::usage, "negative matrix dimension");
}

SparseIntMatrix SparseIntMatrix::from_triplets(int rows, int cols, std::vector<IntTriplet> t) {
  SparseIntMatrix m(rows, cols);
  for (const auto& x : t)
    if (x.row < 0 || x.row >= rows || x.col < 0 || x.col >= cols)
      throw Error(ErrorCode::usage, "triplet index out of range",
                  "(" + std::to_string(x.row) + ", " + std::to_string(x.col) + ")");
  const auto by_column = [](const IntTriplet& a, const IntTriplet& b) { return a.col < b.col; };
  if (std::is_sorted(t.begin(), t.end(), by_column)) {  // e.g. d2, built face by face: sort each column
    for (std::size_t i = 0; i < t.size();) {
      std::size_t j = i + 1;
      while (j < t.size() && t[j].col == t[i].col) ++j;
      std::sort(t.begin() + i, t.begin() + j, [](const IntTriplet& a, const IntTriplet& b) { return a.row < b.row; });
      i = j;
    }
  } else {
    std::sort(t.begin(), t.end(), [](const IntTriplet& a, const IntTriplet& b) {
      return a.col != b.col ? a.col < b.col : a.row < b.row;
    });
  }
  std::vector<std::int64_t> count(std::size_t(cols) + 1, 0);
  m.row_index_.reserve(t.size());
  m.value_.reserve(t.size());
  for (std::size_t i = 0; i < t.size();) {
    std::size_t j = i;
    std::int64_t sum = 0;
    while (j < t.size() && t[j].col == t[i].col && t[j].row == t[i].row) {
      if (!checked_add(sum, t[j].value, &sum))
        throw Error(ErrorCode::numerical_failure, "matrix entry overflows int64");
      ++j;
    }
    if (sum != 0) {
      m.row_index_.push_back(t[i].row);
      m.value_.push_back(sum);
      ++count[t[i].col + 1];
    }
    i = j;
  }
  for (int c = 0; c < cols; ++c) count[c + 1] += count[c];
  m.col_start_ = std::move(count);
  return m;
}

SparseIntMatrix SparseIntMatrix::from_columns(int rows, int cols, std::vector<std::int64_t> col_start,
                                              std::vector<int> row_index, std::vector<std::int64_t> value) {
  SparseIntMatrix m(rows, cols);
  const std::int64_t nnz = static_cast<std::int64_t>(row_index.size());
  if (static_cast<int>(col_start.size()) != cols + 1 || col_start.front() != 0 || col_start.back() != nnz ||
      static_cast<std::int64_t>(value.size()) != nnz)
    throw Error(ErrorCode::usage, "from_columns: inconsistent CSC arrays");
  for (int c = 0; c < cols; ++c) {
    if (col_start[c + 1] < col_start[c]) throw Error(ErrorCode::usage, "from_columns: column starts decrease");
    for (std::int64_t k = col_start[c]; k < col_start[c + 1]; ++k)
      if (row_index[k] < 0 || row_index[k] >= rows || value[k] == 0 ||
          (k > col_start[c] && row_index[k] <= row_index[k - 1]))
        throw Error(ErrorCode::usage, "from_columns: bad entry", "column " + std::to_string(c));
  }
  m.col_start_ = std::move(col_start);
  m.row_index_ = std::move(row_index);
  m.value_ = std::move(value);
  return m;
}

std::int64_t SparseIntMatrix::at(int r, int c) const {
  auto b = row_index_.begin() + col_start_[c], e = row_index_.begin() + col_start_[c + 1];
  auto it = std::lower_bound(b, e, r);
  return (it != e && *it == r) ? value_[it - row_index_.begin()] : 0;
}

std::vector<ExactInteger> SparseIntMatrix::multiply(const std::vector<ExactInteger>& x) const {
  if ((int)x.size() != cols_) throw Error(ErrorCode::usage, "vector length does not match matrix columns");
  std::vector<ExactInteger> y(rows_);
  for (int c = 0; c < cols_; ++c) {
    if (x[c] == 0) continue;
    for (std::int64_t k = col_start_[c]; k < col_start_[c + 1]; ++k) y[row_index_[k]] += x[c] * value_[k];
  }
  return y;
}

std::vector<std::int64_t> SparseIntMatrix::multiply(const std::vector<std::int64_t>& x) const {
  if ((int)x.size() != cols_) throw Error(ErrorCode::usage, "vector length does not match matrix columns");
  std::vector<std::int64_t> y(rows_, 0);
  for (int c = 0; c < cols_; ++c) {
    if (x[c] == 0) continue;
    for (std::int64_t k = col_start_[c]; k < col_start_[c + 1]; ++k) {
      std::int64_t p;
      if (!checked_mul(x[c], value_[k], &p) || !checked_add(y[row_index_[k]], p, &y[row_index_[k]]))
        throw Error(ErrorCode::numerical_failure, "sparse product overflows int64");
    }
  }
  return y;
}

SparseIntVector SparseIntMatrix::multiply(const SparseIntVector& x) const {
  std::vector<std::pair<int, ExactInteger>> terms;
  for (const auto& [c, xc] : x) {
    if (c < 0 || c >= cols_) throw Error(ErrorCode::usage, "sparse vector index out of range");
    for (std::int64_t k = col_start_[c]; k < col_start_[c + 1]; ++k)
      terms.emplace_back(row_index_[k], xc * value_[k]);
  }
  std::sort(terms.begin(), terms.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  SparseIntVector y;
  for (auto& [r, v] : terms) {
    if (!y.empty() && y.back().first == r)
      y.back().second += v;
    else
      y.emplace_back(r, std::move(v));
    // drop a completed zero before starting the next index
  }
  y.erase(std::remove_if(y.begin(), y.end(), [](const auto& p) { return p.second == 0; }), y.end());
  return y;
}

DenseIntMatrix SparseIntMatrix::to_dense(std::int64_t max_entries) const {
  if (std::int64_t(rows_) * cols_ > max_entries)
    throw Error(ErrorCode::usage, "matrix too large to make dense",
                std::to_string(rows_) + " x " + std::to_string(cols_));
  DenseIntMatrix d(rows_, cols_);
  for (int c = 0; c < cols_; ++c)
    for (std::int64_t k = col_start_[c]; k < col_start_[c + 1]; ++k) d(row_index_[k], c) = value_[k];
  return d;
}

DenseIntMatrix DenseIntMatrix::identity(int n) {
  DenseIntMatrix m(n, n);
  for (int i = 0; i < n; ++i) m(i, i) = 1;
  return m;
}

DenseIntMatrix DenseIntMatrix::from_rows(const std::vector<std::vector<std::int64_t>>& rows) {
  int r = static_cast<int>(rows.size());
  int c = r ? static_cast<int>(rows[0].size()) : 0;
  DenseIntMatrix m(r, c);
  for (int i = 0; i < r; ++i) {
    if ((int)rows[i].size() != c) throw Error(ErrorCode::usage, "ragged rows", "row " + std::to_string(i));
    for (int j = 0; j < c; ++j) m(i, j) = rows[i][j];
  }
  return m;
}

DenseIntMatrix DenseIntMatrix::from_int_matrix(const IntMatrix& m) {
  DenseIntMatrix d(static_cast<int>(m.rows()), static_cast<int>(m.cols()));
  for (int i = 0; i < d.rows(); ++i)
    for (int j = 0; j < d.cols(); ++j) d(i, j) = static_cast<long long>(m(i, j));
  return d;
}

std::vector<ExactInteger> DenseIntMatrix::column(int c) const {
  std::vector<ExactInteger> v(rows_);
  for (int r = 0; r < rows_; ++r) v[r] = (*this)(r, c);
  return v;
}

void DenseIntMatrix::set_column(int c, const std::vector<ExactInteger>& v) {
  if ((int)v.size() != rows_) throw Error(ErrorCode::usage, "column length mismatch");
  for (int r = 0; r < rows_; ++r) (*this)(r, c) = v[r];
}

DenseIntMatrix multiply(const DenseIntMatrix& a, const DenseIntMatrix& b) {
  if (a.cols() != b.rows()) throw Error(ErrorCode::usage, "matrix product shape mismatch");
  DenseIntMatrix p(a.rows(), b.cols());
  for (int i = 0; i < a.rows(); ++i)
    for (int k = 0; k < a.cols(); ++k) {
      if (a(i, k) == 0) continue;
      for (int j = 0; j < b.cols(); ++j) p(i, j) += a(i, k) * b(k, j);
    }
  return p;
}

namespace {
// Fraction-free (Bareiss) forward elimination with row pivoting on a copy. Returns the rank and,
// for square input, the determinant.
std::pair<int, ExactInteger> bareiss(DenseIntMatrix m) {
  const int R = m.rows(), C = m.cols();
  ExactInteger prev = 1;
  int sign = 1, rank = 0;
  for (int col = 0; col < C && rank < R; ++col) {
    int piv = -1;
    for (int r = rank; r < R; ++r)
      if (m(r, col) != 0) { piv = r; break; }
    if (piv < 0) continue;
    if (piv != rank) {
      for (int j = 0; j < C; ++j) std::swap(m(piv, j), m(rank, j));
      sign = -sign;
    }
    for (int r = rank + 1; r < R; ++r) {
      for (int j = col + 1; j < C; ++j) m(r, j) = (m(rank, col) * m(r, j) - m(r, col) * m(rank, j)) / prev;
      m(r, col) = 0;
    }
    prev = m(rank, col);
    ++rank;
  }
  ExactInteger det = 0;
  if (R == 0 && C == 0) det = 1;
  else if (R == C && rank == R) det = sign * m(R - 1, C - 1);
  return {rank, det};
}
}  // namespace

ExactInteger determinant(const DenseIntMatrix& a) {
  if (a.rows() != a.cols()) throw Error(ErrorCode::usage, "determinant of a non-square matrix");
  return bareiss(a).second;
}

int rank_over_rationals(const DenseIntMatrix& a) { return bareiss(a).first; }

ExactInteger exact_determinant(const IntMatrix& m) { return determinant(DenseIntMatrix::from_int_matrix(m)); }

IntMatrix symplectic_j(int g) {
  IntMatrix J = IntMatrix::Zero(2 * g, 2 * g);
  for (int i = 0; i < g; ++i) {
    J(i, g + i) = 1;
    J(g + i, i) = -1;
  }
  return J;
}

}  // namespace pm
