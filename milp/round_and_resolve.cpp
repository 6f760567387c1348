#include "milp/round_and_resolve.hpp"

#include <algorithm>
#include <cmath>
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

/// The first member of the heaviest window of `width` consecutive members (by sum of |x|).
int heaviestWindow(const SosSetView& s, const std::vector<double>& x, int width) {
  const int n = static_cast<int>(s.members.size());
  int best = 0;
  double best_mass = -1.0;
  for (int k = 0; k + width <= n; ++k) {
    double mass = 0.0;
    for (int w = 0; w < width; ++w) mass += std::abs(x[s.members[k + w]]);
    if (mass > best_mass) {
      best_mass = mass;
      best = k;
    }
  }
  return best;
}

}  // namespace

std::optional<std::vector<double>> roundAndResolve(DiveContext& ctx, std::vector<double> lo,
                                                   std::vector<double> up,
                                                   const std::vector<double>& x) {
  // The integer columns, most decided (closest to an integer) first.
  std::vector<std::pair<double, int>> order;
  for (std::size_t j = 0; j < x.size(); ++j)
    if (ctx.is_int[j] && lo[j] != up[j])
      order.push_back({std::abs(x[j] - std::round(x[j])), static_cast<int>(j)});
  std::sort(order.begin(), order.end());

  std::vector<int> changed, seed(1);
  std::vector<double> lo_save, up_save;
  for (const auto& [distance, j] : order) {
    (void)distance;
    if (lo[j] == up[j]) continue;  // fixed by the propagation of earlier roundings
    const double nearest = std::clamp(std::round(x[j]), std::ceil(lo[j]), std::floor(up[j]));
    // The other side of x_j, in case the nearest value propagates to an empty domain.
    const double other = nearest > x[j] ? nearest - 1.0 : nearest + 1.0;
    bool fixed = false;
    for (const double v : {nearest, other}) {
      if (v < lo[j] || v > up[j]) continue;
      lo_save = lo;
      up_save = up;
      lo[j] = up[j] = v;
      seed[0] = j;
      if (ctx.propagator.propagate(lo, up, seed, false, changed) ==
          DomainPropagator::Outcome::Feasible) {
        fixed = true;
        break;
      }
      lo = lo_save;
      up = up_save;
    }
    if (!fixed) {
      if (ctx.options.verbosity > 0)
        std::fprintf(stderr, "milp: round-and-resolve: no value of column %d propagates\n", j);
      return std::nullopt;
    }
  }
  std::vector<int> zeroed;
  for (const SosSetView& s : ctx.sos) {
    const int width = s.type == core::SosType::One ? 1 : 2;
    const int keep = heaviestWindow(s, x, width);
    for (int k = 0; k < static_cast<int>(s.members.size()); ++k) {
      if (k >= keep && k < keep + width) continue;
      if (!fixAt(s.members[k], 0.0, lo, up, zeroed)) return std::nullopt;
    }
  }
  if (!zeroed.empty() && ctx.propagator.propagate(lo, up, zeroed, false, changed) !=
                             DomainPropagator::Outcome::Feasible)
    return std::nullopt;
  ctx.lp.syncBounds(lo, up);
  const lp::Result r = ctx.lp.solve(ctx.time_left, ctx.options.dive_iterations);
  if (ctx.options.verbosity > 0)
    std::fprintf(stderr, "milp: round-and-resolve: LP over the continuous columns %s\n",
                 std::string(core::toString(r.status)).c_str());
  if (r.status != core::Status::Optimal) return std::nullopt;
  if (ctx.sigma * r.objective >= ctx.cutoff) return std::nullopt;
  return r.x;
}

}  // namespace discern::milp
