#include "lp/dual_simplex.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/log.hpp"
#include "lp/iteration_report.hpp"

namespace discern::lp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
/// Floor for a DSE weight: keeps a pricing ratio finite after a bad update.
constexpr double kMinWeight = 1e-12;
/// Relative disagreement between alpha_rq from the row (BTRAN) and from the column (FTRAN)
/// beyond which the factorization is considered inaccurate (HiGHS uses a similar test).
constexpr double kPivotAgreement = 1e-7;
/// Optimality is confirmed on values recomputed from the updated factors when their test
/// solve (SimplexState::factorSolveError) is this accurate; on fresh factors otherwise (the
/// "no unnecessary rebuild refactor" of HiGHS, its tolerance 1e-8).
constexpr double kConfirmSolveError = 1e-8;
/// A basis visited this often ends phase 2 as Cycling (lp/basis_cycle_detector.hpp).
constexpr int kCycleRepeats = 4;
/// Most pivots refused per factorization (each costs a BTRAN and an FTRAN for nothing): on
/// greenbea's phase 2, where small pivots are the rule, unlimited refusals outnumbered the
/// iterations and took 51% more of them; the hull LPs need about 3.
constexpr int kMaxRefusals = 10;
/// Devex: a pivot row whose updated weight is off its reference weight by more than this
/// factor (either way, on squared norms: 3^2) starts a new reference framework (Forrest &
/// Goldfarb 1992, Sec. 5; HiGHS HEkkDual::newDevexFramework uses the same 3).
constexpr double kDevexWeightRatio = 9.0;
}  // namespace

DualSimplex::DualSimplex(SimplexState& state, const Options& options, SolveBudget& budget)
    : s_(state), opt_(options), budget_(budget), weights_(state.dual_weights),
      cycle_(kCycleRepeats) {
  // Weights of another pricing rule (a warm start after the option changed) start afresh.
  if (s_.dual_weights_pricing != opt_.pricing) {
    s_.dual_weights.clear();
    s_.dual_weights_pricing = opt_.pricing;
  }
}

// ---- CHUZR: dual steepest edge pricing --------------------------------------------------------
// Pick the basic variable maximizing infeasibility^2 / w_r, where w_r = ||e_r^T B^{-1}||^2
// (Forrest & Goldfarb 1992, "steepest edge simplex algorithms for linear programming").
// The candidates are the listed rows (every row turned infeasible since the last full
// computation; the feasible ones leave the list here). Ties go to the lowest position, as a
// scan of all m rows would find them.
int DualSimplex::chooseRow() {
  const bool dantzig = opt_.pricing == DualPricing::Dantzig;
  const double* e = infeasibility_.data();
  const double* w = weights_.data();
  int best = -1;
  double best_score = 0.0;
  std::size_t kept = 0;
  for (std::size_t t = 0; t < infeasible_rows_.size(); ++t) {
    const int r = infeasible_rows_[t];
    if (e[r] == 0.0) {
      listed_[r] = 0;
      continue;
    }
    infeasible_rows_[kept++] = r;
    if (refused_[r]) continue;
    const double score = dantzig ? e[r] : e[r] / w[r];
    if (score > best_score || (score == best_score && r < best)) {
      best_score = score;
      best = r;
    }
  }
  infeasible_rows_.resize(kept);
  if (best < 0 && !refused_rows_.empty()) {  // only set-aside rows are left: take them now
    clearRefusals();
    refusals_left_ = 0;
    return chooseRow();
  }
  return best;
}

bool DualSimplex::refusePivot(int r, double alpha_rq) {
  if (refusals_left_ == 0) return false;
  double column_max = 0.0;
  for (int i : column_.index) column_max = std::max(column_max, std::abs(column_.value[i]));
  if (std::abs(alpha_rq) >= opt_.relative_pivot_tol * column_max) return false;
  refused_[r] = 1;
  refused_rows_.push_back(r);
  --refusals_left_;
  ++refused_pivots_;
  return true;
}

