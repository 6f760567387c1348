#include "lp/postsolve_stack.hpp"

namespace discern::lp {

void PostsolveStack::emptyRow(int row) { records_.push_back({Kind::EmptyRow, row}); }

void PostsolveStack::freeRow(int row) { records_.push_back({Kind::FreeRow, row}); }

void PostsolveStack::fixedColumn(int col, double value, double cost) {
  Record r{Kind::FixedColumn};
  r.col = col;
  r.value = value;
  r.cost = cost;
  records_.push_back(r);
}

void PostsolveStack::emptyColumn(int col, double value, BasisStatus status, double cost) {
  Record r{Kind::EmptyColumn};
  r.col = col;
  r.value = value;
  r.cost = cost;
  r.status = status;
  records_.push_back(r);
}

void PostsolveStack::pushBoundRecord(Kind kind, int row, int col, double value,
                                     bool lower_from_row, bool upper_from_row, bool fixed_after) {
  Record r{kind, row, col, value};
  r.lower_from_row = lower_from_row;
  r.upper_from_row = upper_from_row;
  r.fixed_after = fixed_after;
  records_.push_back(r);
}

void PostsolveStack::singletonRow(int row, int col, double coef, bool lower_from_row,
                                  bool upper_from_row, bool fixed_after) {
  pushBoundRecord(Kind::SingletonRow, row, col, coef, lower_from_row, upper_from_row, fixed_after);
}

void PostsolveStack::freeColumnSingleton(int row, int col, double coef, double dual,
                                         double s_value, bool s_at_lower,
                                         const std::vector<std::pair<int, double>>& others) {
  Record r{Kind::FreeColumnSingleton, row, col, coef};
  r.dual = dual;
  r.s_value = s_value;
  r.s_at_lower = s_at_lower;
  r.first = static_cast<int>(others_.size());
  others_.insert(others_.end(), others.begin(), others.end());
  r.last = static_cast<int>(others_.size());
  records_.push_back(r);
}

void PostsolveStack::parallelRow(int kept, int removed, double lambda, bool lower_from_removed,
                                 bool upper_from_removed, bool fixed_after) {
  pushBoundRecord(Kind::ParallelRow, kept, removed, lambda, lower_from_removed, upper_from_removed,
                  fixed_after);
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
  for (int t = r.first; t < r.last; ++t) {
    const auto [k, a] = others_[t];
    rest += a * sol.x[k];
  }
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

void PostsolveStack::undo(const core::SparseMatrix& a, LpSolution& sol) const {
  for (auto it = records_.rbegin(); it != records_.rend(); ++it) {
    const Record& r = *it;
    switch (r.kind) {
      case Kind::EmptyRow:
      case Kind::FreeRow:
        sol.y[r.row] = 0.0;
        sol.basis.rows[r.row] = BasisStatus::Basic;
        break;
      case Kind::FixedColumn:
      case Kind::EmptyColumn: {
        // d_j = c_j - sum_i a_ij y_i over the rows restored so far (the others still have y = 0).
        const double dj = r.cost - a.columnDot(r.col, sol.y);
        sol.x[r.col] = r.value;
        sol.d[r.col] = dj;
        if (r.kind == Kind::EmptyColumn)
          sol.basis.columns[r.col] = r.status;
        else  // l = u: either status is right; pick the one the sign of d_j fits
          sol.basis.columns[r.col] = dj >= 0.0 ? BasisStatus::AtLower : BasisStatus::AtUpper;
        break;
      }
      case Kind::SingletonRow:
        undoSingletonRow(r, sol);
        break;
      case Kind::FreeColumnSingleton:
        undoFreeColumnSingleton(r, sol);
        break;
      case Kind::ParallelRow:
        undoParallelRow(r, sol);
        break;
    }
  }
}

void PostsolveStack::undoFarkas(const core::SparseMatrix& a, std::vector<double>& y) const {
  for (auto it = records_.rbegin(); it != records_.rend(); ++it) {
    const Record& r = *it;
    switch (r.kind) {
      case Kind::SingletonRow: {
        y[r.row] = 0.0;
        const double zk = a.columnDot(r.col, y);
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
      case Kind::EmptyRow:
      case Kind::FreeRow:
      case Kind::FreeColumnSingleton:
        y[r.row] = 0.0;
        break;
      case Kind::FixedColumn:
      case Kind::EmptyColumn:
        break;
    }
  }
}

}  // namespace discern::lp
