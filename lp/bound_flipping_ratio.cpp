#include "lp/bound_flipping_ratio.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace discern::lp {

namespace {

/// Position of the largest |g_j| in cand[begin, end).
std::size_t largestG(const std::vector<RatioCandidate>& cand, std::size_t begin, std::size_t end) {
  std::size_t best = begin;
  for (std::size_t k = begin + 1; k < end; ++k)
    if (cand[k].g > cand[best].g) best = k;
  return best;
}

}  // namespace

void boundFlippingRatioTest(std::vector<RatioCandidate>& cand, double slope, double dual_tol,
                            double primal_tol, RatioTestResult& result) {
  result.entering = -1;
  result.flips.clear();
  result.step = 0.0;
  std::vector<std::size_t>& group_start = result.group_start;
  group_start.assign(1, 0);
  // `cand[begin, end)` are the breakpoints not yet grouped.
  std::size_t begin = 0;
  const std::size_t end = cand.size();
  while (true) {
    // Every breakpoint passed with slope left: the dual is unbounded.
    if (begin == end) return;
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
    group_start.push_back(group_end);
    begin = group_end;
    // Every variable of a group the slope outlasts flips and the step goes on past them. (A
    // slope that the flips use up to within the primal tolerance stops here: the leaving
    // variable reaches its bound.)
    if (!(slope - reduction > primal_tol && std::isfinite(reduction))) break;
    slope -= reduction;
  }
  // Harris pass 2 with a large-alpha rule (HiGHS' HEkkDualRow::chooseFinalLargeAlpha): the last
  // group whose largest |g_j| exceeds min(kLargeAlphaRelative max_j |g_j|, kLargeAlphaAbsolute)
  // over all grouped breakpoints; its largest |g_j| enters and only the groups before it flip.
  // Stopping at an earlier group is a shorter dual step that keeps every d_j feasible; a last
  // group of tiny |g_j| alone divides the primal step by a tiny pivot and drives basic values
  // up. The thresholds are milder than HiGHS' min(0.1 max, 1), which gives up long steps on
  // LPs whose pivots are all moderately small.
  // The group holding the largest |g_j| always passes, so the walk back ends.
  double largest = 0.0;
  for (std::size_t k = 0; k < begin; ++k) largest = std::max(largest, cand[k].g);
  const double threshold = std::min(kLargeAlphaRelative * largest, kLargeAlphaAbsolute);
  std::size_t group = group_start.size() - 1, best = 0;
  do {
    --group;
    best = largestG(cand, group_start[group], group_start[group + 1]);
  } while (!(cand[best].g > threshold) && group > 0);
  for (std::size_t k = 0; k < group_start[group]; ++k) result.flips.push_back(static_cast<int>(k));
  result.entering = static_cast<int>(best);
  result.step = std::max(0.0, cand[best].dist / cand[best].g);
}

}  // namespace discern::lp
