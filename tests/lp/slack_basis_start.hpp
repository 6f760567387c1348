#pragma once
/// \file slack_basis_start.hpp
/// Test-only: the start that lp::solve gives the simplex phases, made by hand for the tests
/// that drive lp::DualSimplex, lp::PrimalPhase1 or the superbasic push directly.
///
/// \code
///   lp::SimplexState state;
///   test::loadAtSlackBasis(state, problem);
///   lp::SolveBudget budget = test::iterationBudget(100);
///   lp::DualSimplex dual(state, options, budget);
/// \endcode
#include <cstdint>

#include "lp/dual_simplex.hpp"
#include "lp/lp_problem.hpp"
#include "lp/simplex_state.hpp"

namespace discern::test {

/// A budget of `iterations` simplex iterations; the time limit of 60 s is only a guard.
inline lp::SolveBudget iterationBudget(std::int64_t iterations) {
  lp::SolveBudget budget;
  budget.time_limit = 60;
  budget.iteration_limit = iterations;
  return budget;
}

/// `problem` in `state` at the slack basis: factored, every nonbasic variable at a bound, and
/// the duals computed.
inline void loadAtSlackBasis(lp::SimplexState& state, const lp::LpProblem& problem) {
  state.load(problem);
  state.refactorize();
  state.placeNonbasicAtBounds();
  state.computeDuals();
}

}  // namespace discern::test
