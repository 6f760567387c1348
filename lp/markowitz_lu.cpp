/// \file markowitz_lu.cpp
/// Markowitz LU of a simplex basis; see markowitz_lu.hpp for the method.
#include "lp/markowitz_lu.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace discern::lp {

namespace {
/// Room a column or row gets beyond its entries when it moves to the end of its pool.
inline int grownCapacity(int len) { return 2 * len + 4; }
/// The dense switch needs at least this many columns left (below, the sparse steps are cheap),
/// and at most this many entries in the dense array (beyond, its memory and O(d^3) work).
constexpr int kMinDenseColumns = 16;
constexpr long kMaxDenseEntries = 16L * 1024 * 1024;
}  // namespace

// ---- count lists --------------------------------------------------------------------------

void MarkowitzLu::CountLists::reset(int n) {
  head.assign(n + 1, -1);
  next.assign(n, -1);
  prev.assign(n, -1);
  count_of.assign(n, -1);
}

void MarkowitzLu::CountLists::link(int line, int count) {
  count_of[line] = count;
  prev[line] = -1;
  next[line] = head[count];
  if (head[count] >= 0) prev[head[count]] = line;
  head[count] = line;
}

void MarkowitzLu::CountLists::unlink(int line) {
  const int count = count_of[line];
  if (count < 0) return;
  if (prev[line] >= 0) next[prev[line]] = next[line];
  else head[count] = next[line];
  if (next[line] >= 0) prev[next[line]] = prev[line];
  count_of[line] = -1;
}

// ---- the active submatrix -----------------------------------------------------------------

void MarkowitzLu::load(int n, const int* start, const int* index, const double* value) {
  n_ = n;
  const int nnz = start[n];
  c_start_.assign(n, 0);
  c_len_.assign(n, 0);
  c_cap_.assign(n, 0);
  c_row_.clear();
  c_val_.clear();
  c_row_.reserve(2 * static_cast<std::size_t>(nnz) + 4 * static_cast<std::size_t>(n));
  c_val_.reserve(c_row_.capacity());
  c_slot_.reserve(c_row_.capacity());
  col_max_.assign(n, -1.0);
  original_max_.assign(n, 0.0);
  r_len_.assign(n, 0);
  for (int j = 0; j < n; ++j) {
    c_start_[j] = static_cast<int>(c_row_.size());
    for (int t = start[j]; t < start[j + 1]; ++t) {
      if (value[t] == 0.0) continue;
      c_row_.push_back(index[t]);
      c_val_.push_back(value[t]);
      original_max_[j] = std::max(original_max_[j], std::abs(value[t]));
      ++r_len_[index[t]];
    }
    c_len_[j] = static_cast<int>(c_row_.size()) - c_start_[j];
    c_cap_[j] = c_len_[j];
  }
  c_slot_.assign(c_row_.size(), -1);
  // Row patterns, each with a little room for fill-in.
  r_start_.assign(n, 0);
  r_cap_.assign(n, 0);
  int total = 0;
  for (int i = 0; i < n; ++i) {
    r_start_[i] = total;
    r_cap_[i] = r_len_[i] + 2;
    total += r_cap_[i];
  }
  r_col_.assign(total, -1);
  r_entry_.assign(total, -1);
  r_col_.reserve(2 * static_cast<std::size_t>(total));
  r_entry_.reserve(r_col_.capacity());
  std::fill(r_len_.begin(), r_len_.end(), 0);
  for (int j = 0; j < n; ++j)
    for (int t = c_start_[j]; t < c_start_[j] + c_len_[j]; ++t) {
      const int i = c_row_[t];
      const int slot = r_start_[i] + r_len_[i]++;
      r_col_[slot] = j;
      r_entry_[slot] = t;
      c_slot_[t] = slot;
    }
  active_nnz_ = static_cast<long>(c_row_.size());
  work_ = 2 * active_nnz_;
  active_columns_ = active_rows_ = n;
  columns_.reset(n);
  rows_.reset(n);
  for (int j = 0; j < n; ++j) columns_.link(j, c_len_[j]);
  for (int i = 0; i < n; ++i) rows_.link(i, r_len_[i]);
  column_done_.assign(n, 0);
  row_done_.assign(n, 0);
  pivot_row_.clear();
  pivot_col_.clear();
  pivot_value_.clear();
  l_start_.assign(1, 0);
  l_row_.clear();
  l_val_.clear();
  u_start_.assign(1, 0);
  u_col_.clear();
  u_val_.clear();
  dependent_columns_.clear();
  unpivoted_rows_.clear();
  multiplier_.assign(n, 0.0);
  in_pivot_column_.assign(n, -1);
  seen_.assign(n, 0);
  stamp_ = 0;
}

