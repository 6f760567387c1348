#include "lp/presolve.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "lp/presolve_matrix.hpp"

namespace discern::lp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Largest relative difference |a_kj - lambda a_ij| / max(|a_kj|, |lambda a_ij|) of two rows
/// taken as parallel.
constexpr double kParallelTol = 1e-12;
/// An entry that a doubleton substitution cancels to below this fraction of the larger of its
/// two terms is rounding of an exact zero: it is dropped.
constexpr double kCancelTol = 1e-12;
/// A substituted column's coefficient is at least this fraction of its row's largest.
constexpr double kSubstitutionPivot = 0.01;
/// A substitution may add this many more entries than it removes.
constexpr long kSubstitutionFill = 10;
/// Passes over all rows and columns at most (a pass that changes nothing ends presolve sooner).
constexpr int kMaxPasses = 1000;

/// What one reduction did.
enum class Step { None, Reduced, Infeasible, Unbounded };

/// The least and the largest activity of a row over the column bounds: the finite parts and
/// the number of infinite terms (Andersen & Andersen 1995, sect. 3.2).
struct Activity {
  double min = 0.0, max = 0.0;
  int min_infinite = 0, max_infinite = 0;
  double least() const { return min_infinite > 0 ? -kInf : min; }
  double largest() const { return max_infinite > 0 ? kInf : max; }
  /// Adds (sign +1) or removes (-1) the term a x of a column with bounds [l, u].
  void add(double a, double l, double u, int sign) {
    const double low = a > 0.0 ? l : u, high = a > 0.0 ? u : l;
    if (std::isfinite(low)) min += sign * a * low;
    else min_infinite += sign;
    if (std::isfinite(high)) max += sign * a * high;
    else max_infinite += sign;
  }
};

/// The range of x_j that a row rl <= a x_j + rest <= ru gives, with rest in [rest.least(),
/// rest.largest()]: [(rl - U)/a, (ru - L)/a] for a > 0, [(ru - L)/a, (rl - U)/a] for a < 0
/// (Andersen & Andersen 1995, sect. 3.4).
std::pair<double, double> impliedRange(double a, double rl, double ru, const Activity& rest) {
  const double rest_lo = rest.least(), rest_hi = rest.largest();
  if (a > 0.0) return {(rl - rest_hi) / a, (ru - rest_lo) / a};
  return {(ru - rest_lo) / a, (rl - rest_hi) / a};
}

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

/// The entries of a line but the one at `skip`.
LineEntries without(LineEntries entries, int skip) {
  entries.erase(std::remove_if(entries.begin(), entries.end(),
                               [&](const auto& e) { return e.first == skip; }),
                entries.end());
  return entries;
}

/// The LP while it is being reduced, and the reductions (see presolve.hpp).
class Reducer {
 public:
  Reducer(const LpProblem& p, double tol, PostsolveStack& stack, Presolve::Statistics& stats)
      : a_(p.a), cost_(p.cost), cl_(p.col_lower), cu_(p.col_upper), rl_(p.row_lower),
        ru_(p.row_upper), offset_(p.offset), row_alive_(p.numRows(), 1),
        col_alive_(p.numCols(), 1), activity_(p.numRows()), activity_stale_(p.numRows(), 1),
        tol_(tol), stack_(stack), stats_(stats) {}

  Presolve::Outcome run(const SolveBudget* budget);
  /// The reduced LP: the rows and columns still present, in their original order.
  void extract(LpProblem& reduced, std::vector<int>& row_map, std::vector<int>& col_map) const;

 private:
  int numRows() const { return a_.numRows(); }
  int numCols() const { return a_.numCols(); }
  bool crossedBounds();
  Step simplePass();
  Step reduceRow(int i);
  Step reduceColumn(int j);
  // Rows.
  Step emptyRow(int i);
  Step freeRow(int i);
  Step singletonRow(int i);
  Step forcingOrRedundantRow(int i);
  Step forceRow(int i, bool row_at_upper);
  Step doubletonEquation(int i);
  void substitute(Substitution s);
  Step parallelRows();
  // Columns.
  Step emptyColumn(int j);
  Step columnSingleton(int j);
  Step freeColumnSubstitution(int j);
  Step dominatedColumns();
  void fixColumn(int j, double value, BasisStatus status);

