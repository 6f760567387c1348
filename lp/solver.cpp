#include "lp/solver.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "lp/lp_problem.hpp"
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
    case SimplexOutcome::NumericalTrouble: return core::Status::NumericalTrouble;
  }
  return core::Status::NumericalTrouble;
}
}  // namespace

/// The solver keeps the loaded LP (minimisation form), its scale factors, and one simplex state
/// on the scaled LP that persists between solves for warm starts.
struct Solver::Impl {
  Options options;
  bool maximize = false;
  LpProblem problem;             ///< unscaled, minimisation form
  std::vector<double> col_scale; ///< x = col_scale * x'
  std::vector<double> row_scale; ///< rows' = row_scale * rows
  SimplexState state;            ///< on the scaled problem
  bool loaded = false;

  void computeScaling();
  void loadState();
  bool scaled() const;
  double unscaledInfeasibility() const;
  Result solve();
  Result extract(const SimplexRun& run, SolveBudget& budget) const;
};

void Solver::Impl::computeScaling() {
  const Scaling scaling = options.scale ? Scaling::compute(problem)
                                        : Scaling::identity(problem.numRows(), problem.numCols());
  col_scale = scaling.col;
  row_scale = scaling.row;
}

void Solver::Impl::loadState() {
  computeScaling();
  LpProblem scaled = problem;
  // A' = R A C, c' = C c, column bounds / C, row bounds * R.
  for (int j = 0; j < scaled.numCols(); ++j) {
    for (int k = scaled.a.start[j]; k < scaled.a.start[j + 1]; ++k)
      scaled.a.value[k] *= row_scale[scaled.a.index[k]] * col_scale[j];
    scaled.cost[j] *= col_scale[j];
    scaled.col_lower[j] /= col_scale[j];
    scaled.col_upper[j] /= col_scale[j];
  }
  for (int i = 0; i < scaled.numRows(); ++i) {
    scaled.row_lower[i] *= row_scale[i];
    scaled.row_upper[i] *= row_scale[i];
  }
  state.load(scaled);
}

Result Solver::Impl::extract(const SimplexRun& run, SolveBudget& budget) const {
  Result r;
  r.status = toStatus(run.outcome);
  const int n = problem.numCols(), m = problem.numRows();
  const double sense = maximize ? -1.0 : 1.0;
  r.x.resize(n);
  for (int j = 0; j < n; ++j) r.x[j] = state.x[j] * col_scale[j];
  r.row_activity.assign(m, 0.0);
  problem.a.multiplyAdd(r.x, r.row_activity);
  const std::vector<double> y = state.rowDuals();
  r.row_dual.resize(m);
  for (int i = 0; i < m; ++i) r.row_dual[i] = sense * y[i] * row_scale[i];
  r.reduced_cost.resize(n);
  for (int j = 0; j < n; ++j) r.reduced_cost[j] = sense * state.d[j] / col_scale[j];
  double obj = problem.offset;
  for (int j = 0; j < n; ++j) obj += problem.cost[j] * r.x[j];
  r.objective = sense * obj;
  r.basis = state.exportBasis();
  if (!run.farkas_row.empty()) {
    r.farkas_row.resize(m);
    for (int i = 0; i < m; ++i) r.farkas_row[i] = run.farkas_row[i] * row_scale[i];
  }
  if (!run.primal_ray.empty()) {
    r.primal_ray.resize(n);
    for (int j = 0; j < n; ++j) r.primal_ray[j] = run.primal_ray[j] * col_scale[j];
  }
  r.iterations = budget.iterations;
  r.seconds = budget.elapsed();
  return r;
}

Result Solver::Impl::solve() {
  SolveBudget budget;
  budget.time_limit = options.time_limit;
  budget.iteration_limit = options.iteration_limit;
  if (!loaded) {
    loadState();
    loaded = true;
  }
  SimplexRun run = runSimplex(state, options, budget);
  if (run.outcome == SimplexOutcome::Optimal && scaled() &&
      unscaledInfeasibility() > options.primal_feasibility_tol) {
    // Tolerances met on the scaled LP can be missed on the original one (d = d'/C, x = C x').
    // Continue from the final basis on the unscaled LP (HiGHS does the same).
    const Basis basis = state.exportBasis();
    options.scale = false;
    loadState();
    options.scale = true;
    state.setBasis(basis);
    run = runSimplex(state, options, budget);
  }
  return extract(run, budget);
}

