#include "discrimination/t_search.hpp"

#include <algorithm>

namespace discern::discrimination {

TSearchResult searchSmallestInfeasible(const std::function<SolveRecord(int)>& solve, int t_max,
                                       Search search) {
  TSearchResult res;
  int feasible = 0;    // largest T proven feasible (T = 0: the empty behaviour)
  int lower = 0;       // largest T passed over (feasible or unknown)
  int upper = -1;      // smallest T proven infeasible
  auto attempt = [&](int T) {
    SolveRecord r = solve(T);
    res.tries.push_back(r);
    if (r.answer == Feasibility::Infeasible) upper = T;
    else {
      lower = std::max(lower, T);
      if (r.answer == Feasibility::Feasible) feasible = std::max(feasible, T);
    }
    return r.answer;
  };
  if (search == Search::Linear) {
    for (int T = 1; T <= t_max && upper < 0; ++T) attempt(T);
  } else {
    for (int T = 1; upper < 0; T = std::min(2 * T, t_max)) {
      attempt(T);
      if (T == t_max) break;
    }
    // Bisection on (lower, upper): T is infeasible for T >= upper, feasible at `feasible`.
    while (upper > 0 && upper - lower > 1) attempt(lower + (upper - lower) / 2);
  }
  res.found = upper > 0;
  res.first_infeasible = upper;
  // A feasible T above an unknown one proves the unknown one feasible too (monotonicity).
  res.last_feasible = feasible;
  res.minimal = res.found && feasible == upper - 1;
  return res;
}

}  // namespace discern::discrimination
