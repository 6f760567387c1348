#include "lp/postsolve_stack.hpp"

namespace discern::lp {

int PostsolveStack::store(const LineEntries& entries) {
  const int first = static_cast<int>(entries_.size());
  entries_.insert(entries_.end(), entries.begin(), entries.end());
  return first;
}

double PostsolveStack::dot(int first, int last, const std::vector<double>& y) const {
  double s = 0.0;
  for (int t = first; t < last; ++t) s += entries_[t].second * y[entries_[t].first];
  return s;
}

void PostsolveStack::emptyRow(int row) { records_.push_back({Kind::EmptyRow, row}); }

void PostsolveStack::freeRow(int row) { records_.push_back({Kind::FreeRow, row}); }

void PostsolveStack::push(Record r, const LineEntries& entries) {
  r.first = store(entries);
  r.last = static_cast<int>(entries_.size());
  records_.push_back(r);
}

void PostsolveStack::fixedColumn(int col, double value, double cost, BasisStatus status,
                                 const LineEntries& entries) {
  push({.kind = Kind::FixedColumn, .col = col, .value = value, .cost = cost, .status = status},
       entries);
}

void PostsolveStack::singletonRow(int row, int col, double coef, bool lower_from_row,
                                  bool upper_from_row, bool fixed_after,
                                  const LineEntries& column) {
  push({.kind = Kind::SingletonRow, .row = row, .col = col, .value = coef,
        .lower_from_row = lower_from_row, .upper_from_row = upper_from_row,
        .fixed_after = fixed_after},
       column);
}

void PostsolveStack::freeColumnSingleton(int row, int col, double coef, double dual,
                                         double s_value, bool s_at_lower,
                                         const LineEntries& others) {
  push({.kind = Kind::FreeColumnSingleton, .row = row, .col = col, .value = coef, .dual = dual,
        .s_value = s_value, .s_at_lower = s_at_lower},
       others);
}

void PostsolveStack::parallelRow(int kept, int removed, double lambda, bool lower_from_removed,
                                 bool upper_from_removed, bool fixed_after) {
  push({.kind = Kind::ParallelRow, .row = kept, .col = removed, .value = lambda,
        .lower_from_row = lower_from_removed, .upper_from_row = upper_from_removed,
        .fixed_after = fixed_after},
       {});
}

void PostsolveStack::substitution(const Substitution& s, const LineEntries& row,
                                  const LineEntries& column, const LineEntries& kept_column) {
  Substituted t{s};
  t.row_first = store(row);
  t.row_last = t.column_first = static_cast<int>(entries_.size());
  store(column);
  t.column_last = t.kept_first = static_cast<int>(entries_.size());
  store(kept_column);
  t.kept_last = static_cast<int>(entries_.size());
  Record r{Kind::Substitution, s.row, s.eliminated};
  r.other = static_cast<int>(substitutions_.size());
  substitutions_.push_back(t);
  records_.push_back(r);
}

void PostsolveStack::forcingRow(int row, bool row_at_upper, const std::vector<ForcedColumn>& columns,
                                const std::vector<LineEntries>& entries) {
  Record r{Kind::ForcingRow, row};
  r.row_at_upper = row_at_upper;
  r.first = static_cast<int>(forced_.size());
  for (std::size_t t = 0; t < columns.size(); ++t) {
    Forced f{columns[t]};
    f.first = store(entries[t]);
    f.last = static_cast<int>(entries_.size());
    forced_.push_back(f);
  }
  r.last = static_cast<int>(forced_.size());
  records_.push_back(r);
}

// ---- undo: primal, dual and basis -----------------------------------------------------------

/// d_j = c_j - sum_r a_rj y_r over its entries then; a fixed column (l = u) takes the status
/// the sign of d_j fits, the others the status of their bound.
void PostsolveStack::undoFixedColumn(const Record& r, LpSolution& sol) const {
  const double dj = r.cost - dot(r.first, r.last, sol.y);
  sol.x[r.col] = r.value;
  sol.d[r.col] = dj;
  BasisStatus status = r.status;
  if (status == BasisStatus::Basic) status = dj >= 0.0 ? BasisStatus::AtLower : BasisStatus::AtUpper;
  sol.basis.columns[r.col] = status;
}

/// Parallel rows i (kept) and k = lambda * i (removed) (Andersen & Andersen 1995, sect. 3.5 and
/// 4): the joined row's activity s = a_i x gives row k the activity lambda s. If the joined row
/// is nonbasic at a bound that came from row k, row k is the active one: its logical turns
/// nonbasic at its own matching bound (the same side for lambda > 0, the other for lambda < 0)
/// and takes the price, y_k = y_i / lambda, y_i = 0, while row i's logical turns basic. Then
/// a_k y_k = a_i y_i on every column that was present, so no reduced cost changes; the signs
/// fit (y_i >= 0 at a lower bound becomes y_k >= 0 at k's lower bound for lambda > 0, y_k <= 0 at
/// its upper bound for lambda < 0). Otherwise row k is inactive: y_k = 0, logical basic.
/// For joined bounds that were equal, the sign of y_i says which side is active.
void PostsolveStack::undoParallelRow(const Record& r, LpSolution& sol) const {
  const int i = r.row, k = r.col;
  sol.y[k] = 0.0;
  sol.basis.rows[k] = BasisStatus::Basic;
  BasisStatus& status_i = sol.basis.rows[i];
  if (status_i == BasisStatus::Basic || status_i == BasisStatus::Free) return;
  bool at_lower = status_i == BasisStatus::AtLower;
  if (r.fixed_after) at_lower = sol.y[i] >= 0.0;
  if (!(at_lower ? r.lower_from_row : r.upper_from_row)) {
    status_i = at_lower ? BasisStatus::AtLower : BasisStatus::AtUpper;
    return;
  }
  sol.basis.rows[k] = at_lower == (r.value > 0.0) ? BasisStatus::AtLower : BasisStatus::AtUpper;
  sol.y[k] = sol.y[i] / r.value;
  sol.y[i] = 0.0;
  status_i = BasisStatus::Basic;
}

/// Free column singleton x_j in row i (Andersen & Andersen 1995, sect. 3.4):
///   x_j = (s - sum_k a_ik x_k) / a_ij,  y_i = c_j / a_ij,  d_j = 0,
/// x_j basic and row i's logical nonbasic at the bound s. The other columns' d_k stay: their
/// cost returns from c_k - a_ik y_i to c_k while row i subtracts a_ik y_i.
/// The basis grows as [[B, 0], [r, a_ij]]: column j has no entry in the rows restored so far.
void PostsolveStack::undoFreeColumnSingleton(const Record& r, LpSolution& sol) const {
  double rest = 0.0;
  for (int t = r.first; t < r.last; ++t) rest += entries_[t].second * sol.x[entries_[t].first];
  sol.x[r.col] = (r.s_value - rest) / r.value;
  sol.d[r.col] = 0.0;
  sol.y[r.row] = r.dual;
  sol.basis.columns[r.col] = BasisStatus::Basic;
  sol.basis.rows[r.row] = r.s_at_lower ? BasisStatus::AtLower : BasisStatus::AtUpper;
}

/// Singleton row i: coef * x_k in [rl, ru] was turned into bounds of x_k.
/// With d_k the reduced cost of x_k in the problem without row i, x_k sits at the bound it is
/// nonbasic at (for a fixed x_k: the lower one if d_k >= 0, else the upper one, so that the sign
/// of d_k fits). If that bound is the row's, the row is active: its logical turns nonbasic at
/// the matching row bound and x_k basic, and the row takes over x_k's reduced cost:
///   y_i = d_k / coef,  d_k <- d_k - coef * y_i = 0        (Andersen & Andersen 1995, sect. 4.2)
/// The sign is right: d_k >= 0 at x_k's lower bound, which is the row's lower bound when coef > 0
/// (so y_i >= 0) and its upper bound when coef < 0 (so y_i <= 0); likewise at the upper bound.
/// Otherwise (x_k basic, or at a bound of its own) the row is inactive: y_i = 0, logical basic.
void PostsolveStack::undoSingletonRow(const Record& r, LpSolution& sol) const {
  BasisStatus& col_status = sol.basis.columns[r.col];
  BasisStatus& row_status = sol.basis.rows[r.row];
  double& dk = sol.d[r.col];
  sol.y[r.row] = 0.0;
  row_status = BasisStatus::Basic;
  if (col_status == BasisStatus::Basic || col_status == BasisStatus::Free) return;

  bool at_lower = col_status == BasisStatus::AtLower;
  if (r.fixed_after) at_lower = dk >= 0.0;
  const bool row_bound_active = at_lower ? r.lower_from_row : r.upper_from_row;
  if (!row_bound_active) {
    col_status = at_lower ? BasisStatus::AtLower : BasisStatus::AtUpper;
    return;
  }
  // x_k >= rl/coef (coef > 0) or x_k >= ru/coef (coef < 0) is the active lower bound, etc.
  const bool row_at_lower = at_lower == (r.value > 0.0);
  row_status = row_at_lower ? BasisStatus::AtLower : BasisStatus::AtUpper;
  sol.y[r.row] = dk / r.value;
  dk = 0.0;
  col_status = BasisStatus::Basic;
}

/// Substitution of x_j from the equality row i: x_j = (b - sum_k a_ik x_k) / a_ij. The reduced
/// LP had c'_k = c_k - c_j a_ik / a_ij and a'_rk = a_rk - a_rj a_ik / a_ij, so with
/// y_i = (c_j - sum_{r != i} a_rj y_r - d_j) / a_ij the original's reduced costs are d_j and
///     d_k = d'_k + (a_ik / a_ij) d_j   for the columns k of row i.
/// If x_j is implied free, or the doubleton's x_k is basic or at a bound of its own, x_j is
/// basic: d_j = 0 and every d_k = d'_k. If the doubleton's x_k sits at a bound that came from
/// x_j's, x_j is the one at its bound: x_k turns basic (d_k = 0), and d_j = -(a_ij / a_ik) d'_k,
/// whose sign fits x_j's bound (x_k = (b - a_ij x_j) / a_ik maps x_j's lower bound to x_k's lower
/// one when -a_ij / a_ik > 0, to its upper one otherwise). Row i is an equality: its logical is
/// nonbasic either way.
void PostsolveStack::undoSubstitution(const Record& r, LpSolution& sol) const {
  const Substituted& t = substitutions_[r.other];
  const Substitution& s = t.s;
  const int j = s.eliminated;
  double rest = 0.0;
  for (int e = t.row_first; e < t.row_last; ++e) rest += entries_[e].second * sol.x[entries_[e].first];
  sol.x[j] = (s.rhs - rest) / s.coef;
  double dj = 0.0;
  sol.basis.columns[j] = BasisStatus::Basic;
  if (s.kept >= 0) {
    BasisStatus& status_k = sol.basis.columns[s.kept];
    double& dk = sol.d[s.kept];
    bool at_lower = status_k == BasisStatus::AtLower;
    const bool at_bound = at_lower || status_k == BasisStatus::AtUpper;
    if (at_bound && s.fixed_after) at_lower = dk >= 0.0;
    if (at_bound && (at_lower ? s.lower_from_eliminated : s.upper_from_eliminated)) {
      const double ratio = s.coef / s.coef_kept;
      dj = -ratio * dk;
      dk = 0.0;
      status_k = BasisStatus::Basic;
      const bool j_at_lower = at_lower == (-ratio > 0.0);
      sol.basis.columns[j] = j_at_lower ? BasisStatus::AtLower : BasisStatus::AtUpper;
    }
  }
  sol.d[j] = dj;
  sol.y[s.row] = (s.cost - dot(t.column_first, t.column_last, sol.y) - dj) / s.coef;
  sol.basis.rows[s.row] = BasisStatus::AtLower;
}

double PostsolveStack::forcingMultiplier(const Record& r, const std::vector<double>& v,
                                         int& attained) const {
  // Row at its upper bound (columns at the least activity): y_i <= 0 and, for every column,
  // y_i <= v_t / a_t; at its lower bound: y_i >= 0 and y_i >= v_t / a_t.
  double y = 0.0;
  attained = -1;
  for (int t = r.first; t < r.last; ++t) {
    const ForcedColumn& c = forced_[t].column;
    if (c.fixed) continue;
    const double bound = v[t - r.first] / c.coef;
    if (r.row_at_upper ? bound < y : bound > y) {
      y = bound;
      attained = t - r.first;
    }
  }
  return y;
}

/// Forcing row i (Andersen & Andersen 1995, sect. 3.2 and 4): every column sits at the bound of
/// the row's extreme activity. With d_t^0 = c_t - sum_{r != i} a_rt y_r, the row's price y_i of
/// the sign its active bound allows makes d_t = d_t^0 - a_it y_i fit each column's bound
/// (forcingMultiplier). When y_i != 0, the column that sets it turns basic (d = 0) and the row's
/// logical nonbasic; otherwise the logical is basic.
void PostsolveStack::undoForcingRow(const Record& r, LpSolution& sol) const {
  std::vector<double> v(r.last - r.first);
  for (int t = r.first; t < r.last; ++t) {
    const Forced& f = forced_[t];
    sol.x[f.column.col] = f.column.value;
    v[t - r.first] = f.column.cost - dot(f.first, f.last, sol.y);
  }
  int attained;
  const double y = forcingMultiplier(r, v, attained);
  sol.y[r.row] = y;
  for (int t = r.first; t < r.last; ++t) {
    const ForcedColumn& c = forced_[t].column;
    const double dk = v[t - r.first] - c.coef * y;
    sol.d[c.col] = dk;
    const bool at_lower = c.fixed ? dk >= 0.0 : c.at_lower;
    sol.basis.columns[c.col] = at_lower ? BasisStatus::AtLower : BasisStatus::AtUpper;
  }
  if (attained < 0) {
    sol.basis.rows[r.row] = BasisStatus::Basic;
    return;
  }
  const int col = forced_[r.first + attained].column.col;
  sol.d[col] = 0.0;
  sol.basis.columns[col] = BasisStatus::Basic;
  sol.basis.rows[r.row] = r.row_at_upper ? BasisStatus::AtUpper : BasisStatus::AtLower;
}

void PostsolveStack::undo(LpSolution& sol) const {
  for (auto it = records_.rbegin(); it != records_.rend(); ++it) {
    const Record& r = *it;
    switch (r.kind) {
      case Kind::EmptyRow:
      case Kind::FreeRow:
        sol.y[r.row] = 0.0;
        sol.basis.rows[r.row] = BasisStatus::Basic;
        break;
      case Kind::FixedColumn: undoFixedColumn(r, sol); break;
      case Kind::SingletonRow: undoSingletonRow(r, sol); break;
      case Kind::FreeColumnSingleton: undoFreeColumnSingleton(r, sol); break;
      case Kind::ParallelRow: undoParallelRow(r, sol); break;
      case Kind::Substitution: undoSubstitution(r, sol); break;
      case Kind::ForcingRow: undoForcingRow(r, sol); break;
    }
  }
}

// ---- undo: a Farkas row ---------------------------------------------------------------------

void PostsolveStack::undoSubstitutionFarkas(const Record& r, std::vector<double>& y) const {
  const Substituted& t = substitutions_[r.other];
  const Substitution& s = t.s;
  const double z_j = dot(t.column_first, t.column_last, y);
  y[s.row] = -z_j / s.coef;
  if (s.kept < 0) return;
  const double z_k_before = dot(t.kept_first, t.kept_last, y);
  const double z_k = z_k_before - (s.coef_kept / s.coef) * z_j;  // in the reduced LP
  if ((z_k > 0.0 && s.upper_from_eliminated) || (z_k < 0.0 && s.lower_from_eliminated))
    y[s.row] = -z_k_before / s.coef_kept;
}

void PostsolveStack::undoFarkas(std::vector<double>& y) const {
  for (auto it = records_.rbegin(); it != records_.rend(); ++it) {
    const Record& r = *it;
    switch (r.kind) {
      case Kind::SingletonRow: {
        y[r.row] = 0.0;
        const double zk = dot(r.first, r.last, y);
        if ((zk > 0.0 && r.upper_from_row) || (zk < 0.0 && r.lower_from_row)) y[r.row] = -zk / r.value;
        break;
      }
      case Kind::ParallelRow: {
        const int i = r.row, k = r.col;
        y[k] = 0.0;
        if ((y[i] > 0.0 && r.lower_from_row) || (y[i] < 0.0 && r.upper_from_row)) {
          y[k] = y[i] / r.value;
          y[i] = 0.0;
        }
        break;
      }
      case Kind::Substitution: undoSubstitutionFarkas(r, y); break;
      case Kind::ForcingRow: {
        std::vector<double> v(r.last - r.first);
        for (int t = r.first; t < r.last; ++t) v[t - r.first] = -dot(forced_[t].first, forced_[t].last, y);
        int attained;
        y[r.row] = forcingMultiplier(r, v, attained);
        break;
      }
      case Kind::EmptyRow:
      case Kind::FreeRow:
      case Kind::FreeColumnSingleton:
        y[r.row] = 0.0;
        break;
      case Kind::FixedColumn:
        break;
    }
  }
}

}  // namespace discern::lp