bool Solver::Impl::scaled() const {
  for (double c : col_scale) if (c != 1.0) return true;
  for (double r : row_scale) if (r != 1.0) return true;
  return false;
}

// The largest primal or dual infeasibility of the current state measured on the original LP:
// a scaled variable's bound violation v' is C v' for a column and v' / R for a row; a reduced cost
// d' is d' / C for a column and R d' for a row's logical. Relative to 1 + |bound| or 1 + |cost|.
double Solver::Impl::unscaledInfeasibility() const {
  const int n = state.n, m = state.m;
  double worst = 0.0;
  for (int v = 0; v < n + m; ++v) {
    const double factor = v < n ? col_scale[v] : 1.0 / row_scale[v - n];
    const double viol = std::max({0.0, state.lower[v] - state.x[v], state.x[v] - state.upper[v]});
    const double bound = std::max(std::abs(state.lower[v]), std::abs(state.upper[v]));
    if (viol > 0) worst = std::max(worst, viol * factor / (1.0 + (std::isfinite(bound) ? bound * factor : 0.0)));
    const double dual = state.dualInfeasibility(v) / factor;
    const double cost = v < n ? std::abs(problem.cost[v]) : 0.0;
    worst = std::max(worst, dual / (1.0 + cost));
  }
  return worst;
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
}

Result Solver::solve() { return impl_->solve(); }

namespace {
void checkBounds(double lower, double upper) {
  if (std::isnan(lower) || std::isnan(upper) || lower > upper)
    throw core::InputError({}, 0, "bounds", "invalid bounds [" + std::to_string(lower) + ", " +
                                                std::to_string(upper) + "]");
}
}  // namespace

void Solver::setColumnBounds(int col, double lower, double upper) {
  checkBounds(lower, upper);
  Impl& s = *impl_;
  s.problem.col_lower.at(col) = lower;
  s.problem.col_upper.at(col) = upper;
  if (s.loaded) {
    s.state.lower[col] = lower / s.col_scale[col];
    s.state.upper[col] = upper / s.col_scale[col];
  }
}

void Solver::setRowBounds(int row, double lower, double upper) {
  checkBounds(lower, upper);
  Impl& s = *impl_;
  s.problem.row_lower.at(row) = lower;
  s.problem.row_upper.at(row) = upper;
  if (s.loaded) {
    const int v = s.state.n + row;
    s.state.lower[v] = -upper * s.row_scale[row];
    s.state.upper[v] = -lower * s.row_scale[row];
  }
}

void Solver::setCost(int col, double cost) {
  Impl& s = *impl_;
  const double c = s.maximize ? -cost : cost;
  s.problem.cost.at(col) = c;
  if (s.loaded) s.state.original_cost[col] = c * s.col_scale[col];
}

int Solver::addRow(double lower, double upper, const std::vector<int>& cols,
                   const std::vector<double>& values) {
  checkBounds(lower, upper);
  Impl& s = *impl_;
  const Basis old = s.loaded ? s.state.exportBasis() : Basis{};
  std::vector<core::Triplet> entries;
  const core::SparseMatrix& a = s.problem.a;
  for (int j = 0; j < a.cols; ++j)
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) entries.push_back({a.index[k], j, a.value[k]});
  const int row = a.rows;
  for (std::size_t k = 0; k < cols.size(); ++k) entries.push_back({row, cols[k], values.at(k)});
  s.problem.a = core::SparseMatrix::fromTriplets(row + 1, a.cols, std::move(entries));
  s.problem.row_lower.push_back(lower);
  s.problem.row_upper.push_back(upper);
  if (s.loaded) {
    s.loadState();
    Basis b = old;
    b.rows.push_back(BasisStatus::Basic);
    s.state.setBasis(b);
  }
  return row;
}

void Solver::setBasis(const Basis& basis) {
  Impl& s = *impl_;
  if (!s.loaded) {
    s.loadState();
    s.loaded = true;
  }
  s.state.setBasis(basis);
}

Basis Solver::basis() const { return impl_->loaded ? impl_->state.exportBasis() : Basis{}; }

Result solve(const core::Model& model, const Options& options) {
  Solver solver(options);
  solver.load(model);
  return solver.solve();
}

}  // namespace discern::lp
