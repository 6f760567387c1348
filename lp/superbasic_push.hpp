#pragma once
/// \file superbasic_push.hpp
/// The start at x_j = 0 for the columns without cost, and the push that ends it at a vertex.
///
/// On the slack basis y = B^{-T} c_B = 0, so a column with c_j = 0 has d_j = 0 and is dual
/// feasible at every value inside its bounds, not only at a bound. The dual simplex may
/// therefore start with the nonbasic structurals without cost whose bounds hold 0 at the value 0
/// ("superbasic", as the values pass of CLP and the crossover of Bixby & Saltzman 1994 call
/// nonbasic variables off their bounds). They are candidates of the ratio test either way, as
/// free variables are, and do not flip; their d_j stays 0 up to the ratio test's tolerance: a
/// pivot row with alpha_rj != 0 for one of them has a breakpoint at step 0 (Harris' pass lets
/// the step be at most tol / |alpha_rj| past it), and a row with alpha_rj = 0 leaves d_j alone.
/// On LPs where 0 is nearly feasible (noise and state boxes around 0, as in the detection LPs
/// of discrimination/, whose costs are all zero) the start is far closer to a feasible point
/// than the vertex of the slack basis.
///
/// The dual ends at an optimal point that need not be a vertex. The push (the primal push of a
/// crossover; Bixby & Saltzman 1994, Sec. 3) then moves each superbasic variable x_j to one of
/// its bounds while keeping x_B feasible: with w = B^{-1} a_j, x_B(t) = x_B - t s w for the
/// direction s toward the bound; the ratio test gives the largest t before a basic variable
/// meets a bound. If the bound of x_j comes first, x_j becomes nonbasic there; otherwise the
/// blocking basic variable leaves at its bound and x_j enters the basis. Either way one fewer
/// variable is superbasic, and where d_j = 0 neither the objective nor any reduced cost moves.
/// The reduced costs are those of the true costs (the driver recomputes them after the dual's
/// perturbation and shifts), so a d_j != 0 sends x_j downhill.
///
/// \code
///   s.placeNonbasicAtBounds();  s.computeDuals();          // the slack basis, dual feasible
///   if (startSuperbasic(s, options) > 0) {
///     /* dual phase 2 */
///     int pivots = 0;
///     if (isLimit(pushSuperbasics(s, options, budget, pivots))) { /* stopped at a limit */ }
///   }
/// \endcode
#include "lp/lp_options.hpp"
#include "lp/simplex_state.hpp"
#include "lp/solve_budget.hpp"

namespace discern::lp {

/// Whether the start at 0 pays on the slack basis, with the reduced costs computed and the
/// nonbasic variables at their bounds: putting every nonbasic structural with d_j = 0 whose
/// bounds hold 0 strictly inside at 0 leaves fewer rows infeasible (by more than the primal
/// feasibility tolerance) than the dual's start at the bounds (boxed columns on the bound
/// their d_j asks for), and a sum of infeasibilities at most a tenth of the bounds' one
/// (kInfeasibilityRatio in the .cpp).
bool superbasicStartPays(const SimplexState& s, const Options& opt);
/// Puts those structurals at 0 (NonbasicAt::Zero); returns how many.
int placeSuperbasic(SimplexState& s);
/// placeSuperbasic() as Options::superbasic_start says (Auto: if superbasicStartPays());
/// returns the number placed.
int startSuperbasic(SimplexState& s, const Options& opt);

/// Moves every superbasic variable to a bound or into the basis (file comment), from a primal
/// feasible basis; `pivots` gets the number of basis changes, which count as iterations of the
/// budget. Returns Optimal, or the limit of the budget (its clock, interrupt flag or iteration
/// limit) that stopped it, with superbasic variables left. (A refused basis update
/// refactorizes; the values are then recomputed.)
SimplexOutcome pushSuperbasics(SimplexState& s, const Options& opt, SolveBudget& budget,
                               int& pivots);

}  // namespace discern::lp
