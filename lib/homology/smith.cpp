#include "homology/smith.hpp"
#include "core/large_buffer.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <string>
#include <tuple>

#include "core/error.hpp"

namespace pm {

// ---------------------------------------------------------------------------------------------
// Recording operations
// ---------------------------------------------------------------------------------------------
namespace {

void record_add(SmithForm& s, std::vector<ElementaryOperation>& ops, int target, int source,
                const ExactInteger& factor) {
  ElementaryOperation op;
  op.kind = ElementaryOperation::Kind::add_multiple;
  op.target = target;
  op.source = source;
  static const ExactInteger lo(std::numeric_limits<std::int64_t>::min());
  static const ExactInteger hi(std::numeric_limits<std::int64_t>::max());
  if (factor >= lo && factor <= hi) {
    op.factor = factor.convert_to<std::int64_t>();
  } else {
    op.big_factor = static_cast<int>(s.big_factors.size());
    s.big_factors.push_back(factor);
  }
  ops.push_back(op);
}

void record_add_small(std::vector<ElementaryOperation>& ops, int target, int source, std::int64_t factor) {
  ElementaryOperation op;
  op.kind = ElementaryOperation::Kind::add_multiple;
  op.target = target;
  op.source = source;
  op.factor = factor;
  ops.push_back(op);
}

void record_simple(std::vector<ElementaryOperation>& ops, ElementaryOperation::Kind kind, int target,
                   int source = 0) {
  ElementaryOperation op;
  op.kind = kind;
  op.target = target;
  op.source = source;
  ops.push_back(op);
}

void record_permutation(SmithForm& s, std::vector<ElementaryOperation>& ops, std::vector<int> perm) {
  ElementaryOperation op;
  op.kind = ElementaryOperation::Kind::permute;
  op.target = static_cast<int>(s.permutations.size());
  s.permutations.push_back(std::move(perm));
  ops.push_back(op);
}

ExactInteger factor_of(const SmithForm& s, const ElementaryOperation& op) {
  return op.big_factor >= 0 ? s.big_factors[op.big_factor] : ExactInteger(op.factor);
}

// ---------------------------------------------------------------------------------------------
// Dense Smith normal form (classic Euclidean algorithm) on block [offset.., offset..]
// ---------------------------------------------------------------------------------------------
// Runs on `a` in place, records every operation into s with indices shifted by `offset`, and
// appends the nonzero diagonal to s.diagonal.
void dense_smith_in_place(DenseIntMatrix& a, SmithForm& s, int offset) {
  const int R = a.rows(), C = a.cols();
  auto row_swap = [&](int i, int j) {
    if (i == j) return;
    for (int c = 0; c < C; ++c) std::swap(a(i, c), a(j, c));
    record_simple(s.row_ops, ElementaryOperation::Kind::swap, i + offset, j + offset);
  };
  auto col_swap = [&](int i, int j) {
    if (i == j) return;
    for (int r = 0; r < R; ++r) std::swap(a(r, i), a(r, j));
    record_simple(s.col_ops, ElementaryOperation::Kind::swap, i + offset, j + offset);
  };
  auto row_add = [&](int target, int source, const ExactInteger& f) {  // row target += f row source
    for (int c = 0; c < C; ++c)
      if (a(source, c) != 0) a(target, c) += f * a(source, c);
    record_add(s, s.row_ops, target + offset, source + offset, f);
  };
  auto col_add = [&](int target, int source, const ExactInteger& f) {
    for (int r = 0; r < R; ++r)
      if (a(r, source) != 0) a(r, target) += f * a(r, source);
    record_add(s, s.col_ops, target + offset, source + offset, f);
  };
  for (int t = 0; t < std::min(R, C); ++t) {
    // Smallest nonzero |entry| of the trailing block becomes the pivot.
    int pr = -1, pc = -1;
    for (int r = t; r < R; ++r)
      for (int c = t; c < C; ++c)
        if (a(r, c) != 0 && (pr < 0 || abs(a(r, c)) < abs(a(pr, pc)))) pr = r, pc = c;
    if (pr < 0) break;
    row_swap(t, pr);
    col_swap(t, pc);
    for (;;) {
      // Reduce column t and row t by division with remainder.
      for (int r = t + 1; r < R; ++r)
        if (a(r, t) != 0) {
          ExactInteger q = a(r, t) / a(t, t);  // truncating: |remainder| < |pivot|
          if (q != 0) row_add(r, t, -q);
        }
      for (int c = t + 1; c < C; ++c)
        if (a(t, c) != 0) {
          ExactInteger q = a(t, c) / a(t, t);
          if (q != 0) col_add(c, t, -q);
        }
      // A nonzero remainder is smaller than the pivot: it becomes the new pivot.
      int br = -1, bc = -1;
      for (int r = t + 1; r < R; ++r)
        if (a(r, t) != 0 && (br < 0 || abs(a(r, t)) < abs(a(br, t)))) br = r;
      for (int c = t + 1; c < C; ++c)
        if (a(t, c) != 0 && (bc < 0 || abs(a(t, c)) < abs(a(t, bc)))) bc = c;
      if (br >= 0 && (bc < 0 || abs(a(br, t)) <= abs(a(t, bc)))) {
        row_swap(t, br);
        continue;
      }
      if (bc >= 0) {
        col_swap(t, bc);
        continue;
      }
      // Row and column t are clear; restore divisibility of the trailing block.
      int bad = -1;
      for (int r = t + 1; r < R && bad < 0; ++r)
        for (int c = t + 1; c < C; ++c)
          if (a(r, c) % a(t, t) != 0) { bad = r; break; }
      if (bad < 0) break;
      row_add(t, bad, ExactInteger(1));
    }
    if (a(t, t) < 0) {
      for (int c = 0; c < C; ++c) a(t, c) = -a(t, c);
      record_simple(s.row_ops, ElementaryOperation::Kind::negate, t + offset);
    }
    s.diagonal.push_back(a(t, t));
  }
}

// ---------------------------------------------------------------------------------------------
// Sparse unit-pivot elimination
// ---------------------------------------------------------------------------------------------
// Entries live in a pool; each active row and column keeps a list of entry ids. An id stays in a
// line's list for as long as the entry belongs to that line, except that lists of eliminated
// lines are never read again (so ids may go stale there). Dead entries have value 0 and are
// skipped (and dropped when a pivot line is compacted).
class SparseEliminator {
 public:
  SparseEliminator(const SparseIntMatrix& a, SmithForm& s) : s_(s), m_(a.rows()), n_(a.cols()) {
    row_list_.resize(m_);
    col_list_.resize(n_);
    row_count_.assign(m_, 0);
    col_count_.assign(n_, 0);
    row_done_.assign(m_, 0);
    col_done_.assign(n_, 0);
    row_queued_.assign(m_, -1);
    col_queued_.assign(n_, -1);
    ent_row_.reserve(a.nnz());
    ent_col_.reserve(a.nnz());
    ent_val_.reserve(a.nnz());
    for (int c = 0; c < n_; ++c)
      for (std::int64_t k = a.col_start(c); k < a.col_start(c + 1); ++k) {
        int id = static_cast<int>(ent_val_.size());
        int r = a.row_index(k);
        ent_row_.push_back(r);
        ent_col_.push_back(c);
        ent_val_.push_back(a.value(k));
        row_list_[r].push_back(id);
        col_list_[c].push_back(id);
        ++row_count_[r];
        ++col_count_[c];
      }
    for (int r = 0; r < m_; ++r) push(kRow, r);
    for (int c = 0; c < n_; ++c) push(kCol, c);
  }

