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

// A basis exported with its weights (SimplexState::exportBasis(true), as lp::Result::basis) and
// set into a fresh state must give every basic variable the weight of its own row of B^{-1}:
// the positions are renumbered by setBasis, so a weight that followed its position rather
// than its variable would miss the exact norms of the new factorization.
TEST_CASE("Exported DSE weights follow their basic variables into a warm start", "[pricing]") {
  const auto name = GENERATE(as<std::string>{}, "afiro", "sc50a", "adlittle", "share2b", "scagr7");
  const lp::LpProblem p =
      lp::LpProblem::fromModel(core::readMps(std::string(DISCERN_DATA_DIR) + "/netlib/" + name + ".mps.gz"));
  lp::SimplexState state;
  state.load(p);
  lp::Options options;
  options.perturb_costs = false;
  options.refactor_interval = 1000;
  lp::SolveBudget budget;
  budget.time_limit = 60;
  budget.iteration_limit = 20;
  state.refactorize();
  state.placeNonbasicAtBounds();
  state.computeDuals();
  lp::DualSimplex dual(state, options, budget);
  if (state.maxDualInfeasibility(true) <= options.dual_feasibility_tol) dual.runPhase2();
  else dual.runPhase1();
  REQUIRE(budget.iterations > 0);

  CHECK(state.exportBasis().dual_edge_weights.empty());  // only on request
  const lp::Basis basis = state.exportBasis(true);
  REQUIRE(static_cast<int>(basis.dual_edge_weights.size()) == state.m);

  lp::SimplexState warm;
  warm.load(p);
  warm.setBasis(basis);
  warm.refactorize();
  REQUIRE(static_cast<int>(warm.dual_weights.size()) == warm.m);
  // The positions really moved (else the check below would not tell variable from position).
  CHECK(warm.basic != state.basic);
  double worst = 0.0;
  std::vector<double> row(warm.m);
  for (int r = 0; r < warm.m; ++r) {
    std::fill(row.begin(), row.end(), 0.0);
    row[r] = 1.0;
    warm.factor.btran(row);
    double exact = 0.0;
    for (double v : row) exact += v * v;
    worst = std::max(worst, std::abs(warm.dual_weights[r] - exact) / (1.0 + exact));
  }
  INFO(name);
  CHECK(worst < 1e-8);

  // Weights of another size are not taken.
  lp::Basis short_basis = basis;
  short_basis.dual_edge_weights.pop_back();
  warm.setBasis(short_basis);
  CHECK(warm.dual_weights.empty());
}

// The factor test behind the optimality confirmation without refactorization (HiGHS' "no
// unnecessary rebuild refactor"): small on the updated factors of a real solve, large once B
// no longer is what was factored.
TEST_CASE("factorSolveError tells accurate updated factors from stale ones", "[pricing]") {
  const auto name = GENERATE(as<std::string>{}, "afiro", "sc50a", "adlittle", "share2b", "scagr7");
  const lp::LpProblem p =
      lp::LpProblem::fromModel(core::readMps(std::string(DISCERN_DATA_DIR) + "/netlib/" + name + ".mps.gz"));
  lp::SimplexState state;
  state.load(p);
  lp::Options options;
  options.refactor_interval = 1000;  // the updates stay in the factors
  lp::SolveBudget budget;
  budget.time_limit = 60;
  budget.iteration_limit = 30;
  state.refactorize();
  state.placeNonbasicAtBounds();
  state.computeDuals();
  lp::DualSimplex dual(state, options, budget);
  if (state.maxDualInfeasibility(true) <= options.dual_feasibility_tol) dual.runPhase2();
  else dual.runPhase1();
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
