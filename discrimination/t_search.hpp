#pragma once
/// \file t_search.hpp
/// The search for the smallest T whose feasibility problem is infeasible, for problems monotone
/// in T (docs/paper-reading.md, Theorem 1: a behaviour of length T+1 contains one of length T).
/// Internal.
///   Bisect: T = 1, 2, 4, ... (capped at t_max) until Infeasible, then bisection between the
///           largest T known feasible and the first infeasible one.
///   Linear: T = 1, 2, 3, ... until Infeasible.
/// Unknown answers (limits) are never taken as infeasible: the search moves on as if feasible,
/// and the result is then not `minimal`.
#include <functional>
#include <vector>

#include "discrimination/detectability.hpp"

namespace discern::discrimination {

struct TSearchResult {
  bool found = false;   ///< some T <= t_max proven infeasible
  int first_infeasible = 0;
  int last_feasible = 0;  ///< largest T proven feasible below first_infeasible (0 if none)
  bool minimal = false;   ///< last_feasible == first_infeasible - 1
  std::vector<SolveRecord> tries;
};

TSearchResult searchSmallestInfeasible(const std::function<SolveRecord(int)>& solve, int t_max,
                                       Search search);

}  // namespace discern::discrimination