  void removeRow(int i);
  /// Drops column j at x_j = value: rl <= a_i x <= ru becomes rl - a_ij v <= a_i x - a_ij v <=
  /// ru - a_ij v, and the objective gains c_j v.
  void removeColumnAt(int j, double value);
  /// The row's activity range over the current column bounds (kept until the row is touched).
  const Activity& rowActivity(int i) const;
  /// The rows of column j change (its bounds, entries or presence): their activities go stale.
  void touchRowsOf(int j);
  /// x_j's bounds can never be active: the rows (row i alone, or every row of x_j when i < 0)
  /// with the other columns' bounds keep x_j inside them.
  bool impliedFree(int j, int i) const;
  double parallelFactor(const LineEntries& ri, const LineEntries& rk) const;
  /// tol relative to the size of a bound.
  double tolAt(double bound) const { return tol_ * std::max(1.0, std::abs(bound)); }

  PresolveMatrix a_;
  std::vector<double> cost_, cl_, cu_, rl_, ru_;
  double offset_;
  std::vector<char> row_alive_, col_alive_;
  mutable std::vector<Activity> activity_;
  mutable std::vector<char> activity_stale_;
  double tol_;
  PostsolveStack& stack_;
  Presolve::Statistics& stats_;
};

// ---- the driver -----------------------------------------------------------------------------

bool Reducer::crossedBounds() {
  // Crossed bounds: infeasible beyond tol, otherwise made equal. A lower bound of +inf or an
  // upper bound of -inf cannot be met either.
  auto fix = [&](double& lo, double& hi) {
    if (lo == kInf || hi == -kInf || lo > hi + tol_) return true;
    if (lo > hi) hi = lo;
    return false;
  };
  for (int j = 0; j < numCols(); ++j)
    if (fix(cl_[j], cu_[j])) return true;
  for (int i = 0; i < numRows(); ++i)
    if (fix(rl_[i], ru_[i])) return true;
  return false;
}

Presolve::Outcome Reducer::run(const SolveBudget* budget) {
  if (crossedBounds()) return Presolve::Outcome::Infeasible;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    SimplexOutcome why;
    if (budget != nullptr && budget->stopNow(why)) return Presolve::Outcome::Stopped;
    Step s = simplePass();
    // The rules that look at the whole LP, once the simple ones have run out.
    if (s == Step::None) s = dominatedColumns();
    if (s == Step::None) s = parallelRows();
    if (s == Step::Infeasible) return Presolve::Outcome::Infeasible;
    if (s == Step::Unbounded) return Presolve::Outcome::Unbounded;
    if (s == Step::None) break;
  }
  return Presolve::Outcome::Reduced;
}

Step Reducer::simplePass() {
  Step result = Step::None;
  auto note = [&](Step s) {
    if (s == Step::Reduced) result = Step::Reduced;
    return s == Step::Infeasible || s == Step::Unbounded;
  };
  for (int i = 0; i < numRows(); ++i)
    if (row_alive_[i])
      if (const Step s = reduceRow(i); note(s)) return s;
  for (int j = 0; j < numCols(); ++j)
    if (col_alive_[j])
      if (const Step s = reduceColumn(j); note(s)) return s;
  return result;
}

Step Reducer::reduceRow(int i) {
  if (a_.rowLength(i) == 0) return emptyRow(i);
  if (rl_[i] == -kInf && ru_[i] == kInf) return freeRow(i);
  if (a_.rowLength(i) == 1) return singletonRow(i);
  if (const Step s = forcingOrRedundantRow(i); s != Step::None) return s;
  if (a_.rowLength(i) == 2 && rl_[i] == ru_[i]) return doubletonEquation(i);
  return Step::None;
}