double MarkowitzLu::columnMax(int j) {
  if (col_max_[j] >= 0.0) return col_max_[j];
  double m = 0.0;
  for (int t = c_start_[j], end = t + c_len_[j]; t < end; ++t) m = std::max(m, std::abs(c_val_[t]));
  col_max_[j] = m;
  return m;
}

void MarkowitzLu::removeFromColumn(int j, int t) {
  const int last = c_start_[j] + c_len_[j] - 1;
  if (t != last) {
    c_row_[t] = c_row_[last];
    c_val_[t] = c_val_[last];
    c_slot_[t] = c_slot_[last];
    r_entry_[c_slot_[t]] = t;
  }
  --c_len_[j];
}

void MarkowitzLu::removeFromRow(int i, int s) {
  const int last = r_start_[i] + r_len_[i] - 1;
  if (s != last) {
    r_col_[s] = r_col_[last];
    r_entry_[s] = r_entry_[last];
    c_slot_[r_entry_[s]] = s;
  }
  --r_len_[i];
}

void MarkowitzLu::appendEntry(int j, int i, double v) {
  if (c_len_[j] == c_cap_[j]) {  // full: the column moves to the end of its pool
    const int old = c_start_[j], len = c_len_[j];
    const int start = static_cast<int>(c_row_.size());
    c_cap_[j] = grownCapacity(len);
    c_row_.resize(start + c_cap_[j]);
    c_val_.resize(start + c_cap_[j]);
    c_slot_.resize(start + c_cap_[j]);
    for (int e = 0; e < len; ++e) {
      c_row_[start + e] = c_row_[old + e];
      c_val_[start + e] = c_val_[old + e];
      c_slot_[start + e] = c_slot_[old + e];
      r_entry_[c_slot_[start + e]] = start + e;
    }
    c_start_[j] = start;
  }
  if (r_len_[i] == r_cap_[i]) {  // the row likewise
    const int old = r_start_[i], len = r_len_[i];
    const int start = static_cast<int>(r_col_.size());
    r_cap_[i] = grownCapacity(len);
    r_col_.resize(start + r_cap_[i]);
    r_entry_.resize(start + r_cap_[i]);
    for (int e = 0; e < len; ++e) {
      r_col_[start + e] = r_col_[old + e];
      r_entry_[start + e] = r_entry_[old + e];
      c_slot_[r_entry_[start + e]] = start + e;
    }
    r_start_[i] = start;
  }
  const int t = c_start_[j] + c_len_[j]++;
  const int s = r_start_[i] + r_len_[i]++;
  c_row_[t] = i;
  c_val_[t] = v;
  c_slot_[t] = s;
  r_col_[s] = j;
  r_entry_[s] = t;
}

void MarkowitzLu::dropColumn(int j) {
  for (int t = c_start_[j], end = t + c_len_[j]; t < end; ++t) {
    const int i = c_row_[t];
    removeFromRow(i, c_slot_[t]);
    rows_.relink(i, r_len_[i]);
  }
  active_nnz_ -= c_len_[j];
  --active_columns_;
  c_len_[j] = 0;
  columns_.unlink(j);
  column_done_[j] = 1;
  dependent_columns_.push_back(j);
}

// ---- pivot search ---------------------------------------------------------------------------

bool MarkowitzLu::examineColumn(int q, long long& best, int& best_p, int& best_q) {
  const double cmax = columnMax(q);
  if (!(cmax > opt_.singular_tol * original_max_[q])) {
    dropColumn(q);
    return false;
  }
  const double threshold = opt_.pivot_threshold * cmax;
  const long long cq = c_len_[q] - 1;
  for (int t = c_start_[q], end = t + c_len_[q]; t < end; ++t) {
    if (std::abs(c_val_[t]) < threshold) continue;
    const long long merit = cq * (r_len_[c_row_[t]] - 1);
    if (merit < best) {
      best = merit;
      best_p = c_row_[t];
      best_q = q;
    }
  }
  return true;
}

void MarkowitzLu::examineRow(int p, long long& best, int& best_p, int& best_q) {
  const long long rp = r_len_[p] - 1;
  for (int s = r_start_[p], end = s + r_len_[p]; s < end; ++s) {
    const int j = r_col_[s];
    const long long merit = rp * (c_len_[j] - 1);
    if (merit >= best) continue;
    const double cmax = columnMax(j);
    // A dependent column is left for examineColumn to drop.
    if (!(cmax > opt_.singular_tol * original_max_[j])) continue;
    if (std::abs(c_val_[r_entry_[s]]) < opt_.pivot_threshold * cmax) continue;
    best = merit;
    best_p = p;
    best_q = j;
  }
}

