#include "milp/feasibility_pump.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <random>

#include "lp/solver.hpp"
#include "milp/propagated_rounding.hpp"

namespace discern::milp {

namespace {

constexpr double kAlphaDecay = 0.9;  ///< phi of Achterberg & Berthold: alpha_k = phi^k
constexpr int kFlipBase = 20;        ///< T of Fischetti, Glover & Lodi: flip TT in [T/2, 3T/2]
constexpr int kCycleMemory = 3;      ///< earlier roundings a new one is compared with

/// x~: the rounded value of every free integer column, and the kept support of every SOS set.
struct Rounding {
  std::vector<double> value;  ///< by position in Pump::free_
  std::vector<int> keep;      ///< by set: first kept member (heaviestSupport)
  bool operator==(const Rounding&) const = default;
};

class Pump {
 public:
  Pump(const PumpContext& ctx, const std::vector<double>& lo, const std::vector<double>& up)
      : ctx_(ctx), cost_(ctx.model.cost()), lo_(lo), up_(up), lp_(ctx.lp),
        deadline_(std::chrono::steady_clock::now() + std::chrono::duration<double>(ctx.time_left)),
        rng_(20050101) {
    for (std::size_t j = 0; j < lo.size(); ++j)
      if (ctx.is_int[j] && lo[j] < up[j]) free_.push_back(static_cast<int>(j));
    for (double c : cost_) cost_norm_ += c * c;
    cost_norm_ = std::sqrt(cost_norm_);
    lp_.load(ctx.model);
    const std::vector<double>& ml = ctx.model.colLower();
    const std::vector<double>& mu = ctx.model.colUpper();
    for (std::size_t j = 0; j < lo.size(); ++j)
      if (lo[j] != ml[j] || up[j] != mu[j]) lp_.setColumnBounds(static_cast<int>(j), lo[j], up[j]);
  }

  std::optional<std::vector<double>> run(std::vector<double> x, std::int64_t budget, PumpStats& st);

 private:
  bool integral(const std::vector<double>& x) const;
  Rounding round(const std::vector<double>& x) const;
  /// Sets the LP costs to the distance to r mixed with the true objective by alpha.
  void setDistanceCosts(const Rounding& r, double alpha);
  /// The LP with every free integer column fixed at its rounding (and every SOS member outside
  /// the kept support at 0): the point if it is feasible. The bounds are restored after.
  std::optional<std::vector<double>> solveFixed(const Rounding& r, std::int64_t budget, PumpStats& st);
  /// Solves the pump's LP within what is left of the budget and the time.
  lp::Result solveWithin(std::int64_t budget, PumpStats& st);
  /// 1-cycle: moves the TT free columns farthest from x toward x; false if none differs.
  bool flip(Rounding& r, const std::vector<double>& x);
  /// verbosity > 2: one line per pass (fractional columns, their summed distance to integrality).
  void reportPass(int pass, const std::vector<double>& x, std::int64_t iterations) const;
  /// Longer cycle: random perturbation of the rounding.
  void perturb(Rounding& r, const std::vector<double>& x);

