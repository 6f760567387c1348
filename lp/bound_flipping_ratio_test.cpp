#include "lp/bound_flipping_ratio_test.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace discern::lp {

void boundFlippingRatioTest(std::vector<RatioCandidate>& cand, double slope, double dual_tol,
                            double primal_tol, RatioTestResult& result) {
  result.entering = -1;
  result.flips.clear();
  result.step = 0.0;
  // `cand[begin, end)` are the breakpoints not yet passed.
  std::size_t begin = 0;
  const std::size_t end = cand.size();
  while (begin < end) {
    // Harris pass 1: the largest step that keeps every remaining d_j within -dual_tol.
    double theta_max = std::numeric_limits<double>::infinity();
    for (std::size_t k = begin; k < end; ++k)
      theta_max = std::min(theta_max, (cand[k].dist + dual_tol) / cand[k].g);
    // The group of breakpoints at or before theta_max; move it to the front of the range.
    std::size_t group_end = begin;
    double reduction = 0.0;
    for (std::size_t k = begin; k < end; ++k) {
      if (cand[k].dist / cand[k].g <= theta_max) {
        reduction += cand[k].g * cand[k].range;
        std::swap(cand[k], cand[group_end++]);
      }
    }
    if (slope - reduction > primal_tol && std::isfinite(reduction)) {
      // Every variable of the group flips; the step goes on past them. (A slope that the flips
      // use up to within the primal tolerance stops here: the leaving variable reaches its bound.)
      for (std::size_t k = begin; k < group_end; ++k) result.flips.push_back(static_cast<int>(k));
      slope -= reduction;
      begin = group_end;
      continue;
    }
    // Harris pass 2: within the group, the largest |g_j| enters.
    std::size_t best = begin;
    for (std::size_t k = begin + 1; k < group_end; ++k)
      if (cand[k].g > cand[best].g) best = k;
    result.entering = static_cast<int>(best);
    result.step = std::max(0.0, cand[best].dist / cand[best].g);
    return;
  }
}

}  // namespace discern::lp
