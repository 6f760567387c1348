#include "lp/presolve.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

namespace discern::lp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Largest relative difference |a_kj - lambda a_ij| / max(|a_kj|, |lambda a_ij|) of two rows
/// taken as parallel.
constexpr double kParallelTol = 1e-12;

/// The LP while it is being reduced: the original matrix (by columns and by rows) with flags for
/// what is still present, the current bounds, and how many present entries each line has.
struct Work {
  const LpProblem& p;
  core::SparseMatrix rows;  // A^T: row i's entries are rows.index/value in [start[i], start[i+1])
  std::vector<double> cost, cl, cu, rl, ru;  // cost changes with free column singletons
  double offset;
  std::vector<char> row_alive, col_alive;
  std::vector<int> row_count, col_count;

  explicit Work(const LpProblem& problem)
      : p(problem), rows(problem.a.transposed()), cost(problem.cost), cl(problem.col_lower), cu(problem.col_upper),
        rl(problem.row_lower), ru(problem.row_upper), offset(problem.offset),
        row_alive(problem.numRows(), 1), col_alive(problem.numCols(), 1),
        row_count(problem.numRows()), col_count(problem.numCols()) {
    for (int i = 0; i < problem.numRows(); ++i) row_count[i] = rows.columnLength(i);
    for (int j = 0; j < problem.numCols(); ++j) col_count[j] = problem.a.columnLength(j);
  }

  /// Drops row i: its columns lose one entry each.
  void removeRow(int i) {
    row_alive[i] = 0;
    for (int k = rows.start[i]; k < rows.start[i + 1]; ++k)
      if (col_alive[rows.index[k]]) --col_count[rows.index[k]];
  }

  /// Drops column j at x_j = value: rl <= a_i x <= ru becomes
  /// rl - a_ij v <= a_i x - a_ij v <= ru - a_ij v, and the objective gains c_j v.
  void removeColumn(int j, double value) {
    col_alive[j] = 0;
    offset += cost[j] * value;
    for (int k = p.a.start[j]; k < p.a.start[j + 1]; ++k) {
      const int i = p.a.index[k];
      if (!row_alive[i]) continue;
      --row_count[i];
      const double shift = p.a.value[k] * value;
      if (rl[i] > -kInf) rl[i] -= shift;
      if (ru[i] < kInf) ru[i] -= shift;
    }
  }

  /// The present entries (column, value) of row i, but column `skip`.
  std::vector<std::pair<int, double>> rowEntries(int i, int skip) const {
    std::vector<std::pair<int, double>> out;
    for (int k = rows.start[i]; k < rows.start[i + 1]; ++k)
      if (col_alive[rows.index[k]] && rows.index[k] != skip) out.push_back({rows.index[k], rows.value[k]});
    return out;
  }

  /// The one present entry (row, value) of column j.
  std::pair<int, double> singleColumnEntry(int j) const {
    for (int k = p.a.start[j]; k < p.a.start[j + 1]; ++k)
      if (row_alive[p.a.index[k]]) return {p.a.index[k], p.a.value[k]};
    return {-1, 0.0};
  }

  /// Column singleton j (entry a in row i): are its bounds implied by the row?
  /// With rest = sum_{k != j} a_ik x_k in [L, U] (from the other columns' bounds) and
  /// rl <= a x_j + rest <= ru, x_j lies in [(rl - U)/a, (ru - L)/a] for a > 0 and in
  /// [(ru - L)/a, (rl - U)/a] for a < 0. If that is inside [l_j, u_j] (within tol), x_j's bounds
  /// can never be active: x_j is implied free (Andersen & Andersen 1995, sect. 3.4).
  bool impliedFree(int j, int i, double a, double tol) const {
    double rest_lo = 0.0, rest_hi = 0.0;  // -inf / +inf at worst, never inf - inf
    for (int k = rows.start[i]; k < rows.start[i + 1]; ++k) {
      const int col = rows.index[k];
      if (!col_alive[col] || col == j) continue;
      const double v = rows.value[k];
      rest_lo += v > 0.0 ? v * cl[col] : v * cu[col];
      rest_hi += v > 0.0 ? v * cu[col] : v * cl[col];
    }
    const double lo = a > 0.0 ? (rl[i] - rest_hi) / a : (ru[i] - rest_lo) / a;
    const double hi = a > 0.0 ? (ru[i] - rest_lo) / a : (rl[i] - rest_hi) / a;
    return lo >= cl[j] - tol && hi <= cu[j] + tol;
  }

  /// Row k parallel to row i: a_k = lambda a_i over the present columns.
  struct ParallelPair {
    int kept, removed;
    double lambda;
  };

