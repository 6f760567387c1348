/// \file forrest_tomlin_lu.cpp
/// Forrest-Tomlin updated LU of the simplex basis; see forrest_tomlin_lu.hpp for the math.
#include "lp/forrest_tomlin_lu.hpp"

#include "lp/depth_first_reach.hpp"
#include "lp/klu_factors.hpp"

#include <algorithm>
#include <cmath>

namespace discern::lp {

namespace {

/// Stores v, or kListedZero for an exact cancellation in a listed entry. Only for listed
/// vectors: in a dense solve (listed = false) the marker would leak into the answer as a value
/// of 1e-50 where the exact result is 0 (a primal value at its bound, a dual at 0).
inline double keepListed(double v) { return v != 0.0 ? v : kListedZero; }

/// Transposes a pivot-space matrix held by (start, len, index, value) into compressed form;
/// `slot_out` receives, for each entry of the transpose, the place of the entry it came from.
void transpose(int n, const std::vector<int>& start, const std::vector<int>& len,
               const std::vector<int>& index, const std::vector<double>& value,
               std::vector<int>& t_start, std::vector<int>& t_len, std::vector<int>& t_index,
               std::vector<double>& t_value, std::vector<int>* slot_out) {
  t_len.assign(n, 0);
  for (int k = 0; k < n; ++k)
    for (int t = start[k]; t < start[k] + len[k]; ++t) ++t_len[index[t]];
  t_start.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) t_start[i + 1] = t_start[i] + t_len[i];
  const int total = t_start[n];
  t_index.resize(total);
  t_value.resize(total);
  if (slot_out != nullptr) slot_out->resize(total);
  std::vector<int> next(t_start.begin(), t_start.end() - 1);
  for (int k = 0; k < n; ++k) {
    for (int t = start[k]; t < start[k] + len[k]; ++t) {
      const int place = next[index[t]]++;
      t_index[place] = k;
      t_value[place] = value[t];
      if (slot_out != nullptr) (*slot_out)[place] = t;
    }
  }
  t_start.resize(n);  // the pools keep one start per node (len gives the end)
}

}  // namespace

void ForrestTomlinLu::setPivots(int n, const std::vector<int>& row_of_pivot,
                                const std::vector<int>& column_of_pivot, const int* column_map) {
  n_ = n;
  row_of_pivot_ = row_of_pivot;
  position_of_pivot_.resize(n);
  pivot_of_row_.resize(n);
  pivot_of_position_.resize(n);
  for (int k = 0; k < n; ++k) {
    const int c = column_of_pivot[k];
    position_of_pivot_[k] = column_map != nullptr ? column_map[c] : c;
    pivot_of_row_[row_of_pivot_[k]] = k;
    pivot_of_position_[position_of_pivot_[k]] = k;
  }
  w_.resize(n);
  scratch_.resize(n);
  spike_.resize(n);
  search_.resize(n);
}

void ForrestTomlinLu::finishL() {
  transpose(n_, l_col_start_, l_col_len_, l_col_index_, l_col_value_, l_row_start_, l_row_len_,
            l_row_index_, l_row_value_, nullptr);
  l_nonempty_columns_.clear();
  l_nonempty_rows_.clear();
  for (int k = 0; k < n_; ++k) {
    if (l_col_len_[k] > 0) l_nonempty_columns_.push_back(k);
    if (l_row_len_[k] > 0) l_nonempty_rows_.push_back(k);
  }
}

void ForrestTomlinLu::finishU() {
  const int n = n_;
  u_inverse_.resize(n);
  for (int k = 0; k < n; ++k) u_inverse_[k] = 1.0 / u_diagonal_[k];
  transpose(n, u_col_start_, u_col_len_, u_col_index_, u_col_value_, u_row_start_, u_row_len_,
            u_row_index_, u_row_value_, &u_row_slot_);
  u_row_capacity_ = u_row_len_;
  order_.resize(n);
  place_in_order_.resize(n);
  for (int k = 0; k < n; ++k) order_[k] = place_in_order_[k] = k;
  spreading_order_.clear();
  place_in_spreading_.assign(n, -1);
  u_inverse_if_empty_.resize(n);
  for (int k = 0; k < n; ++k) {
    u_inverse_if_empty_[k] = u_col_len_[k] == 0 ? u_inverse_[k] : 1.0;
    if (u_col_len_[k] == 0) continue;
    place_in_spreading_[k] = static_cast<int>(spreading_order_.size());
    spreading_order_.push_back(k);
  }
  eta_pivot_.clear();
  eta_start_.assign(1, 0);
  eta_index_.clear();
  eta_value_.clear();
  update_nonzeros_ = 0;
  spike_valid_ = false;
}

