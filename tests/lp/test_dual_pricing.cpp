// Dual steepest edge pricing: the updated weights must equal the exact ||e_r^T B^{-1}||^2 of the
// current basis (Forrest & Goldfarb 1992 update formulas, checked against a fresh BTRAN per row).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/mps.hpp"
#include "lp/dual_simplex.hpp"
#include "lp/lp_problem.hpp"
#include "lp/simplex_state.hpp"

using namespace discern;

namespace {

/// Runs `iterations` dual simplex iterations on the slack basis and compares each DSE weight with
/// the squared norm of the corresponding row of B^{-1}.
double worstWeightError(const lp::LpProblem& problem, int iterations) {
  lp::SimplexState state;
  state.load(problem);
  lp::Options options;
  options.perturb_costs = false;
  options.refactor_interval = 1000;  // keep the updated weights (a refactorization keeps them too)
  lp::SolveBudget budget;
  budget.time_limit = 60;
  budget.iteration_limit = iterations;
  state.refactorize();
  state.placeNonbasicAtBounds();
  state.computeDuals();
  lp::DualSimplex dual(state, options, budget);
  const bool dual_feasible = state.maxDualInfeasibility(true) <= options.dual_feasibility_tol;
  if (dual_feasible) dual.runPhase2();
  else dual.runPhase1();
  REQUIRE(budget.iterations > 0);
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

TEST_CASE("DSE weights follow the exact row norms of B^{-1}", "[pricing]") {
  const auto name = GENERATE(as<std::string>{}, "afiro", "sc50a", "adlittle", "share2b", "scagr7");
  const lp::LpProblem p =
      lp::LpProblem::fromModel(core::readMps(std::string(DISCERN_DATA_DIR) + "/netlib/" + name + ".mps.gz"));
  for (int iterations : {5, 20, 40}) {
    INFO(name << " after " << iterations << " iterations");
    CHECK(worstWeightError(p, iterations) < 1e-8);
  }
}