  void run() {
    while (queued_items_ > 0) {
      // Bucket queue: the lowest nonempty count, first in first out within it.
      while (bucket_head_[lowest_bucket_] == buckets_[lowest_bucket_].size()) {
        buckets_[lowest_bucket_].clear();
        bucket_head_[lowest_bucket_] = 0;
        ++lowest_bucket_;
      }
      const int count = lowest_bucket_;
      const auto [kind, line] = buckets_[count][bucket_head_[count]++];
      --queued_items_;
      int& queued = kind == kRow ? row_queued_[line] : col_queued_[line];
      if (queued == count) queued = -1;
      if (kind == kRow ? (row_done_[line] || row_count_[line] != count)
                       : (col_done_[line] || col_count_[line] != count))
        continue;  // stale
      // In this line, the unit entry whose crossing line is shortest.
      auto& list = kind == kRow ? row_list_[line] : col_list_[line];
      compact(list, kind, line);
      int best = -1, best_cross = 0;
      for (int id : list) {
        if (ent_val_[id] != 1 && ent_val_[id] != -1) continue;
        int cross = kind == kRow ? col_count_[ent_col_[id]] : row_count_[ent_row_[id]];
        int cross_index = kind == kRow ? ent_col_[id] : ent_row_[id];
        int best_index = best < 0 ? 0 : (kind == kRow ? ent_col_[best] : ent_row_[best]);
        if (best < 0 || cross < best_cross || (cross == best_cross && cross_index < best_index))
          best = id, best_cross = cross;
      }
      if (best < 0) continue;  // no unit here; re-queued if the line changes
      pivot(best);
    }
  }

  /// Pivots (row, col, value) in elimination order.
  std::vector<std::tuple<int, int, std::int64_t>> pivots;

  int rows() const { return m_; }
  int cols() const { return n_; }
  bool row_done(int r) const { return row_done_[r]; }
  bool col_done(int c) const { return col_done_[c]; }
  int row_count(int r) const { return row_count_[r]; }
  int col_count(int c) const { return col_count_[c]; }
  /// Remaining nonzero entries (row, col, value).
  std::vector<IntTriplet> remaining() const {
    std::vector<IntTriplet> out;
    for (std::size_t id = 0; id < ent_val_.size(); ++id)
      if (ent_val_[id] != 0) out.push_back({ent_row_[id], ent_col_[id], ent_val_[id]});
    return out;
  }

 private:
  static constexpr int kRow = 0, kCol = 1;

  // Queues a line at its current count, unless it is already queued at that count.
  void push(int kind, int line) {
    int count = kind == kRow ? row_count_[line] : col_count_[line];
    int& queued = kind == kRow ? row_queued_[line] : col_queued_[line];
    if (count > 0 && queued != count) {
      if (count >= static_cast<int>(buckets_.size())) {
        buckets_.resize(count + 1);
        bucket_head_.resize(count + 1, 0);
      }
      buckets_[count].emplace_back(kind, line);
      lowest_bucket_ = std::min(lowest_bucket_, count);
      ++queued_items_;
      queued = count;
    }
  }

  bool belongs(int id, int kind, int line) const {
    return ent_val_[id] != 0 && (kind == kRow ? ent_row_[id] == line : ent_col_[id] == line);
  }

  void compact(std::vector<int>& list, int kind, int line) {
    list.erase(std::remove_if(list.begin(), list.end(), [&](int id) { return !belongs(id, kind, line); }),
               list.end());
  }

  /// The live entry (r, c), or -1. Scans the shorter of the two lists.
  int find(int r, int c) const {
    if (row_list_[r].size() <= col_list_[c].size()) {
      for (int id : row_list_[r])
        if (ent_val_[id] != 0 && ent_row_[id] == r && ent_col_[id] == c) return id;
    } else {
      for (int id : col_list_[c])
        if (ent_val_[id] != 0 && ent_row_[id] == r && ent_col_[id] == c) return id;
    }
    return -1;
  }