bool MarkowitzLu::choosePivot(int& p, int& q) {
  long long best = std::numeric_limits<long long>::max();
  p = q = -1;
  int examined = 0;
  for (int count = 1; count <= n_; ++count) {
    for (int j = columns_.head[count]; j >= 0;) {
      const int next = columns_.next[j];
      if (examineColumn(j, best, p, q) && p >= 0 && ++examined >= opt_.search_limit) return true;
      if (best == 0) return true;
      j = next;
    }
    for (int i = rows_.head[count]; i >= 0; i = rows_.next[i]) {
      examineRow(i, best, p, q);
      if (p >= 0 && (++examined >= opt_.search_limit || best == 0)) return true;
    }
    const long long c = count;
    if (p >= 0 && best <= c * c) return true;
  }
  // Columns left with no entries at all are dependent.
  while (columns_.head[0] >= 0) dropColumn(columns_.head[0]);
  return p >= 0;
}

// ---- elimination ----------------------------------------------------------------------------

void MarkowitzLu::eliminate(int p, int q) {
  const int k = static_cast<int>(pivot_row_.size());
  // Column q: the pivot and L's multipliers; q leaves every row it has an entry in.
  double pivot = 0.0;
  for (int t = c_start_[q], end = t + c_len_[q]; t < end; ++t)
    if (c_row_[t] == p) pivot = c_val_[t];
  const int l_first = static_cast<int>(l_row_.size());
  for (int t = c_start_[q], end = t + c_len_[q]; t < end; ++t) {
    const int i = c_row_[t];
    if (i == p) continue;
    const double m = c_val_[t] / pivot;
    l_row_.push_back(i);
    l_val_.push_back(m);
    multiplier_[i] = m;
    in_pivot_column_[i] = k;
    removeFromRow(i, c_slot_[t]);
  }
  const int l_last = static_cast<int>(l_row_.size());
  work_ += c_len_[q] + r_len_[p];
  active_nnz_ -= c_len_[q] + r_len_[p] - 1;
  --active_columns_;
  --active_rows_;
  c_len_[q] = 0;
  columns_.unlink(q);
  column_done_[q] = 1;
  // Row p: U's row, and the update a_ij -= l_i a_pj of every column j it reaches.
  for (int s = 0; s < r_len_[p]; ++s) {
    const int j = r_col_[r_start_[p] + s];
    if (j == q) continue;
    const int t = r_entry_[r_start_[p] + s];
    const double u = c_val_[t];
    removeFromColumn(j, t);
    u_col_.push_back(j);
    u_val_.push_back(u);
    if (l_last > l_first) {
      work_ += c_len_[j] + (l_last - l_first);
      ++stamp_;
      for (int t2 = c_start_[j], end = t2 + c_len_[j]; t2 < end; ++t2) {
        const int i = c_row_[t2];
        if (in_pivot_column_[i] != k) continue;
        c_val_[t2] -= multiplier_[i] * u;
        seen_[i] = stamp_;
      }
      for (int e = l_first; e < l_last; ++e) {  // fill-in
        const int i = l_row_[e];
        if (seen_[i] == stamp_) continue;
        appendEntry(j, i, -multiplier_[i] * u);
        ++active_nnz_;
      }
    }
    col_max_[j] = -1.0;
    columns_.relink(j, c_len_[j]);
  }
  for (int e = l_first; e < l_last; ++e) rows_.relink(l_row_[e], r_len_[l_row_[e]]);
  r_len_[p] = 0;
  rows_.unlink(p);
  row_done_[p] = 1;
  pivot_row_.push_back(p);
  pivot_col_.push_back(q);
  pivot_value_.push_back(pivot);
  l_start_.push_back(l_last);
  u_start_.push_back(static_cast<int>(u_col_.size()));
}

void MarkowitzLu::checkBudget() const {
  SimplexOutcome why;
  if (budget_ != nullptr && budget_->stopNow(why)) throw SolveStopped(why);
}

int MarkowitzLu::factorize(int n, const int* start, const int* index, const double* value,
                           const MarkowitzOptions& options, TriangularFactors& out,
                           const SolveBudget* budget) {
  opt_ = options;
  budget_ = budget;
  load(n, start, index, value);
  int p, q;
  while (choosePivot(p, q)) {
    eliminate(p, q);
    if (pivot_row_.size() % kPivotsPerCheck == 0) checkBudget();
    if (denseDue()) {
      eliminateDense();
      break;
    }
  }
  if (!dependent_columns_.empty()) {
    for (int i = 0; i < n; ++i)
      if (!row_done_[i]) unpivoted_rows_.push_back(i);
    return static_cast<int>(dependent_columns_.size());
  }
  writeFactors(out);
  return 0;
}

bool MarkowitzLu::denseDue() const {
  const long entries = static_cast<long>(active_rows_) * active_columns_;
  return active_columns_ >= kMinDenseColumns && entries <= kMaxDenseEntries &&
         static_cast<double>(active_nnz_) > opt_.dense_density * static_cast<double>(entries);
}