void DualSimplex::clearRefusals() {
  for (int r : refused_rows_) refused_[r] = 0;
  refused_rows_.clear();
}

void DualSimplex::computeInfeasibilities() {
  infeasibility_.resize(s_.m);
  listed_.assign(s_.m, 0);
  infeasible_rows_.clear();
  for (int r = 0; r < s_.m; ++r) updateInfeasibility(r);
}

// ---- CHUZC ------------------------------------------------------------------------------------
// delta > 0: the leaving variable is above its upper bound and the dual step is theta = +t;
// delta < 0: below its lower bound, theta = -t. With g_j = sign(delta) * alpha_rj, the reduced
// costs move as d_j - t g_j; j at its lower bound (d_j >= 0) binds when g_j > 0, at its upper
// bound (d_j <= 0) when g_j < 0, a free one whenever g_j != 0, at t = d_j / g_j (negative when
// d_j, inside the tolerance, has the sign opposite to g_j: a breakpoint already passed).
int DualSimplex::chooseColumn(int /*r*/, double delta) {
  const double sign = delta > 0 ? 1.0 : -1.0;
  candidates_.clear();
  for (int v : alpha_row_.index) {
    if (s_.position[v] >= 0 || s_.isFixed(v)) continue;
    const double alpha = alpha_row_.value[v];
    if (std::abs(alpha) < opt_.pivot_tol) continue;
    const double g = sign * alpha;
    double dist;
    const bool zero = s_.at[v] == NonbasicAt::Zero;  // free, or superbasic: moves either way
    if (zero) dist = g > 0 ? s_.d[v] : -s_.d[v];
    else if (s_.at[v] == NonbasicAt::Lower) {
      if (g <= 0) continue;
      dist = s_.d[v];
    } else {
      if (g >= 0) continue;
      dist = -s_.d[v];
    }
    const double range = s_.isBoxed(v) && !zero ? s_.upper[v] - s_.lower[v] : kInf;
    candidates_.push_back({v, dist, std::abs(g), range});
  }
  boundFlippingRatioTest(candidates_, std::abs(delta), opt_.dual_feasibility_tol,
                         opt_.primal_feasibility_tol, ratio_);
  return ratio_.entering < 0 ? -1 : candidates_[ratio_.entering].var;
}

// The flipped variables jump to their other bound: x_B -= B^{-1} sum_j a_j dx_j.
void DualSimplex::applyFlips() {
  if (ratio_.flips.empty()) return;
  work_.clear();
  for (int k : ratio_.flips) {
    const int v = candidates_[k].var;
    const double old_value = s_.x[v];
    s_.at[v] = s_.at[v] == NonbasicAt::Lower ? NonbasicAt::Upper : NonbasicAt::Lower;
    s_.x[v] = s_.boundValue(v);
    s_.addColumn(v, s_.x[v] - old_value, work_);
  }
  s_.factor.ftran(work_);
  for (int k : work_.index) {
    s_.x[s_.basic[k]] -= work_.value[k];
    updateInfeasibility(k);
  }
}