  void pivot(int pid) {
    const int p = ent_row_[pid], q = ent_col_[pid];
    const std::int64_t a = ent_val_[pid];  // +-1, so 1/a = a
    compact(row_list_[p], kRow, p);
    compact(col_list_[q], kCol, q);
    col_others_.clear();
    row_others_.clear();
    for (int id : col_list_[q])
      if (id != pid) col_others_.push_back(id);
    for (int id : row_list_[p])
      if (id != pid) row_others_.push_back(id);
    // Schur complement A_ij -= A_iq A_pj / a, all overflow-checked before anything changes.
    updates_.clear();
    for (int ci : col_others_) {
      const int i = ent_row_[ci];
      const std::int64_t b = ent_val_[ci];
      for (int rj : row_others_) {
        const int j = ent_col_[rj];
        std::int64_t prod, delta, now;
        if (!checked_mul(b, ent_val_[rj], &prod) || !checked_mul(prod, -a, &delta)) return;
        int id = find(i, j);
        now = id >= 0 ? ent_val_[id] : 0;
        if (!checked_add(now, delta, &now)) return;
        updates_.push_back({i, j, id, now});
      }
    }
    for (int ci : col_others_)
      if (ent_val_[ci] == std::numeric_limits<std::int64_t>::min()) return;
    for (int rj : row_others_)
      if (ent_val_[rj] == std::numeric_limits<std::int64_t>::min()) return;

    // U: row i -= (A_iq / a) row p;  V: col j -= (A_pj / a) col q.
    for (int ci : col_others_) record_add_small(s_.row_ops, ent_row_[ci], p, -ent_val_[ci] * a);
    for (int rj : row_others_) record_add_small(s_.col_ops, ent_col_[rj], q, -ent_val_[rj] * a);
    pivots.emplace_back(p, q, a);

    // Kill row p and column q (their ids become reusable for fill in this step).
    auto kill = [&](int id) {
      ent_val_[id] = 0;
      --row_count_[ent_row_[id]];
      --col_count_[ent_col_[id]];
    };
    kill(pid);
    for (int ci : col_others_) kill(ci);
    for (int rj : row_others_) kill(rj);
    row_done_[p] = 1;
    col_done_[q] = 1;

    // Apply. Fill (i, j) reuses the dead entry (i, q) when row p had one other entry (it is
    // already in row i's list), or (p, j) when column q had one (already in column j's list).
    const bool reuse_col_entries = row_others_.size() == 1;
    const bool reuse_row_entries = !reuse_col_entries && col_others_.size() == 1;
    std::size_t k = 0;
    for (int ci : col_others_) {
      for (int rj : row_others_) {
        const Update& u = updates_[k++];
        if (u.id >= 0) {
          if (u.value == 0) {
            ent_val_[u.id] = 0;
            --row_count_[u.i];
            --col_count_[u.j];
          } else {
            ent_val_[u.id] = u.value;
          }
          continue;
        }
        if (u.value == 0) continue;
        int id;
        if (reuse_col_entries) {
          id = ci;
          ent_col_[id] = u.j;
          col_list_[u.j].push_back(id);
        } else if (reuse_row_entries) {
          id = rj;
          ent_row_[id] = u.i;
          row_list_[u.i].push_back(id);
        } else {
          id = static_cast<int>(ent_val_.size());
          ent_row_.push_back(u.i);
          ent_col_.push_back(u.j);
          ent_val_.push_back(0);
          row_list_[u.i].push_back(id);
          col_list_[u.j].push_back(id);
        }
        ent_row_[id] = u.i;
        ent_col_[id] = u.j;
        ent_val_[id] = u.value;
        ++row_count_[u.i];
        ++col_count_[u.j];
      }
    }
    // Reuse never changes the row of a column-q entry nor the column of a row-p entry.
    for (int ci : col_others_) push(kRow, ent_row_[ci]);
    for (int rj : row_others_) push(kCol, ent_col_[rj]);
  }

  struct Update {
    int i, j, id;
    std::int64_t value;
  };

  SmithForm& s_;
  int m_, n_;
  std::vector<int> ent_row_, ent_col_;
  std::vector<std::int64_t> ent_val_;
  std::vector<std::vector<int>> row_list_, col_list_;
  std::vector<int> row_count_, col_count_;
  std::vector<char> row_done_, col_done_;
  std::vector<int> row_queued_, col_queued_;  // count a line is queued at, or -1
  // Queued lines by count: buckets_[c] holds (kind, line) pairs pushed at count c, in push order;
  // entries before bucket_head_[c] were popped. No nonempty bucket lies below lowest_bucket_.
  std::vector<std::vector<std::pair<int, int>>> buckets_;
  std::vector<std::size_t> bucket_head_;
  int lowest_bucket_ = 0;
  std::size_t queued_items_ = 0;
  std::vector<int> col_others_, row_others_;
  std::vector<Update> updates_;
};

// ---------------------------------------------------------------------------------------------
// Fill-free phase: singleton pivots and zero column combinations on the unchanged input
// ---------------------------------------------------------------------------------------------
// The matrix is held once in CSC (the input) and once in CSR (positions into the CSC), flat.
// A line is live until it is eliminated; the current matrix is always diag(pivots) ⊕ (the input
// restricted to live rows × live columns), because every step below is fill-free: a pivot on a
// singleton row or column (only the other line's entries are cleared), or the zeroing of one
// column by a ±1 combination of live columns that sums to zero (proofs/homology.md, Lemma E4).
// So values are never written and a line's live entries are found by scanning its static list.
class FillFreePeeler {
 public:
  /// Records its operations into *record unless record is null.
  FillFreePeeler(const SparseIntMatrix& a, SmithForm* record)
      : a_(a), record_(record), m_(a.rows()), n_(a.cols()) {
    if (a.nnz() > std::numeric_limits<int>::max())
      throw Error(ErrorCode::count_too_large, "Smith normal form: more than 2^31-1 nonzero entries");
    row_count_ = large_vector<int>(m_, 0);
    col_count_ = large_vector<int>(n_);
    for (int c = 0; c < n_; ++c) {
      col_count_[c] = static_cast<int>(a.col_start(c + 1) - a.col_start(c));
      for (std::int64_t k = a.col_start(c); k < a.col_start(c + 1); ++k) ++row_count_[a.row_index(k)];
    }
    row_start_ = large_vector<int>(std::size_t(m_) + 1);  // nnz <= INT_MAX: int offsets
    row_start_[0] = 0;
    for (int r = 0; r < m_; ++r) row_start_[r + 1] = row_start_[r] + row_count_[r];
    row_col_ = large_vector<int>(a.nnz());
    row_pos_ = large_vector<int>(a.nnz());
    for (int c = 0; c < n_; ++c)  // row_start_[r] runs to the end of row r, then moves up one
      for (std::int64_t k = a.col_start(c); k < a.col_start(c + 1); ++k) {
        const int t = row_start_[a.row_index(k)]++;
        row_col_[t] = c;
        row_pos_[t] = static_cast<int>(k);
      }
    for (int r = m_; r > 0; --r) row_start_[r] = row_start_[r - 1];
    row_start_[0] = 0;
    row_state_ = large_vector<char>(m_, kLive);
    col_state_ = large_vector<char>(n_, kLive);
    if (record_) pivots.reserve(std::min(m_, n_));
  }