Step Reducer::reduceColumn(int j) {
  if (cl_[j] == cu_[j]) {
    fixColumn(j, cl_[j], BasisStatus::Basic);
    ++stats_.fixed_columns;
    return Step::Reduced;
  }
  if (a_.columnLength(j) == 0) return emptyColumn(j);
  if (a_.columnLength(j) == 1) return columnSingleton(j);
  return freeColumnSubstitution(j);
}

void Reducer::removeRow(int i) {
  row_alive_[i] = 0;
  a_.clearRow(i);
}

void Reducer::removeColumnAt(int j, double value) {
  touchRowsOf(j);
  col_alive_[j] = 0;
  offset_ += cost_[j] * value;
  for (int e = a_.columnFirst(j); e >= 0; e = a_.columnNext(e)) {
    const int i = a_.row(e);
    const double shift = a_.value(e) * value;
    if (rl_[i] > -kInf) rl_[i] -= shift;
    if (ru_[i] < kInf) ru_[i] -= shift;
  }
  a_.clearColumn(j);
}

void Reducer::fixColumn(int j, double value, BasisStatus status) {
  stack_.fixedColumn(j, value, cost_[j], status, a_.columnEntries(j));
  removeColumnAt(j, value);
}

const Activity& Reducer::rowActivity(int i) const {
  Activity& act = activity_[i];
  if (!activity_stale_[i]) return act;
  act = Activity{};
  for (int e = a_.rowFirst(i); e >= 0; e = a_.rowNext(e)) {
    const int k = a_.column(e);
    act.add(a_.value(e), cl_[k], cu_[k], 1);
  }
  activity_stale_[i] = 0;
  return act;
}

void Reducer::touchRowsOf(int j) {
  for (int e = a_.columnFirst(j); e >= 0; e = a_.columnNext(e)) activity_stale_[a_.row(e)] = 1;
}

// ---- rows -----------------------------------------------------------------------------------

Step Reducer::emptyRow(int i) {
  // 0 = a_i x must lie in [rl, ru].
  if (rl_[i] > tol_ || ru_[i] < -tol_) return Step::Infeasible;
  stack_.emptyRow(i);
  removeRow(i);
  ++stats_.empty_rows;
  return Step::Reduced;
}

Step Reducer::freeRow(int i) {
  stack_.freeRow(i);
  removeRow(i);
  ++stats_.free_rows;
  return Step::Reduced;
}

Step Reducer::singletonRow(int i) {
  // rl <= a x_k <= ru is x_k in [rl/a, ru/a] (swapped for a < 0).
  const int e = a_.rowFirst(i);
  const int k = a_.column(e);
  const double a = a_.value(e);
  const double implied_lower = a > 0.0 ? rl_[i] / a : ru_[i] / a;
  const double implied_upper = a > 0.0 ? ru_[i] / a : rl_[i] / a;
  double lower = std::max(cl_[k], implied_lower), upper = std::min(cu_[k], implied_upper);
  if (lower > upper + tolAt(upper)) return Step::Infeasible;
  if (lower > upper) {  // crossed within tol: meet at the bound the row did not move
    if (lower != cl_[k]) lower = upper;
    else upper = lower;
  }
  const bool lower_from_row = lower > cl_[k];
  const bool upper_from_row = upper < cu_[k];
  stack_.singletonRow(i, k, a, lower_from_row, upper_from_row, lower == upper,
                      without(a_.columnEntries(k), i));
  cl_[k] = lower;
  cu_[k] = upper;
  removeRow(i);
  touchRowsOf(k);
  ++stats_.singleton_rows;
  return Step::Reduced;
}