// Dual steepest edge update ("dual algorithm II" of Forrest & Goldfarb 1992):
//   w_r' = w_r / alpha_rq^2,
//   w_i' = w_i - 2 (alpha_iq / alpha_rq) tau_i + (alpha_iq / alpha_rq)^2 w_r,  tau = B^{-1} rho_r.
void DualSimplex::updateWeights(int r, double alpha_rq) {
  if (opt_.pricing == DualPricing::Dantzig) return;
  const double w_r = weights_[r];
  if (opt_.pricing == DualPricing::SteepestEdge) {
    // tau_ = B^{-1} rho_r came with the FTRAN of the entering column.
    // Lower bound from the leaving column a_l: row i of the new B^{-1} has inner product
    // -alpha_iq / alpha_rq with a_l, so its squared norm is at least ratio^2 / ||a_l||^2.
    const int leaving = s_.basic[r];
    double leaving_norm2 = 1.0;
    if (leaving < s_.n) {
      leaving_norm2 = 0.0;
      for (int k = s_.a.start[leaving]; k < s_.a.start[leaving + 1]; ++k)
        leaving_norm2 += s_.a.value[k] * s_.a.value[k];
    }
    for (int i : column_.index) {
      if (i == r || column_.value[i] == 0.0) continue;
      const double ratio = column_.value[i] / alpha_rq;
      weights_[i] = std::max(weights_[i] - 2.0 * ratio * tau_.value[i] + ratio * ratio * w_r,
                             std::max(kMinWeight, ratio * ratio / leaving_norm2));
    }
    weights_[r] = std::max(w_r / (alpha_rq * alpha_rq), kMinWeight);
  } else {  // Devex: w_i' = max(w_i, (alpha_iq / alpha_rq)^2 w_r), every weight at least 1.
    const double w_q = std::max(w_r / (alpha_rq * alpha_rq), 1.0);
    for (int i : column_.index) {
      if (i == r || column_.value[i] == 0.0) continue;
      const double a = column_.value[i];
      weights_[i] = std::max(weights_[i], a * a * w_q);
    }
    weights_[r] = w_q;
  }
}

// Devex (Forrest & Goldfarb 1992, Sec. 5, the dual form of Harris 1973): w_r approximates the
// squared norm of row r of B^{-1} [A I] restricted to a reference set of variables, the basic
// ones when the framework started (where every weight is then exactly 1).
void DualSimplex::startDevexFramework() {
  devex_reference_.assign(s_.n + s_.m, 0);
  for (int v : s_.basic) devex_reference_[v] = 1;
  weights_.assign(s_.m, 1.0);
  new_devex_framework_ = false;
}

void DualSimplex::checkDevexWeight(int r) {
  double exact = devex_reference_[s_.basic[r]] ? 1.0 : 0.0;
  for (int v : alpha_row_.index) {
    if (s_.position[v] >= 0 || !devex_reference_[v]) continue;
    const double a = alpha_row_.value[v];
    exact += a * a;
  }
  exact = std::max(exact, 1.0);
  const double updated = weights_[r];
  if (updated > kDevexWeightRatio * exact || exact > kDevexWeightRatio * updated)
    new_devex_framework_ = true;
  weights_[r] = exact;
}

void DualSimplex::shiftCostsToDualFeasible() {
  const double tol = opt_.dual_feasibility_tol;
  for (int v = 0; v < s_.n + s_.m; ++v) {
    if (s_.position[v] >= 0 || s_.isBoxed(v)) continue;
    if (s_.dualInfeasibility(v) > tol) {
      s_.cost[v] -= s_.d[v];
      s_.d[v] = 0.0;
    }
  }
}

void DualSimplex::refactorAndRecompute() {
  clearRefusals();
  refusals_left_ = kMaxRefusals;
  if (s_.refactorize() > 0) {  // dependent columns were swapped for logicals
    if (opt_.pricing == DualPricing::Devex) startDevexFramework();
    else weights_.assign(s_.m, 1.0);
    cycle_.set(BasisCycleDetector::hashOf(s_, false));
  }
  recompute();
}

void DualSimplex::recompute() {
  s_.computeDuals();
  s_.flipBoxedToDualFeasible(opt_.dual_feasibility_tol);
  shiftCostsToDualFeasible();
  s_.placeNonbasicAtBounds(true);
  s_.computePrimal();
  computeInfeasibilities();
}