  /// Peels singletons; when none is left, zeroes one column of every closed ±1 block and peels
  /// again, until neither applies (at most kMaxRounds zeroing rounds).
  void run() {
    // a line is queued when its count reaches 1, which happens at most once
    reserve_large(row_queue_, m_);
    reserve_large(col_queue_, n_);
    for (int r = 0; r < m_; ++r)
      if (row_count_[r] == 1) row_queue_.push_back(r);
    for (int c = 0; c < n_; ++c)
      if (col_count_[c] == 1) col_queue_.push_back(c);
    for (int round = 0;; ++round) {
      peel();
      if (round == kMaxRounds || !zero_closed_blocks()) break;
    }
  }

  std::vector<std::tuple<int, int, std::int64_t>> pivots;  ///< (row, col, ±1) in elimination order, if recording
  int num_pivots = 0;

  bool row_pivot(int r) const { return row_state_[r] == kPivot; }
  bool col_pivot(int c) const { return col_state_[c] == kPivot; }
  /// The entries of live rows × live columns (the input's values), column by column.
  std::vector<IntTriplet> remaining() const {
    std::vector<IntTriplet> out;
    for (int c = 0; c < n_; ++c) {
      if (col_state_[c] != kLive || col_count_[c] == 0) continue;
      for (std::int64_t k = a_.col_start(c); k < a_.col_start(c + 1); ++k)
        if (row_state_[a_.row_index(k)] == kLive) out.push_back({a_.row_index(k), c, a_.value(k)});
    }
    return out;
  }

 private:
  static constexpr char kLive = 0, kPivot = 1, kZeroed = 2;  // kZeroed: a column made zero
  static constexpr int kRow = 0, kCol = 1, kMaxRounds = 8;
  void push(int kind, int line) { (kind == kRow ? row_queue_ : col_queue_).push_back(line); }

  // Serves the singleton rows first in first out, then the columns, until both queues are done.
  void peel() {
    while (row_head_ < row_queue_.size() || col_head_ < col_queue_.size()) {
      for (; row_head_ < row_queue_.size(); ++row_head_) {
        const int line = row_queue_[row_head_];
        if (row_state_[line] != kLive || row_count_[line] != 1) continue;
        int t = row_start_[line];
        while (col_state_[row_col_[t]] != kLive) ++t;
        pivot_singleton_row(line, row_col_[t], a_.value(row_pos_[t]));
      }
      for (; col_head_ < col_queue_.size(); ++col_head_) {
        const int line = col_queue_[col_head_];
        if (col_state_[line] != kLive || col_count_[line] != 1) continue;
        std::int64_t k = a_.col_start(line);
        while (row_state_[a_.row_index(k)] != kLive) ++k;
        pivot_singleton_col(a_.row_index(k), line, a_.value(k));
      }
    }
  }

  // Row p's only live entry is a = a_pq: R_i -= a_iq a R_p clears column q; nothing else changes.
  void pivot_singleton_row(int p, int q, std::int64_t a) {
    if (a != 1 && a != -1) return;  // a non-unit singleton stays for the dense phase
    for (std::int64_t k = a_.col_start(q); k < a_.col_start(q + 1); ++k)
      if (a_.value(k) == std::numeric_limits<std::int64_t>::min()) return;  // -value would overflow
    for (std::int64_t k = a_.col_start(q); k < a_.col_start(q + 1); ++k) {
      const int i = a_.row_index(k);
      if (i == p || row_state_[i] != kLive) continue;
      if (record_) record_add_small(record_->row_ops, i, p, -a_.value(k) * a);
      if (--row_count_[i] == 1) push(kRow, i);
    }
    row_state_[p] = col_state_[q] = kPivot;
    ++num_pivots;
    if (record_) pivots.emplace_back(p, q, a);
  }