// With [L, U] the row's activity range over the column bounds: L > ru or U < rl is
// infeasible; L = ru (within tol) forces every column to the bound that gives L, U = rl to the
// bound that gives U; [L, U] inside [rl, ru] makes the row redundant, and a side it can never
// reach is dropped.
Step Reducer::forcingOrRedundantRow(int i) {
  const Activity& act = rowActivity(i);
  const double low = act.least(), high = act.largest();
  if (low > ru_[i] + tolAt(ru_[i]) || high < rl_[i] - tolAt(rl_[i])) return Step::Infeasible;
  if (ru_[i] < kInf && low >= ru_[i] - tolAt(ru_[i])) return forceRow(i, true);
  if (rl_[i] > -kInf && high <= rl_[i] + tolAt(rl_[i])) return forceRow(i, false);
  const bool lower_redundant = rl_[i] == -kInf || low >= rl_[i];
  const bool upper_redundant = ru_[i] == kInf || high <= ru_[i];
  if (lower_redundant && upper_redundant) {
    stack_.freeRow(i);
    removeRow(i);
    ++stats_.redundant_rows;
    return Step::Reduced;
  }
  if (lower_redundant && rl_[i] > -kInf) {
    rl_[i] = -kInf;
    return Step::Reduced;
  }
  if (upper_redundant && ru_[i] < kInf) {
    ru_[i] = kInf;
    return Step::Reduced;
  }
  return Step::None;
}

Step Reducer::forceRow(int i, bool row_at_upper) {
  // At the least activity (row at its upper bound) a column with a_ik > 0 sits at its lower
  // bound and one with a_ik < 0 at its upper bound; at the largest activity the other way.
  std::vector<ForcedColumn> columns;
  std::vector<LineEntries> entries;
  for (int e = a_.rowFirst(i); e >= 0; e = a_.rowNext(e)) {
    ForcedColumn c;
    c.col = a_.column(e);
    c.coef = a_.value(e);
    c.at_lower = (c.coef > 0.0) == row_at_upper;
    c.value = c.at_lower ? cl_[c.col] : cu_[c.col];
    c.cost = cost_[c.col];
    c.fixed = cl_[c.col] == cu_[c.col];
    columns.push_back(c);
    entries.push_back(without(a_.columnEntries(c.col), i));
  }
  stack_.forcingRow(i, row_at_upper, columns, entries);
  removeRow(i);
  for (const ForcedColumn& c : columns) removeColumnAt(c.col, c.value);
  ++stats_.forcing_rows;
  return Step::Reduced;
}

// x_j = (b - sum_{k != j} a_ik x_k) / a_ij from the equality row i goes into every other row r
// of x_j: a_rj x_j = a_rj b / a_ij - sum_k (a_rj a_ik / a_ij) x_k, so row r's bounds move by
// a_rj b / a_ij and its entries a_rk by -a_rj a_ik / a_ij (new ones where it had none); the
// objective gains c_j b / a_ij and c_k loses c_j a_ik / a_ij. Row i and x_j go.
void Reducer::substitute(Substitution s) {
  const int i = s.row, j = s.eliminated;
  const double aj = s.coef, b = s.rhs;
  s.cost = cost_[j];
  const LineEntries row = without(a_.rowEntries(i), j);
  removeRow(i);
  touchRowsOf(j);
  const LineEntries column = a_.columnEntries(j);
  stack_.substitution(s, row, column, s.kept >= 0 ? a_.columnEntries(s.kept) : LineEntries{});
  for (const auto& [r, arj] : column) {
    const double shift = arj * b / aj;
    if (rl_[r] > -kInf) rl_[r] -= shift;
    if (ru_[r] < kInf) ru_[r] -= shift;
    for (const auto& [k, aik] : row) {
      const double delta = -arj * aik / aj;
      const int e = a_.find(r, k);
      if (e < 0) {
        a_.add(r, k, delta);
        continue;
      }
      const double old = a_.value(e), sum = old + delta;
      if (std::abs(sum) <= kCancelTol * std::max(std::abs(old), std::abs(delta))) a_.remove(e);
      else a_.setValue(e, sum);
    }
  }
  for (const auto& [k, aik] : row) cost_[k] -= cost_[j] * aik / aj;
  offset_ += cost_[j] * b / aj;
  col_alive_[j] = 0;
  a_.clearColumn(j);
}