void ForrestTomlinLu::load(const TriangularFactors& f, const int* column_map) {
  const int n = f.n;
  setPivots(n, f.row_of_pivot, f.column_of_pivot, column_map);
  l_col_start_.assign(f.l_start.begin(), f.l_start.begin() + n);
  l_col_len_.resize(n);
  for (int k = 0; k < n; ++k) l_col_len_[k] = f.l_start[k + 1] - f.l_start[k];
  l_col_index_ = f.l_index;
  l_col_value_ = f.l_value;
  finishL();
  u_col_start_.assign(f.u_start.begin(), f.u_start.begin() + n);
  u_col_len_.resize(n);
  for (int k = 0; k < n; ++k) u_col_len_[k] = f.u_start[k + 1] - f.u_start[k];
  // The pool of U's columns grows at its end with every update: room for the usual run.
  u_col_index_.reserve(2 * f.u_index.size() + n);
  u_col_value_.reserve(2 * f.u_index.size() + n);
  u_col_index_ = f.u_index;
  u_col_value_ = f.u_value;
  u_diagonal_ = f.u_diagonal;
  finishU();
}

ForrestTomlinLu::Extract ForrestTomlinLu::extract(void* symbolic_ptr, void* numeric_ptr,
                                                  void* common_ptr, const int* column_map) {
  KluParts parts;
  if (!parts.extract(symbolic_ptr, numeric_ptr, common_ptr)) return Extract::KluFailed;
  const int n = parts.n;
  const auto &lp = parts.lp, &li = parts.li, &up = parts.up, &ui = parts.ui, &fp = parts.fp,
             &fi = parts.fi;
  const auto &lx = parts.lx, &ux = parts.ux, &fx = parts.fx, &r = parts.r;
  // Scratch first: the fold of F below uses the hyper-sparse L solve.
  setPivots(n, parts.p, parts.q, column_map);

  // L~ = D L D^{-1}, strict part, by column: l~_ik = r_i l_ik / r_k.
  l_col_start_.assign(n, 0);
  l_col_len_.assign(n, 0);
  l_col_index_.clear();
  l_col_value_.clear();
  for (int k = 0; k < n; ++k) {
    l_col_start_[k] = static_cast<int>(l_col_index_.size());
    for (int t = lp[k]; t < lp[k + 1]; ++t) {
      const int i = li[t];
      if (i == k || lx[t] == 0.0) continue;
      l_col_index_.push_back(i);
      l_col_value_.push_back(r[i] * lx[t] / r[k]);
    }
    l_col_len_[k] = static_cast<int>(l_col_index_.size()) - l_col_start_[k];
  }
  finishL();

  // U = D U_klu + L~^{-1} D F, by column: the block's own entries, then the folded F column.
  u_col_start_.assign(n, 0);
  u_col_len_.assign(n, 0);
  u_col_index_.clear();
  u_col_value_.clear();
  u_col_index_.reserve(parts.unz + parts.nzoff + n);
  u_col_value_.reserve(parts.unz + parts.nzoff + n);
  u_diagonal_.assign(n, 0.0);
  const bool has_l = !l_col_index_.empty();
  const double budget = kFoldGrowth * (static_cast<double>(parts.unz) + parts.nzoff);
  ScatteredVector& f_col = scratch_;
  for (int k = 0; k < n; ++k) {
    u_col_start_[k] = static_cast<int>(u_col_index_.size());
    for (int t = up[k]; t < up[k + 1]; ++t) {
      const int i = ui[t];
      if (i == k) {
        u_diagonal_[k] = r[k] * ux[t];
      } else if (ux[t] != 0.0) {
        u_col_index_.push_back(i);
        u_col_value_.push_back(r[i] * ux[t]);
      }
    }
    if (fp[k + 1] > fp[k]) {
      for (int t = fp[k]; t < fp[k + 1]; ++t)
        if (fx[t] != 0.0) f_col.add(fi[t], r[fi[t]] * fx[t]);
      bool listed = true;
      if (has_l) solveL(f_col, listed, true);
      if (!listed) f_col.rebuildIndex();
      for (int i : f_col.index) {
        if (std::abs(f_col.value[i]) > kListedZero) {  // not cancelled to (about) zero
          u_col_index_.push_back(i);
          u_col_value_.push_back(f_col.value[i]);
        }
      }
      f_col.clear();
    }
    u_col_len_[k] = static_cast<int>(u_col_index_.size()) - u_col_start_[k];
    if (static_cast<double>(u_col_index_.size()) > budget) return Extract::TooDense;
  }
  finishU();
  return Extract::Ok;
}

