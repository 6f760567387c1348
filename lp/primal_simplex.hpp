#pragma once
/// \file primal_simplex.hpp
/// The bounded primal simplex method, phase 2: from a primal feasible basis to an optimal one.
/// Used after the dual simplex to remove the cost perturbation and shifts (clean-up), after an
/// objective change on a primal feasible basis, and to find a primal ray of an unbounded LP.
///
/// One iteration (Maros 2003, Ch. 9; Koberstein 2005, Sec. 5):
///   pricing    pick a dual infeasible nonbasic q by Devex (Forrest & Goldfarb 1992);
///   FTRAN      alpha_q = B^{-1} a_q;
///   CHUZR      Harris two-pass ratio test over the basic variables, and q's own bound flip;
///   update     primal values; if a basic variable leaves, BTRAN + PRICE for the dual update.
#include <vector>

#include "lp/basis_cycle_detector.hpp"
#include "lp/primal_devex_pricing.hpp"
#include "lp/simplex_state.hpp"
#include "lp/solve_budget.hpp"

namespace discern::lp {

class PrimalSimplex {
 public:
  PrimalSimplex(SimplexState& state, const Options& options, SolveBudget& budget);
  /// Requires a primal feasible basis (within tolerance). Returns Optimal, Unbounded (with a
  /// ray, see primalRay()), or a limit / NumericalTrouble. After Unbounded, primalRay() is the
  /// direction over the n structural variables of the scaled problem.
  SimplexOutcome run();
  const std::vector<double>& primalRay() const { return ray_; }

 private:
  void refresh();
  int chooseRow(int q, double direction, double& step, bool& flip) const;

  SimplexState& s_;
  const Options& opt_;
  SolveBudget& budget_;
  PrimalDevexPricing pricing_;
  std::vector<double> column_, rho_;
  SimplexState::PivotRow alpha_row_;
  std::vector<double> ray_;
  BasisCycleDetector cycle_;  ///< (basis, bounds) pairs visited by this run
};

}  // namespace discern::lp
