#include "lp/primal_phase1.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lp/iteration_report.hpp"

namespace discern::lp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
/// Iterations without a decrease of w (beyond a relative 1e-9) before the run gives up as
/// Cycling and hands the basis to the dual simplex.
constexpr int kStallIterations = 2000;
}  // namespace

PrimalPhase1::PrimalPhase1(SimplexState& state, const Options& options, SolveBudget& budget)
    : s_(state), opt_(options), budget_(budget) {}

double PrimalPhase1::statusOf(int v) const {
  const double tol = opt_.primal_feasibility_tol;
  if (s_.x[v] < s_.lower[v] - tol) return -1.0;
  if (s_.x[v] > s_.upper[v] + tol) return 1.0;
  return 0.0;
}

void PrimalPhase1::refresh() {
  s_.computePrimal();
  infeasible_ = 0;
  for (int k = 0; k < s_.m; ++k) {
    c_[k] = statusOf(s_.basic[k]);
    infeasible_ += c_[k] != 0.0;
  }
  std::vector<double> y = c_;
  s_.factor.btran(y);  // y = B^{-T} c_B, d_j = 0 - y^T a_j
  for (int j = 0; j < s_.n; ++j) s_.d[j] = s_.position[j] >= 0 ? 0.0 : -s_.a.columnDot(j, y);
  for (int i = 0; i < s_.m; ++i) s_.d[s_.n + i] = s_.position[s_.n + i] >= 0 ? 0.0 : -y[i];
  pricing_.rescore(s_);
}

double PrimalPhase1::sumOfInfeasibilities() const {
  double w = 0.0;
  for (int k = 0; k < s_.m; ++k) {
    if (c_[k] == 0.0) continue;
    const int v = s_.basic[k];
    w += c_[k] < 0 ? s_.lower[v] - s_.x[v] : s_.x[v] - s_.upper[v];
  }
  return w;
}

// x_i(t) = x_i - t g_i with g_i = direction * alpha_iq. A basic variable moving toward a bound
// it may reach gives a breakpoint there: a feasible one where it would turn infeasible, an
// infeasible one where it turns feasible and, past that, at its other bound. Each adds |g_i| to
// the slope of w, which starts at -|d_q|. The step stops at the breakpoint where the slope turns
// nonnegative (or at the last one, or at q's own bound); among the breakpoints within the
// feasibility tolerance of that step (Harris 1973) the one with the largest |g_i| leaves.
int PrimalPhase1::chooseRow(int q, double direction, double& step) {
  const double tol = opt_.primal_feasibility_tol;
  breaks_.clear();
  for (int i : column_.index) {
    const double g = direction * column_.value[i];
    if (std::abs(g) < opt_.pivot_tol) continue;
    const int v = s_.basic[i];
    const double x = s_.x[v], l = s_.lower[v], u = s_.upper[v];
    const double slope = std::abs(g);
    if (g > 0) {  // x_i decreases
      if (x > u + tol) {
        breaks_.push_back({(x - u) / g, slope, i, u});
        if (l > -kInf) breaks_.push_back({(x - l) / g, slope, i, l});
      } else if (x >= l - tol && l > -kInf) {
        breaks_.push_back({std::max(0.0, (x - l) / g), slope, i, l});
      }
    } else {  // x_i increases
      if (x < l - tol) {
        breaks_.push_back({(x - l) / g, slope, i, l});
        if (u < kInf) breaks_.push_back({(x - u) / g, slope, i, u});
      } else if (x <= u + tol && u < kInf) {
        breaks_.push_back({std::max(0.0, (x - u) / g), slope, i, u});
      }
    }
  }
  const double range = s_.isBoxed(q) ? s_.upper[q] - s_.lower[q] : kInf;
  // The breakpoints in increasing t, taken from a heap: the walk usually stops after a few of
  // them, so sorting all would cost more than the rest of the iteration.
  const auto later = [](const Breakpoint& a, const Breakpoint& b) { return a.t > b.t; };
  std::make_heap(breaks_.begin(), breaks_.end(), later);
  double slope = -std::abs(s_.d[q]);
  auto heap_end = breaks_.end();
  int stop = -1;
  while (heap_end != breaks_.begin() && breaks_.front().t < range) {
    std::pop_heap(breaks_.begin(), heap_end, later);  // the earliest goes to *(heap_end - 1)
    --heap_end;
    stop = static_cast<int>(heap_end - breaks_.begin());
    slope += heap_end->slope;
    if (slope >= 0.0) break;
  }
  // q reaches its other bound first (step inf: nothing limits it, impossible while w > 0), or
  // every breakpoint before that bound is passed with w still falling: q flips.
  if (stop < 0 || (slope < 0.0 && range < kInf)) {
    step = range;
    return -1;
  }
  // Harris: the largest |g| among the breakpoints that lie within tol of the stopping step.
  const double t_stop = breaks_[stop].t;
  int best = stop;
  for (int k = 0; k < static_cast<int>(breaks_.size()); ++k) {
    const Breakpoint& b = breaks_[k];
    if (std::abs(b.t - t_stop) <= tol / b.slope && b.slope > breaks_[best].slope) best = k;
  }
  step = std::max(0.0, breaks_[best].t);
  return best;
}

