#pragma once
/// \file primal_phase1.hpp
/// The primal simplex, phase 1: from any basis to a primal feasible one, by minimizing the sum
/// of infeasibilities of the basic variables,
///     w(x) = sum_B max(0, l_i - x_i) + max(0, x_i - u_i),
/// with the nonbasic variables at their bounds (so they are always feasible).
///
/// The first phase of lp::Algorithm::Primal (lp_options.hpp), from the slack basis. Its
/// iterations need no dual steepest edge update, whose FTRAN of tau = B^{-1} rho_r is dense on
/// long staircase LPs (the feasibility LPs of discrimination/'s detection problems, where the
/// sum of infeasibilities is the whole objective). Elsewhere the dual is faster, and the default.
///
/// One iteration (Maros 2003, "Computational Techniques of the Simplex Method", ch. 9):
///   costs      c_i = -1 (x_i < l_i), +1 (x_i > u_i), 0 (feasible) for the basic variables;
///   BTRAN      y = B^{-T} c_B, and the reduced costs d_j = -y^T a_j of the nonbasic variables;
///   pricing    a nonbasic q with d_q < 0 at its lower bound, > 0 at its upper (largest |d_q|
///              relative to its Devex weight, lp/primal_devex_pricing.hpp);
///   FTRAN      alpha_q = B^{-1} a_q;
///   ratio test w is piecewise linear along the step (slope -|d_q| at t = 0); each basic
///              variable adds |alpha_iq| to the slope where it reaches a bound. The step goes
///              through these breakpoints while the slope stays negative (the long step of
///              Maros 1986, "A general Phase-I method in linear programming"), then the
///              variable of the last breakpoint leaves at that bound;
///   update     x_B -= t dir alpha_q, basis change, product-form update of the factors.
/// The reduced costs are updated, not recomputed: a basis change moves them along the pivot
/// row as in phase 2 (d_j -= theta_d alpha_rj), and a change of the costs c_B at the positions
/// whose variables crossed a bound moves them by -(B^{-T} dc)^T a_j (one sparse BTRAN and PRICE).
/// They are computed afresh, with x_B and c_B, at every refactorization.
///
/// Usage (within the driver, lp/simplex_driver.cpp):
/// \code
///   PrimalPhase1 phase1(state, options, budget);
///   if (phase1.run() == SimplexOutcome::Optimal) { /* the basis is primal feasible */ }
/// \endcode
/// "Infeasible" comes with the Farkas row y = B^{-T} c_B (the solver tests it on the unscaled LP
/// before it reports it). Any other outcome leaves a valid basis, from which the dual simplex
/// decides the LP.
#include <vector>

#include "lp/primal_devex_pricing.hpp"
#include "lp/simplex_state.hpp"
#include "lp/solve_budget.hpp"

namespace discern::lp {

class PrimalPhase1 {
 public:
  PrimalPhase1(SimplexState& state, const Options& options, SolveBudget& budget);

  /// Optimal: the basis is primal feasible (checked on fresh factors). Infeasible: w > 0 and no
  /// nonbasic variable decreases it (the LP is infeasible up to tolerances; the caller proves
  /// it). NumericalTrouble, Cycling (no decrease of w over many iterations), or a limit.
  SimplexOutcome run();

  /// After run() returned Infeasible: the row multipliers y = B^{-T} c_B of the scaled problem,
  /// a Farkas certificate in the convention of DualSimplex::farkasRow (lp_result.hpp).
  const std::vector<double>& farkasRow() const;

 private:
  /// One breakpoint of w along the step: basic position `row` reaches `bound` at step t.
  struct Breakpoint {
    double t;
    double slope;  ///< |alpha_iq|: what the slope of w gains there
    int row;
    double bound;
  };

  /// -1 below its lower bound, +1 above its upper bound, 0 inside (within the tolerance).
  double statusOf(int v) const;
  /// c_B, x_B and d afresh (after a refactorization).
  void refresh();
  /// w of the current x_B.
  double sumOfInfeasibilities() const;
  /// The breakpoint that limits the step (its index in breaks_), or -1 for q's own bound flip
  /// with step = its range (step = inf when nothing limits it, impossible while w > 0).
  int chooseRow(int q, double direction, double& step);
  /// The positions of alpha_q whose variable changed status get their new cost; d follows.
  void updateCosts();

  SimplexState& s_;
  const Options& opt_;
  SolveBudget& budget_;
  std::vector<double> c_;          ///< phase-1 costs by basis position
  int infeasible_ = 0;             ///< nonzeros of c_
  ScatteredVector column_;         ///< alpha_q
  ScatteredVector rho_;            ///< B^{-T} e_r
  ScatteredVector dc_;             ///< the changes of c_B, then B^{-T} of them
  PrimalDevexPricing pricing_;
  SimplexState::PivotRow alpha_row_, dc_row_;
  std::vector<Breakpoint> breaks_;
  std::vector<double> farkas_;
};

}  // namespace discern::lp