SimplexOutcome DualSimplex::runPhase2() {
  const int m = s_.m;
  const int nv = s_.n + s_.m;
  rho_.resize(m);
  column_.resize(m);
  work_.resize(m);
  tau_.resize(m);
  alpha_row_.resize(nv);
  refused_.resize(m, 0);  // all 0 but the listed rows, which clearRefusals resets
  clearRefusals();
  refusals_left_ = kMaxRefusals;
  // Steepest edge weights carry over a warm start; Devex starts a framework at every phase 2.
  if (opt_.pricing == DualPricing::Devex) startDevexFramework();
  else if (static_cast<int>(weights_.size()) != m) weights_.assign(m, 1.0);

  // A warm start keeps a valid factorization (only bounds or costs changed).
  if (s_.factor_valid) recompute();
  else refactorAndRecompute();
  bool fresh = true;  // factorization fresh since the last numerical check
  cycle_.reset(BasisCycleDetector::hashOf(s_, false));
  while (true) {
    if (budget_.iterations >= budget_.iteration_limit) return SimplexOutcome::IterationLimit;
    if (SimplexOutcome why; budget_.limitReached(why)) return why;
    if (s_.refactorDue(opt_.refactor_interval, opt_.refactor_eta_ratio)) {
      refactorAndRecompute();
      fresh = true;
    }

    const int r = chooseRow();
    if (r < 0) {
      if (!fresh) {  // confirm optimality on fresh values, from fresh factors if need be
        if (s_.factorSolveError() <= kConfirmSolveError) recompute();
        else refactorAndRecompute();
        fresh = true;
        continue;
      }
      return SimplexOutcome::Optimal;
    }
    const int leaving = s_.basic[r];
    const double x_r = s_.x[leaving];
    const double delta = x_r < s_.lower[leaving] ? x_r - s_.lower[leaving] : x_r - s_.upper[leaving];

    s_.pivotRow(r, rho_, alpha_row_, opt_.zero_tol);
    if (opt_.pricing == DualPricing::SteepestEdge) {
      double norm2 = 0.0;
      for (int i : rho_.index) norm2 += rho_.value[i] * rho_.value[i];
      weights_[r] = norm2;  // the exact weight comes for free with rho_r
    }

    const int q = chooseColumn(r, delta);
    if (q < 0) {
      if (!fresh) {
        refactorAndRecompute();
        fresh = true;
        continue;
      }
      // Dual unbounded: no nonbasic move can bring x_r back toward its bound. Every point in
      // the bounds then has x_r + sum_j alpha_rj x_j < 0 (delta > 0) or > 0 (delta < 0), while
      // rho^T [A I] v = 0 must hold; y = sign(delta) rho is the Farkas certificate of
      // lp_result.hpp (lower(y) > upper(A^T y)).
      farkas_ = rho_.value;
      if (delta < 0)
        for (double& v : farkas_) v = -v;
      return SimplexOutcome::Infeasible;
    }

    if (opt_.pricing == DualPricing::Devex) checkDevexWeight(r);

    // FTRAN of the entering column and a numerical check against the pivot row.
    column_.clear();
    s_.addColumn(q, 1.0, column_);
    if (opt_.pricing == DualPricing::SteepestEdge) {
      tau_.copyFrom(rho_);
      s_.factor.ftranForUpdateWith(column_, tau_);
    } else {
      s_.factor.ftranForUpdate(column_);
    }
    const double alpha_rq = column_.value[r];
    const double alpha_row = alpha_row_.value[q];
    if (std::abs(alpha_rq - alpha_row) > kPivotAgreement * (1.0 + std::abs(alpha_row)) ||
        std::abs(alpha_rq) < opt_.pivot_tol) {
      if (!fresh) {
        refactorAndRecompute();
        fresh = true;
        continue;
      }
      if (std::abs(alpha_rq) < opt_.pivot_tol) return SimplexOutcome::NumericalTrouble;
    }
    if (refusePivot(r, alpha_rq)) continue;

    // Dual update: theta_d = d_q / alpha_rq; a d_q of the wrong sign (inside Harris' tolerance)
    // is shifted to zero first, so the dual objective never decreases.
    if (candidates_[ratio_.entering].dist < 0.0) {
      s_.cost[q] -= s_.d[q];
      s_.d[q] = 0.0;
    }
    const double theta_d = s_.d[q] / alpha_row;
    if (theta_d != 0.0) {
      for (int v : alpha_row_.index)
        if (s_.position[v] < 0) s_.d[v] -= theta_d * alpha_row_.value[v];
    }
    s_.d[q] = 0.0;
    s_.d[leaving] = -theta_d;

    // Primal update: bound flips, then the step that puts the leaving variable on its bound.
    applyFlips();
    const double bound = delta > 0 ? s_.upper[leaving] : s_.lower[leaving];
    const double theta_p = (s_.x[leaving] - bound) / alpha_rq;
    for (int k : column_.index) {
      s_.x[s_.basic[k]] -= theta_p * column_.value[k];
      updateInfeasibility(k);
    }
    s_.x[q] += theta_p;

    updateWeights(r, alpha_rq);

    // Basis change.
    s_.position[leaving] = -1;
    s_.at[leaving] = delta > 0 && !s_.isFixed(leaving) ? NonbasicAt::Upper : NonbasicAt::Lower;
    s_.x[leaving] = bound;
    s_.basic[r] = q;
    s_.position[q] = r;
    updateInfeasibility(r);
    ++budget_.iterations;
    if (opt_.on_iteration) reportIteration(opt_, s_, budget_.iterations, method_, q, leaving, theta_p);
    fresh = false;
    cycle_.toggle(leaving, 0);
    cycle_.toggle(q, 0);
    if (!s_.factor.update(r)) {
      refactorAndRecompute();
      fresh = true;
    } else {
      ++s_.updates_since_refactor;
    }
    if (new_devex_framework_) startDevexFramework();
    if (cycle_.visitAndCheck()) return SimplexOutcome::Cycling;
    if (core::logEnabled(core::LogLevel::Debug) && budget_.iterations % 1000 == 0) {
      double sum = 0.0;
      s_.maxPrimalInfeasibility(&sum);
      core::logf(core::LogLevel::Debug, "dual it %lld  obj %.10e  sum pinf %.3e  refused %lld",
                 static_cast<long long>(budget_.iterations), s_.objective(s_.cost), sum,
                 static_cast<long long>(refused_pivots_));
    }
  }
}

