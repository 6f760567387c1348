#include "lp/primal_simplex.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lp/iteration_report.hpp"

namespace discern::lp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
/// A (basis, bounds) pair visited this often ends the run as Cycling (lp/basis_cycle_detector.hpp).
constexpr int kCycleRepeats = 4;
}

PrimalSimplex::PrimalSimplex(SimplexState& state, const Options& options, SolveBudget& budget)
    : s_(state), opt_(options), budget_(budget), cycle_(kCycleRepeats) {}

// Harris' two-pass ratio test (Harris 1973). x_B(t) = x_B - t * direction * alpha_q.
// Pass 1 finds the largest step with every basic variable inside its bounds relaxed by the
// feasibility tolerance; pass 2 takes, among the rows that block within that step, the one with
// the largest |alpha_iq|. Returns the leaving position, or -1 when the entering variable's own
// bound (flip = true) or nothing (step = inf: unbounded) limits the step.
int PrimalSimplex::chooseRow(int q, double direction, double& step, bool& flip) const {
  const double tol = opt_.primal_feasibility_tol;
  double theta_max = kInf;
  for (int i = 0; i < s_.m; ++i) {
    const double g = direction * column_[i];
    if (std::abs(g) < opt_.pivot_tol) continue;
    const int v = s_.basic[i];
    if (g > 0 && std::isfinite(s_.lower[v])) theta_max = std::min(theta_max, (s_.x[v] - s_.lower[v] + tol) / g);
    if (g < 0 && std::isfinite(s_.upper[v])) theta_max = std::min(theta_max, (s_.x[v] - s_.upper[v] - tol) / g);
  }
  const double range = s_.isBoxed(q) ? s_.upper[q] - s_.lower[q] : kInf;
  flip = false;
  if (range <= theta_max) {
    step = range;
    flip = std::isfinite(range);
    return -1;
  }
  if (!std::isfinite(theta_max)) {
    step = kInf;
    return -1;
  }
  int best = -1;
  double best_alpha = 0.0;
  for (int i = 0; i < s_.m; ++i) {
    const double g = direction * column_[i];
    if (std::abs(g) < opt_.pivot_tol) continue;
    const int v = s_.basic[i];
    double ratio;
    if (g > 0 && std::isfinite(s_.lower[v])) ratio = (s_.x[v] - s_.lower[v]) / g;
    else if (g < 0 && std::isfinite(s_.upper[v])) ratio = (s_.x[v] - s_.upper[v]) / g;
    else continue;
    if (ratio <= theta_max && std::abs(g) > best_alpha) {
      best_alpha = std::abs(g);
      best = i;
    }
  }
  const int v = s_.basic[best];
  const double g = direction * column_[best];
  step = std::max(0.0, g > 0 ? (s_.x[v] - s_.lower[v]) / g : (s_.x[v] - s_.upper[v]) / g);
  return best;
}

// Fresh factors and fresh primal and dual values (after an update limit, or to confirm a verdict).
void PrimalSimplex::refresh() {
  if (s_.refactorize() > 0) cycle_.set(BasisCycleDetector::hashOf(s_, true));
  s_.computePrimal();
  s_.computeDuals();
  pricing_.rescore(s_);
}

