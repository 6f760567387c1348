#include "lp/klu_factors.hpp"

#include <klu.h>

#include <algorithm>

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
  if (z != 0.0) z *= u_inverse_[k];
  return z;
}

bool KluParts::extract(void* symbolic_ptr, void* numeric_ptr, void* common_ptr) {
  auto* symbolic = static_cast<klu_symbolic*>(symbolic_ptr);
  auto* numeric = static_cast<klu_numeric*>(numeric_ptr);
  auto* common = static_cast<klu_common*>(common_ptr);
  n = symbolic->n;
  unz = numeric->unz;
  nzoff = numeric->nzoff;
  lp.assign(n + 1, 0), li.assign(numeric->lnz, 0), lx.assign(numeric->lnz, 0.0);
  up.assign(n + 1, 0), ui.assign(numeric->unz, 0), ux.assign(numeric->unz, 0.0);
  fp.assign(n + 1, 0), fi.assign(numeric->nzoff, 0), fx.assign(numeric->nzoff, 0.0);
  p.assign(n, 0), q.assign(n, 0), r.assign(n, 0.0), blocks.assign(symbolic->nblocks + 1, 0);
  // KLU rejects null output arrays that it is asked to fill; empty vectors may hand out null.
  if (li.empty()) li.reserve(1), lx.reserve(1);
  if (ui.empty()) ui.reserve(1), ux.reserve(1);
  if (fi.empty()) fi.reserve(1), fx.reserve(1);
  // The scale factors come by pivot position (klu_factor permutes them so), all ones without
  // scaling.
  return klu_extract(numeric, symbolic, lp.data(), li.data(), lx.data(), up.data(), ui.data(),
                     ux.data(), fp.data(), fi.data(), fx.data(), p.data(), q.data(), r.data(),
                     blocks.data(), common) != 0;
}

bool KluFactors::extract(void* symbolic_ptr, void* numeric_ptr, void* common_ptr,
                         const int* column_map) {
  KluParts parts;
  if (!parts.extract(symbolic_ptr, numeric_ptr, common_ptr)) return false;
  n_ = parts.n;
  const int n = n_;
  const auto &lp = parts.lp, &li = parts.li, &up = parts.up, &ui = parts.ui, &fp = parts.fp,
             &fi = parts.fi;
  const auto &lx = parts.lx, &ux = parts.ux, &fx = parts.fx, &r = parts.r;
  row_of_pivot_ = parts.p;
  col_of_pivot_ = parts.q;
  block_start_ = parts.blocks;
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
  u_inverse_.resize(n);
  for (int k = 0; k < n; ++k) u_inverse_[k] = 1.0 / u_diagonal_[k];
  scaleAndRename(n, fp, fi, fx, r, false, row_of_pivot_, f_cols_.start, f_cols_.index,
                 f_cols_.value, nullptr);
  // BTRAN copies: by row, entries in the slots of basis positions.
  transposeRenamed(n, l_cols_.start, l_cols_.index, l_cols_.value, pivot_of_row, col_of_pivot_,
                   l_rows_.start, l_rows_.index, l_rows_.value);
  transposeRenamed(n, u_cols_.start, u_cols_.index, u_cols_.value, pivot_of_row, col_of_pivot_,
                   u_rows_.start, u_rows_.index, u_rows_.value);
  transposeRenamed(n, f_cols_.start, f_cols_.index, f_cols_.value, pivot_of_row, col_of_pivot_,
                   f_rows_.start, f_rows_.index, f_rows_.value);
  // The block graphs of the hyper-sparse solves.
  const int blocks = static_cast<int>(block_start_.size()) - 1;
  block_of_pivot_.resize(n);
  for (int b = 0; b < blocks; ++b)
    for (int k = block_start_[b]; k < block_start_[b + 1]; ++k) block_of_pivot_[k] = b;
  block_of_row_.resize(n);
  block_of_position_.resize(n);
  for (int k = 0; k < n; ++k) {
    block_of_row_[row_of_pivot_[k]] = block_of_pivot_[k];
    block_of_position_[col_of_pivot_[k]] = block_of_pivot_[k];
  }
  buildBlockGraph(f_cols_, pivot_of_row, ftran_graph_);
  buildBlockGraph(f_rows_, pivot_of_col, btran_graph_);
  search_.resize(blocks);
  return true;
}

// Block b's step of FTRAN (forward) or BTRAN. FTRAN solves (D M) z = P b by blocks, last to
// first (z_k lives in slot P(k) of x): in block k, L_k then U_k by column scatters,
//     L: for j ascending,  z_i -= l_ij z_j (i > j);   U: for j descending, z_j /= u_jj,
//     z_i -= u_ij z_j (i < j),
// then the entries of F in block k's columns. BTRAN solves (D M)^T u = Q^T c by blocks, first
// to last (u_k in slot Q(k) of y): U_k^T then L_k^T by row scatters,
//     U^T: for i ascending, u_i /= u_ii, u_j -= u_ij u_i (j > i);   L^T: for i descending,
//     u_j -= l_ij u_i (j < i),
// then the rows of F in block k (the result is y = P^T u). A block of one pivot (the usual case
// in simplex bases: slacks and triangular parts) has no L or U entries.
inline void KluFactors::solveBlock(int b, double* x, bool forward) const {
  const int* slot = (forward ? row_of_pivot_ : col_of_pivot_).data();
  const int k1 = block_start_[b], k2 = block_start_[b + 1];
  if (k2 - k1 == 1) {
    divideByPivot(x[slot[k1]], k1);
  } else {
    const Compressed& ascending = forward ? l_cols_ : u_rows_;
    const Compressed& descending = forward ? u_cols_ : l_rows_;
    for (int k = k1; k < k2; ++k)
      scatterColumn(ascending, k, forward ? x[slot[k]] : divideByPivot(x[slot[k]], k), x);
    for (int k = k2 - 1; k >= k1; --k)
      scatterColumn(descending, k, forward ? divideByPivot(x[slot[k]], k) : x[slot[k]], x);
  }
  const Compressed& f = forward ? f_cols_ : f_rows_;
  for (int k = k1; k < k2; ++k) scatterColumn(f, k, x[slot[k]], x);
}

