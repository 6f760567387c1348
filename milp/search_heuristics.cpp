#include <algorithm>
#include <chrono>
#include <cmath>

#include "milp/branch_and_bound.hpp"
#include "milp/feasibility_pump.hpp"
#include "milp/final_lp_polish.hpp"
#include "milp/round_and_resolve.hpp"

// The heuristics the search calls (milp/branch_and_bound.hpp); the heuristics themselves are
// in heuristics.hpp, round_and_resolve.hpp and feasibility_pump.hpp.
namespace discern::milp {

void BranchAndBound::rememberRootForPump(const lp::Result& r) {
  pump_x_ = r.x;
  pump_lo_ = lo_;
  pump_up_ = up_;
  root_iterations_ = lp_.iterations;
}

bool BranchAndBound::pumpDue() const {
  return opt_.feasibility_pump && !pump_done_ && !has_inc_ && !pump_x_.empty() &&
         static_cast<double>(lp_.iterations - root_iterations_) >=
             opt_.pump_delay * static_cast<double>(root_iterations_);
}

std::int64_t BranchAndBound::rootHeuristicIterations(double factor, std::int64_t root) const {
  return std::max<std::int64_t>(opt_.dive_iterations,
                                static_cast<std::int64_t>(factor * static_cast<double>(root)));
}

std::int64_t BranchAndBound::diveAllowance() const {
  const double others = static_cast<double>(lp_.iterations - dive_lp_iterations_);
  const auto quota = static_cast<std::int64_t>(opt_.dive_iteration_quota * others) +
                     opt_.dive_iteration_offset - dive_lp_iterations_;
  return std::min(opt_.dive_iterations, quota);
}

void BranchAndBound::tryDive(const lp::Result& r) {
  const std::int64_t dive_limit = diveAllowance();
  if (dive_limit <= 0) return;
  DiveContext ctx{lp_, prop_, is_int_, sos_, opt_, sigma_, pruneThreshold(), timeLeft()};
  const std::int64_t before = lp_.iterations;
  if (auto p = fractionalDive(ctx, lo_, up_, r.x, dive_limit)) tryCandidate(*p, true);
  dive_lp_iterations_ += lp_.iterations - before;
  lp_.syncBounds(lo_, up_);
  lp_.setBasis(r.basis);
}

void BranchAndBound::tryRoundAndResolve(const lp::Result& r) {
  if (!opt_.round_and_resolve) return;
  DiveContext ctx{lp_, prop_, is_int_, sos_, opt_, sigma_, pruneThreshold(), timeLeft()};
  const std::int64_t limit =
      rootHeuristicIterations(opt_.round_and_resolve_iteration_factor, lp_.iterations);
  if (auto p = roundAndResolve(ctx, lo_, up_, r.x, limit)) tryCandidate(*p, true);
  lp_.syncBounds(lo_, up_);
  lp_.setBasis(r.basis);
}

void BranchAndBound::tryZeroStartRounding() {
  if (!opt_.zero_start_rounding || has_inc_) return;
  const std::vector<double>& cost = work_.cost();
  bool any = false;  // a column the start puts at 0
  for (int j = 0; j < work_.numColumns(); ++j) {
    any = any || (cost[j] == 0.0 && lp::boundsHoldZeroInside(lo_[j], up_[j]));
    // The start is one of a dual feasible slack basis (d = sigma c there): a cost that asks
    // for a missing bound sends the LP to dual phase 1, and the start would not be taken.
    const double d = sigma_ * cost[j];
    if ((d > 0.0 && std::isinf(lo_[j])) || (d < 0.0 && std::isinf(up_[j]))) return;
  }
  if (!any) return;
  // An LP of its own (the model's rows at the node's bounds), so that the tree's LP keeps its
  // basis, factors and edge weights: the rounding's re-solve runs there too.
  lp::Options options = nodeLpOptions(opt_);
  options.superbasic_start = lp::SuperbasicStart::Always;
  options.algorithm = lp::Algorithm::Dual;  // the start is one of the dual simplex
  NodeLp lp(work_, options);
  lp.syncBounds(lo_, up_);
  const std::int64_t limit =
      rootHeuristicIterations(opt_.round_and_resolve_iteration_factor, lp_.iterations);
  const lp::Result point = lp.solve(timeLeft(), limit);
  if (point.status == core::Status::Optimal) {
    DiveContext ctx{lp, prop_, is_int_, sos_, opt_, sigma_, pruneThreshold(), timeLeft()};
    if (auto p = roundAndResolve(ctx, lo_, up_, point.x, limit)) tryCandidate(*p, true);
  }
  pump_iterations_ += lp.iterations;  // counted with the pump's: LPs of their own
}

void BranchAndBound::tryFeasibilityPump() {
  pump_done_ = true;
  const lp::Options lp_options = nodeLpOptions(opt_);
  const PumpContext ctx{work_, is_int_, sos_, opt_, lp_options, &prop_, sigma_, timeLeft()};
  const std::int64_t budget = rootHeuristicIterations(opt_.pump_iteration_factor, root_iterations_);
  PumpStats stats;
  const auto t0 = Clock::now();
  if (auto p = feasibilityPump(ctx, pump_lo_, pump_up_, pump_x_, budget, &stats))
    tryCandidate(*p, true);
  pump_iterations_ += stats.iterations;
  pump_seconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
}

void BranchAndBound::polishIncumbent() {
  // Only the continuous columns' costs can move: without any, there is nothing to polish.
  bool continuous_cost = false;
  for (int j = 0; j < n_; ++j) continuous_cost |= !is_int_[j] && model_.cost()[j] != 0.0;
  if (!continuous_cost || timeLeft() <= 0.0) return;
  const auto p = finalLpPolish(model_, inc_x_, opt_.sos_zero_tol, timeLeft());
  if (!p) return;
  const IncumbentCheck c = checkIncumbent(model_, *p, tol_);
  if (!c.ok) return;
  inc_x_ = *p;
  inc_ = sigma_ * model_.objectiveValue(inc_x_);
  res_.max_bound_violation = c.max_bound_violation;
  res_.max_row_violation = c.max_row_violation;
  res_.max_integrality_violation = c.max_integrality_violation;
}

}  // namespace discern::milp