SimplexOutcome PrimalSimplex::run() {
  const int m = s_.m;
  const int nv = s_.n + s_.m;
  column_.assign(m, 0.0);
  rho_.assign(m, 0.0);
  alpha_row_.resize(nv);
  if (!s_.factor_valid) s_.refactorize();
  s_.placeNonbasicAtBounds();
  s_.computePrimal();
  s_.computeDuals();
  pricing_.reset(s_, opt_.dual_feasibility_tol);
  bool fresh = true;
  // The primal objective falls strictly on a nondegenerate step, so in exact arithmetic a basis
  // with the same nonbasic bounds never comes back; the key includes the bounds because a flip
  // changes the point without changing the basis.
  cycle_.reset(BasisCycleDetector::hashOf(s_, true));
  while (true) {
    if (budget_.iterations >= budget_.iteration_limit) return SimplexOutcome::IterationLimit;
    if (SimplexOutcome why; budget_.limitReached(why)) return why;
    if (s_.refactorDue(opt_.refactor_interval, opt_.refactor_eta_ratio)) {
      refresh();
      fresh = true;
    }
    const int q = pricing_.choose(s_);
    if (q < 0) {
      if (!fresh) {
        refresh();
        fresh = true;
        continue;
      }
      return SimplexOutcome::Optimal;
    }
    const double direction = s_.d[q] < 0 ? 1.0 : -1.0;
    std::fill(column_.begin(), column_.end(), 0.0);
    s_.addColumn(q, 1.0, column_);
    s_.factor.ftranForUpdate(column_);

    double step;
    bool flip;
    const int r = chooseRow(q, direction, step, flip);
    if (r < 0 && !flip) {
      if (!fresh) {
        refresh();
        fresh = true;
        continue;
      }
      // Unbounded: the ray moves q by `direction` and the basic variables by -direction * alpha_q.
      ray_.assign(s_.n, 0.0);
      if (q < s_.n) ray_[q] = direction;
      for (int k = 0; k < m; ++k)
        if (s_.basic[k] < s_.n) ray_[s_.basic[k]] = -direction * column_[k];
      return SimplexOutcome::Unbounded;
    }
    // Primal update.
    for (int k = 0; k < m; ++k)
      if (column_[k] != 0.0) s_.x[s_.basic[k]] -= step * direction * column_[k];
    s_.x[q] += step * direction;
    ++budget_.iterations;
    if (opt_.on_iteration)
      reportIteration(opt_, s_, budget_.iterations, IterationInfo::Method::PrimalPhase2, q,
                      flip ? -1 : s_.basic[r], step * direction);
    fresh = false;
    if (flip) {
      s_.at[q] = s_.at[q] == NonbasicAt::Lower ? NonbasicAt::Upper : NonbasicAt::Lower;
      s_.x[q] = s_.boundValue(q);
      pricing_.touch(s_, q);
      cycle_.toggle(q, 1);
      if (cycle_.visitAndCheck()) return SimplexOutcome::Cycling;
      continue;
    }
    // Basis change: BTRAN + PRICE for the dual update d_j -= theta_d alpha_rj.
    const int leaving = s_.basic[r];
    const double alpha_rq = column_[r];
    s_.pivotRow(r, rho_, alpha_row_, opt_.zero_tol);
    const double theta_d = s_.d[q] / alpha_rq;
    for (int v : alpha_row_.index)
      if (s_.position[v] < 0) s_.d[v] -= theta_d * alpha_row_.value[v];
    s_.d[q] = 0.0;
    s_.d[leaving] = -theta_d;
    pricing_.update(s_, alpha_row_, q, leaving, alpha_rq);

    const double g = direction * alpha_rq;
    if (s_.at[q] == NonbasicAt::Upper) cycle_.toggle(q, 1);
    s_.position[leaving] = -1;
    s_.at[leaving] = (g > 0 || s_.isFixed(leaving)) ? NonbasicAt::Lower : NonbasicAt::Upper;
    if (!std::isfinite(s_.boundValue(leaving))) s_.at[leaving] = NonbasicAt::Zero;
    s_.x[leaving] = s_.boundValue(leaving);
    s_.basic[r] = q;
    s_.position[q] = r;
    pricing_.touch(s_, alpha_row_.index);
    pricing_.touch(s_, leaving);
    pricing_.touch(s_, q);
    cycle_.toggle(q, 0);
    cycle_.toggle(leaving, 0);
    if (s_.at[leaving] == NonbasicAt::Upper) cycle_.toggle(leaving, 1);
    s_.dual_weights.clear();  // the dual's edge weights no longer match this basis
    if (!s_.factor.update(r)) {
      refresh();
      fresh = true;
    } else {
      ++s_.updates_since_refactor;
    }
    if (cycle_.visitAndCheck()) return SimplexOutcome::Cycling;
  }
}

}  // namespace discern::lp