  const PumpContext& ctx_;
  const std::vector<double>& cost_;
  const std::vector<double>& lo_;
  const std::vector<double>& up_;
  lp::Solver lp_;
  /// Floating-point time: an infinite time limit stays representable.
  decltype(std::chrono::steady_clock::now() + std::chrono::duration<double>()) deadline_;
  std::vector<int> free_;
  double cost_norm_ = 0.0;
  std::mt19937 rng_;
};

bool Pump::integral(const std::vector<double>& x) const {
  const double tol = ctx_.options.integrality_tol;
  for (int j : free_)
    if (std::abs(x[j] - std::round(x[j])) > tol) return false;
  for (const SosSetView& s : ctx_.sos)
    if (sosViolated(s, x, ctx_.options.sos_zero_tol)) return false;
  return true;
}

void Pump::reportPass(int pass, const std::vector<double>& x, std::int64_t iterations) const {
  int fractional = 0;
  double sum = 0.0;
  for (int j : free_) {
    const double f = std::abs(x[j] - std::round(x[j]));
    if (f > ctx_.options.integrality_tol) ++fractional, sum += f;
  }
  std::fprintf(stderr, "milp: pump pass %d: %d fractional (sum %.4g), %lld iterations\n", pass + 1,
               fractional, sum, static_cast<long long>(iterations));
}

Rounding Pump::round(const std::vector<double>& x) const {
  Rounding r;
  r.value.reserve(free_.size());
  for (int j : free_) r.value.push_back(std::clamp(std::round(x[j]), lo_[j], up_[j]));
  for (const SosSetView& s : ctx_.sos) r.keep.push_back(heaviestSupport(s, x));
  if (!ctx_.propagator) return r;
  // Rounding with propagation (propagated_rounding.hpp), most decided columns first; a column
  // no value of which propagates keeps its nearest value, unpropagated.
  std::vector<std::pair<double, int>> order;
  for (std::size_t k = 0; k < free_.size(); ++k)
    order.push_back({std::abs(x[free_[k]] - r.value[k]), static_cast<int>(k)});
  std::sort(order.begin(), order.end());
  // Past its work budget or the deadline, the remaining columns keep their nearest values.
  std::vector<double> lo = lo_, up = up_;
  PropagatedRounding rounding(*ctx_.propagator, lo, up);
  const std::int64_t work_end =
      ctx_.propagator->work() + static_cast<std::int64_t>(ctx_.options.pump_rounding_work);
  for (const auto& [dist, k] : order) {
    if (ctx_.propagator->work() >= work_end || std::chrono::steady_clock::now() >= deadline_) break;
    const int j = free_[k];
    if (lo[j] == up[j]) r.value[k] = lo[j];
    else r.value[k] = rounding.fix(j, x[j]).value_or(PropagatedRounding::nearest(x[j], lo[j], up[j]));
  }
  return r;
}

void Pump::setDistanceCosts(const Rounding& r, double alpha) {
  // d_j = +1 pulls x_j down to its lower bound, -1 up to its upper bound, 0 no pull.
  std::vector<double> d(cost_.size(), 0.0);
  for (std::size_t k = 0; k < free_.size(); ++k) {
    const int j = free_[k];
    if (r.value[k] == lo_[j]) d[j] = 1.0;
    else if (r.value[k] == up_[j]) d[j] = -1.0;
  }
  for (std::size_t s = 0; s < ctx_.sos.size(); ++s) {
    const SosSetView& set = ctx_.sos[s];
    const int width = supportWidth(set);
    for (int k = 0; k < static_cast<int>(set.members.size()); ++k) {
      if (k >= r.keep[s] && k < r.keep[s] + width) continue;
      const int j = set.members[k];  // target 0: a linear pull only if 0 is a bound
      d[j] = lo_[j] == 0.0 ? 1.0 : up_[j] == 0.0 ? -1.0 : 0.0;
    }
  }
  double d_norm = 0.0;
  for (double v : d) d_norm += v * v;
  d_norm = std::sqrt(d_norm);
  const double scale = cost_norm_ > 0.0 ? alpha * d_norm / cost_norm_ : 0.0;
  // The LP takes costs in the model's sense; sigma turns the distance into the same sense.
  for (std::size_t j = 0; j < d.size(); ++j)
    lp_.setCost(static_cast<int>(j), ctx_.sigma * (1.0 - alpha) * d[j] + scale * cost_[j]);
}

std::optional<std::vector<double>> Pump::solveFixed(const Rounding& r, std::int64_t budget,
                                                    PumpStats& st) {
  std::vector<int> changed;
  for (std::size_t k = 0; k < free_.size(); ++k) {
    lp_.setColumnBounds(free_[k], r.value[k], r.value[k]);
    changed.push_back(free_[k]);
  }
  for (std::size_t s = 0; s < ctx_.sos.size(); ++s) {
    const SosSetView& set = ctx_.sos[s];
    for (int k = 0; k < static_cast<int>(set.members.size()); ++k) {
      const int j = set.members[k];
      if ((k >= r.keep[s] && k < r.keep[s] + supportWidth(set)) || lo_[j] > 0.0 || up_[j] < 0.0) continue;
      lp_.setColumnBounds(j, 0.0, 0.0);
      changed.push_back(j);
    }
  }
  const lp::Result res = solveWithin(budget, st);
  ++st.fixed_solves;
  for (int j : changed) lp_.setColumnBounds(j, lo_[j], up_[j]);
  if (res.status != core::Status::Optimal) return std::nullopt;
  return res.x;
}

lp::Result Pump::solveWithin(std::int64_t budget, PumpStats& st) {
  const double left = std::chrono::duration<double>(deadline_ - std::chrono::steady_clock::now()).count();
  lp_.options().time_limit = std::max(0.0, left);
  // A pass that has started is finished: an LP cut off at its iteration limit tells nothing,
  // so each LP may take the whole budget (no new pass starts once the budget is used).
  lp_.options().iteration_limit = std::max<std::int64_t>(1, budget);
  const lp::Result res = lp_.solve();
  st.iterations += res.iterations;
  return res;
}

bool Pump::flip(Rounding& r, const std::vector<double>& x) {
  std::vector<std::pair<double, int>> distance;  // (-|x_j - x~_j|, position)
  for (std::size_t k = 0; k < free_.size(); ++k) {
    const double dist = std::abs(x[free_[k]] - r.value[k]);
    if (dist > ctx_.options.integrality_tol) distance.push_back({-dist, static_cast<int>(k)});
  }
  if (distance.empty()) return false;
  std::uniform_int_distribution<int> tt(kFlipBase / 2, 3 * kFlipBase / 2);
  const std::size_t count = std::min<std::size_t>(distance.size(), tt(rng_));
  std::partial_sort(distance.begin(), distance.begin() + count, distance.end());
  for (std::size_t i = 0; i < count; ++i) {
    const int k = distance[i].second, j = free_[k];
    const double step = x[j] > r.value[k] ? 1.0 : -1.0;  // a binary flips to its other value
    r.value[k] = std::clamp(r.value[k] + step, lo_[j], up_[j]);
  }
  return true;
}

void Pump::perturb(Rounding& r, const std::vector<double>& x) {
  std::uniform_real_distribution<double> rho(-0.3, 0.7);
  for (std::size_t k = 0; k < free_.size(); ++k) {
    const int j = free_[k];
    const double dist = std::abs(x[j] - r.value[k]);
    if (dist + std::max(rho(rng_), 0.0) <= 0.5) continue;
    const double step = x[j] > r.value[k] ? 1.0 : x[j] < r.value[k] ? -1.0
                        : r.value[k] < up_[j] ? 1.0 : -1.0;
    r.value[k] = std::clamp(r.value[k] + step, lo_[j], up_[j]);
  }
}

std::optional<std::vector<double>> Pump::run(std::vector<double> x, std::int64_t budget,
                                             PumpStats& st) {
  std::deque<Rounding> recent;
  Rounding r = round(x);
  double alpha = 1.0;
  std::optional<std::vector<double>> found;
  for (int pass = 0; pass < ctx_.options.pump_max_passes && !found; ++pass) {
    if (st.iterations >= budget || std::chrono::steady_clock::now() >= deadline_) break;
    alpha *= kAlphaDecay;
    setDistanceCosts(r, alpha);
    const lp::Result res = solveWithin(budget, st);
    ++st.passes;
    if (res.status != core::Status::Optimal) break;
    x = res.x;
    if (ctx_.options.verbosity > 2) reportPass(pass, x, res.iterations);
    if (integral(x)) {
      found = x;
      break;
    }
    Rounding next = round(x);
    if (next == r) {  // 1-cycle: the LP point rounds back to where it came from
      if (!flip(next, x)) break;
      ++st.flips;
    } else if (std::find(recent.begin(), recent.end(), next) != recent.end()) {
      perturb(next, x);
      ++st.restarts;
    }
    recent.push_back(r);
    if (static_cast<int>(recent.size()) > kCycleMemory) recent.pop_front();
    r = std::move(next);
    // x~ may have a continuous completion although the LP point is not integral: big-M rows
    // let the LP keep binaries a little off 0 or 1 at no cost.
    if ((found = solveFixed(r, budget, st))) break;
  }
  if (ctx_.options.verbosity > 1)
    std::fprintf(stderr, "milp: feasibility pump: %s after %d passes (%d flips, %d restarts, "
                 "%d fixed LPs, %lld iterations)\n", found ? "a point" : "nothing", st.passes,
                 st.flips, st.restarts, st.fixed_solves, static_cast<long long>(st.iterations));
  return found;
}

}  // namespace

std::optional<std::vector<double>> feasibilityPump(const PumpContext& ctx,
                                                   const std::vector<double>& lo,
                                                   const std::vector<double>& up,
                                                   std::vector<double> x,
                                                   std::int64_t iteration_budget, PumpStats* stats) {
  PumpStats local;
  Pump pump(ctx, lo, up);
  return pump.run(std::move(x), iteration_budget, stats ? *stats : local);
}

}  // namespace discern::milp