std::vector<double> DualSimplex::farkasRow() const { return farkas_; }

SimplexOutcome DualSimplex::runPhase1() {
  const std::vector<double> lower = s_.lower, upper = s_.upper;
  const int nv = s_.n + s_.m;
  for (int v = 0; v < nv; ++v) {
    const bool lo = std::isfinite(lower[v]), up = std::isfinite(upper[v]);
    if (lo && up) s_.lower[v] = s_.upper[v] = 0.0;
    else if (lo) s_.lower[v] = 0.0, s_.upper[v] = 1.0;
    else if (up) s_.lower[v] = -1.0, s_.upper[v] = 0.0;
    else s_.lower[v] = -1000.0, s_.upper[v] = 1000.0;
  }
  // Nonbasic free variables sit at 0 in the original; in the box they start at a bound.
  for (int v = 0; v < nv; ++v)
    if (s_.position[v] < 0 && s_.at[v] == NonbasicAt::Zero) s_.at[v] = NonbasicAt::Lower;
  // The edge weights depend on B only, not on the bounds: phase 2 goes on with them.
  method_ = IterationInfo::Method::DualPhase1;
  SimplexOutcome out = runPhase2();
  method_ = IterationInfo::Method::DualPhase2;
  s_.lower = lower;
  s_.upper = upper;
  // The auxiliary problem is feasible (0 is in every box): "infeasible" is numerical failure.
  if (out == SimplexOutcome::Infeasible) return SimplexOutcome::NumericalTrouble;
  if (out != SimplexOutcome::Optimal) return out;
  s_.computeDuals();
  s_.placeNonbasicAtBounds();
  return s_.maxDualInfeasibility(true) <= opt_.dual_feasibility_tol ? SimplexOutcome::Optimal
                                                                     : SimplexOutcome::Unbounded;
}

}  // namespace discern::lp