// After the step, the variables of alpha_q's positions may have crossed bounds: their costs
// change by dc, and d by -(B^{-T} dc)^T a_j.
void PrimalPhase1::updateCosts() {
  dc_.clear();
  for (int k : column_.index) {
    const double before = c_[k];
    const double now = statusOf(s_.basic[k]);
    if (now == before) continue;
    c_[k] = now;
    infeasible_ += (now != 0.0) - (before != 0.0);
    dc_.add(k, now - before);
  }
  if (dc_.count() == 0) return;
  s_.priceVector(dc_, dc_row_, opt_.zero_tol);
  for (int v : dc_row_.index)
    if (s_.position[v] < 0) s_.d[v] -= dc_row_.value[v];
  pricing_.touch(s_, dc_row_.index);
}

SimplexOutcome PrimalPhase1::run() {
  const int m = s_.m;
  const int nv = s_.n + s_.m;
  c_.assign(m, 0.0);
  column_.resize(m);
  rho_.resize(m);
  dc_.resize(m);
  alpha_row_.resize(nv);
  dc_row_.resize(nv);
  pricing_.reset(s_, opt_.dual_feasibility_tol);
  if (!s_.factor_valid) s_.refactorize();
  s_.placeNonbasicAtBounds();
  refresh();
  double best_w = kInf;
  int stalled = 0;
  bool fresh = true;
  while (true) {
    if (budget_.iterations >= budget_.iteration_limit) return SimplexOutcome::IterationLimit;
    if (SimplexOutcome why; budget_.limitReached(why)) return why;
    if (s_.refactorDue(opt_.refactor_interval, opt_.refactor_eta_ratio)) {
      s_.refactorize();
      refresh();
      fresh = true;
    }
    if (infeasible_ == 0) {
      if (!fresh) {  // confirm on fresh factors and values
        s_.refactorize();
        refresh();
        fresh = true;
        continue;
      }
      return SimplexOutcome::Optimal;
    }
    if ((budget_.iterations & 31) == 0) {  // stall test every 32 iterations (w costs O(m))
      const double w = sumOfInfeasibilities();
      if (w < best_w * (1.0 - 1e-9)) {
        best_w = w;
        stalled = 0;
      } else if ((stalled += 32) > kStallIterations) {
        return SimplexOutcome::Cycling;
      }
    }
    const int q = pricing_.choose(s_);
    if (q < 0) {
      if (!fresh) {
        s_.refactorize();
        refresh();
        fresh = true;
        continue;
      }
      // min w > 0: y = B^{-T} c_B is a Farkas row. With z_v = y^T a_v (c_B on the basic
      // variables, -d_v <= 0 at lower and >= 0 at upper bounds on the nonbasic ones), the
      // largest value of z^T v over the bounds is z^T x - w = -w < 0, while [A I] v = 0 needs
      // z^T v = 0 (the same sign convention as the dual simplex's row, lp_result.hpp).
      farkas_ = c_;
      s_.factor.btran(farkas_);
      return SimplexOutcome::Infeasible;
    }
    const double direction = s_.d[q] < 0 ? 1.0 : -1.0;
    column_.clear();
    s_.addColumn(q, 1.0, column_);
    s_.factor.ftranForUpdate(column_);
    double step;
    const int b = chooseRow(q, direction, step);
    if (b < 0 && !std::isfinite(step)) return SimplexOutcome::NumericalTrouble;

    for (int k : column_.index) s_.x[s_.basic[k]] -= step * direction * column_.value[k];
    s_.x[q] += step * direction;
    ++budget_.iterations;
    if (opt_.on_iteration)
      reportIteration(opt_, s_, budget_.iterations, IterationInfo::Method::PrimalPhase1, q,
                      b < 0 ? -1 : s_.basic[breaks_[b].row], step * direction);
    fresh = false;
    if (b < 0) {  // q's own bound flip
      s_.at[q] = s_.at[q] == NonbasicAt::Lower ? NonbasicAt::Upper : NonbasicAt::Lower;
      s_.x[q] = s_.boundValue(q);
      pricing_.touch(s_, q);
      updateCosts();
      continue;
    }
    // Basis change: q enters at position r; the leaving variable sits at the breakpoint's bound.
    // Along the pivot row, d_j -= theta_d alpha_rj with theta_d = d_q / alpha_rq (costs as they
    // were); the leaving variable's d is then -theta_d less its old cost (now 0, as nonbasic).
    const int r = breaks_[b].row;
    const double bound = breaks_[b].bound;
    const int leaving = s_.basic[r];
    const double alpha_rq = column_.value[r];
    s_.pivotRow(r, rho_, alpha_row_, opt_.zero_tol);
    const double theta_d = s_.d[q] / alpha_rq;
    for (int v : alpha_row_.index)
      if (s_.position[v] < 0) s_.d[v] -= theta_d * alpha_row_.value[v];
    pricing_.update(s_, alpha_row_, q, leaving, alpha_rq);
    s_.position[leaving] = -1;
    s_.at[leaving] = bound == s_.lower[leaving] ? NonbasicAt::Lower : NonbasicAt::Upper;
    s_.x[leaving] = s_.boundValue(leaving);
    s_.d[leaving] = -theta_d - c_[r];
    infeasible_ -= c_[r] != 0.0;
    c_[r] = 0.0;  // q's cost as a nonbasic variable; updateCosts sets its own
    s_.basic[r] = q;
    s_.position[q] = r;
    s_.d[q] = 0.0;
    pricing_.touch(s_, alpha_row_.index);
    pricing_.touch(s_, leaving);
    pricing_.touch(s_, q);
    s_.dual_weights.clear();  // the dual's edge weights no longer match this basis
    if (!s_.factor.update(r)) {
      s_.refactorize();
      refresh();
      fresh = true;
      continue;
    }
    ++s_.updates_since_refactor;
    updateCosts();
  }
}

}  // namespace discern::lp