// ---- depth-first search (lp/depth_first_reach.hpp) -------------------------------------------

int ForrestTomlinLu::reach(const Graph& g, const std::vector<int>& seeds, int max_nodes) const {
  return depthFirstReach(
      search_, n_, seeds, [](int s) { return s; }, [&](int k) { return g.start[k]; },
      [&](int k) { return g.start[k] + g.len[k]; },
      [&](int t) { return g.value[t] != 0.0 ? g.index[t] : -1; }, [](int) { return 1; },
      max_nodes);
}

// ---- the triangular stages ------------------------------------------------------------------
// Each runs on a listed w by its reach when `sparse` allows and the reach is small; otherwise
// by the plain loop, after which w's list is stale (listed = false).

namespace {

/// out[slot[k]] := w[k] for every pivot k, listing the nonzeros and clearing w, in one pass
/// (each slot is written and listed; the list grows only past nonzeros: no branch).
void moveOut(ScatteredVector& w, ScatteredVector& out, const std::vector<int>& slot) {
  const int n = w.size();
  out.index.resize(n);
  int* listed = out.index.data();
  double* v = w.value.data();
  double* o = out.value.data();
  int count = 0;
  for (int k = 0; k < n; ++k) {
    const double z = v[k];
    v[k] = 0.0;
    const int s = slot[k];
    o[s] = z;
    listed[count] = s;
    count += z != 0.0;
  }
  out.index.resize(count);
  w.index.clear();
}

}  // namespace

// v_k (times the inverse diagonal u_kk^{-1}, if given) spreads along line k of g:
// v_i -= g_ki v_k for the entries of the line. Returns the entries visited (none for v_k = 0).
inline long ForrestTomlinLu::spread(double* v, const Graph& g, int k, const double* inverse) {
  double vk = v[k];
  if (vk == 0.0) return 0;
  if (inverse != nullptr) {
    vk *= inverse[k];
    v[k] = vk;
  }
  for (int t = g.start[k], end = t + g.len[k]; t < end; ++t) v[g.index[t]] -= g.value[t] * vk;
  return g.len[k];
}

namespace {

/// Lists the reached pivots that hold a nonzero (every nonzero of w lies in the reach).
inline void listReach(ScatteredVector& w, const int* reach, int top, int n) {
  w.index.clear();
  for (int t = top; t < n; ++t)
    if (w.value[reach[t]] != 0.0) w.index.push_back(reach[t]);
}

}  // namespace

// Runs `step` on the pivots the listed entries of w reach in graph g, in topological order,
// when `sparse` allows, w's input is sparse and the reach holds at most max_reach pivots;
// otherwise `plain` runs step on every pivot in the stage's own order (w unlisted after).
template <class Step, class Plain>
void ForrestTomlinLu::stage(ScatteredVector& w, bool& listed, bool sparse, const Graph& g,
                            int max_reach, Step step, Plain plain) const {
  if (listed && sparse && w.count() <= kDenseInputFraction * n_) {
    const int top = reach(g, w.index, max_reach);
    if (top >= 0) {
      const int* reached = search_.reach.data();
      for (int t = top; t < n_; ++t) {
        search_.mark[reached[t]] = 0;
        step(reached[t]);
      }
      listReach(w, reached, top, n_);
      return;
    }
  }
  plain(step);
  listed = false;
}

