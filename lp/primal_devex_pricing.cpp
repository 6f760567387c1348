#include "lp/primal_devex_pricing.hpp"

#include <algorithm>
#include <cmath>

namespace discern::lp {

// The loop spells out SimplexState::dualInfeasibility (a call per variable would cost more than
// the arithmetic on large LPs): fixed variables never enter, free ones in either direction.
int PrimalDevexPricing::choose(const SimplexState& s, double tol) const {
  int best = -1;
  double best_score = 0.0;
  const int nv = s.n + s.m;
  for (int v = 0; v < nv; ++v) {
    if (s.position[v] >= 0 || s.lower[v] == s.upper[v]) continue;
    const double d = s.d[v];
    double infeas;
    if (s.isFree(v) || s.at[v] == NonbasicAt::Zero) infeas = std::abs(d);
    else if (s.at[v] == NonbasicAt::Lower) infeas = -d;
    else infeas = d;
    if (infeas <= tol) continue;
    const double score = infeas * infeas / weights_[v];
    if (score > best_score) {
      best_score = score;
      best = v;
    }
  }
  return best;
}

void PrimalDevexPricing::update(const SimplexState& s, const SimplexState::PivotRow& alpha_row,
                                int q, int leaving, double alpha_rq) {
  const double w_q = weights_[q];
  for (int v : alpha_row.index) {
    if (s.position[v] >= 0 || alpha_row.value[v] == 0.0) continue;
    const double ratio = alpha_row.value[v] / alpha_rq;
    weights_[v] = std::max(weights_[v], ratio * ratio * w_q);
  }
  weights_[leaving] = std::max(w_q / (alpha_rq * alpha_rq), 1.0);
}

}  // namespace discern::lp