  // Column q's only live entry is a = a_pq: C_j -= a_pj a C_q clears row p.
  void pivot_singleton_col(int p, int q, std::int64_t a) {
    if (a != 1 && a != -1) return;
    for (int t = row_start_[p]; t < row_start_[p + 1]; ++t)
      if (a_.value(row_pos_[t]) == std::numeric_limits<std::int64_t>::min()) return;
    for (int t = row_start_[p]; t < row_start_[p + 1]; ++t) {
      const int j = row_col_[t];
      if (j == q || col_state_[j] != kLive) continue;
      if (record_) record_add_small(record_->col_ops, j, q, -a_.value(row_pos_[t]) * a);
      if (--col_count_[j] == 1) push(kCol, j);
    }
    row_state_[p] = col_state_[q] = kPivot;
    ++num_pivots;
    if (record_) pivots.emplace_back(p, q, a);
  }

  // The other live entry (column, value) of a live row with exactly two, one of them in column f.
  std::pair<int, std::int64_t> other_entry(int i, int f) const {
    for (int t = row_start_[i]; t < row_start_[i + 1]; ++t) {
      const int g = row_col_[t];
      if (g != f && col_state_[g] == kLive) return {g, a_.value(row_pos_[t])};
    }
    return {-1, 0};
  }

  // Closed blocks: sets S of live columns, connected through live rows, such that every live row
  // meeting S has exactly two live entries, both ±1, and signs ε (ε = 1 on the first column r)
  // make Σ_{f∈S} ε_f C_f = 0. Then C_r += Σ_{f≠r} ε_f C_f makes column r zero (Lemma E4), and its
  // rows lose an entry, which restarts the peeling. Returns whether any column was zeroed.
  bool zero_closed_blocks() {
    if (sign_.empty()) sign_ = large_vector<signed char>(n_, 0);
    reserve_large(block_, n_);
    std::fill(sign_.begin(), sign_.end(), 0);
    bool progress = false;
    for (int r = 0; r < n_; ++r) {
      if (col_state_[r] != kLive || col_count_[r] == 0 || sign_[r] != 0) continue;
      block_.assign(1, r);
      sign_[r] = 1;
      bool closed = true;
      for (std::size_t b = 0; b < block_.size(); ++b) {
        const int f = block_[b];
        for (std::int64_t k = a_.col_start(f); k < a_.col_start(f + 1); ++k) {
          const int i = a_.row_index(k);
          if (row_state_[i] != kLive) continue;
          const std::int64_t aif = a_.value(k);
          if (row_count_[i] != 2 || (aif != 1 && aif != -1)) {
            closed = false;
            continue;
          }
          const auto [g, aig] = other_entry(i, f);
          if (aig != 1 && aig != -1) {
            closed = false;
            continue;
          }
          const signed char want = static_cast<signed char>(-sign_[f] * aif * aig);  // ε_f a_if + ε_g a_ig = 0
          if (sign_[g] == 0) {
            sign_[g] = want;
            block_.push_back(g);
          } else if (sign_[g] != want) {
            closed = false;
          }
        }
      }
      if (!closed) continue;
      if (record_)
        for (std::size_t b = 1; b < block_.size(); ++b) record_add_small(record_->col_ops, r, block_[b], sign_[block_[b]]);
      col_state_[r] = kZeroed;
      for (std::int64_t k = a_.col_start(r); k < a_.col_start(r + 1); ++k) {
        const int i = a_.row_index(k);
        if (row_state_[i] == kLive && --row_count_[i] == 1) push(kRow, i);
      }
      progress = true;
    }
    return progress;
  }