// L w' = w: column j spreads w_j to the rows below it. L is block diagonal, so reaches stay
// inside KLU's blocks and the search always pays.
void ForrestTomlinLu::solveL(ScatteredVector& w, bool& listed, bool sparse) const {
  if (l_col_index_.empty()) return;
  double* v = w.value.data();
  auto step = [&](int j) { solve_work_ += spread(v, lColumns(), j, nullptr); };
  stage(w, listed, sparse, lColumns(), n_, step, [&](auto& f) {
    for (int j : l_nonempty_columns_) f(j);  // ascending
  });
}

// U w' = w, last pivot first: w_k /= u_kk, then column k spreads w_k to the rows above.
// The plain loop runs the steps of the spreading pivots only (in pivot order, the others add
// nothing to any row), then divides the others by their diagonal all at once.
void ForrestTomlinLu::solveU(ScatteredVector& w, bool& listed, bool sparse) const {
  double* v = w.value.data();
  auto step = [&](int k) { solve_work_ += spread(v, uColumns(), k, u_inverse_.data()); };
  stage(w, listed, sparse, uColumns(), static_cast<int>(kDenseReachFraction * n_), step,
        [&](auto& f) {
          for (int place = static_cast<int>(spreading_order_.size()) - 1; place >= 0; --place)
            if (spreading_order_[place] >= 0) f(spreading_order_[place]);
          const double* scale = u_inverse_if_empty_.data();
          for (int k = 0; k < n_; ++k) v[k] *= scale[k];
        });
}

// U^T w' = w, first pivot first: w_k /= u_kk, then row k spreads w_k to the columns right of it.
void ForrestTomlinLu::solveUTransposed(ScatteredVector& w, bool& listed, bool sparse) const {
  double* v = w.value.data();
  auto step = [&](int k) { solve_work_ += spread(v, uRows(), k, u_inverse_.data()); };
  stage(w, listed, sparse, uRows(), static_cast<int>(kDenseReachFraction * n_), step,
        [&](auto& f) {
          for (int k : order_)
            if (k >= 0) f(k);
        });
}

// L^T w' = w, last row first: row i spreads w_i to the columns left of it.
void ForrestTomlinLu::solveLTransposed(ScatteredVector& w, bool& listed, bool sparse) const {
  if (l_row_index_.empty()) return;
  double* v = w.value.data();
  auto step = [&](int i) { solve_work_ += spread(v, lRows(), i, nullptr); };
  stage(w, listed, sparse, lRows(), n_, step, [&](auto& f) {
    for (auto it = l_nonempty_rows_.rbegin(); it != l_nonempty_rows_.rend(); ++it) f(*it);
  });
}

// y_{p_i} -= r_i^T y for i = 1..t (oldest first).
void ForrestTomlinLu::applyRowEtas(ScatteredVector& w, bool listed) const {
  double* v = w.value.data();
  solve_work_ += static_cast<long>(eta_index_.size());
  for (size_t e = 0; e < eta_pivot_.size(); ++e) {
    double s = 0.0;
    for (int t = eta_start_[e]; t < eta_start_[e + 1]; ++t) s += eta_value_[t] * v[eta_index_[t]];
    if (s == 0.0) continue;
    const int p = eta_pivot_[e];
    if (listed && v[p] == 0.0) w.index.push_back(p);
    v[p] = listed ? keepListed(v[p] - s) : v[p] - s;  // a dense vector keeps exact zeros
  }
}

// w -= r_i w_{p_i} for i = t..1 (newest first).
void ForrestTomlinLu::applyRowEtasTransposed(ScatteredVector& w, bool listed) const {
  double* v = w.value.data();
  for (int e = static_cast<int>(eta_pivot_.size()) - 1; e >= 0; --e) {
    const double wp = v[eta_pivot_[e]];
    if (wp == 0.0) continue;
    solve_work_ += eta_start_[e + 1] - eta_start_[e];
    for (int t = eta_start_[e]; t < eta_start_[e + 1]; ++t) {
      const int j = eta_index_[t];
      if (listed && v[j] == 0.0) w.index.push_back(j);
      v[j] = listed ? keepListed(v[j] - eta_value_[t] * wp) : v[j] - eta_value_[t] * wp;
    }
  }
}

