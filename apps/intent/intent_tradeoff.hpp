#pragma once
/// \file intent_tradeoff.hpp
/// The paper's trade-off (Sec. V-B: accuracy of the abstraction, the cost of computing it, the
/// guaranteed detection time T), measured over region budgets: for each budget K, every function
/// of every intent is refined from one region up to K regions (abstraction/refinement.hpp, the
/// stage's shift and options), then the three pairs of Table I are searched (Theorem 1). A row
/// holds the informativeness (band / f_D band at the training points), the abstraction's time,
/// T per pair and the detection CPU time. `pickBudget`: past the plateau of T a larger budget
/// only costs time, so take the cheapest budget whose T is within 5 % (and one step) of the best
/// T of every pair (an undetected pair counts as t_max + 1); when no budget is on the plateau of
/// every pair, the one whose worst T relative to its pair's best is least.
///
/// \code
///   const std::vector<TradeoffRow> rows = runTradeoff(run, {1, 2, 4, 8, 16, 32, 64}, progress);
///   const TradeoffPick pick = pickBudget(rows);   // pick.budget, pick.reason
/// \endcode
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "apps/intent/intent_pipeline.hpp"

namespace discern::apps::intent {

/// Runs the budgets over the data side of `run` (its samples, bounds, W and V).
std::vector<TradeoffRow> runTradeoff(const IntentRun& run, const std::vector<int>& budgets,
                                     const std::function<void(const std::string&)>& progress);

TradeoffPick pickBudget(const std::vector<TradeoffRow>& rows);

/// tradeoff.csv and the Markdown table.
std::string tradeoffCsv(const std::vector<TradeoffRow>& rows);
std::string tradeoffText(const std::vector<TradeoffRow>& rows, const TradeoffPick& pick);

}  // namespace discern::apps::intent