Step Reducer::doubletonEquation(int i) {
  // a_j x_j + a_k x_k = b; x_j, the column with the larger |coefficient| (then the one with
  // fewer entries), is eliminated: x_k = t + s x_j with s = -a_j / a_k, t = b / a_k, and x_j's
  // bounds become bounds of x_k.
  const int e1 = a_.rowFirst(i), e2 = a_.rowNext(e1);
  int j = a_.column(e1), k = a_.column(e2);
  double aj = a_.value(e1), ak = a_.value(e2);
  if (std::abs(ak) > std::abs(aj) ||
      (std::abs(ak) == std::abs(aj) && a_.columnLength(k) < a_.columnLength(j))) {
    std::swap(j, k);
    std::swap(aj, ak);
  }
  const double b = rl_[i], slope = -aj / ak, shift = b / ak;
  const double lower_j = shift + slope * (slope > 0.0 ? cl_[j] : cu_[j]);
  const double upper_j = shift + slope * (slope > 0.0 ? cu_[j] : cl_[j]);
  double lower = std::max(cl_[k], lower_j), upper = std::min(cu_[k], upper_j);
  if (lower > upper + tolAt(upper)) return Step::Infeasible;
  if (lower > upper) {  // crossed within tol: meet at the bound x_j's did not move
    if (lower != cl_[k]) lower = upper;
    else upper = lower;
  }
  const Substitution s{.row = i, .eliminated = j, .coef = aj, .rhs = b, .kept = k,
                       .coef_kept = ak, .lower_from_eliminated = lower > cl_[k],
                       .upper_from_eliminated = upper < cu_[k], .fixed_after = lower == upper};
  substitute(s);
  cl_[k] = lower;
  cu_[k] = upper;
  touchRowsOf(k);
  ++stats_.doubleton_equations;
  return Step::Reduced;
}

// An implied free column x_j (its rows and the other columns' bounds keep it inside its own
// bounds, impliedFree) is eliminated by one of its equality rows i, the one of least
// Markowitz count (|row i| - 1)(|x_j| - 1), the number of entries the substitution may add;
// it must add at most kSubstitutionFill more than the |row i| + |x_j| - 1 it removes, and x_j's
// coefficient be at least kSubstitutionPivot of the row's largest (no entry grows much).
Step Reducer::freeColumnSubstitution(int j) {
  const int length = a_.columnLength(j);
  int best = -1;
  long best_fill = 0;
  double best_coef = 0.0;
  for (int e = a_.columnFirst(j); e >= 0; e = a_.columnNext(e)) {
    const int i = a_.row(e);
    if (rl_[i] != ru_[i]) continue;
    const long fill = static_cast<long>(a_.rowLength(i) - 1) * (length - 1);
    if (fill > a_.rowLength(i) + length - 1 + kSubstitutionFill || (best >= 0 && fill >= best_fill))
      continue;
    double row_max = 0.0;
    for (int t = a_.rowFirst(i); t >= 0; t = a_.rowNext(t)) row_max = std::max(row_max, std::abs(a_.value(t)));
    if (std::abs(a_.value(e)) < kSubstitutionPivot * row_max) continue;
    best = i;
    best_fill = fill;
    best_coef = a_.value(e);
  }
  if (best < 0 || !impliedFree(j, -1)) return Step::None;
  substitute({.row = best, .eliminated = j, .coef = best_coef, .rhs = rl_[best]});
  ++stats_.free_column_substitutions;
  return Step::Reduced;
}

/// lambda with rk = lambda ri (both sorted by column) to kParallelTol, or 0.
double Reducer::parallelFactor(const LineEntries& ri, const LineEntries& rk) const {
  if (ri.size() != rk.size()) return 0.0;
  double lambda = 0.0;
  for (std::size_t t = 0; t < ri.size(); ++t) {
    if (ri[t].first != rk[t].first) return 0.0;
    const double ai = ri[t].second, ak = rk[t].second;
    if (lambda == 0.0) lambda = ak / ai;
    else if (std::abs(ak - lambda * ai) > kParallelTol * std::max(std::abs(ak), std::abs(lambda * ai)))
      return 0.0;
  }
  return lambda;
}

