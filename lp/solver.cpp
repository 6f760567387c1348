#include "lp/solver.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "core/error.hpp"
#include "lp/lp_problem.hpp"
#include "lp/postsolve_stack.hpp"
#include "lp/presolve.hpp"
#include "core/log.hpp"
#include "lp/farkas_check.hpp"
#include "lp/primal_ray_check.hpp"
#include "lp/scaling.hpp"
#include "lp/simplex_driver.hpp"
#include "lp/simplex_state.hpp"

namespace discern::lp {

namespace {

core::Status toStatus(SimplexOutcome o) {
  switch (o) {
    case SimplexOutcome::Optimal: return core::Status::Optimal;
    case SimplexOutcome::Infeasible: return core::Status::Infeasible;
    case SimplexOutcome::Unbounded: return core::Status::Unbounded;
    case SimplexOutcome::IterationLimit: return core::Status::IterationLimit;
    case SimplexOutcome::TimeLimit: return core::Status::TimeLimit;
    case SimplexOutcome::Interrupted: return core::Status::Interrupted;
    case SimplexOutcome::NumericalTrouble: return core::Status::NumericalTrouble;
    case SimplexOutcome::Cycling: return core::Status::NumericalTrouble;
  }
  return core::Status::NumericalTrouble;
}

/// |P - D| / (1 + |P|) with the dual objective D = sum_i y_i b_i(y_i) + sum_j d_j l_j(d_j) + c0,
/// where b_i(y) is the row bound that y's sign selects (rl for y > 0, ru for y < 0) and l_j(d)
/// the column bound (see lp_result.hpp). Terms with an infinite bound are dual infeasibilities
/// measured elsewhere and left out here.
double relativeGap(const LpProblem& problem, const LpSolution& sol) {
  double primal = problem.offset, dual = problem.offset;
  for (int j = 0; j < problem.numCols(); ++j) {
    primal += problem.cost[j] * sol.x[j];
    const double b = sol.d[j] > 0 ? problem.col_lower[j] : problem.col_upper[j];
    if (sol.d[j] != 0 && std::isfinite(b)) dual += sol.d[j] * b;
  }
  for (int i = 0; i < problem.numRows(); ++i) {
    const double b = sol.y[i] > 0 ? problem.row_lower[i] : problem.row_upper[i];
    if (sol.y[i] != 0 && std::isfinite(b)) dual += sol.y[i] * b;
  }
  return std::abs(primal - dual) / (1.0 + std::abs(primal));
}

/// The largest wrong sign of a dual toward an infinite bound (d_j > 0 needs a finite lower
/// bound, d_j < 0 a finite upper one, y_i > 0 a finite row lower bound, y_i < 0 an upper one),
/// measured as the certificate checker does: |d_j| / (1 + max(|c_j|, max_i |a_ij y_i|)) and
/// |y_i| max_j |a_ij| / (1 + ||c||_inf).
double dualViolation(const LpProblem& problem, const LpSolution& sol) {
  double worst = 0.0, c_max = 0.0;
  std::vector<double> row_max(problem.numRows(), 0.0);
  for (int j = 0; j < problem.numCols(); ++j) {
    c_max = std::max(c_max, std::abs(problem.cost[j]));
    double term_max = std::abs(problem.cost[j]);
    for (int k = problem.a.start[j]; k < problem.a.start[j + 1]; ++k) {
      const int i = problem.a.index[k];
      row_max[i] = std::max(row_max[i], std::abs(problem.a.value[k]));
      term_max = std::max(term_max, std::abs(problem.a.value[k] * sol.y[i]));
    }
    const double dj = sol.d[j];
    const bool wrong = (dj > 0.0 && problem.col_lower[j] == -core::kInf) ||
                       (dj < 0.0 && problem.col_upper[j] == core::kInf);
    if (wrong) worst = std::max(worst, std::abs(dj) / (1.0 + term_max));
  }
  for (int i = 0; i < problem.numRows(); ++i) {
    const double yi = sol.y[i];
    const bool wrong = (yi > 0.0 && problem.row_lower[i] == -core::kInf) ||
                       (yi < 0.0 && problem.row_upper[i] == core::kInf);
    if (wrong) worst = std::max(worst, std::abs(yi) * row_max[i] / (1.0 + c_max));
  }
  return worst;
}

/// The largest difference between a reported reduced cost and c_j - a_j^T y, relative to the
/// size of the terms (1 + |c_j| + sum_i |a_ij y_i|), as the certificate checker measures it.
double reducedCostMismatch(const LpProblem& problem, const LpSolution& sol) {
  double worst = 0.0;
  for (int j = 0; j < problem.numCols(); ++j) {
    double d = problem.cost[j], size = 1.0 + std::abs(problem.cost[j]);
    for (int k = problem.a.start[j]; k < problem.a.start[j + 1]; ++k) {
      const double term = problem.a.value[k] * sol.y[problem.a.index[k]];
      d -= term;
      size += std::abs(term);
    }
    worst = std::max(worst, std::abs(sol.d[j] - d) / size);
  }
  return worst;
}

/// An "optimal" leaves the solver only if, on the unscaled LP, its point violates no bound by
/// more than kVerifyPrimalTol (relative, lp/primal_ray_check.hpp), no dual has the wrong sign
/// toward an infinite bound by more than kVerifyDualTol, its reduced costs are c - A^T y to
/// kVerifyConsistencyTol and its relative duality gap is at most kVerifyGapTol: the
/// certificate checker's default tolerances, so that an answer the checker would reject is
/// retried (or reported as numerical trouble) instead.
constexpr double kVerifyPrimalTol = 1e-6;
constexpr double kVerifyDualTol = 1e-6;
constexpr double kVerifyConsistencyTol = 1e-7;
constexpr double kVerifyGapTol = 1e-7;

bool optimumHolds(const LpProblem& problem, const LpSolution& sol) {
  return primalViolation(problem, sol.x) <= kVerifyPrimalTol &&
         dualViolation(problem, sol) <= kVerifyDualTol &&
         reducedCostMismatch(problem, sol) <= kVerifyConsistencyTol &&
         relativeGap(problem, sol) <= kVerifyGapTol;
}

/// One LP (minimisation form), its scale factors, and a simplex state on the scaled LP.
struct ScaledLp {
  LpProblem problem;              ///< unscaled
  std::vector<double> col_scale;  ///< x = col_scale * x'
  std::vector<double> row_scale;  ///< rows' = row_scale * rows
  SimplexState state;