void KluFactors::ftran(std::vector<double>& x_vector, std::vector<double>& out) const {
  double* x = x_vector.data();
  for (int b = static_cast<int>(block_start_.size()) - 2; b >= 0; --b) solveBlock(b, x, true);
  const int n = n_;
  const int* slot = row_of_pivot_.data();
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

void KluFactors::btran(std::vector<double>& y_vector, std::vector<double>& out) const {
  double* y = y_vector.data();
  const int blocks = static_cast<int>(block_start_.size()) - 1;
  for (int b = 0; b < blocks; ++b) solveBlock(b, y, false);
  const int n = n_;
  const int* slot = col_of_pivot_.data();
  for (int k = 0; k < n; ++k) out[row_of_pivot_[k]] = y[slot[k]];
  y_vector.swap(out);
}

// ---- hyper-sparse solves --------------------------------------------------------------------

// Block b points to the blocks of the slots of F's entries in b's columns (FTRAN: rows of F(:,k)
// in the slots of rows of B) or rows (BTRAN: columns of F(k,:) in the slots of positions); each
// target once.
void KluFactors::buildBlockGraph(const Compressed& f, const std::vector<int>& pivot_of_slot,
                                 BlockGraph& graph) const {
  const int blocks = static_cast<int>(block_start_.size()) - 1;
  graph.start.assign(blocks + 1, 0);
  graph.index.clear();
  std::vector<int> last_source(blocks, -1);
  for (int b = 0; b < blocks; ++b) {
    for (int k = block_start_[b]; k < block_start_[b + 1]; ++k) {
      for (int t = f.start[k]; t < f.start[k + 1]; ++t) {
        const int target = block_of_pivot_[pivot_of_slot[f.index[t]]];
        if (last_source[target] == b) continue;
        last_source[target] = b;
        graph.index.push_back(target);
      }
    }
    graph.start[b + 1] = static_cast<int>(graph.index.size());
  }
}

// lp/depth_first_reach.hpp on the block graph; a block weighs its pivots.
int KluFactors::reach(const BlockGraph& graph, const std::vector<int>& block_of_slot,
                      const std::vector<int>& slots, int max_pivots) const {
  return depthFirstReach(
      search_, static_cast<int>(block_start_.size()) - 1, slots,
      [&](int s) { return block_of_slot[s]; }, [&](int b) { return graph.start[b]; },
      [&](int b) { return graph.start[b + 1]; }, [&](int t) { return graph.index[t]; },
      [&](int b) { return block_start_[b + 1] - block_start_[b]; }, max_pivots);
}

void KluFactors::solve(ScatteredVector& x, ScatteredVector& work, bool forward,
                       bool hyper_sparse) const {
  const int n = n_;
  const int blocks = static_cast<int>(block_start_.size()) - 1;
  const int* in_slot = forward ? row_of_pivot_.data() : col_of_pivot_.data();
  const int* out_slot = forward ? col_of_pivot_.data() : row_of_pivot_.data();
  double* v = x.value.data();
  double* out = work.value.data();
  work.index.clear();
  const int max_pivots = static_cast<int>(kDenseReachFraction * n);
  int top = -1;
  if (hyper_sparse && x.count() <= kDenseInputFraction * n) {
    top = forward ? reach(ftran_graph_, block_of_row_, x.index, max_pivots)
                  : reach(btran_graph_, block_of_position_, x.index, max_pivots);
  }
  if (top < 0) {
    // Plain loop over all blocks, then the permutation pass over all pivots.
    if (forward)
      for (int b = blocks - 1; b >= 0; --b) solveBlock(b, v, true);
    else
      for (int b = 0; b < blocks; ++b) solveBlock(b, v, false);
    // (Every slot is written and listed; the list grows only past nonzeros: no branch.)
    work.index.resize(n);
    int* listed = work.index.data();
    int count = 0;
    for (int k = 0; k < n; ++k) {
      const double z = v[in_slot[k]];
      out[out_slot[k]] = z;
      listed[count] = out_slot[k];
      count += z != 0.0;
    }
    work.index.resize(count);
    std::fill(x.value.begin(), x.value.end(), 0.0);
  } else {
    // Numeric on the reached blocks in topological order: each block's step, then the
    // permutation of its pivots into work (clearing x on the way).
    for (int t = top; t < blocks; ++t) {
      const int b = search_.reach[t];
      search_.mark[b] = 0;
      solveBlock(b, v, forward);
      // Every block that feeds b came before it: b's values are final.
      for (int k = block_start_[b]; k < block_start_[b + 1]; ++k) {
        const double z = v[in_slot[k]];
        if (z == 0.0) continue;
        v[in_slot[k]] = 0.0;
        out[out_slot[k]] = z;
        work.index.push_back(out_slot[k]);
      }
    }
  }
  x.index.clear();
  x.value.swap(work.value);
  x.index.swap(work.index);
}

void KluFactors::ftran(ScatteredVector& x, ScatteredVector& work, bool hyper_sparse) const {
  solve(x, work, true, hyper_sparse);
}
void KluFactors::btran(ScatteredVector& y, ScatteredVector& work, bool hyper_sparse) const {
  solve(y, work, false, hyper_sparse);
}

}  // namespace discern::lp
