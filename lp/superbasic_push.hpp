#pragma once
/// \file superbasic_push.hpp
/// The zero-cost start at x_N = 0 and the push that ends it at a vertex.
///
/// An LP whose costs are all zero asks for a feasible point alone. Every basis is then dual
/// feasible (y = B^{-T} c_B = 0, d = 0), and so is every value of a nonbasic variable inside its
/// bounds, not only a bound. The dual simplex may therefore start with the nonbasic structurals
/// whose bounds hold 0 at the value 0 ("superbasic", as the values pass of CLP and the
/// crossover of Bixby & Saltzman 1994 call nonbasic variables off their bounds): they enter
/// either way, as free variables do, and do not flip. On LPs where 0 is nearly feasible (noise
/// and state boxes around 0: the detection LPs of discrimination/) the start is far closer to
/// a feasible point than any vertex of the slack basis.
///
/// The dual ends at a feasible point that need not be a vertex. The push (the primal push of a
/// crossover; Bixby & Saltzman 1994, Sec. 3) then moves each superbasic variable x_j to one of
/// its bounds while keeping x_B feasible: with d_j = B^{-1} a_j, x_B(t) = x_B - t s d_j for the
/// direction s toward the bound; the ratio test gives the largest t before a basic variable
/// meets a bound. If the bound of x_j comes first, x_j becomes nonbasic there; otherwise the
/// blocking basic variable leaves at its bound and x_j enters the basis. Either way one fewer
/// variable is superbasic, the costs stay zero and no dual value changes.
///
/// \code
///   if (startSuperbasic(state)) { ... dual phase 2 ...;  pushSuperbasics(state, options); }
/// \endcode
#include "lp/lp_options.hpp"
#include "lp/simplex_state.hpp"

namespace discern::lp {

/// Whether the start at 0 pays on the slack basis of an LP whose working costs are all zero,
/// with the nonbasic variables at their bounds: putting every nonbasic structural whose bounds
/// hold 0 strictly inside at 0 leaves fewer rows infeasible (by more than tol) than the bounds
/// do, and a sum of infeasibilities at most kInfeasibilityRatio (the .cpp) times theirs.
bool superbasicStartPays(const SimplexState& s, double tol);
/// Puts those structurals at 0 (NonbasicAt::Zero); returns how many.
int placeSuperbasic(SimplexState& s);
/// placeSuperbasic() if superbasicStartPays(); returns the number placed.
int startSuperbasic(SimplexState& s, double tol);

/// Moves every superbasic variable to a bound or into the basis (file comment), from a primal
/// feasible basis, with all costs zero. Returns the number of basis changes. (A refused basis
/// update refactorizes; the values are then recomputed.)
int pushSuperbasics(SimplexState& s, const Options& opt);

}  // namespace discern::lp