  void load(const LpProblem& p, bool scale) {
    problem = p;
    const Scaling s = scale ? Scaling::compute(problem)
                            : Scaling::identity(problem.numRows(), problem.numCols());
    col_scale = s.col;
    row_scale = s.row;
    LpProblem scaled = problem;
    s.apply(scaled);
    state.load(scaled);
  }

  bool scaled() const {
    return std::any_of(col_scale.begin(), col_scale.end(), [](double c) { return c != 1.0; }) ||
           std::any_of(row_scale.begin(), row_scale.end(), [](double r) { return r != 1.0; });
  }

  // The largest primal or dual infeasibility of the state measured on the unscaled LP: a scaled
  // bound violation v' is C v' for a column and v' / R for a row; a reduced cost d' is d' / C for
  // a column and R d' for a row's logical. Relative to 1 + |bound| or 1 + |cost|.
  double unscaledInfeasibility() const {
    const int n = state.n, m = state.m;
    double worst = 0.0;
    for (int v = 0; v < n + m; ++v) {
      const double factor = v < n ? col_scale[v] : 1.0 / row_scale[v - n];
      const double viol = std::max({0.0, state.lower[v] - state.x[v], state.x[v] - state.upper[v]});
      if (viol > 0) {
        const double bound = std::max(std::abs(state.lower[v]), std::abs(state.upper[v]));
        worst = std::max(worst, viol * factor / (1.0 + (std::isfinite(bound) ? bound * factor : 0.0)));
      }
      const double cost = v < n ? std::abs(problem.cost[v]) : 0.0;
      worst = std::max(worst, state.dualInfeasibility(v) / factor / (1.0 + cost));
    }
    return worst;
  }

