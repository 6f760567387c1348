#include "lp/superbasic_push.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "core/log.hpp"

namespace discern::lp {

namespace {
/// The start at 0 (Options::SuperbasicStart::Auto) is taken when it leaves fewer rows
/// infeasible and a sum of infeasibilities at most this fraction of the bounds' sum. The LPs
/// the start is for (noise and state boxes around 0) are orders of magnitude less infeasible at
/// 0 than at the bounds; a start that is only somewhat less infeasible gains little in the dual,
/// costs the push, and on the root LP of a MILP moves the vertex its tree starts from.
constexpr double kInfeasibilityRatio = 0.1;
/// The push reads the clock every this many moves (each an FTRAN).
constexpr int kMovesPerCheck = 32;

/// The step of a push: x_j moves by `step` times `direction`; `leaving` is the basis position
/// that blocks it (-1: x_j reaches its own bound first).
struct PushStep {
  double step = 0.0;
  int leaving = -1;
};

/// Harris' two-pass ratio test on x_B(t) = x_B - t * direction * column (t >= 0), with the
/// bound of x_j at distance `own`: pass 1 finds the largest t that keeps every basic variable
/// within its bounds widened by tol (a basic variable already outside its bound by up to tol
/// gets only what is left of the tolerance, never a whole tol more); pass 2 takes, among the
/// basic variables that meet their exact bound by then, the one with the largest |column_i|
/// (the most stable pivot).
PushStep ratioTest(const SimplexState& s, const ScatteredVector& column, double direction,
                   double own, double tol, double pivot_tol) {
  double t_max = own;
  for (int i : column.index) {
    const double rate = -direction * column.value[i];  // d x_Bi / dt
    if (std::abs(column.value[i]) < pivot_tol) continue;
    const int v = s.basic[i];
    const double room = rate < 0 ? s.x[v] - s.lower[v] : s.upper[v] - s.x[v];
    if (std::isfinite(room)) t_max = std::min(t_max, std::max(0.0, (room + tol) / std::abs(rate)));
  }
  PushStep best{own, -1};
  if (own <= t_max) return best;
  double largest = 0.0;
  for (int i : column.index) {
    const double rate = -direction * column.value[i];
    if (std::abs(column.value[i]) < pivot_tol) continue;
    const int v = s.basic[i];
    const double room = rate < 0 ? s.x[v] - s.lower[v] : s.upper[v] - s.x[v];
    if (!std::isfinite(room)) continue;
    const double t = std::max(room, 0.0) / std::abs(rate);
    if (t <= t_max && std::abs(rate) > largest) {
      largest = std::abs(rate);
      best = {t, i};
    }
  }
  return best;
}

/// The rows of the slack basis whose logical s = -A x_N lies outside its bounds by more than
/// tol, for the nonbasic values x; `sum` gets the sum of the violations.
int infeasibleRows(const SimplexState& s, const std::vector<double>& x, double tol, double& sum) {
  std::vector<double> logical(s.m, 0.0);
  for (int j = 0; j < s.n; ++j) {
    if (x[j] == 0.0) continue;
    for (int k = s.a.start[j]; k < s.a.start[j + 1]; ++k) logical[s.a.index[k]] -= s.a.value[k] * x[j];
  }
  int count = 0;
  sum = 0.0;
  for (int i = 0; i < s.m; ++i) {
    const int v = s.n + i;
    count += logical[i] < s.lower[v] - tol || logical[i] > s.upper[v] + tol;
    sum += std::max(0.0, s.lower[v] - logical[i]) + std::max(0.0, logical[i] - s.upper[v]);
  }
  return count;
}

/// A nonbasic structural whose bounds hold 0 strictly inside and whose reduced cost is 0.
bool eligible(const SimplexState& s, int j) {
  return s.position[j] < 0 && s.d[j] == 0.0 && boundsHoldZeroInside(s.lower[j], s.upper[j]);
}
}  // namespace

bool superbasicStartPays(const SimplexState& s, const Options& opt) {
  // The dual simplex's start: boxed columns on the bound their reduced cost asks for.
  std::vector<double> at_bounds(s.x.begin(), s.x.begin() + s.n);
  for (int j = 0; j < s.n; ++j) {
    if (s.position[j] >= 0 || !s.isBoxed(j)) continue;
    if (s.d[j] < -opt.dual_feasibility_tol) at_bounds[j] = s.upper[j];
    else if (s.d[j] > opt.dual_feasibility_tol) at_bounds[j] = s.lower[j];
  }
  std::vector<double> at_zero = at_bounds;
  int placed = 0;
  for (int j = 0; j < s.n; ++j)
    if (eligible(s, j)) at_zero[j] = 0.0, ++placed;
  if (placed == 0) return false;
  double sum_zero = 0.0, sum_bounds = 0.0;
  const double tol = opt.primal_feasibility_tol;
  const int rows_zero = infeasibleRows(s, at_zero, tol, sum_zero);
  const int rows_bounds = infeasibleRows(s, at_bounds, tol, sum_bounds);
  core::logf(core::LogLevel::Debug,
             "superbasic start: %d at 0; infeasible rows %d (sum %.3e) against %d (sum %.3e) at bounds",
             placed, rows_zero, sum_zero, rows_bounds, sum_bounds);
  return rows_zero < rows_bounds && sum_zero <= kInfeasibilityRatio * sum_bounds;
}

int placeSuperbasic(SimplexState& s) {
  int placed = 0;
  for (int j = 0; j < s.n; ++j) {
    if (!eligible(s, j)) continue;
    s.at[j] = NonbasicAt::Zero;
    s.x[j] = 0.0;
    ++placed;
  }
  return placed;
}

int startSuperbasic(SimplexState& s, const Options& opt) {
  if (opt.superbasic_start == SuperbasicStart::Off) return 0;
  if (opt.superbasic_start == SuperbasicStart::Auto && !superbasicStartPays(s, opt)) return 0;
  return placeSuperbasic(s);
}

SimplexOutcome pushSuperbasics(SimplexState& s, const Options& opt, SolveBudget& budget,
                               int& pivots) {
  ScatteredVector column;
  column.resize(s.m);
  pivots = 0;
  SimplexOutcome stop = SimplexOutcome::Optimal;
  int moved = 0;
  for (int j = 0; j < s.n + s.m; ++j) {
    if (!s.isSuperbasic(j)) continue;
    // Every move costs an FTRAN, a pivot also counts as an iteration: the clock is read every
    // kMovesPerCheck moves.
    if (++moved % kMovesPerCheck == 0 && budget.stopNow(stop)) break;
    // Downhill if d_j is not 0 (rounding in the dual's updates), else toward the nearer bound
    // (a finite one: superbasic variables have one).
    const double to_lower = s.x[j] - s.lower[j], to_upper = s.upper[j] - s.x[j];
    bool down = s.d[j] != 0.0 ? s.d[j] > 0.0 : to_lower <= to_upper;
    if (!std::isfinite(down ? to_lower : to_upper)) down = !down;
    const double direction = down ? -1.0 : 1.0;
    const double own = down ? to_lower : to_upper;
    column.clear();
    s.addColumn(j, 1.0, column);
    s.factor.ftranForUpdate(column);
    const PushStep p = ratioTest(s, column, direction, own, opt.primal_feasibility_tol, opt.pivot_tol);
    if (p.leaving >= 0 && budget.iterations >= budget.iteration_limit) {
      stop = SimplexOutcome::IterationLimit;
      break;
    }
    const double move = direction * p.step;
    for (int i : column.index) s.x[s.basic[i]] -= move * column.value[i];
    s.x[j] += move;
    if (p.leaving < 0) {
      s.at[j] = down ? NonbasicAt::Lower : NonbasicAt::Upper;
      s.x[j] = s.boundValue(j);
      continue;
    }
    // x_j enters at the blocking position; the leaving variable sits on the bound it met.
    const int r = p.leaving, leaving = s.basic[r];
    const bool at_upper = -direction * column.value[r] > 0;
    s.position[leaving] = -1;
    s.at[leaving] = at_upper && !s.isFixed(leaving) ? NonbasicAt::Upper : NonbasicAt::Lower;
    s.x[leaving] = at_upper ? s.upper[leaving] : s.lower[leaving];
    s.basic[r] = j;
    s.position[j] = r;
    s.d[j] = 0.0;  // the dual step d_j / alpha_rj is 0 (or rounding): no other d_k moves
    s.d[leaving] = 0.0;
    ++pivots;
    ++budget.iterations;
    if (!s.factor.update(r) || s.refactorDue(opt.refactor_interval, opt.refactor_eta_ratio, opt.refactor_on_work)) {
      s.refactorize();
      s.computePrimal();
    } else {
      ++s.updates_since_refactor;
    }
  }
  // The dual edge weights belong to the basis the dual simplex ended on (exact ones after the
  // push, one BTRAN per row, did not change the detection MILPs' trees).
  if (pivots > 0) s.dual_weights.clear();
  return stop;
}

}  // namespace discern::lp