// Rows with two or more entries are grouped by a hash of their column pattern and their entries
// divided by the first (Bixby & Wagner 1987); a pair counts only if every entry agrees to
// kParallelTol (relative). Each removed row k = lambda i joins the first row i of its class:
// lo_k <= a_i x <= hi_k with [lo_k, hi_k] = [rl_k, ru_k] / lambda (ends swapped for lambda < 0).
Step Reducer::parallelRows() {
  std::vector<LineEntries> rows(numRows());
  std::vector<std::pair<std::uint64_t, int>> keyed;
  for (int i = 0; i < numRows(); ++i) {
    if (!row_alive_[i] || a_.rowLength(i) < 2) continue;
    rows[i] = a_.rowEntries(i);
    std::sort(rows[i].begin(), rows[i].end());
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a over (column, entry / first entry)
    auto mix = [&](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
    const double first = rows[i].front().second;
    for (const auto& [col, v] : rows[i]) {
      mix(static_cast<std::uint64_t>(col));
      // Rounded to float: rows equal up to a few ulps almost always hash alike; a pair split
      // by a rounding boundary is only a missed reduction.
      mix(std::bit_cast<std::uint32_t>(static_cast<float>(v / first)));
    }
    keyed.push_back({h, i});
  }
  std::sort(keyed.begin(), keyed.end());
  Step result = Step::None;
  std::vector<int> classes;  // first rows of the classes seen in the current hash group
  for (std::size_t g = 0; g < keyed.size();) {
    std::size_t end = g;
    while (end < keyed.size() && keyed[end].first == keyed[g].first) ++end;
    classes.clear();
    for (std::size_t t = g; t < end; ++t) {
      const int k = keyed[t].second;
      int kept = -1;
      double lambda = 0.0;
      for (int i : classes) {
        lambda = parallelFactor(rows[i], rows[k]);
        if (lambda != 0.0) {
          kept = i;
          break;
        }
      }
      if (kept < 0) {
        classes.push_back(k);
        continue;
      }
      const double lo_k = (lambda > 0.0 ? rl_[k] : ru_[k]) / lambda;
      const double hi_k = (lambda > 0.0 ? ru_[k] : rl_[k]) / lambda;
      const bool lower_from_k = lo_k > rl_[kept], upper_from_k = hi_k < ru_[kept];
      double lower = std::max(rl_[kept], lo_k), upper = std::min(ru_[kept], hi_k);
      if (lower > upper + tolAt(upper)) return Step::Infeasible;
      if (lower > upper) lower = upper;  // crossed within tol: meet at the upper one
      stack_.parallelRow(kept, k, lambda, lower_from_k, upper_from_k, lower == upper);
      rl_[kept] = lower;
      ru_[kept] = upper;
      removeRow(k);
      ++stats_.parallel_rows;
      result = Step::Reduced;
    }
    g = end;
  }
  return result;
}

// ---- columns --------------------------------------------------------------------------------

Step Reducer::emptyColumn(int j) {
  const auto choice = emptyColumnValue(cost_[j], cl_[j], cu_[j], tol_);
  if (!choice) return Step::Unbounded;
  fixColumn(j, choice->first, choice->second);
  ++stats_.empty_columns;
  return Step::Reduced;
}

bool Reducer::impliedFree(int j, int i) const {
  double lo = -kInf, hi = kInf;
  for (int e = a_.columnFirst(j); e >= 0; e = a_.columnNext(e)) {
    const int r = a_.row(e);
    if (i >= 0 && r != i) continue;
    Activity rest = rowActivity(r);
    rest.add(a_.value(e), cl_[j], cu_[j], -1);
    const auto [row_lo, row_hi] = impliedRange(a_.value(e), rl_[r], ru_[r], rest);
    lo = std::max(lo, row_lo);
    hi = std::min(hi, row_hi);
  }
  return lo >= cl_[j] - tol_ && hi <= cu_[j] + tol_;
}

Step Reducer::columnSingleton(int j) {
  // Free (or implied free) column singleton: x_j absorbs its row, whose activity s is then
  // free in [rl, ru] at the price y = c_j / a_ij (see PostsolveStack::freeColumnSingleton).
  const int e = a_.columnFirst(j);
  const int i = a_.row(e);
  const double a = a_.value(e);
  const bool is_free = cl_[j] == -kInf && cu_[j] == kInf;
  if (!is_free && !impliedFree(j, i)) return Step::None;
  const double y = cost_[j] / a;
  const bool lower_finite = rl_[i] > -kInf, upper_finite = ru_[i] < kInf;
  if (!lower_finite && !upper_finite) return Step::None;  // a free row: the row pass removes it
  bool s_at_lower;
  if (y > tol_) {
    if (!lower_finite) return Step::Unbounded;
    s_at_lower = true;
  } else if (y < -tol_) {
    if (!upper_finite) return Step::Unbounded;
    s_at_lower = false;
  } else {
    s_at_lower = lower_finite;
  }
  const double s = s_at_lower ? rl_[i] : ru_[i];
  const LineEntries others = without(a_.rowEntries(i), j);
  for (const auto& [k, aik] : others) cost_[k] -= y * aik;
  offset_ += y * s;
  stack_.freeColumnSingleton(i, j, a, y, s, s_at_lower, others);
  col_alive_[j] = 0;
  removeRow(i);
  ++(is_free ? stats_.free_column_singletons : stats_.implied_free_column_singletons);
  return Step::Reduced;
}

// Bounds on the duals y of every dual feasible solution: from the row sides (no lower bound:
// y_i <= 0; no upper bound: y_i >= 0) and from the column singletons (k only in row i, with no
// upper bound: d_k = c_k - a_ik y_i >= 0; no lower bound: d_k <= 0). Over that box,
// d_j = c_j - a_j^T y lies in [c_j - max a_j^T y, c_j - min a_j^T y]; a column's own singleton
// bound is left out of its test. A column fixed here that gave a bound takes it away from the
// later tests. The weak test uses the row sides alone (see presolve.hpp).
Step Reducer::dominatedColumns() {
  const int m = numRows();
  std::vector<double> sign_lo(m, -kInf), sign_hi(m, kInf);
  for (int i = 0; i < m; ++i) {
    if (!row_alive_[i]) continue;
    if (ru_[i] == kInf) sign_lo[i] = 0.0;
    if (rl_[i] == -kInf) sign_hi[i] = 0.0;
  }
  std::vector<double> y_lo = sign_lo, y_hi = sign_hi;
  std::vector<int> lo_from(m, -1), hi_from(m, -1);
  for (int k = 0; k < numCols(); ++k) {
    if (!col_alive_[k] || a_.columnLength(k) != 1) continue;
    const int e = a_.columnFirst(k);
    const int i = a_.row(e);
    const double a = a_.value(e), bound = cost_[k] / a;
    // d_k >= 0 (no upper bound): a y_i <= c_k; d_k <= 0 (no lower bound): a y_i >= c_k.
    auto tighten = [&](bool y_at_most) {
      if (y_at_most && bound < y_hi[i]) y_hi[i] = bound, hi_from[i] = k;
      if (!y_at_most && bound > y_lo[i]) y_lo[i] = bound, lo_from[i] = k;
    };
    if (cu_[k] == kInf) tighten(a > 0.0);
    if (cl_[k] == -kInf) tighten(a < 0.0);
  }
  Step result = Step::None;
  for (int j = 0; j < numCols(); ++j) {
    if (!col_alive_[j] || a_.columnLength(j) == 0) continue;
    double top = 0.0, bottom = 0.0;          // max and min of a_j^T y over the box
    bool top_inf = false, bottom_inf = false;
    bool lowering_safe = true, raising_safe = true;  // every a_ij y_i <= 0 (>= 0) on the sides
    for (int e = a_.columnFirst(j); e >= 0; e = a_.columnNext(e)) {
      const int i = a_.row(e);
      const double v = a_.value(e);
      const double lo = lo_from[i] == j ? sign_lo[i] : y_lo[i];
      const double hi = hi_from[i] == j ? sign_hi[i] : y_hi[i];
      const double up = v > 0.0 ? hi : lo, down = v > 0.0 ? lo : hi;
      if (std::isfinite(up)) top += v * up;
      else top_inf = true;
      if (std::isfinite(down)) bottom += v * down;
      else bottom_inf = true;
      lowering_safe = lowering_safe && (v > 0.0 ? sign_hi[i] == 0.0 : sign_lo[i] == 0.0);
      raising_safe = raising_safe && (v > 0.0 ? sign_lo[i] == 0.0 : sign_hi[i] == 0.0);
    }
    const double d_min = top_inf ? -kInf : cost_[j] - top;
    const double d_max = bottom_inf ? kInf : cost_[j] - bottom;
    BasisStatus status = BasisStatus::Basic;
    if (d_min > tol_ || (lowering_safe && cost_[j] >= 0.0 && cl_[j] > -kInf)) {
      if (cl_[j] == -kInf) return Step::Unbounded;
      status = BasisStatus::AtLower;
      ++(d_min > tol_ ? stats_.dominated_columns : stats_.weakly_dominated_columns);
    } else if (d_max < -tol_ || (raising_safe && cost_[j] <= 0.0 && cu_[j] < kInf)) {
      if (cu_[j] == kInf) return Step::Unbounded;
      status = BasisStatus::AtUpper;
      ++(d_max < -tol_ ? stats_.dominated_columns : stats_.weakly_dominated_columns);
    } else {
      continue;
    }
    if (a_.columnLength(j) == 1) {  // its bounds on y_i no longer hold without it
      const int i = a_.row(a_.columnFirst(j));
      if (lo_from[i] == j) y_lo[i] = sign_lo[i], lo_from[i] = -1;
      if (hi_from[i] == j) y_hi[i] = sign_hi[i], hi_from[i] = -1;
    }
    fixColumn(j, status == BasisStatus::AtLower ? cl_[j] : cu_[j], status);
    result = Step::Reduced;
  }
  return result;
}

void Reducer::extract(LpProblem& reduced, std::vector<int>& row_map,
                      std::vector<int>& col_map) const {
  row_map.clear();
  col_map.clear();
  for (int i = 0; i < numRows(); ++i)
    if (row_alive_[i]) row_map.push_back(i);
  for (int j = 0; j < numCols(); ++j)
    if (col_alive_[j]) col_map.push_back(j);
  reduced = LpProblem{};
  reduced.a = a_.extract(row_map, col_map);
  for (int j : col_map) {
    reduced.cost.push_back(cost_[j]);
    reduced.col_lower.push_back(cl_[j]);
    reduced.col_upper.push_back(cu_[j]);
  }
  for (int i : row_map) {
    reduced.row_lower.push_back(rl_[i]);
    reduced.row_upper.push_back(ru_[i]);
  }
  reduced.offset = offset_;
}

}  // namespace

Presolve::Outcome Presolve::run(const LpProblem& original, double tol, const SolveBudget* budget) {
  original_ = original;
  stack_.clear();
  stats_ = {};
  Reducer reducer(original_, tol, stack_, stats_);
  const Outcome outcome = reducer.run(budget);
  if (outcome == Outcome::Reduced) reducer.extract(reduced_, row_map_, col_map_);
  return outcome;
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

  stack_.undo(s);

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
  stack_.undoFarkas(y);
  return y;
}

}  // namespace discern::lp
