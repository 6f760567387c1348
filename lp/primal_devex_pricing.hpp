#pragma once
/// \file primal_devex_pricing.hpp
/// Pricing of the primal simplex (both phases) by Devex reference weights (Forrest & Goldfarb
/// 1992, Sec. 3): the entering variable is the dual infeasible nonbasic q maximizing
/// d_q^2 / w_q, and after a pivot on alpha_rq
///     w_j = max(w_j, (alpha_rj / alpha_rq)^2 w_q)  for the nonbasic j of the pivot row,
///     w_leaving = max(w_q / alpha_rq^2, 1).
///
/// \code
///   PrimalDevexPricing pricing;
///   pricing.reset(state.numVariables());                  // all weights 1
///   const int q = pricing.choose(state, options.dual_feasibility_tol);
///   ...                                                   // FTRAN, ratio test, pivot row
///   pricing.update(state, alpha_row, q, leaving, alpha_rq);
/// \endcode
#include <vector>

#include "lp/simplex_state.hpp"

namespace discern::lp {

class PrimalDevexPricing {
 public:
  /// Weights 1 for all `variables` (n + m): the current nonbasic set is the reference framework.
  void reset(int variables) { weights_.assign(variables, 1.0); }
  /// The nonbasic variable whose dual infeasibility (SimplexState::dualInfeasibility) above
  /// `tol` has the largest d^2 / w, or -1 when there is none.
  int choose(const SimplexState& s, double tol) const;
  /// The weights after the pivot of q on `alpha_row` (alpha_rq = its entry of q), before the
  /// basis arrays change: `leaving` is still the basic variable of row r.
  void update(const SimplexState& s, const SimplexState::PivotRow& alpha_row, int q, int leaving,
              double alpha_rq);

 private:
  std::vector<double> weights_;  ///< per variable
};

}  // namespace discern::lp