  /// The pairs (i, k), i < k, of present rows with two or more present entries and
  /// a_k = lambda a_i (Andersen & Andersen 1995, sect. 3.5). Candidates are grouped by a hash
  /// of the column pattern and the entries divided by the row's first entry, as Bixby & Wagner
  /// (1987) do; a pair counts only if every entry agrees to kParallelTol (relative). Each
  /// removed row is paired with the first row of its class.
  std::vector<ParallelPair> parallelRows() const {
    const int m = static_cast<int>(rl.size());
    std::vector<std::pair<std::uint64_t, int>> keyed;
    for (int i = 0; i < m; ++i) {
      if (!row_alive[i] || row_count[i] < 2) continue;
      std::uint64_t h = 1469598103934665603ull;  // FNV-1a over (column, entry / first entry)
      auto mix = [&](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
      double first = 0.0;
      for (int t = rows.start[i]; t < rows.start[i + 1]; ++t) {
        if (!col_alive[rows.index[t]]) continue;
        if (first == 0.0) first = rows.value[t];
        mix(static_cast<std::uint64_t>(rows.index[t]));
        // Rounded to float: rows equal up to a few ulps almost always hash alike; a pair split
        // by a rounding boundary is only a missed reduction.
        mix(std::bit_cast<std::uint32_t>(static_cast<float>(rows.value[t] / first)));
      }
      keyed.push_back({h, i});
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<ParallelPair> pairs;
    std::vector<int> classes;  // first rows of the classes seen in the current hash group
    for (std::size_t g = 0; g < keyed.size();) {
      std::size_t end = g;
      while (end < keyed.size() && keyed[end].first == keyed[g].first) ++end;
      classes.clear();
      for (std::size_t t = g; t < end; ++t) {
        const int k = keyed[t].second;
        bool matched = false;
        for (int i : classes) {
          if (const double lambda = parallelFactor(i, k); lambda != 0.0) {
            pairs.push_back({i, k, lambda});
            matched = true;
            break;
          }
        }
        if (!matched) classes.push_back(k);
      }
      g = end;
    }
    return pairs;
  }

  /// lambda with a_k = lambda a_i over the present columns (to kParallelTol), or 0.
  double parallelFactor(int i, int k) const {
    if (row_count[i] != row_count[k]) return 0.0;
    int s = rows.start[i], t = rows.start[k];
    const int s_end = rows.start[i + 1], t_end = rows.start[k + 1];
    double lambda = 0.0;
    while (true) {
      while (s < s_end && !col_alive[rows.index[s]]) ++s;
      while (t < t_end && !col_alive[rows.index[t]]) ++t;
      if (s == s_end || t == t_end) return s == s_end && t == t_end ? lambda : 0.0;
      if (rows.index[s] != rows.index[t]) return 0.0;
      const double ai = rows.value[s], ak = rows.value[t];
      if (ai == 0.0 || ak == 0.0) return 0.0;
      if (lambda == 0.0) lambda = ak / ai;
      else if (std::abs(ak - lambda * ai) > kParallelTol * std::max(std::abs(ak), std::abs(lambda * ai)))
        return 0.0;
      ++s, ++t;
    }
  }

  /// The one present entry (column, value) of row i.
  std::pair<int, double> singleEntry(int i) const {
    for (int k = rows.start[i]; k < rows.start[i + 1]; ++k)
      if (col_alive[rows.index[k]]) return {rows.index[k], rows.value[k]};
    return {-1, 0.0};
  }
};

/// The value an empty column takes: the bound its cost prefers (lower for c_j > 0, upper for
/// c_j < 0); for c_j = 0 (|c_j| <= tol) any finite bound, or 0 for a free column.
/// Returns nothing when the preferred bound is infinite and c_j != 0: the LP is unbounded
/// (if it is feasible at all).
std::optional<std::pair<double, BasisStatus>> emptyColumnValue(double c, double l, double u,
                                                               double tol) {
  if (c > tol) {
    if (l == -kInf) return std::nullopt;
    return std::pair{l, BasisStatus::AtLower};
  }
  if (c < -tol) {
    if (u == kInf) return std::nullopt;
    return std::pair{u, BasisStatus::AtUpper};
  }
  // Zero cost: the bound on the side the (tiny) cost leans to, if finite.
  const bool prefer_upper = c < 0.0;
  if (prefer_upper && u < kInf) return std::pair{u, BasisStatus::AtUpper};
  if (l > -kInf) return std::pair{l, BasisStatus::AtLower};
  if (u < kInf) return std::pair{u, BasisStatus::AtUpper};
  return std::pair{0.0, BasisStatus::Free};
}

}  // namespace

Presolve::Outcome Presolve::run(const LpProblem& original, double tol) {
  original_ = original;
  stack_.clear();
  stats_ = {};
  const int m = original.numRows();
  const int n = original.numCols();
  Work w(original_);

  // Crossed bounds: infeasible beyond tol, otherwise made equal. A lower bound of +inf or an
  // upper bound of -inf cannot be met either.
  for (int j = 0; j < n; ++j) {
    if (w.cl[j] == kInf || w.cu[j] == -kInf) return Outcome::Infeasible;
    if (w.cl[j] > w.cu[j] + tol) return Outcome::Infeasible;
    if (w.cl[j] > w.cu[j]) w.cu[j] = w.cl[j];
  }
  for (int i = 0; i < m; ++i) {
    if (w.rl[i] == kInf || w.ru[i] == -kInf) return Outcome::Infeasible;
    if (w.rl[i] > w.ru[i] + tol) return Outcome::Infeasible;
    if (w.rl[i] > w.ru[i]) w.ru[i] = w.rl[i];
  }

  bool changed = true;
  while (changed) {
    changed = false;
    for (int i = 0; i < m; ++i) {
      if (!w.row_alive[i]) continue;
      if (w.row_count[i] == 0) {
        // Empty row: 0 = a_i x must lie in [rl, ru].
        if (w.rl[i] > tol || w.ru[i] < -tol) return Outcome::Infeasible;
        stack_.emptyRow(i);
        w.removeRow(i);
        ++stats_.empty_rows;
        changed = true;
      } else if (w.rl[i] == -kInf && w.ru[i] == kInf) {
        stack_.freeRow(i);
        w.removeRow(i);
        ++stats_.free_rows;
        changed = true;
      } else if (w.row_count[i] == 1) {
        // Singleton row: rl <= a x_k <= ru is x_k in [rl/a, ru/a] (swapped for a < 0).
        const auto [k, a] = w.singleEntry(i);
        const double implied_lower = a > 0.0 ? w.rl[i] / a : w.ru[i] / a;
        const double implied_upper = a > 0.0 ? w.ru[i] / a : w.rl[i] / a;
        double lower = w.cl[k], upper = w.cu[k];
        if (implied_lower > lower) lower = implied_lower;
        if (implied_upper < upper) upper = implied_upper;
        if (lower > upper + tol) return Outcome::Infeasible;
        if (lower > upper) {  // crossed within tol: meet at the bound the row did not move
          if (lower != w.cl[k]) lower = upper; else upper = lower;
        }
        const bool lower_from_row = lower > w.cl[k];
        const bool upper_from_row = upper < w.cu[k];
        stack_.singletonRow(i, k, a, lower_from_row, upper_from_row, lower == upper);
        w.cl[k] = lower;
        w.cu[k] = upper;
        w.removeRow(i);
        ++stats_.singleton_rows;
        changed = true;
      }
    }
    for (int j = 0; j < n; ++j) {
      if (!w.col_alive[j]) continue;
      if (w.cl[j] == w.cu[j]) {
        stack_.fixedColumn(j, w.cl[j], w.cost[j]);
        w.removeColumn(j, w.cl[j]);
        ++stats_.fixed_columns;
        changed = true;
      } else if (w.col_count[j] == 0) {
        const auto choice = emptyColumnValue(w.cost[j], w.cl[j], w.cu[j], tol);
        if (!choice) return Outcome::Unbounded;
        stack_.emptyColumn(j, choice->first, choice->second, w.cost[j]);
        w.removeColumn(j, choice->first);
        ++stats_.empty_columns;
        changed = true;
      } else if (w.col_count[j] == 1) {
        // Free (or implied free) column singleton: x_j absorbs its row, whose activity s is then
        // free in [rl, ru] at the price y = c_j / a_ij (see PostsolveStack::freeColumnSingleton).
        const auto [i, a] = w.singleColumnEntry(j);
        const bool is_free = w.cl[j] == -kInf && w.cu[j] == kInf;
        if (!is_free && !w.impliedFree(j, i, a, tol)) continue;
        const double y = w.cost[j] / a;
        const bool lower_finite = w.rl[i] > -kInf, upper_finite = w.ru[i] < kInf;
        if (!lower_finite && !upper_finite) continue;  // a free row: the row pass removes it
        bool s_at_lower;
        if (y > tol) {
          if (!lower_finite) return Outcome::Unbounded;
          s_at_lower = true;
        } else if (y < -tol) {
          if (!upper_finite) return Outcome::Unbounded;
          s_at_lower = false;
        } else {
          s_at_lower = lower_finite;
        }
        const double s = s_at_lower ? w.rl[i] : w.ru[i];
        const auto others = w.rowEntries(i, j);
        for (const auto& [k, aik] : others) w.cost[k] -= y * aik;
        w.offset += y * s;
        stack_.freeColumnSingleton(i, j, a, y, s, s_at_lower, others);
        w.col_alive[j] = 0;
        w.removeRow(i);
        ++(is_free ? stats_.free_column_singletons : stats_.implied_free_column_singletons);
        changed = true;
      }
    }
    if (!changed) {
      // Parallel rows, once the simple rules have run out: lo_k <= a_i x <= hi_k with
      // [lo_k, hi_k] = [rl_k, ru_k] / lambda (ends swapped for lambda < 0) joins row i's bounds.
      for (const auto& [i, k, lambda] : w.parallelRows()) {
        const double lo_k = (lambda > 0.0 ? w.rl[k] : w.ru[k]) / lambda;
        const double hi_k = (lambda > 0.0 ? w.ru[k] : w.rl[k]) / lambda;
        const bool lower_from_k = lo_k > w.rl[i], upper_from_k = hi_k < w.ru[i];
        double lower = std::max(w.rl[i], lo_k), upper = std::min(w.ru[i], hi_k);
        if (lower > upper + tol) return Outcome::Infeasible;
        if (lower > upper) lower = upper;  // crossed within tol: meet at the upper one
        stack_.parallelRow(i, k, lambda, lower_from_k, upper_from_k, lower == upper);
        w.rl[i] = lower;
        w.ru[i] = upper;
        w.removeRow(k);
        ++stats_.parallel_rows;
        changed = true;
      }
    }
  }

  // The reduced LP: the rows and columns still present, renumbered in their original order.
  row_map_.clear();
  col_map_.clear();
  std::vector<int> new_row(m, -1);
  for (int i = 0; i < m; ++i)
    if (w.row_alive[i]) {
      new_row[i] = static_cast<int>(row_map_.size());
      row_map_.push_back(i);
    }
  for (int j = 0; j < n; ++j)
    if (w.col_alive[j]) col_map_.push_back(j);

  reduced_ = LpProblem{};
  reduced_.a.rows = static_cast<int>(row_map_.size());
  reduced_.a.cols = static_cast<int>(col_map_.size());
  for (int j : col_map_) {
    for (int k = original.a.start[j]; k < original.a.start[j + 1]; ++k) {
      const int r = new_row[original.a.index[k]];
      if (r < 0) continue;
      reduced_.a.index.push_back(r);
      reduced_.a.value.push_back(original.a.value[k]);
    }
    reduced_.a.start.push_back(static_cast<int>(reduced_.a.index.size()));
    reduced_.cost.push_back(w.cost[j]);
    reduced_.col_lower.push_back(w.cl[j]);
    reduced_.col_upper.push_back(w.cu[j]);
  }
  for (int i : row_map_) {
    reduced_.row_lower.push_back(w.rl[i]);
    reduced_.row_upper.push_back(w.ru[i]);
  }
  reduced_.offset = w.offset;
  return Outcome::Reduced;
}

Presolve::Solution Presolve::postsolve(const Solution& rs) const {
  const int m = original_.numRows();
  const int n = original_.numCols();
  const std::size_t rm = row_map_.size(), rn = col_map_.size();
  if (rs.x.size() != rn || rs.d.size() != rn || rs.basis.columns.size() != rn ||
      rs.y.size() != rm || rs.basis.rows.size() != rm)
    throw std::invalid_argument("Presolve::postsolve: solution (with basis) not sized for reduced()");
  Solution s;
  s.x.assign(n, 0.0);
  s.d.assign(n, 0.0);
  s.y.assign(m, 0.0);
  s.basis.columns.assign(n, BasisStatus::Basic);
  s.basis.rows.assign(m, BasisStatus::Basic);
  for (std::size_t j = 0; j < col_map_.size(); ++j) {
    s.x[col_map_[j]] = rs.x[j];
    s.d[col_map_[j]] = rs.d[j];
    s.basis.columns[col_map_[j]] = rs.basis.columns[j];
  }
  for (std::size_t i = 0; i < row_map_.size(); ++i) {
    s.y[row_map_[i]] = rs.y[i];
    s.basis.rows[row_map_[i]] = rs.basis.rows[i];
  }

  stack_.undo(original_.a, s);

  // Recompute A x and d = c - A^T y on the original, so both identities hold to rounding.
  s.row_activity.assign(m, 0.0);
  original_.a.multiplyAdd(s.x, s.row_activity);
  for (int j = 0; j < n; ++j) {
    const bool basic = s.basis.columns[j] == BasisStatus::Basic;
    s.d[j] = basic ? 0.0 : original_.cost[j] - original_.a.columnDot(j, s.y);
  }
  return s;
}

std::vector<double> Presolve::postsolveFarkas(const std::vector<double>& reduced_farkas_row) const {
  if (reduced_farkas_row.size() != row_map_.size())
    throw std::invalid_argument("Presolve::postsolveFarkas: row not sized for reduced()");
  std::vector<double> y(original_.numRows(), 0.0);
  for (std::size_t i = 0; i < row_map_.size(); ++i) y[row_map_[i]] = reduced_farkas_row[i];
  stack_.undoFarkas(original_.a, y);
  return y;
}

}  // namespace discern::lp
