#include "lp/klu_factors.hpp"

#include <klu.h>

namespace discern::lp {

namespace {

/// The strict part of a compressed-by-column matrix M (pivot positions), with the row scaling
/// folded in and the row indices renamed to vector slots:
///   out(slot[i], k) = r_i m_ik / (divide_by_column_scale ? r_k : 1)   for i != k.
/// The diagonal r_k m_kk goes to `diagonal` when given.
void scaleAndRename(int n, const std::vector<int>& start, const std::vector<int>& index,
                    const std::vector<double>& value, const std::vector<double>& r,
                    bool divide_by_column_scale, const std::vector<int>& slot,
                    std::vector<int>& out_start, std::vector<int>& out_index,
                    std::vector<double>& out_value, std::vector<double>* diagonal) {
  out_start.assign(n + 1, 0);
  out_index.clear();
  out_value.clear();
  out_index.reserve(index.size());
  out_value.reserve(index.size());
  for (int k = 0; k < n; ++k) {
    const double column_factor = divide_by_column_scale ? 1.0 / r[k] : 1.0;
    for (int t = start[k]; t < start[k + 1]; ++t) {
      const int i = index[t];
      if (i == k) {
        if (diagonal != nullptr) (*diagonal)[k] = r[k] * value[t];
        continue;
      }
      out_index.push_back(slot[i]);
      out_value.push_back(r[i] * value[t] * column_factor);
    }
    out_start[k + 1] = static_cast<int>(out_index.size());
  }
}

/// The transpose of a compressed matrix with outer index k (pivot positions) and inner indices
/// slot_of_pivot[i]: the result has outer index i and inner indices slot_of_transposed[k].
void transposeRenamed(int n, const std::vector<int>& start, const std::vector<int>& index,
                      const std::vector<double>& value, const std::vector<int>& pivot_of_slot,
                      const std::vector<int>& slot_of_transposed, std::vector<int>& t_start,
                      std::vector<int>& t_index, std::vector<double>& t_value) {
  t_start.assign(n + 1, 0);
  for (int s : index) ++t_start[pivot_of_slot[s] + 1];
  for (int i = 0; i < n; ++i) t_start[i + 1] += t_start[i];
  t_index.resize(index.size());
  t_value.resize(value.size());
  std::vector<int> next(t_start.begin(), t_start.end() - 1);
  for (int k = 0; k < n; ++k) {
    for (int t = start[k]; t < start[k + 1]; ++t) {
      const int place = next[pivot_of_slot[index[t]]]++;
      t_index[place] = slot_of_transposed[k];
      t_value[place] = value[t];
    }
  }
}

}  // namespace

/// x[slots of column k] -= value * column k (nothing for a zero value).
inline void KluFactors::scatterColumn(const Compressed& m, int k, double value, double* x) {
  if (value == 0.0) return;
  for (int t = m.start[k]; t < m.start[k + 1]; ++t) x[m.index[t]] -= m.value[t] * value;
}

/// The same for two vectors: one pass over column k serves both.
inline void KluFactors::scatterColumn2(const Compressed& m, int k, double v1, double* x1,
                                       double v2, double* x2) {
  if (v1 == 0.0) return scatterColumn(m, k, v2, x2);
  if (v2 == 0.0) return scatterColumn(m, k, v1, x1);
  for (int t = m.start[k]; t < m.start[k + 1]; ++t) {
    x1[m.index[t]] -= m.value[t] * v1;
    x2[m.index[t]] -= m.value[t] * v2;
  }
}

/// z := z / u_kk, returned (zeros stay zero without a division).
inline double KluFactors::divideByPivot(double& z, int k) const {
  if (z != 0.0) z /= u_diagonal_[k];
  return z;
}

bool KluFactors::extract(void* symbolic_ptr, void* numeric_ptr, void* common_ptr,
                         const int* column_map) {
  auto* symbolic = static_cast<klu_symbolic*>(symbolic_ptr);
  auto* numeric = static_cast<klu_numeric*>(numeric_ptr);
  auto* common = static_cast<klu_common*>(common_ptr);
  n_ = symbolic->n;
  const int n = n_;
  std::vector<int> lp(n + 1), li(numeric->lnz), up(n + 1), ui(numeric->unz);
  std::vector<double> lx(numeric->lnz), ux(numeric->unz);
  std::vector<int> fp(n + 1), fi(numeric->nzoff);
  std::vector<double> fx(numeric->nzoff), r(n);
  row_of_pivot_.resize(n);
  col_of_pivot_.resize(n);
  block_start_.resize(symbolic->nblocks + 1);
  // KLU rejects null output arrays that it is asked to fill; empty vectors may hand out null.
  if (li.empty()) li.reserve(1), lx.reserve(1);
  if (ui.empty()) ui.reserve(1), ux.reserve(1);
  if (fi.empty()) fi.reserve(1), fx.reserve(1);
  if (!klu_extract(numeric, symbolic, lp.data(), li.data(), lx.data(), up.data(), ui.data(),
                   ux.data(), fp.data(), fi.data(), fx.data(), row_of_pivot_.data(),
                   col_of_pivot_.data(), r.data(), block_start_.data(), common)) {
    return false;
  }
  // klu_extract hands out KLU's scale factors by pivot position (klu_factor permutes them so),
  // all ones without scaling.
  if (column_map != nullptr)
    for (int k = 0; k < n; ++k) col_of_pivot_[k] = column_map[col_of_pivot_[k]];
  std::vector<int> pivot_of_row(n), pivot_of_col(n);
  for (int k = 0; k < n; ++k) {
    pivot_of_row[row_of_pivot_[k]] = k;
    pivot_of_col[col_of_pivot_[k]] = k;
  }
  // FTRAN copies: by column, entries in the slots of rows of B.
  u_diagonal_.assign(n, 0.0);
  scaleAndRename(n, lp, li, lx, r, true, row_of_pivot_, l_cols_.start, l_cols_.index,
                 l_cols_.value, nullptr);
  scaleAndRename(n, up, ui, ux, r, false, row_of_pivot_, u_cols_.start, u_cols_.index,
                 u_cols_.value, &u_diagonal_);
  scaleAndRename(n, fp, fi, fx, r, false, row_of_pivot_, f_cols_.start, f_cols_.index,
                 f_cols_.value, nullptr);
  // BTRAN copies: by row, entries in the slots of basis positions.
  transposeRenamed(n, l_cols_.start, l_cols_.index, l_cols_.value, pivot_of_row, col_of_pivot_,
                   l_rows_.start, l_rows_.index, l_rows_.value);
  transposeRenamed(n, u_cols_.start, u_cols_.index, u_cols_.value, pivot_of_row, col_of_pivot_,
                   u_rows_.start, u_rows_.index, u_rows_.value);
  transposeRenamed(n, f_cols_.start, f_cols_.index, f_cols_.value, pivot_of_row, col_of_pivot_,
                   f_rows_.start, f_rows_.index, f_rows_.value);
  return true;
}

// (D M) z = P b by blocks, last to first; z_k lives in slot P(k) of x. In block k, L_k then U_k
// by column scatters:  L: for j ascending,  z_i -= l_ij z_j (i > j);
//                      U: for j descending, z_j /= u_jj, z_i -= u_ij z_j (i < j);
// then the entries of F in block k's columns. A block of one pivot (the usual case in simplex
// bases: slacks and triangular parts) has no L or U entries.
void KluFactors::ftran(std::vector<double>& x_vector, std::vector<double>& out) const {
  double* x = x_vector.data();
  const int* slot = row_of_pivot_.data();
  for (int b = static_cast<int>(block_start_.size()) - 2; b >= 0; --b) {
    const int k1 = block_start_[b], k2 = block_start_[b + 1];
    if (k2 - k1 == 1) {
      scatterColumn(f_cols_, k1, divideByPivot(x[slot[k1]], k1), x);
      continue;
    }
    for (int j = k1; j < k2; ++j) scatterColumn(l_cols_, j, x[slot[j]], x);
    for (int j = k2 - 1; j >= k1; --j) scatterColumn(u_cols_, j, divideByPivot(x[slot[j]], j), x);
    for (int j = k1; j < k2; ++j) scatterColumn(f_cols_, j, x[slot[j]], x);
  }
  const int n = n_;
  for (int k = 0; k < n; ++k) out[col_of_pivot_[k]] = x[slot[k]];
  x_vector.swap(out);
}

void KluFactors::ftran2(std::vector<double>& x1_vector, std::vector<double>& x2_vector,
                        std::vector<double>& out1, std::vector<double>& out2) const {
  double* x1 = x1_vector.data();
  double* x2 = x2_vector.data();
  const int* slot = row_of_pivot_.data();
  for (int b = static_cast<int>(block_start_.size()) - 2; b >= 0; --b) {
    const int k1 = block_start_[b], k2 = block_start_[b + 1];
    if (k2 - k1 == 1) {
      const int s = slot[k1];
      scatterColumn2(f_cols_, k1, divideByPivot(x1[s], k1), x1, divideByPivot(x2[s], k1), x2);
      continue;
    }
    for (int j = k1; j < k2; ++j) scatterColumn2(l_cols_, j, x1[slot[j]], x1, x2[slot[j]], x2);
    for (int j = k2 - 1; j >= k1; --j) {
      const int s = slot[j];
      scatterColumn2(u_cols_, j, divideByPivot(x1[s], j), x1, divideByPivot(x2[s], j), x2);
    }
    for (int j = k1; j < k2; ++j) scatterColumn2(f_cols_, j, x1[slot[j]], x1, x2[slot[j]], x2);
  }
  const int n = n_;
  for (int k = 0; k < n; ++k) {
    out1[col_of_pivot_[k]] = x1[slot[k]];
    out2[col_of_pivot_[k]] = x2[slot[k]];
  }
  x1_vector.swap(out1);
  x2_vector.swap(out2);
}

// (D M)^T u = Q^T c by blocks, first to last; u_k lives in slot Q(k) of y. In block k, U_k^T
// then L_k^T by row scatters:  U^T: for i ascending, u_i /= u_ii, u_j -= u_ij u_i (j > i);
//                              L^T: for i descending, u_j -= l_ij u_i (j < i);
// then the rows of F in block k. The result is y = P^T u.
void KluFactors::btran(std::vector<double>& y_vector, std::vector<double>& out) const {
  double* y = y_vector.data();
  const int* slot = col_of_pivot_.data();
  const int blocks = static_cast<int>(block_start_.size()) - 1;
  for (int b = 0; b < blocks; ++b) {
    const int k1 = block_start_[b], k2 = block_start_[b + 1];
    if (k2 - k1 == 1) {
      scatterColumn(f_rows_, k1, divideByPivot(y[slot[k1]], k1), y);
      continue;
    }
    for (int i = k1; i < k2; ++i) scatterColumn(u_rows_, i, divideByPivot(y[slot[i]], i), y);
    for (int i = k2 - 1; i >= k1; --i) scatterColumn(l_rows_, i, y[slot[i]], y);
    for (int i = k1; i < k2; ++i) scatterColumn(f_rows_, i, y[slot[i]], y);
  }
  const int n = n_;
  for (int k = 0; k < n; ++k) out[row_of_pivot_[k]] = y[slot[k]];
  y_vector.swap(out);
}

}  // namespace discern::lp
