#pragma once
/// \file primal_devex_pricing.hpp
/// Pricing of the primal simplex (both phases) by Devex reference weights (Forrest & Goldfarb
/// 1992, Sec. 3): the entering variable is the dual infeasible nonbasic q maximizing
/// d_q^2 / w_q, and after a pivot on alpha_rq
///     w_j = max(w_j, (alpha_rj / alpha_rq)^2 w_q)  for the nonbasic j of the pivot row,
///     w_leaving = max(w_q / alpha_rq^2, 1).
///
/// The scores live in a max-heap (ties to the lowest index, as a full scan finds them), so that
/// an iteration costs the variables whose d, weight or status changed, not all n + m
/// (the idea of HiGHS' hyper-sparse CHUZC, Hall & McKinnon 2005). The caller touch()es every
/// variable it changes; entries that no longer match the score are dropped when they reach the
/// top, and the top is checked against the state before it is chosen. choose() finds no
/// candidate only after a full scan agrees.
///
/// \code
///   PrimalDevexPricing pricing;
///   pricing.reset(state, options.dual_feasibility_tol);   // all weights 1, scores of all
///   const int q = pricing.choose(state);
///   ...                                                   // FTRAN, ratio test, pivot row
///   pricing.update(state, alpha_row, q, leaving, alpha_rq);  // weights, before the exchange
///   ...                                                   // the exchange, d along the row
///   pricing.touch(state, alpha_row.index); pricing.touch(state, leaving); pricing.touch(state, q);
/// \endcode
#include <vector>

#include "lp/simplex_state.hpp"

namespace discern::lp {

class PrimalDevexPricing {
 public:
  /// Weights 1 for all n + m variables (the current nonbasic set is the reference framework);
  /// `tol` is the dual feasibility tolerance of choose().
  void reset(const SimplexState& s, double tol);
  /// Recomputes every score (after d was recomputed from scratch).
  void rescore(const SimplexState& s);
  /// The nonbasic variable whose dual infeasibility (SimplexState::dualInfeasibility) above
  /// tol has the largest d^2 / w (the lowest index among equals), or -1 when there is none.
  int choose(const SimplexState& s);
  /// The weights after the pivot of q on `alpha_row` (alpha_rq = its entry of q), before the
  /// basis arrays change: `leaving` is still the basic variable of row r.
  void update(const SimplexState& s, const SimplexState::PivotRow& alpha_row, int q, int leaving,
              double alpha_rq);
  /// v's d, status or weight changed: its score is recomputed.
  void touch(const SimplexState& s, int v);
  void touch(const SimplexState& s, const std::vector<int>& variables) {
    for (int v : variables) touch(s, v);
  }

 private:
  struct Entry {
    double score;
    int v;
  };
  /// Heap order: larger score first, then lower index.
  static bool before(const Entry& a, const Entry& b) {
    return a.score < b.score || (a.score == b.score && a.v > b.v);
  }
  /// d_v^2 / w_v for an attractive nonbasic v, 0 otherwise.
  double scoreOf(const SimplexState& s, int v) const;
  void push(int v, double score);

  double tol_ = 0.0;
  std::vector<double> weights_;  ///< per variable
  std::vector<double> score_;    ///< per variable: the score of its newest heap entry (or 0)
  std::vector<Entry> heap_;
};

}  // namespace discern::lp