// ---- solves ---------------------------------------------------------------------------------

namespace {

/// to[map[i]] := from[i] for the listed entries of `from`, listing them in `to` and clearing
/// `from` (the moves into pivot space and out of it).
void moveListed(ScatteredVector& from, ScatteredVector& to, const std::vector<int>& map) {
  for (int i : from.index) {
    const double v = from.value[i];
    from.value[i] = 0.0;
    if (v == 0.0) continue;
    to.value[map[i]] = v;
    to.index.push_back(map[i]);
  }
  from.index.clear();
}

/// x[slot[k]] := w[k] and w := 0: by w's list when it is current, else by one pass over all.
void moveBack(ScatteredVector& w, ScatteredVector& x, const std::vector<int>& slot, bool listed) {
  if (listed) moveListed(w, x, slot);
  else moveOut(w, x, slot);
}

}  // namespace

void ForrestTomlinLu::ftran(ScatteredVector& x, bool hyper_sparse, bool keep_spike) {
  ScatteredVector& w = w_;
  moveListed(x, w, pivot_of_row_);  // w = P x (pivot space)
  bool listed = true;
  solveL(w, listed, hyper_sparse);
  applyRowEtas(w, listed);
  if (keep_spike) {
    if (!listed) w.rebuildIndex(), listed = true;
    spike_.copyFrom(w);
    spike_valid_ = true;
  }
  solveU(w, listed, hyper_sparse);
  moveBack(w, x, position_of_pivot_, listed);  // x = Q w (basis positions)
}

void ForrestTomlinLu::btran(ScatteredVector& y, bool hyper_sparse) const {
  ScatteredVector& w = w_;
  moveListed(y, w, pivot_of_position_);  // w = Q^T y (pivot space)
  bool listed = true;
  solveUTransposed(w, listed, hyper_sparse);
  applyRowEtasTransposed(w, listed);
  solveLTransposed(w, listed, hyper_sparse);
  moveBack(w, y, row_of_pivot_, listed);  // y = P^T w (rows of B)
}

void ForrestTomlinLu::ftran(std::vector<double>& x, bool keep_spike) {
  ScatteredVector& w = w_;
  for (int k = 0; k < n_; ++k) w.value[k] = x[row_of_pivot_[k]];
  bool listed = false;
  solveL(w, listed, false);
  applyRowEtas(w, false);
  if (keep_spike) {
    spike_.clear();
    spike_.value = w.value;
    spike_.rebuildIndex();
    spike_valid_ = true;
  }
  solveU(w, listed, false);
  for (int k = 0; k < n_; ++k) x[position_of_pivot_[k]] = w.value[k];
  std::fill(w.value.begin(), w.value.end(), 0.0);
}

