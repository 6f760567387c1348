#include "lp/simplex_driver.hpp"

#include <cmath>
#include <random>

#include "core/log.hpp"
#include "lp/primal_phase1.hpp"
#include "lp/primal_simplex.hpp"
#include "lp/superbasic_push.hpp"

namespace discern::lp {

namespace {
/// Relative size of the cost perturbation (HiGHS uses 5e-7 as its base).
constexpr double kPerturbationBase = 5e-7;
/// Rounds of (dual phase 2, primal clean-up) before giving up.
constexpr int kMaxRounds = 4;

// With zero costs every basis is dual feasible, so a dual phase 2 decides primal feasibility:
// Infeasible (with a Farkas row) or Optimal, i.e. a primal feasible basis.
SimplexRun zeroCostPhase2(SimplexState& s, const Options& opt, SolveBudget& budget) {
  SimplexRun run;
  s.cost.assign(s.numVariables(), 0.0);
  DualSimplex dual(s, opt, budget);
  run.outcome = dual.runPhase2();
  s.cost = s.original_cost;
  if (run.outcome == SimplexOutcome::Infeasible) run.farkas_row = dual.farkasRow();
  return run;
}

// The primal simplex from a primal feasible basis; an unbounded outcome carries its ray.
// The ray is found on fresh factors, but on an ill-conditioned basis the fresh primal values can
// show that the incrementally updated ones had drifted and feasibility was lost on the way.
// The ray (B^{-1} a_q with q's own move) is a recession direction whatever x is, but
// "unbounded" also needs a feasible point: the zero-cost phase 2 restores primal feasibility from
// this basis and the ray is reported with the point it finds (both are tested by the solver on
// the unscaled LP before they leave it).
SimplexRun runPrimal(SimplexState& s, const Options& opt, SolveBudget& budget) {
  PrimalSimplex primal(s, opt, budget);
  SimplexRun run;
  run.outcome = primal.run();
  if (run.outcome != SimplexOutcome::Unbounded) return run;
  run.primal_ray = primal.primalRay();
  if (s.maxPrimalInfeasibility() <= opt.primal_feasibility_tol) return run;
  core::logf(core::LogLevel::Debug, "primal ray found on a basis that lost feasibility: restoring it");
  SimplexRun feasible = zeroCostPhase2(s, opt, budget);
  return feasible.outcome == SimplexOutcome::Optimal ? run : feasible;
}

// Dual infeasible problem: infeasible or unbounded. The zero-cost phase 2 decides primal
// feasibility; a primal feasible basis then goes to the primal simplex on the true costs, which
// ends in a ray (or an optimum, if phase 1 was misled).
SimplexRun decideDualInfeasible(SimplexState& s, const Options& opt, SolveBudget& budget) {
  SimplexRun run = zeroCostPhase2(s, opt, budget);
  if (run.outcome != SimplexOutcome::Optimal) return run;
  return runPrimal(s, opt, budget);
}
}  // namespace

void perturbCosts(SimplexState& s, const Options& opt) {
  std::mt19937_64 rng(opt.seed);
  std::uniform_real_distribution<double> unit(1.0, 2.0);
  double max_cost = 0.0;
  for (int j = 0; j < s.n; ++j) max_cost = std::max(max_cost, std::abs(s.cost[j]));
  // The base scales with the largest cost up to 1 (each amount carries the factor 1 + |c_j|
  // already); growing past 1 with the largest cost, as HEkk::initialiseCost does, perturbs the
  // cheap columns of LPs whose costs span many orders of magnitude by more than their costs
  // and leaves more of those badly scaled LPs in numerical trouble. A feasibility LP (all costs
  // zero) is left alone: there every basis is dual feasible and the ratio test breaks its ties
  // by the size of the pivot, an order that a perturbation would replace by its random one.
  if (max_cost == 0.0) return;
  const double base = kPerturbationBase * std::min(1.0, std::max(max_cost, 1e-3));
  for (int j = 0; j < s.n; ++j) {
    if (s.isFixed(j) || s.isFree(j) || s.isSuperbasic(j)) continue;  // d_j must stay 0
    const double amount = base * (1.0 + std::abs(s.cost[j])) * unit(rng);
    const bool lo = std::isfinite(s.lower[j]), up = std::isfinite(s.upper[j]);
    double sign;
    if (lo && !up) sign = 1.0;
    else if (up && !lo) sign = -1.0;
    else sign = (s.position[j] < 0 && s.at[j] == NonbasicAt::Upper) ? -1.0 : 1.0;
    s.cost[j] += sign * amount;
  }
}

namespace {
bool isSlackBasis(const SimplexState& s) {
  for (int v : s.basic)
    if (v < s.n) return false;
  return true;
}

// Algorithm::Primal applies to cold starts: the slack basis.
bool wantsPrimal(const SimplexState& s, const Options& opt) {
  return opt.algorithm == Algorithm::Primal && isSlackBasis(s);
}

// The start of lp/superbasic_push.hpp applies to cold starts (the slack basis).
bool wantsSuperbasicStart(const SimplexState& s, const Options& opt) {
  return opt.superbasic_start != SuperbasicStart::Off && isSlackBasis(s);
}

// Primal phase 1, then primal phase 2 on the true costs. Returns false (with the basis it
// reached) when the dual simplex should take over: phase 1 stalled or ran into numerical trouble,
// or phase 2 did not end on a verified answer.
bool runPrimalPhases(SimplexState& s, const Options& opt, SolveBudget& budget, SimplexRun& run) {
  PrimalPhase1 phase1(s, opt, budget);
  const SimplexOutcome o = phase1.run();
  core::logf(core::LogLevel::Debug, "primal phase 1: outcome %d after %lld iterations",
             static_cast<int>(o), static_cast<long long>(budget.iterations));
  if (o == SimplexOutcome::Infeasible) {
    run.outcome = o;
    run.farkas_row = phase1.farkasRow();
    return true;
  }
  if (isLimit(o)) {
    run.outcome = o;
    return true;
  }
  if (o != SimplexOutcome::Optimal) return false;  // stalled or numerical trouble
  s.cost = s.original_cost;
  run = runPrimal(s, opt, budget);  // from the feasible basis; zero costs end at once
  if (isLimit(run.outcome) || run.outcome == SimplexOutcome::Unbounded) return true;
  return run.outcome == SimplexOutcome::Optimal &&
         s.maxPrimalInfeasibility() <= opt.primal_feasibility_tol;
}
}  // namespace

namespace {
/// The budget the state's fresh factorizations check while a run lasts (lp/solve_budget.hpp).
struct FactorBudget {
  SimplexState& s;
  FactorBudget(SimplexState& state, const SolveBudget& budget) : s(state) { s.factor.setBudget(&budget); }
  ~FactorBudget() { s.factor.setBudget(nullptr); }
  FactorBudget(const FactorBudget&) = delete;
  FactorBudget& operator=(const FactorBudget&) = delete;
};
}  // namespace

SimplexRun runSimplex(SimplexState& s, const Options& opt, SolveBudget& budget) {
  const FactorBudget factor_budget(s, budget);
  SimplexRun run;
  BasisFactorizationOptions factor_options = s.factor.options();
  if (factor_options.update != opt.basis_update) {  // takes effect at the next factorization
    factor_options.update = opt.basis_update;
    s.factor.setOptions(factor_options);
    s.factor_valid = false;
  }
  DualSimplex dual(s, opt, budget);
  s.cost = s.original_cost;
  if (wantsPrimal(s, opt)) {
    if (runPrimalPhases(s, opt, budget, run)) return run;
    run = {};
    s.cost = s.original_cost;
  }
  if (!s.factor_valid) s.refactorize();
  s.placeNonbasicAtBounds();
  s.computeDuals();
  if (s.maxDualInfeasibility(true) > opt.dual_feasibility_tol) {
    // A primal feasible basis (a warm start after an objective change) goes to the primal
    // simplex directly; otherwise dual phase 1 makes the basis dual feasible.
    s.computePrimal();
    if (s.maxPrimalInfeasibility() <= opt.primal_feasibility_tol) {
      run = runPrimal(s, opt, budget);
      if (run.outcome != SimplexOutcome::Optimal ||
          s.maxPrimalInfeasibility() <= opt.primal_feasibility_tol)
        return run;
    }
    const SimplexOutcome o = dual.runPhase1();
    core::logf(core::LogLevel::Debug, "dual phase 1: outcome %d after %lld iterations",
               static_cast<int>(o), static_cast<long long>(budget.iterations));
    if (o == SimplexOutcome::Unbounded) return decideDualInfeasible(s, opt, budget);
    if (o != SimplexOutcome::Optimal) {
      run.outcome = o;
      return run;
    }
  }
  // A dual feasible slack basis: the columns without cost whose bounds hold 0 may start at 0.
  const bool superbasic = wantsSuperbasicStart(s, opt) && startSuperbasic(s, opt) > 0;
  for (int round = 0; round < kMaxRounds; ++round) {
    if (opt.perturb_costs && round == 0) perturbCosts(s, opt);
    SimplexOutcome o = dual.runPhase2();
    // Perturbation and shifts end here: the true costs for the verdict or the clean-up.
    s.cost = s.original_cost;
    if (o == SimplexOutcome::Infeasible) {
      run.outcome = o;
      run.farkas_row = dual.farkasRow();
      return run;
    }
    if (o == SimplexOutcome::Cycling) {
      // The dual came back to a basis it had visited (stalled on a degenerate vertex, or
      // rounding that undoes its own repairs): the primal simplex goes on from this basis, as
      // HiGHS falls back on its primal. Its answers face the same certificate tests.
      core::logf(core::LogLevel::Debug, "dual phase 2 cycled after %lld iterations: primal",
                 static_cast<long long>(budget.iterations));
      if (runPrimalPhases(s, opt, budget, run)) return run;
      run.outcome = SimplexOutcome::Cycling;
      return run;
    }
    if (o != SimplexOutcome::Optimal) {
      run.outcome = o;
      return run;
    }
    if (superbasic) {
      s.computeDuals();  // of the true costs: the push goes downhill where d_j != 0
      int pivots = 0;
      const SimplexOutcome push = pushSuperbasics(s, opt, budget, pivots);
      core::logf(core::LogLevel::Debug, "superbasic push: %d pivots after %lld iterations", pivots,
                 static_cast<long long>(budget.iterations));
      if (isLimit(push)) {
        run.outcome = push;
        return run;
      }
    }
    // Clean-up: the primal simplex from this primal feasible basis.
    run = runPrimal(s, opt, budget);
    // (Unbounded cannot happen in exact arithmetic after dual phase 2; it is reported as found.)
    if (run.outcome != SimplexOutcome::Optimal) return run;
    // Primal simplex ends on fresh values; accept if still primal feasible.
    if (s.maxPrimalInfeasibility() <= opt.primal_feasibility_tol) {
      run.outcome = SimplexOutcome::Optimal;
      return run;
    }
    dual.resetWeights();
  }
  run.outcome = SimplexOutcome::NumericalTrouble;
  return run;
}

}  // namespace discern::lp