  /// Runs the simplex phases; tolerances met on the scaled LP but missed on the original one
  /// (d = d'/C, x = C x') are repaired by continuing on the unscaled LP from the final basis,
  /// as HiGHS does.
  SimplexRun run(const Options& options, SolveBudget& budget) {
    SimplexRun r = runSimplex(state, options, budget);
    if (r.outcome == SimplexOutcome::Optimal && scaled() &&
        unscaledInfeasibility() > options.primal_feasibility_tol) {
      restartUnscaled();
      r = runSimplex(state, options, budget);
    }
    // Polish: a reduced cost of the wrong sign inside the tolerance still costs |d_j| times the
    // distance to the other bound in the duality gap. Where the gap is visible, iterate on with
    // tolerances a hundred times tighter.
    // The tight tolerances may lie below the accuracy the basis allows (near-dependent rows,
    // huge bounds): a polish that does not end optimal falls back to the basis it started from,
    // which is re-solved with the normal tolerances.
    if (r.outcome == SimplexOutcome::Optimal && relativeGap() > options.gap_target) {
      Options tight = options;
      tight.primal_feasibility_tol *= options.polish_factor;
      tight.dual_feasibility_tol *= options.polish_factor;
      tight.perturb_costs = false;
      if (scaled()) restartUnscaled();
      const Basis before = state.exportBasis();
      r = runSimplex(state, tight, budget);
      if (r.outcome == SimplexOutcome::Optimal || isLimit(r.outcome)) return r;
      core::logf(core::LogLevel::Debug, "polish ended with outcome %d: back to its start",
                 static_cast<int>(r.outcome));
      state.setBasis(before);
      r = runSimplex(state, options, budget);
    }
    return r;
  }

  void restartUnscaled() {
    const Basis basis = state.exportBasis();
    load(LpProblem(problem), false);
    state.setBasis(basis);
  }

  double relativeGap() const { return lp::relativeGap(problem, solution()); }

  /// Primal and dual values of the unscaled LP (minimisation form) and the basis.
  LpSolution solution() const {
    const int n = problem.numCols(), m = problem.numRows();
    LpSolution s;
    s.x.resize(n);
    for (int j = 0; j < n; ++j) s.x[j] = state.x[j] * col_scale[j];
    s.row_activity.assign(m, 0.0);
    problem.a.multiplyAdd(s.x, s.row_activity);
    const std::vector<double> y = state.rowDuals();
    s.y.resize(m);
    for (int i = 0; i < m; ++i) s.y[i] = y[i] * row_scale[i];
    s.d.resize(n);
    for (int j = 0; j < n; ++j) s.d[j] = state.d[j] / col_scale[j];
    s.basis = state.exportBasis(true);
    return s;
  }

  std::vector<double> unscaleFarkas(const std::vector<double>& y) const {
    std::vector<double> out(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) out[i] = y[i] * row_scale[i];
    return out;
  }
  std::vector<double> unscaleRay(const std::vector<double>& r) const {
    std::vector<double> out(r.size());
    for (std::size_t j = 0; j < r.size(); ++j) out[j] = r[j] * col_scale[j];
    return out;
  }
};

}  // namespace

/// The solver keeps the loaded LP and one ScaledLp that persists between solves for warm
/// starts. A cold solve may go through presolve; its postsolved basis then seeds the warm state.
struct Solver::Impl {
  Options options;
  bool maximize = false;
  LpProblem problem;  ///< as loaded (minimisation form), with the caller's changes
  ScaledLp lp;
  bool loaded = false;       ///< `lp` holds `problem` with a basis
  Basis pending_basis;       ///< a basis to start from at the next load

  void ensureLoaded() {
    if (loaded) return;
    lp.load(problem, options.scale);
    if (!pending_basis.empty()) lp.state.setBasis(pending_basis);
    pending_basis = {};
    loaded = true;
  }