// The steps of ftran's plain loops (solveL, applyRowEtas, solveU), each on K vectors at once.
template <int K>
void ForrestTomlinLu::ftranInterleaved(ScatteredVector* const* xs, bool keep_spike) {
  const int n = n_;
  // multi_ is all zero between calls (its last pass below clears what it reads).
  const std::size_t size = static_cast<std::size_t>(n) * K;
  if (multi_.size() < size) multi_.assign(size, 0.0);
  double* w = multi_.data();
  for (int t = 0; t < K; ++t) {  // w_t = P x_t (pivot space)
    ScatteredVector& x = *xs[t];
    for (int i : x.index) {
      w[pivot_of_row_[i] * K + t] = x.value[i];
      x.value[i] = 0.0;
    }
    x.index.clear();
  }
  for (int j : l_nonempty_columns_) {  // L: column j spreads w_j to the rows below it
    const double* wj = w + static_cast<std::size_t>(j) * K;
    bool any = false;
    for (int t = 0; t < K; ++t) any = any || wj[t] != 0.0;
    if (!any) continue;
    solve_work_ += l_col_len_[j];
    double v[K];
    for (int t = 0; t < K; ++t) v[t] = wj[t];
    for (int e = l_col_start_[j], end = e + l_col_len_[j]; e < end; ++e) {
      double* wi = w + static_cast<std::size_t>(l_col_index_[e]) * K;
      const double l = l_col_value_[e];
      for (int t = 0; t < K; ++t) wi[t] -= l * v[t];
    }
  }
  solve_work_ += static_cast<long>(eta_index_.size());
  for (std::size_t e = 0; e < eta_pivot_.size(); ++e) {  // y_p -= r^T y, oldest first
    double sum[K] = {};
    for (int t2 = eta_start_[e]; t2 < eta_start_[e + 1]; ++t2) {
      const double* wi = w + static_cast<std::size_t>(eta_index_[t2]) * K;
      for (int t = 0; t < K; ++t) sum[t] += eta_value_[t2] * wi[t];
    }
    double* wp = w + static_cast<std::size_t>(eta_pivot_[e]) * K;
    for (int t = 0; t < K; ++t) wp[t] -= sum[t];
  }
  if (keep_spike) {
    spike_.clear();
    for (int k = 0; k < n; ++k) spike_.value[k] = w[static_cast<std::size_t>(k) * K];
    spike_.rebuildIndex();
    spike_valid_ = true;
  }
  for (int place = static_cast<int>(spreading_order_.size()) - 1; place >= 0; --place) {
    const int k = spreading_order_[place];  // U: w_k /= u_kk, column k spreads to the rows above
    if (k < 0) continue;
    double* wk = w + static_cast<std::size_t>(k) * K;
    bool any = false;
    double v[K];
    for (int t = 0; t < K; ++t) {
      v[t] = wk[t] * u_inverse_[k];
      wk[t] = v[t];
      any = any || v[t] != 0.0;
    }
    if (!any) continue;
    solve_work_ += u_col_len_[k];
    for (int e = u_col_start_[k], end = e + u_col_len_[k]; e < end; ++e) {
      double* wi = w + static_cast<std::size_t>(u_col_index_[e]) * K;
      const double u = u_col_value_[e];
      for (int t = 0; t < K; ++t) wi[t] -= u * v[t];
    }
  }
  for (int k = 0; k < n; ++k) {  // the pivots without U entries, then x_t = Q w_t
    const double scale = u_inverse_if_empty_[k];
    const int pos = position_of_pivot_[k];
    double* wk = w + static_cast<std::size_t>(k) * K;
    for (int t = 0; t < K; ++t) {
      xs[t]->value[pos] = wk[t] * scale;
      wk[t] = 0.0;
    }
  }
  for (int t = 0; t < K; ++t) xs[t]->rebuildIndex();
}

void ForrestTomlinLu::ftranDense(ScatteredVector* const* xs, int count, bool keep_spike) {
  if (count == 2) ftranInterleaved<2>(xs, keep_spike);
  else ftranInterleaved<3>(xs, keep_spike);
}

void ForrestTomlinLu::btran(std::vector<double>& y) const {
  ScatteredVector& w = w_;
  for (int k = 0; k < n_; ++k) w.value[k] = y[position_of_pivot_[k]];
  bool listed = false;
  solveUTransposed(w, listed, false);
  applyRowEtasTransposed(w, false);
  solveLTransposed(w, listed, false);
  for (int k = 0; k < n_; ++k) y[row_of_pivot_[k]] = w.value[k];
  std::fill(w.value.begin(), w.value.end(), 0.0);
}

// ---- the update -----------------------------------------------------------------------------

void ForrestTomlinLu::appendToRow(int i, int column, double value, int column_slot) {
  if (u_row_len_[i] == u_row_capacity_[i]) {  // full: move row i to the end with more room
    const int old = u_row_start_[i], len = u_row_len_[i];
    const int capacity = 2 * len + 4;
    const int start = static_cast<int>(u_row_index_.size());
    u_row_index_.resize(start + capacity);
    u_row_slot_.resize(start + capacity);
    u_row_value_.resize(start + capacity);
    std::copy(u_row_index_.begin() + old, u_row_index_.begin() + old + len,
              u_row_index_.begin() + start);
    std::copy(u_row_slot_.begin() + old, u_row_slot_.begin() + old + len,
              u_row_slot_.begin() + start);
    std::copy(u_row_value_.begin() + old, u_row_value_.begin() + old + len,
              u_row_value_.begin() + start);
    u_row_start_[i] = start;
    u_row_capacity_[i] = capacity;
  }
  const int t = u_row_start_[i] + u_row_len_[i]++;
  u_row_index_[t] = column;
  u_row_value_[t] = value;
  u_row_slot_[t] = column_slot;
}

