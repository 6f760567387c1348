#pragma once
/// \file simplex_driver.hpp
/// The sequence of simplex phases that solves one LP in computational form:
///   1. dual phase 1 (auxiliary problem) if the starting basis is not dual feasible;
///   2. cost perturbation, dual phase 2;
///   3. removal of the perturbation and shifts, primal simplex clean-up;
///   4. a final check on fresh values, back to 2 (without perturbation) if it fails.
/// A dual infeasible problem is decided by a zero-cost dual phase 2 (infeasible: Farkas ray) and
/// then the primal simplex on the true costs (unbounded: primal ray).
#include <vector>

#include "lp/dual_simplex.hpp"
#include "lp/simplex_state.hpp"

namespace discern::lp {

struct SimplexRun {
  SimplexOutcome outcome = SimplexOutcome::NumericalTrouble;
  std::vector<double> farkas_row;  ///< for Infeasible (scaled problem)
  std::vector<double> primal_ray;  ///< for Unbounded (scaled problem)
};

SimplexRun runSimplex(SimplexState& state, const Options& options, SolveBudget& budget);

/// Adds a small perturbation to the costs, in the direction that makes each reduced cost more
/// dual feasible (Koberstein 2005, Sec. 6.2.2; HiGHS's cost perturbation), seeded.
void perturbCosts(SimplexState& state, const Options& options);

}  // namespace discern::lp