  Result solve();
  /// solve() on a budget; SolveStopped leaves it.
  Result solveWithin(SolveBudget& budget);
  /// The certificate of an Infeasible or Unbounded run, tested on the unscaled LP and cleaned of
  /// rounding noise (lp/farkas_check.hpp, lp/primal_ray_check.hpp), unscaled.
  struct Certificate {
    bool holds = false;
    std::vector<double> farkas_row;
    std::vector<double> primal_ray;
  };
  Certificate certify(const SimplexRun& run) const;
  bool solvePresolved(SolveBudget& budget, Result& result);
  Result finish(const LpSolution& s, SimplexOutcome outcome, SolveBudget& budget) const;
  /// The point of a solve stopped before the simplex: x = 0 moved into its bounds, zero duals,
  /// no basis.
  LpSolution unsolved() const;
};

LpSolution Solver::Impl::unsolved() const {
  LpSolution s;
  const int n = problem.numCols(), m = problem.numRows();
  s.x.resize(n);
  for (int j = 0; j < n; ++j) s.x[j] = std::max(problem.col_lower[j], std::min(problem.col_upper[j], 0.0));
  s.row_activity.assign(m, 0.0);
  problem.a.multiplyAdd(s.x, s.row_activity);
  s.y.assign(m, 0.0);
  s.d.assign(n, 0.0);
  return s;
}

Result Solver::Impl::finish(const LpSolution& s, SimplexOutcome outcome, SolveBudget& budget) const {
  Result r;
  r.status = toStatus(outcome);
  const double sense = maximize ? -1.0 : 1.0;
  r.x = s.x;
  r.row_activity = s.row_activity;
  r.row_dual = s.y;
  for (double& v : r.row_dual) v *= sense;
  r.reduced_cost = s.d;
  for (double& v : r.reduced_cost) v *= sense;
  double obj = problem.offset;
  for (int j = 0; j < problem.numCols(); ++j) obj += problem.cost[j] * r.x[j];
  r.objective = sense * obj;
  r.basis = s.basis;
  r.iterations = budget.iterations;
  r.seconds = budget.elapsed();
  return r;
}

// Presolve -> scale -> simplex -> unscale -> postsolve. An infeasible reduced LP answers for the
// full LP when its postsolved Farkas row passes the test on the full LP. Returns false when the
// answer must come from the full LP instead (presolve itself says infeasible/unbounded, the
// reduced LP is unbounded or failed, or its proof does not carry over).
bool Solver::Impl::solvePresolved(SolveBudget& budget, Result& result) {
  Presolve presolve;
  const Presolve::Outcome outcome = presolve.run(problem, options.primal_feasibility_tol, &budget);
  if (outcome == Presolve::Outcome::Stopped) {  // the time limit or an interrupt: no answer
    SimplexOutcome why = SimplexOutcome::TimeLimit;
    budget.stopNow(why);
    result = finish(unsolved(), why, budget);
    return true;
  }
  if (outcome != Presolve::Outcome::Reduced) return false;
  const Presolve::Statistics& st = presolve.statistics();
  core::logf(core::LogLevel::Debug,
             "presolve: %d rows, %d columns, %ld nonzeros left of %d, %d, %ld; rows: %d empty, "
             "%d free, %d singleton, %d forcing, %d redundant, %d doubleton, %d parallel; "
             "columns: %d fixed, %d empty, %d free and %d implied free singletons, %d substituted, "
             "%d dominated, %d weakly dominated",
             presolve.reduced().numRows(), presolve.reduced().numCols(),
             static_cast<long>(presolve.reduced().a.nonzeros()), problem.numRows(),
             problem.numCols(), static_cast<long>(problem.a.nonzeros()), st.empty_rows,
             st.free_rows, st.singleton_rows, st.forcing_rows, st.redundant_rows,
             st.doubleton_equations, st.parallel_rows, st.fixed_columns, st.empty_columns,
             st.free_column_singletons, st.implied_free_column_singletons,
             st.free_column_substitutions, st.dominated_columns,
             st.weakly_dominated_columns);
  ScaledLp reduced;
  reduced.load(presolve.reduced(), options.scale);
  const SimplexRun run = reduced.run(options, budget);
  if (run.outcome == SimplexOutcome::Infeasible && !run.farkas_row.empty()) {
    // The reduced LP's Farkas row, postsolved, is tested on the full LP; if it proves
    // infeasibility there, the full LP needs no solve of its own. (Otherwise, or if the test
    // fails, the full LP is solved from scratch.)
    const std::vector<double> y = presolve.postsolveFarkas(reduced.unscaleFarkas(run.farkas_row));
    CleanFarkasRow clean = cleanFarkasRow(problem, y, options.farkas_margin);
    core::logf(core::LogLevel::Debug, "presolved LP infeasible: postsolved Farkas row %s (margin %g)",
               clean.y.empty() ? "fails" : "holds", clean.margin);
    if (clean.y.empty()) return false;
    const LpSolution full = presolve.postsolve(reduced.solution());
    result = finish(full, run.outcome, budget);
    result.farkas_row = std::move(clean.y);
    pending_basis = full.basis;
    loaded = false;
    return true;
  }
  if (run.outcome != SimplexOutcome::Optimal) return false;
  const LpSolution full = presolve.postsolve(reduced.solution());
  if (!optimumHolds(problem, full)) return false;
  result = finish(full, run.outcome, budget);
  pending_basis = full.basis;  // warm starts continue on the full LP from here
  loaded = false;
  return true;
}

Result Solver::Impl::solve() {
  SolveBudget budget;
  budget.time_limit = options.time_limit;
  budget.iteration_limit = options.iteration_limit;
  budget.interrupt = options.interrupt;
  try {
    return solveWithin(budget);
  } catch (const SolveStopped& stop) {  // a fresh factorization stopped at the limit
    lp.state.factor_valid = false;
    return finish(unsolved(), stop.why(), budget);
  }
}

Result Solver::Impl::solveWithin(SolveBudget& budget) {
  const bool cold = !loaded && pending_basis.empty();
  if (cold && options.presolve) {
    Result r;
    if (solvePresolved(budget, r)) return r;
  }
  ensureLoaded();
  SimplexRun run = lp.run(options, budget);
  // "Optimal", "Infeasible" and "Unbounded" leave the solver only with certificates that hold
  // on the unscaled LP. A failed one (a tolerance decision of a ratio test, or values drifted on an
  // ill-conditioned basis) gets one more try on the unscaled LP from the final basis; failing
  // again, the answer is numerical trouble.
  Certificate cert = certify(run);
  if (!cert.holds) {
    core::logf(core::LogLevel::Debug, "certificate of outcome %d failed its test: retrying unscaled",
               static_cast<int>(run.outcome));
    if (lp.scaled()) lp.restartUnscaled();
    run = lp.run(options, budget);
    cert = certify(run);
    if (!cert.holds) {
      run.outcome = SimplexOutcome::NumericalTrouble;
      cert = {};
    }
  }
  Result r = finish(lp.solution(), run.outcome, budget);
  r.farkas_row = std::move(cert.farkas_row);
  r.primal_ray = std::move(cert.primal_ray);
  return r;
}

Solver::Impl::Certificate Solver::Impl::certify(const SimplexRun& run) const {
  Certificate c;
  if (run.outcome == SimplexOutcome::Infeasible) {
    if (run.farkas_row.empty()) return c;
    CleanFarkasRow clean = cleanFarkasRow(problem, lp.unscaleFarkas(run.farkas_row), options.farkas_margin);
    c.holds = !clean.y.empty();
    c.farkas_row = std::move(clean.y);
    return c;
  }
  if (run.outcome == SimplexOutcome::Unbounded) {
    if (run.primal_ray.empty()) return c;
    if (primalViolation(problem, lp.solution().x) > options.primal_feasibility_tol) return c;
    c.primal_ray = cleanPrimalRay(problem, lp.unscaleRay(run.primal_ray), options.ray_defect_tol,
                                  options.ray_descent_tol);
    c.holds = !c.primal_ray.empty();
    return c;
  }
  // An optimum is its own certificate (point and duals); other outcomes claim nothing.
  c.holds = run.outcome != SimplexOutcome::Optimal || optimumHolds(problem, lp.solution());
  return c;
}

Solver::Solver(Options options) : impl_(std::make_unique<Impl>()) { impl_->options = options; }
Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;
Options& Solver::options() { return impl_->options; }

void Solver::load(const core::Model& model) {
  impl_->problem = LpProblem::fromModel(model);
  impl_->maximize = model.sense() == core::ObjectiveSense::Maximize;
  impl_->loaded = false;
  impl_->pending_basis = {};
}

Result Solver::solve() { return impl_->solve(); }

namespace {
void checkBounds(double lower, double upper) {
  if (std::isnan(lower) || std::isnan(upper) || lower > upper)
    throw core::InputError({}, 0, "bounds", "invalid bounds [" + std::to_string(lower) + ", " +
                                                std::to_string(upper) + "]");
}
}  // namespace

// A column x_j = C_j x'_j of the scaled LP has the bounds [l, u] / C_j; the logical of row i,
// s = -R_i (A x)_i, has the bounds [-R_i u, -R_i l].
void Solver::setColumnBounds(int col, double lower, double upper) {
  checkBounds(lower, upper);
  Impl& s = *impl_;
  s.problem.col_lower.at(col) = lower;
  s.problem.col_upper.at(col) = upper;
  if (!s.loaded) return;
  std::tie(s.lp.problem.col_lower[col], s.lp.problem.col_upper[col]) = std::pair{lower, upper};
  const double scale = s.lp.col_scale[col];
  std::tie(s.lp.state.lower[col], s.lp.state.upper[col]) = std::pair{lower / scale, upper / scale};
}

void Solver::setRowBounds(int row, double lower, double upper) {
  checkBounds(lower, upper);
  Impl& s = *impl_;
  std::tie(s.problem.row_lower.at(row), s.problem.row_upper.at(row)) = std::pair{lower, upper};
  if (!s.loaded) return;
  std::tie(s.lp.problem.row_lower[row], s.lp.problem.row_upper[row]) = std::pair{lower, upper};
  const int v = s.lp.state.n + row;
  const double scale = s.lp.row_scale[row];
  std::tie(s.lp.state.lower[v], s.lp.state.upper[v]) = std::pair{-upper * scale, -lower * scale};
}

void Solver::setCost(int col, double cost) {
  if (!std::isfinite(cost)) throw core::InputError({}, 0, "cost", "cost is not finite");
  Impl& s = *impl_;
  const double c = s.maximize ? -cost : cost;
  s.problem.cost.at(col) = c;
  if (s.loaded) {
    s.lp.problem.cost[col] = c;
    s.lp.state.original_cost[col] = c * s.lp.col_scale[col];
  }
}

int Solver::addRow(double lower, double upper, const std::vector<int>& cols,
                   const std::vector<double>& values) {
  return addRows({NewRow{lower, upper, cols, values}});
}

int Solver::addRows(const std::vector<NewRow>& rows) {
  Impl& s = *impl_;
  const core::SparseMatrix& a = s.problem.a;
  const int first = a.rows;
  for (const NewRow& row : rows) {
    checkBounds(row.lower, row.upper);
    if (row.cols.size() != row.values.size())
      throw core::InputError({}, 0, "row", "index and value lists differ in length");
    for (int j : row.cols)
      if (j < 0 || j >= a.cols) throw core::InputError({}, 0, "row", "unknown column " + std::to_string(j));
  }
  Basis basis = s.loaded ? s.lp.state.exportBasis() : s.pending_basis;
  std::vector<core::Triplet> entries;
  entries.reserve(a.nonzeros());
  for (int j = 0; j < a.cols; ++j)
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) entries.push_back({a.index[k], j, a.value[k]});
  int row_index = first;
  for (const NewRow& row : rows) {
    for (std::size_t k = 0; k < row.cols.size(); ++k) entries.push_back({row_index, row.cols[k], row.values[k]});
    s.problem.row_lower.push_back(row.lower);
    s.problem.row_upper.push_back(row.upper);
    ++row_index;
  }
  s.problem.a = core::SparseMatrix::fromTriplets(row_index, a.cols, std::move(entries));
  // The new rows' logicals are basic, so the old basis extends to a basis of the new LP.
  if (!basis.empty()) basis.rows.resize(row_index, BasisStatus::Basic);
  s.pending_basis = basis;
  s.loaded = false;
  return first;
}

void Solver::setBasis(const Basis& basis) {
  Impl& s = *impl_;
  if (s.loaded) {
    // Same LP: only the basis changes (one fresh factorization at the next solve), unless it is
    // the basis the solver already holds, whose factors and edge weights stay valid.
    const Basis current = s.lp.state.exportBasis();
    if (basis.columns == current.columns && basis.rows == current.rows) return;
    s.lp.state.setBasis(basis);
    return;
  }
  s.pending_basis = basis;
}

Basis Solver::basis() const {
  const Impl& s = *impl_;
  return s.loaded ? s.lp.state.exportBasis() : s.pending_basis;
}

Result solve(const core::Model& model, const Options& options) {
  Solver solver(options);
  solver.load(model);
  return solver.solve();
}

}  // namespace discern::lp
