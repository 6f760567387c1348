#include "milp/heuristics.hpp"

#include <algorithm>
#include <cmath>

namespace discern::milp {

SimpleRounding::SimpleRounding(const core::Model& model)
    : down_locks_(model.numColumns(), 0), up_locks_(model.numColumns(), 0),
      is_int_(model.numColumns(), 0) {
  const core::SparseMatrix& a = model.matrix();
  for (int j = 0; j < model.numColumns(); ++j) {
    is_int_[j] = model.types()[j] == core::VarType::Integer;
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) {
      const int i = a.index[k];
      const bool lower = std::isfinite(model.rowLower()[i]);
      const bool upper = std::isfinite(model.rowUpper()[i]);
      if (a.value[k] > 0) {
        down_locks_[j] += lower;
        up_locks_[j] += upper;
      } else {
        down_locks_[j] += upper;
        up_locks_[j] += lower;
      }
    }
  }
}

std::optional<std::vector<double>> SimpleRounding::round(const std::vector<double>& x,
                                                         double tol) const {
  std::vector<double> p = x;
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (!is_int_[j]) continue;
    const double f = x[j] - std::floor(x[j]);
    if (f <= tol || f >= 1.0 - tol) {
      p[j] = std::round(x[j]);
      continue;
    }
    if (down_locks_[j] == 0) p[j] = std::floor(x[j]);
    else if (up_locks_[j] == 0) p[j] = std::ceil(x[j]);
    else return std::nullopt;
  }
  return p;
}

std::optional<std::vector<double>> fractionalDive(DiveContext& ctx, std::vector<double> lo,
                                                  std::vector<double> up, std::vector<double> x,
                                                  std::int64_t iteration_limit) {
  const Options& opt = ctx.options;
  std::int64_t iterations = 0;
  std::vector<int> changed, seed(1);
  for (int depth = 0; depth < opt.dive_max_depth; ++depth) {
    // the least fractional integer column
    int col = -1;
    double best = 2.0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (!ctx.is_int[j] || lo[j] == up[j]) continue;
      const double f = x[j] - std::floor(x[j]);
      const double dist = std::min(f, 1.0 - f);
      if (dist > opt.integrality_tol && dist < best) {
        best = dist;
        col = static_cast<int>(j);
      }
    }
    std::vector<int> zeroed;
    if (col < 0) {
      // integral: repair the first violated SOS by keeping its largest member (pair)
      for (const SosSetView& s : ctx.sos) {
        if (!sosViolated(s, x, opt.sos_zero_tol)) continue;
        const int n = static_cast<int>(s.members.size());
        const int keep = heaviestSupport(s, x), width = supportWidth(s);
        for (int k = 0; k < n; ++k)
          if (k < keep || k >= keep + width) zeroed.push_back(s.members[k]);
        break;
      }
      if (zeroed.empty()) return x;  // integral and every SOS holds: a candidate
    }
    // apply the dive step (and, after an infeasible LP, its opposite once)
    bool solved = false;
    const std::vector<double> lo_save = lo, up_save = up;
    for (int attempt = 0; attempt < (col >= 0 ? 2 : 1) && !solved; ++attempt) {
      lo = lo_save;
      up = up_save;
      changed.clear();
      bool empty = false;
      if (col >= 0) {
        const bool round_up = (x[col] - std::floor(x[col]) >= 0.5) != (attempt == 1);
        if (round_up) lo[col] = std::ceil(x[col]);
        else up[col] = std::floor(x[col]);
        seed[0] = col;
        empty = ctx.propagator.propagate(lo, up, seed, false, changed) !=
                DomainPropagator::Outcome::Feasible;
      } else {
        for (int j : zeroed) {
          if (lo[j] > 0.0 || up[j] < 0.0) empty = true;
          lo[j] = 0.0;
          up[j] = 0.0;
        }
        if (!empty)
          empty = ctx.propagator.propagate(lo, up, zeroed, false, changed) !=
                  DomainPropagator::Outcome::Feasible;
      }
      if (empty) continue;
      ctx.lp.syncBounds(lo, up);
      const std::int64_t before = ctx.lp.iterations;
      const lp::Result r = ctx.lp.solve(ctx.time_left, std::max<std::int64_t>(
                                                           1, iteration_limit - iterations));
      iterations += ctx.lp.iterations - before;
      if (r.status != core::Status::Optimal) {
        if (r.status == core::Status::Infeasible) continue;
        return std::nullopt;  // limit or trouble: give up
      }
      if (ctx.sigma * r.objective >= ctx.cutoff) return std::nullopt;
      x = r.x;
      solved = true;
    }
    if (!solved || iterations >= iteration_limit) return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace discern::milp