// The active rows and columns as a dense matrix D (by column, rows in `perm` order), factored
// by right-looking elimination with partial pivoting: column c takes the largest |d_rc| among
// the rows not yet pivoted, which moves to place k. A column whose largest entry there is at
// most singular_tol of its column of B is dependent and is skipped.
void MarkowitzLu::eliminateDense() {
  std::vector<int> cols, perm;
  for (int j = 0; j < n_; ++j)
    if (!column_done_[j]) cols.push_back(j);
  for (int i = 0; i < n_; ++i)
    if (!row_done_[i]) perm.push_back(i);
  std::stable_sort(cols.begin(), cols.end(), [&](int a, int b) { return c_len_[a] < c_len_[b]; });
  const int dr = static_cast<int>(perm.size()), dc = static_cast<int>(cols.size());
  std::vector<int> place(n_, -1);
  for (int r = 0; r < dr; ++r) place[perm[r]] = r;
  dense_.assign(static_cast<std::size_t>(dr) * dc, 0.0);
  work_ += static_cast<long>(dr) * dc;
  for (int c = 0; c < dc; ++c) {
    const int j = cols[c];
    double* col = dense_.data() + static_cast<std::size_t>(c) * dr;
    for (int t = c_start_[j], end = t + c_len_[j]; t < end; ++t) col[place[c_row_[t]]] = c_val_[t];
  }
  int k = 0;
  for (int c = 0; c < dc; ++c) {
    if (c % kPivotsPerCheck == kPivotsPerCheck - 1) checkBudget();
    const int j = cols[c];
    double* col = dense_.data() + static_cast<std::size_t>(c) * dr;
    int best = k;
    for (int r = k + 1; r < dr; ++r)
      if (std::abs(col[r]) > std::abs(col[best])) best = r;
    column_done_[j] = 1;
    if (k >= dr || !(std::abs(col[best]) > opt_.singular_tol * original_max_[j])) {
      dependent_columns_.push_back(j);
      continue;
    }
    if (best != k) {  // row best moves to place k in the columns still to come
      std::swap(perm[best], perm[k]);
      for (int c2 = c; c2 < dc; ++c2) {
        double* other = dense_.data() + static_cast<std::size_t>(c2) * dr;
        std::swap(other[best], other[k]);
      }
    }
    const double pivot = col[k];
    for (int r = k + 1; r < dr; ++r) {
      col[r] /= pivot;
      if (col[r] == 0.0) continue;
      l_row_.push_back(perm[r]);
      l_val_.push_back(col[r]);
    }
    work_ += static_cast<long>(dr - k) * (dc - c);
    for (int c2 = c + 1; c2 < dc; ++c2) {
      double* other = dense_.data() + static_cast<std::size_t>(c2) * dr;
      const double u = other[k];
      if (u == 0.0) continue;
      u_col_.push_back(cols[c2]);
      u_val_.push_back(u);
      for (int r = k + 1; r < dr; ++r) other[r] -= col[r] * u;
    }
    row_done_[perm[k]] = 1;
    pivot_row_.push_back(perm[k]);
    pivot_col_.push_back(j);
    pivot_value_.push_back(pivot);
    l_start_.push_back(static_cast<int>(l_row_.size()));
    u_start_.push_back(static_cast<int>(u_col_.size()));
    ++k;
  }
}

void MarkowitzLu::writeFactors(TriangularFactors& out) const {
  const int n = n_;
  out.n = n;
  out.row_of_pivot = pivot_row_;
  out.column_of_pivot = pivot_col_;
  out.u_diagonal = pivot_value_;
  std::vector<int> pivot_of_row(n), pivot_of_col(n);
  for (int k = 0; k < n; ++k) {
    pivot_of_row[pivot_row_[k]] = k;
    pivot_of_col[pivot_col_[k]] = k;
  }
  out.l_start = l_start_;
  out.l_index.resize(l_row_.size());
  for (std::size_t e = 0; e < l_row_.size(); ++e) out.l_index[e] = pivot_of_row[l_row_[e]];
  out.l_value = l_val_;
  // U was produced by rows (pivot k, columns of B): transpose into columns of pivot space.
  out.u_start.assign(n + 1, 0);
  for (int j : u_col_) ++out.u_start[pivot_of_col[j] + 1];
  for (int k = 0; k < n; ++k) out.u_start[k + 1] += out.u_start[k];
  out.u_index.resize(u_col_.size());
  out.u_value.resize(u_col_.size());
  std::vector<int> next(out.u_start.begin(), out.u_start.end() - 1);
  for (int k = 0; k < n; ++k)
    for (int e = u_start_[k]; e < u_start_[k + 1]; ++e) {
      const int place = next[pivot_of_col[u_col_[e]]]++;
      out.u_index[place] = k;
      out.u_value[place] = u_val_[e];
    }
}

}  // namespace discern::lp