void ForrestTomlinLu::removeFromRow(int i, int column_slot) {
  const int start = u_row_start_[i];
  const int last = start + u_row_len_[i] - 1;
  for (int t = start; t <= last; ++t) {
    if (u_row_slot_[t] != column_slot) continue;
    u_row_index_[t] = u_row_index_[last];
    u_row_value_[t] = u_row_value_[last];
    u_row_slot_[t] = u_row_slot_[last];
    --u_row_len_[i];
    return;
  }
}

bool ForrestTomlinLu::update(int position, double alpha, double drop) {
  if (!spike_valid_ || position < 0 || position >= n_) return false;
  const int p = pivot_of_position_[position];
  // v = U^{-T} e_p; r = -u_pp v off p (file comment).
  ScatteredVector& v = scratch_;
  v.clear();
  v.add(p, 1.0);
  bool listed = true;
  solveUTransposed(v, listed, true);
  if (!listed) v.rebuildIndex();
  const double u_pp = u_diagonal_[p];
  const double* s = spike_.value.data();
  double pivot = s[p];
  for (int j : v.index)
    if (j != p) pivot += u_pp * v.value[j] * s[j];  // s_p - r^T s with r_j = -u_pp v_j
  const double expected = alpha * u_pp;
  if (!(std::abs(pivot - expected) <= kPivotAgreement * std::max(1.0, std::abs(expected))) ||
      pivot == 0.0) {
    v.clear();
    return false;
  }
  // The row eta R = I - e_p r^T.
  for (int j : v.index) {
    if (j == p || v.value[j] == 0.0) continue;
    eta_index_.push_back(j);
    eta_value_.push_back(-u_pp * v.value[j]);
  }
  eta_pivot_.push_back(p);
  eta_start_.push_back(static_cast<int>(eta_index_.size()));
  update_nonzeros_ += eta_start_.back() - eta_start_[eta_start_.size() - 2];
  v.clear();
  // Row p leaves U: its entries are zeroed in the column pool.
  for (int t = u_row_start_[p], end = t + u_row_len_[p]; t < end; ++t)
    u_col_value_[u_row_slot_[t]] = 0.0;
  u_row_len_[p] = 0;
  // The old column p leaves U: its entries leave their rows.
  for (int t = u_col_start_[p], end = t + u_col_len_[p]; t < end; ++t)
    if (u_col_value_[t] != 0.0) removeFromRow(u_col_index_[t], t);
  // The spike becomes column p, appended to the pool (and to its rows).
  double spike_max = 0.0;
  for (int i : spike_.index) spike_max = std::max(spike_max, std::abs(s[i]));
  const double cut = drop * spike_max;
  u_col_start_[p] = static_cast<int>(u_col_index_.size());
  for (int i : spike_.index) {
    if (i == p || !(std::abs(s[i]) > cut)) continue;
    const int t = static_cast<int>(u_col_index_.size());
    u_col_index_.push_back(i);
    u_col_value_.push_back(s[i]);
    appendToRow(i, p, s[i], t);
  }
  u_col_len_[p] = static_cast<int>(u_col_index_.size()) - u_col_start_[p];
  update_nonzeros_ += u_col_len_[p];
  u_diagonal_[p] = pivot;
  u_inverse_[p] = 1.0 / pivot;
  // Pivot p moves to the end of the order (and of the spreading order if its column has
  // entries).
  order_[place_in_order_[p]] = -1;
  place_in_order_[p] = static_cast<int>(order_.size());
  order_.push_back(p);
  if (place_in_spreading_[p] >= 0) spreading_order_[place_in_spreading_[p]] = -1;
  place_in_spreading_[p] = -1;
  if (u_col_len_[p] > 0) {
    place_in_spreading_[p] = static_cast<int>(spreading_order_.size());
    spreading_order_.push_back(p);
  }
  u_inverse_if_empty_[p] = u_col_len_[p] == 0 ? u_inverse_[p] : 1.0;
  spike_.clear();
  spike_valid_ = false;
  return true;
}

}  // namespace discern::lp
