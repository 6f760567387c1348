// Dual steepest edge pricing: the updated weights must equal the exact ||e_r^T B^{-1}||^2 of the
// current basis (Forrest & Goldfarb 1992 update formulas, checked against a fresh BTRAN per row).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "core/model.hpp"
#include "core/mps.hpp"
#include "lp/dual_simplex.hpp"
#include "lp/lp_problem.hpp"
#include "lp/simplex_state.hpp"
#include "slack_basis_start.hpp"
#include "tests/support/test_data.hpp"

using namespace discern;
using core::kInf;

namespace {

lp::LpProblem netlib(const std::string& name) {
  return lp::LpProblem::fromModel(core::readMps(test::netlibFile(name)));
}

/// Loads `problem` into `state` and runs `iterations` dual simplex iterations (phase 1 first if
/// the slack basis is dual infeasible) without cost perturbation and without refactorization,
/// so that the DSE weights and the factors carry their updates.
void runDualIterations(const lp::LpProblem& problem, lp::SimplexState& state, int iterations) {
  test::loadAtSlackBasis(state, problem);
  lp::Options options;
  options.perturb_costs = false;
  options.refactor_interval = 1000;
  lp::SolveBudget budget = test::iterationBudget(iterations);
  lp::DualSimplex dual(state, options, budget);
  if (state.maxDualInfeasibility(true) <= options.dual_feasibility_tol) dual.runPhase2();
  else dual.runPhase1();
  REQUIRE(budget.iterations > 0);
}

/// Largest relative difference between the state's DSE weights and the squared norms of the
/// rows of B^{-1} (one fresh BTRAN per row).
double worstWeightError(const lp::SimplexState& state) {
  REQUIRE(static_cast<int>(state.dual_weights.size()) == state.m);
  double worst = 0.0;
  std::vector<double> row(state.m);
  for (int r = 0; r < state.m; ++r) {
    std::fill(row.begin(), row.end(), 0.0);
    row[r] = 1.0;
    state.factor.btran(row);
    double exact = 0.0;
    for (double v : row) exact += v * v;
    worst = std::max(worst, std::abs(state.dual_weights[r] - exact) / (1.0 + exact));
  }
  return worst;
}

}  // namespace

TEST_CASE("DSE weights follow the exact row norms of B^{-1}", "[pricing][netlib-data]") {
  const auto name = GENERATE(as<std::string>{}, "afiro", "sc50a", "adlittle", "share2b", "scagr7");
  const lp::LpProblem p = netlib(name);
  for (int iterations : {5, 20, 40}) {
    INFO(name << " after " << iterations << " iterations");
    lp::SimplexState state;
    runDualIterations(p, state, iterations);
    CHECK(worstWeightError(state) < 1e-8);
  }
}

// A basis exported with its weights (SimplexState::exportBasis(true), as lp::Result::basis) and
// set into a fresh state must give every basic variable the weight of its own row of B^{-1}:
// the positions are renumbered by setBasis, so a weight that followed its position rather
// than its variable would miss the exact norms of the new factorization.
TEST_CASE("Exported DSE weights follow their basic variables into a warm start",
          "[pricing][netlib-data]") {
  const auto name = GENERATE(as<std::string>{}, "afiro", "sc50a", "adlittle", "share2b", "scagr7");
  INFO(name);
  const lp::LpProblem p = netlib(name);
  lp::SimplexState state;
  runDualIterations(p, state, 20);

  CHECK(state.exportBasis().dual_edge_weights.empty());  // only on request
  const lp::Basis basis = state.exportBasis(true);
  REQUIRE(static_cast<int>(basis.dual_edge_weights.size()) == state.m);

  lp::SimplexState warm;
  warm.load(p);
  warm.setBasis(basis);
  warm.refactorize();
  // The positions really moved (else the check below would not tell variable from position).
  CHECK(warm.basic != state.basic);
  CHECK(worstWeightError(warm) < 1e-8);

  // Weights of another size, or not positive and finite, are not taken.
  lp::Basis short_basis = basis;
  short_basis.dual_edge_weights.pop_back();
  warm.setBasis(short_basis);
  CHECK(warm.dual_weights.empty());
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    lp::Basis bad_basis = basis;
    bad_basis.dual_edge_weights.back() = bad;
    warm.setBasis(basis);
    REQUIRE_FALSE(warm.dual_weights.empty());
    warm.setBasis(bad_basis);
    CHECK(warm.dual_weights.empty());
  }
}

// The factor test behind the optimality confirmation without refactorization (HiGHS' "no
// unnecessary rebuild refactor"): small on the updated factors of a real solve, large once B
// no longer is what was factored.
TEST_CASE("factorSolveError tells accurate updated factors from stale ones",
          "[pricing][netlib-data]") {
  const auto name = GENERATE(as<std::string>{}, "afiro", "sc50a", "adlittle", "share2b", "scagr7");
  lp::SimplexState state;
  runDualIterations(netlib(name), state, 30);
  INFO(name << ": " << state.updates_since_refactor << " updates");
  REQUIRE(state.updates_since_refactor > 0);
  CHECK(state.factorSolveError() < 1e-9);
  // B changes under the factors: a basic structural column among the tested positions (every
  // (m / 50)-th) is scaled by 2.
  int structural = -1;
  const int count = std::min(state.m, 50);
  for (int t = 0; t < count && structural < 0; ++t) {
    const int v = state.basic[static_cast<int>(static_cast<long>(t) * state.m / count)];
    if (v < state.n) structural = v;
  }
  REQUIRE(structural >= 0);
  for (int t = state.a.start[structural]; t < state.a.start[structural + 1]; ++t) state.a.value[t] *= 2.0;
  CHECK(state.factorSolveError() > 1e-3);
}

// The dual refuses a pivot that is small in its own column (Options::relative_pivot_tol): from
// the slack basis alpha_q = a_q, so the LP below makes the first choice, row 0 with x0 entering
// (alpha = 1e-3 against 1e3 in row 1, a ratio of 1e-6), such a pivot. Row 0 waits, row 2 goes
// first, and row 0 is taken when it is the only one left. With the tolerance at 0 nothing is
// refused; both runs end optimal at the same point.
TEST_CASE("a pivot tiny in its column is refused and its row taken later", "[pricing][pivot]") {
  core::Model m;
  const int x0 = m.addColumn("x0", 0.0, 2000.0, 0.0);
  const int x1 = m.addColumn("x1", 0.0, 10.0, 0.0);
  m.addRow("r0", 1.0, kInf, {x0}, {1e-3});              // infeasible at the slack basis
  m.addRow("r1", -kInf, 2e6, {x0, x1}, {1e3, 1.0});     // the column's large entry
  m.addRow("r2", 1.0, kInf, {x1}, {1.0});               // infeasible, a sound pivot
  for (const double tol : {1e-5, 0.0}) {
    INFO("relative_pivot_tol " << tol);
    lp::SimplexState state;
    test::loadAtSlackBasis(state, lp::LpProblem::fromModel(m));
    lp::Options options;
    options.perturb_costs = false;
    options.relative_pivot_tol = tol;
    lp::SolveBudget budget = test::iterationBudget(100);
    lp::DualSimplex dual(state, options, budget);
    REQUIRE(dual.runPhase2() == lp::SimplexOutcome::Optimal);
    CHECK(dual.refusedPivots() == (tol > 0 ? 1 : 0));
    CHECK(budget.iterations == 2);
    CHECK(state.x[x0] == Approx(1000.0));
    CHECK(state.x[x1] == Approx(1.0));
  }
}