  const SparseIntMatrix& a_;
  SmithForm* record_;
  int m_, n_;
  std::vector<int> row_start_;  // CSR of the input: row r is row_start_[r] .. row_start_[r+1]-1
  std::vector<int> row_col_, row_pos_;    // column and CSC position of each CSR entry
  std::vector<int> row_count_, col_count_;  // live entries of each live line
  std::vector<char> row_state_, col_state_;
  std::vector<int> row_queue_, col_queue_;  // lines that became singletons, first in first out
  std::size_t row_head_ = 0, col_head_ = 0;
  std::vector<signed char> sign_;  // ε of zero_closed_blocks (0: not reached this round)
  std::vector<int> block_;
};

/// The distinct rows and columns of `entries`, increasing, and the position of a line in such a list.
struct LeftoverLines {
  std::vector<int> rows, cols;
  explicit LeftoverLines(const std::vector<IntTriplet>& entries) {
    for (const auto& t : entries) rows.push_back(t.row), cols.push_back(t.col);
    for (auto* lines : {&rows, &cols}) {
      std::sort(lines->begin(), lines->end());
      lines->erase(std::unique(lines->begin(), lines->end()), lines->end());
    }
  }
  static int local(const std::vector<int>& lines, int x) {
    return static_cast<int>(std::lower_bound(lines.begin(), lines.end(), x) - lines.begin());
  }
};

/// Unit pivots of the sparse phase: the fill-free phase, then Markowitz elimination with fill on
/// what it leaves (compacted to its nonzero lines). Pivots are in elimination order; `remaining`
/// are the nonzero entries left (original indices).
struct UnitElimination {
  int num_pivots = 0;
  std::vector<std::tuple<int, int, std::int64_t>> pivots;  // only when recording
  std::vector<char> row_pivot, col_pivot;                  // only when recording
  std::vector<IntTriplet> remaining;
};

UnitElimination eliminate_unit_pivots(const SparseIntMatrix& a, SmithForm* record) {
  UnitElimination out;
  std::vector<IntTriplet> rest;
  {
    FillFreePeeler peeler(a, record);
    peeler.run();
    out.num_pivots = peeler.num_pivots;
    out.pivots = std::move(peeler.pivots);
    if (record) {
      out.row_pivot.resize(a.rows());
      out.col_pivot.resize(a.cols());
      for (int r = 0; r < a.rows(); ++r) out.row_pivot[r] = peeler.row_pivot(r);
      for (int c = 0; c < a.cols(); ++c) out.col_pivot[c] = peeler.col_pivot(c);
    }
    rest = peeler.remaining();
  }
  if (rest.empty()) return out;
  // Compact the leftover lines (increasing original index) and eliminate with fill.
  const LeftoverLines lines(rest);
  const std::vector<int>&rows = lines.rows, &cols = lines.cols;
  for (auto& t : rest) t.row = LeftoverLines::local(rows, t.row), t.col = LeftoverLines::local(cols, t.col);
  const SparseIntMatrix block =
      SparseIntMatrix::from_triplets(static_cast<int>(rows.size()), static_cast<int>(cols.size()), std::move(rest));
  SmithForm ops;
  SparseEliminator elim(block, ops);
  elim.run();
  if (record) {
    for (ElementaryOperation op : ops.row_ops) {
      op.target = rows[op.target], op.source = rows[op.source];
      record->row_ops.push_back(op);
    }
    for (ElementaryOperation op : ops.col_ops) {
      op.target = cols[op.target], op.source = cols[op.source];
      record->col_ops.push_back(op);
    }
  }
  out.num_pivots += static_cast<int>(elim.pivots.size());
  if (record)
    for (auto [p, q, v] : elim.pivots) {
      out.pivots.emplace_back(rows[p], cols[q], v);
      out.row_pivot[rows[p]] = out.col_pivot[cols[q]] = 1;
    }
  for (const auto& t : elim.remaining()) out.remaining.push_back({rows[t.row], cols[t.col], t.value});
  return out;
}

// ---------------------------------------------------------------------------------------------
// Applying operations to vectors
// ---------------------------------------------------------------------------------------------
using Kind = ElementaryOperation::Kind;

void permute_forward(std::vector<ExactInteger>& x, const std::vector<int>& p) {  // y[k] = x[p[k]]
  std::vector<ExactInteger> y(x.size());
  for (std::size_t k = 0; k < p.size(); ++k) y[k] = std::move(x[p[k]]);
  x = std::move(y);
}
void permute_backward(std::vector<ExactInteger>& x, const std::vector<int>& p) {  // y[p[k]] = x[k]
  std::vector<ExactInteger> y(x.size());
  for (std::size_t k = 0; k < p.size(); ++k) y[p[k]] = std::move(x[k]);
  x = std::move(y);
}

void check_length(const std::vector<ExactInteger>& x, int n) {
  if ((int)x.size() != n) throw Error(ErrorCode::usage, "vector length does not match the Smith form");
}

std::vector<std::int64_t> to_int64_vector(const std::vector<ExactInteger>& x) {
  std::vector<std::int64_t> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = to_int64_checked(x[i], "transformed vector");
  return y;
}
std::vector<ExactInteger> to_exact_vector(const std::vector<std::int64_t>& x) {
  return std::vector<ExactInteger>(x.begin(), x.end());
}

}  // namespace

std::vector<ExactInteger> SmithForm::nontrivial_invariant_factors() const {
  std::vector<ExactInteger> out;
  for (const auto& d : diagonal)
    if (d > 1) out.push_back(d);
  return out;
}

// U x = R_N ... R_1 x: each row operation acts on x as on a column of A.
std::vector<ExactInteger> SmithForm::apply_U(std::vector<ExactInteger> x) const {
  check_length(x, rows);
  for (const auto& op : row_ops) switch (op.kind) {
      case Kind::swap: std::swap(x[op.target], x[op.source]); break;
      case Kind::negate: x[op.target] = -x[op.target]; break;
      case Kind::add_multiple:
        if (x[op.source] != 0) x[op.target] += factor_of(*this, op) * x[op.source];
        break;
      case Kind::permute: permute_forward(x, permutations[op.target]); break;
    }
  return x;
}

std::vector<ExactInteger> SmithForm::apply_U_inverse(std::vector<ExactInteger> x) const {
  check_length(x, rows);
  for (auto it = row_ops.rbegin(); it != row_ops.rend(); ++it) {
    const auto& op = *it;
    switch (op.kind) {
      case Kind::swap: std::swap(x[op.target], x[op.source]); break;
      case Kind::negate: x[op.target] = -x[op.target]; break;
      case Kind::add_multiple:
        if (x[op.source] != 0) x[op.target] -= factor_of(*this, op) * x[op.source];
        break;
      case Kind::permute: permute_backward(x, permutations[op.target]); break;
    }
  }
  return x;
}

// V x = C_1 (C_2 (... C_M x)). The column operation "col t += f col s" is A -> A (I + f e_s e_t^T),
// whose matrix sends x to x + f x_t e_s; "new col k = old col p[k]" is P e_k = e_{p[k]}.
std::vector<ExactInteger> SmithForm::apply_V(std::vector<ExactInteger> x) const {
  check_length(x, cols);
  for (auto it = col_ops.rbegin(); it != col_ops.rend(); ++it) {
    const auto& op = *it;
    switch (op.kind) {
      case Kind::swap: std::swap(x[op.target], x[op.source]); break;
      case Kind::negate: x[op.target] = -x[op.target]; break;
      case Kind::add_multiple:
        if (x[op.target] != 0) x[op.source] += factor_of(*this, op) * x[op.target];
        break;
      case Kind::permute: permute_backward(x, permutations[op.target]); break;
    }
  }
  return x;
}

std::vector<ExactInteger> SmithForm::apply_V_inverse(std::vector<ExactInteger> x) const {
  check_length(x, cols);
  for (const auto& op : col_ops) switch (op.kind) {
      case Kind::swap: std::swap(x[op.target], x[op.source]); break;
      case Kind::negate: x[op.target] = -x[op.target]; break;
      case Kind::add_multiple:
        if (x[op.target] != 0) x[op.source] -= factor_of(*this, op) * x[op.target];
        break;
      case Kind::permute: permute_forward(x, permutations[op.target]); break;
    }
  return x;
}

std::vector<std::int64_t> SmithForm::apply_U(const std::vector<std::int64_t>& x) const {
  return to_int64_vector(apply_U(to_exact_vector(x)));
}
std::vector<std::int64_t> SmithForm::apply_U_inverse(const std::vector<std::int64_t>& x) const {
  return to_int64_vector(apply_U_inverse(to_exact_vector(x)));
}
std::vector<std::int64_t> SmithForm::apply_V(const std::vector<std::int64_t>& x) const {
  return to_int64_vector(apply_V(to_exact_vector(x)));
}
std::vector<std::int64_t> SmithForm::apply_V_inverse(const std::vector<std::int64_t>& x) const {
  return to_int64_vector(apply_V_inverse(to_exact_vector(x)));
}

namespace {
template <class F>
DenseIntMatrix apply_to_columns(const DenseIntMatrix& m, int expected_rows, F f) {
  if (m.rows() != expected_rows) throw Error(ErrorCode::usage, "matrix rows do not match the Smith form");
  DenseIntMatrix out(m.rows(), m.cols());
  for (int c = 0; c < m.cols(); ++c) out.set_column(c, f(m.column(c)));
  return out;
}
}  // namespace

DenseIntMatrix SmithForm::apply_U(const DenseIntMatrix& m) const {
  return apply_to_columns(m, rows, [&](std::vector<ExactInteger> v) { return apply_U(std::move(v)); });
}
DenseIntMatrix SmithForm::apply_U_inverse(const DenseIntMatrix& m) const {
  return apply_to_columns(m, rows, [&](std::vector<ExactInteger> v) { return apply_U_inverse(std::move(v)); });
}
DenseIntMatrix SmithForm::apply_V(const DenseIntMatrix& m) const {
  return apply_to_columns(m, cols, [&](std::vector<ExactInteger> v) { return apply_V(std::move(v)); });
}
DenseIntMatrix SmithForm::apply_V_inverse(const DenseIntMatrix& m) const {
  return apply_to_columns(m, cols, [&](std::vector<ExactInteger> v) { return apply_V_inverse(std::move(v)); });
}

// U^{-1} = R_1^{-1} R_2^{-1} ... R_N^{-1} = I * R_1^{-1} * ... * R_N^{-1}: replay the row
// operations' inverses, in recorded order, as column operations on I. The inverse of "row t +=
// f row s" acts on the right as "col s -= f col t"; swaps and negations act the same; the inverse
// of "new row k = old row p[k]" acts on the right as "new col k = old col p[k]".
// A backward pass first marks which columns the wanted ones depend on.
std::vector<SparseIntVector> SmithForm::U_inverse_columns(int first) const {
  if (first < 0 || first > rows) throw Error(ErrorCode::usage, "U_inverse_columns: first out of range");
  // needed[k] at step i: column k (between ops i-1 and i) influences a wanted final column.
  std::vector<char> needed(rows, 0);
  for (int k = first; k < rows; ++k) needed[k] = 1;
  std::vector<char> skip(row_ops.size(), 0);
  for (std::size_t i = row_ops.size(); i-- > 0;) {
    const auto& op = row_ops[i];
    switch (op.kind) {
      case Kind::swap: std::swap(needed[op.target], needed[op.source]); break;
      case Kind::negate: skip[i] = !needed[op.target]; break;
      case Kind::add_multiple:  // col source -= f col target
        if (needed[op.source]) needed[op.target] = 1;
        else skip[i] = 1;
        break;
      case Kind::permute: {  // new col k = old col p[k]
        const auto& p = permutations[op.target];
        std::vector<char> before(rows, 0);
        for (int k = 0; k < rows; ++k) before[p[k]] = needed[k];
        needed = std::move(before);
        break;
      }
    }
  }
  // Forward pass on sparse columns; slot[k] = storage of current column k (or -1 if not kept).
  std::vector<int> slot(rows, -1);
  std::vector<SparseIntVector> store;
  for (int k = 0; k < rows; ++k)
    if (needed[k]) {
      slot[k] = static_cast<int>(store.size());
      store.push_back({{k, ExactInteger(1)}});
    }
  auto axpy = [](SparseIntVector& y, const ExactInteger& f, const SparseIntVector& x) {  // y += f x
    SparseIntVector out;
    out.reserve(y.size() + x.size());
    std::size_t a = 0, b = 0;
    while (a < y.size() || b < x.size()) {
      if (b == x.size() || (a < y.size() && y[a].first < x[b].first)) {
        out.push_back(std::move(y[a++]));
      } else if (a == y.size() || x[b].first < y[a].first) {
        out.emplace_back(x[b].first, f * x[b].second);
        ++b;
      } else {
        ExactInteger v = y[a].second + f * x[b].second;
        if (v != 0) out.emplace_back(y[a].first, std::move(v));
        ++a, ++b;
      }
    }
    y = std::move(out);
  };
  for (std::size_t i = 0; i < row_ops.size(); ++i) {
    if (skip[i]) continue;
    const auto& op = row_ops[i];
    switch (op.kind) {
      case Kind::swap: std::swap(slot[op.target], slot[op.source]); break;
      case Kind::negate:
        for (auto& e : store[slot[op.target]]) e.second = -e.second;
        break;
      case Kind::add_multiple:
        axpy(store[slot[op.source]], -factor_of(*this, op), store[slot[op.target]]);
        break;
      case Kind::permute: {
        const auto& p = permutations[op.target];
        std::vector<int> next(rows);
        for (int k = 0; k < rows; ++k) next[k] = slot[p[k]];
        slot = std::move(next);
        break;
      }
    }
  }
  std::vector<SparseIntVector> out;
  out.reserve(rows - first);
  for (int k = first; k < rows; ++k) out.push_back(std::move(store[slot[k]]));
  return out;
}

DenseIntMatrix SmithForm::materialize_U(int max_dimension) const {
  if (rows > max_dimension)
    throw Error(ErrorCode::usage, "materialize_U: matrix too large", std::to_string(rows) + " rows");
  return apply_U(DenseIntMatrix::identity(rows));
}

DenseIntMatrix SmithForm::materialize_V(int max_dimension) const {
  if (cols > max_dimension)
    throw Error(ErrorCode::usage, "materialize_V: matrix too large", std::to_string(cols) + " columns");
  return apply_V(DenseIntMatrix::identity(cols));
}

DenseIntMatrix SmithForm::materialize_D(int max_dimension) const {
  if (rows > max_dimension || cols > max_dimension)
    throw Error(ErrorCode::usage, "materialize_D: matrix too large");
  DenseIntMatrix d(rows, cols);
  for (int i = 0; i < rank(); ++i) d(i, i) = diagonal[i];
  return d;
}

SmithForm dense_smith_form(const DenseIntMatrix& a) {
  SmithForm s;
  s.rows = a.rows();
  s.cols = a.cols();
  s.dense_block_rows = a.rows();
  s.dense_block_cols = a.cols();
  DenseIntMatrix work = a;
  dense_smith_in_place(work, s, 0);
  return s;
}

namespace {

void check_dense_block(int block_rows, int block_cols, std::int64_t max_dense_entries) {
  if (std::int64_t(block_rows) * block_cols > max_dense_entries)
    throw Error(ErrorCode::numerical_failure,
                "Smith normal form: the block left after unit-pivot elimination is too large for the "
                "dense routine",
                std::to_string(block_rows) + " x " + std::to_string(block_cols));
}

}  // namespace

SmithForm compute_smith_form(const SparseIntMatrix& a, std::int64_t max_dense_entries) {
  SmithForm s;
  s.rows = a.rows();
  s.cols = a.cols();
  UnitElimination elim = eliminate_unit_pivots(a, &s);
  const int k = static_cast<int>(elim.pivots.size());
  s.num_unit_pivots = k;
  // Make every pivot +1: negate its row.
  for (auto [p, q, v] : elim.pivots)
    if (v < 0) record_simple(s.row_ops, Kind::negate, p);
  // Order: pivots, then lines of the remaining nonzero block, then the remaining zero lines.
  std::vector<char> row_in_block(s.rows, 0), col_in_block(s.cols, 0);
  for (const auto& t : elim.remaining) row_in_block[t.row] = col_in_block[t.col] = 1;
  std::vector<int> row_perm, col_perm;
  row_perm.reserve(s.rows);
  col_perm.reserve(s.cols);
  for (auto [p, q, v] : elim.pivots) {
    row_perm.push_back(p);
    col_perm.push_back(q);
  }
  for (int r = 0; r < s.rows; ++r)
    if (row_in_block[r]) row_perm.push_back(r);
  for (int c = 0; c < s.cols; ++c)
    if (col_in_block[c]) col_perm.push_back(c);
  const int block_rows = static_cast<int>(row_perm.size()) - k;
  const int block_cols = static_cast<int>(col_perm.size()) - k;
  for (int r = 0; r < s.rows; ++r)
    if (!elim.row_pivot[r] && !row_in_block[r]) row_perm.push_back(r);
  for (int c = 0; c < s.cols; ++c)
    if (!elim.col_pivot[c] && !col_in_block[c]) col_perm.push_back(c);
  s.dense_block_rows = block_rows;
  s.dense_block_cols = block_cols;
  check_dense_block(block_rows, block_cols, max_dense_entries);
  // position of each original line after the permutation
  std::vector<int> row_pos(s.rows), col_pos(s.cols);
  for (int i = 0; i < s.rows; ++i) row_pos[row_perm[i]] = i;
  for (int j = 0; j < s.cols; ++j) col_pos[col_perm[j]] = j;
  record_permutation(s, s.row_ops, std::move(row_perm));
  record_permutation(s, s.col_ops, std::move(col_perm));
  s.diagonal.assign(k, ExactInteger(1));
  if (block_rows > 0 && block_cols > 0) {
    DenseIntMatrix block(block_rows, block_cols);
    for (const auto& t : elim.remaining) {
      // the negations touched pivot rows only, so remaining entries keep their sign
      block(row_pos[t.row] - k, col_pos[t.col] - k) = t.value;
    }
    dense_smith_in_place(block, s, k);
  }
  return s;
}

SmithInvariants smith_invariants(const SparseIntMatrix& a, std::int64_t max_dense_entries) {
  UnitElimination elim = eliminate_unit_pivots(a, nullptr);
  SmithInvariants out;
  out.unit_pivots = elim.num_pivots;
  const LeftoverLines lines(elim.remaining);
  out.dense_block_rows = static_cast<int>(lines.rows.size());
  out.dense_block_cols = static_cast<int>(lines.cols.size());
  check_dense_block(out.dense_block_rows, out.dense_block_cols, max_dense_entries);
  SmithForm rest;
  if (!elim.remaining.empty()) {
    DenseIntMatrix block(out.dense_block_rows, out.dense_block_cols);
    for (const auto& t : elim.remaining)
      block(LeftoverLines::local(lines.rows, t.row), LeftoverLines::local(lines.cols, t.col)) = t.value;
    dense_smith_in_place(block, rest, 0);
  }
  out.rank = out.unit_pivots + rest.rank();
  for (auto& d : rest.diagonal)
    if (d == 1) ++out.unit_factors;
    else out.nontrivial.push_back(std::move(d));
  out.unit_factors += out.unit_pivots;
  return out;
}

}  // namespace pm
