#include "milp/round_and_resolve.hpp"

#include "milp/propagated_rounding.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace discern::milp {

namespace {

/// Fixes column j to v (within its bounds); false if v is outside them.
bool fixAt(int j, double v, std::vector<double>& lo, std::vector<double>& up,
           std::vector<int>& changed) {
  if (v < lo[j] || v > up[j]) return false;
  if (lo[j] != v || up[j] != v) changed.push_back(j);
  lo[j] = up[j] = v;
  return true;
}

}  // namespace

std::optional<std::vector<double>> roundAndResolve(DiveContext& ctx, std::vector<double> lo,
                                                   std::vector<double> up,
                                                   const std::vector<double>& x,
                                                   std::int64_t iteration_limit) {
  const double tol = ctx.options.integrality_tol;
  // The integral columns of x are fixed together with one propagation (on set partitioning
  // problems that is nearly every column); the fractional ones then one at a time, most decided
  // (closest to an integer) first.
  std::vector<int> integral, changed;
  std::vector<std::pair<double, int>> fractional;
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (!ctx.is_int[j] || lo[j] == up[j]) continue;
    const double distance = std::abs(x[j] - std::round(x[j]));
    if (distance > tol) {
      fractional.push_back({distance, static_cast<int>(j)});
      continue;
    }
    const double v = PropagatedRounding::nearest(x[j], lo[j], up[j]);
    if (!fixAt(static_cast<int>(j), v, lo, up, integral)) return std::nullopt;
  }
  if (!integral.empty() && ctx.propagator.propagate(lo, up, integral, false, changed) !=
                               DomainPropagator::Outcome::Feasible)
    return std::nullopt;
  std::sort(fractional.begin(), fractional.end());

  PropagatedRounding rounding(ctx.propagator, lo, up);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(ctx.time_left);
  const std::int64_t work_start = ctx.propagator.work();
  auto overBudget = [&]() {
    return static_cast<double>(ctx.propagator.work() - work_start) > ctx.options.round_and_resolve_work ||
           std::chrono::steady_clock::now() > deadline;
  };
  for (std::size_t step = 0; step < fractional.size(); ++step) {
    const int j = fractional[step].second;
    if ((step & 63) == 63 && overBudget()) return std::nullopt;
    if (lo[j] == up[j]) continue;  // fixed by the propagation of earlier roundings
    if (!rounding.fix(j, x[j])) {
      if (ctx.options.verbosity > 1)
        std::fprintf(stderr, "milp: round-and-resolve: no value of column %d propagates\n", j);
      return std::nullopt;
    }
  }
  std::vector<int> zeroed;
  for (const SosSetView& s : ctx.sos) {
    const int keep = heaviestSupport(s, x), width = supportWidth(s);
    for (int k = 0; k < static_cast<int>(s.members.size()); ++k) {
      if (k >= keep && k < keep + width) continue;
      if (!fixAt(s.members[k], 0.0, lo, up, zeroed)) return std::nullopt;
    }
  }
  if (!zeroed.empty() && ctx.propagator.propagate(lo, up, zeroed, false, changed) !=
                             DomainPropagator::Outcome::Feasible)
    return std::nullopt;
  ctx.lp.syncBounds(lo, up);
  const lp::Result r = ctx.lp.solve(ctx.time_left, iteration_limit);
  if (ctx.options.verbosity > 1)
    std::fprintf(stderr, "milp: round-and-resolve: LP over the continuous columns %s\n",
                 std::string(core::toString(r.status)).c_str());
  if (r.status != core::Status::Optimal) return std::nullopt;
  if (ctx.sigma * r.objective >= ctx.cutoff) return std::nullopt;
  return r.x;
}

}  // namespace discern::milp
