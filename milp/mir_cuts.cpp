#include "milp/mir_cuts.hpp"

#include <algorithm>
#include <cmath>

namespace discern::milp {

namespace {

/// A column or slack of the base inequality after the move to its bound: y >= 0 with
/// coefficient `coef` (x = lower + y, or x = upper - y; `free_integral`: an integer column with
/// an integral coefficient and no finite bound, kept as it is).
struct Term {
  int index;  ///< column, or position in agg.slacks
  bool slack;
  bool at_upper;
  bool integer;
  bool free_integral;
  double coef;
};

/// Coefficient of an integer y in the MIR inequality: floor(a) + max(0, f_a - f) / (1 - f).
double mirCoefficient(double a, double f) {
  const double fa = a - std::floor(a);
  return std::floor(a) + std::max(0.0, fa - f) / (1.0 - f);
}

bool isFinite(double v, double max_bound) { return std::abs(v) <= max_bound; }

}  // namespace

bool Aggregation::addRow(const CutRows& rows, int i, double lambda, bool upper_side) {
  const double rl = rows.lower(i), ru = rows.upper(i);
  const bool equality = rl == ru;
  const double side = equality ? ru : (upper_side ? ru : rl);
  if (!std::isfinite(side)) return false;
  const auto cols = rows.cols(i);
  const auto vals = rows.values(i);
  for (std::size_t k = 0; k < cols.size(); ++k) {
    const int j = cols[k];
    if (!mark_[j]) {
      mark_[j] = 1;
      support.push_back(j);
    }
    alpha[j] += lambda * vals[k];
  }
  beta += lambda * side;
  // a_i x = ru - t  =>  lambda a_i x + lambda t = lambda ru;  a_i x = rl + t  =>  ... - lambda t
  if (!equality) slacks.push_back({i, upper_side, upper_side ? lambda : -lambda});
  return true;
}

void Aggregation::clear() {
  for (int j : support) {
    alpha[j] = 0.0;
    mark_[j] = 0;
  }
  support.clear();
  slacks.clear();
  beta = 0.0;
}

std::optional<Cut> mirCut(const Aggregation& agg, const CutRows& rows, const MirPoint& point,
                          double delta, const std::vector<char>& complement_upper,
                          const MirOptions& opt) {
  const double tiny = 1e-12;
  std::vector<Term> terms;
  terms.reserve(agg.support.size() + agg.slacks.size());
  double beta = agg.beta / delta;
  // 1. move every column to a bound
  for (int j : agg.support) {
    const double a = agg.alpha[j] / delta;
    if (a == 0.0) continue;
    const double l = point.lo[j], u = point.up[j];
    const bool lf = isFinite(l, opt.max_bound), uf = isFinite(u, opt.max_bound);
    const bool integer = rows.isInteger(j);
    bool at_upper;
    if (integer) {
      if (complement_upper[j] && uf) at_upper = true;
      else if (lf) at_upper = false;
      else if (uf) at_upper = true;
      else if (a == std::round(a)) {
        terms.push_back({j, false, false, true, true, a});
        continue;
      } else if (std::abs(a) < tiny) {
        continue;  // negligible; covered by the right-hand side margin
      } else {
        return std::nullopt;
      }
    } else {
      if (lf && uf) at_upper = u - point.x[j] < point.x[j] - l;
      else if (lf) at_upper = false;
      else if (uf) at_upper = true;
      else if (std::abs(a) < tiny) continue;
      else return std::nullopt;
    }
    beta -= a * (at_upper ? u : l);
    terms.push_back({j, false, at_upper, integer, false, at_upper ? -a : a});
  }
  // 2. the slacks are nonnegative already
  for (std::size_t s = 0; s < agg.slacks.size(); ++s) {
    const SlackTerm& t = agg.slacks[s];
    const double side = t.upper_side ? rows.upper(t.row) : rows.lower(t.row);
    const bool integer = rows.integral(t.row) && side == std::round(side);
    if (t.gamma != 0.0)
      terms.push_back({static_cast<int>(s), true, false, integer, false, t.gamma / delta});
  }
  if (!std::isfinite(beta) || std::abs(beta) > opt.max_bound) return std::nullopt;
  const double f = beta - std::floor(beta);
  if (f < opt.min_fraction || f > 1.0 - opt.min_fraction) return std::nullopt;

  // 3. the MIR inequality in y, written back in x
  const int n = rows.numColumns();
  std::vector<double> pi(n, 0.0);
  std::vector<char> touched(n, 0);
  std::vector<int> support;
  auto add = [&](int j, double v) {
    if (!touched[j]) {
      touched[j] = 1;
      support.push_back(j);
    }
    pi[j] += v;
  };
  double rhs = std::floor(beta);
  for (const Term& t : terms) {
    const double g = t.free_integral ? t.coef
                     : t.integer     ? mirCoefficient(t.coef, f)
                                     : std::min(0.0, t.coef) / (1.0 - f);
    if (g == 0.0) continue;
    if (t.slack) {
      const SlackTerm& s = agg.slacks[t.index];
      const auto cols = rows.cols(s.row);
      const auto vals = rows.values(s.row);
      // upper side: t = ru - a_i x;  lower side: t = a_i x - rl
      const double sign = s.upper_side ? -1.0 : 1.0;
      for (std::size_t k = 0; k < cols.size(); ++k) add(cols[k], sign * g * vals[k]);
      rhs -= s.upper_side ? g * rows.upper(s.row) : -g * rows.lower(s.row);
    } else if (t.free_integral) {
      add(t.index, g);
    } else if (t.at_upper) {  // y = u - x
      add(t.index, -g);
      rhs -= g * point.up[t.index];
    } else {  // y = x - l
      add(t.index, g);
      rhs += g * point.lo[t.index];
    }
  }

  // 4. numerics: remove tiny coefficients over the bounds, bound the dynamism
  double maxabs = 0.0;
  for (int j : support) maxabs = std::max(maxabs, std::abs(pi[j]));
  if (maxabs == 0.0) return std::nullopt;
  Cut cut;
  double minabs = maxabs;
  std::sort(support.begin(), support.end());
  for (int j : support) {
    const double v = pi[j];
    if (v == 0.0) continue;
    if (std::abs(v) <= opt.zero_coefficient * maxabs) {
      // v x_j >= v l_j (v > 0) or v u_j (v < 0): drop the term, relax the right-hand side
      const double b = v > 0 ? point.lo[j] : point.up[j];
      if (!isFinite(b, opt.max_bound)) return std::nullopt;
      rhs -= v * b;
      continue;
    }
    minabs = std::min(minabs, std::abs(v));
    cut.cols.push_back(j);
    cut.values.push_back(v);
  }
  if (cut.cols.empty() || maxabs > opt.max_dynamism * minabs) return std::nullopt;
  if (static_cast<double>(cut.cols.size()) > opt.max_density * n + 20) return std::nullopt;
  if (!std::isfinite(rhs)) return std::nullopt;
  cut.upper = rhs + opt.rhs_safety * std::max(1.0, std::abs(rhs));
  if (cutEfficacy(cut, point.x) <= opt.min_efficacy) return std::nullopt;
  return cut;
}

namespace {

/// Tries the divisors of Marchand & Wolsey's step 2 on one aggregation; returns the most
/// efficacious cut.
std::optional<Cut> bestDivisor(const Aggregation& agg, const CutRows& rows, const MirPoint& p,
                               const std::vector<char>& complement_upper, double integrality_tol,
                               const MirOptions& opt) {
  constexpr int kMaxDivisors = 8;
  std::vector<double> deltas;
  for (int j : agg.support) {
    const double a = std::abs(agg.alpha[j]);
    if (!rows.isInteger(j) || a < 1e-6) continue;
    if (p.x[j] <= p.lo[j] + integrality_tol || p.x[j] >= p.up[j] - integrality_tol) continue;
    bool seen = false;
    for (double d : deltas) seen = seen || std::abs(d - a) <= 1e-9 * a;
    if (!seen) deltas.push_back(a);
    if (static_cast<int>(deltas.size()) >= kMaxDivisors) break;
  }
  if (deltas.empty()) deltas.push_back(1.0);
  std::optional<Cut> best;
  double best_eff = 0.0, best_delta = 0.0;
  auto attempt = [&](double d) {
    std::optional<Cut> c = mirCut(agg, rows, p, d, complement_upper, opt);
    if (!c) return;
    const double e = cutEfficacy(*c, p.x);
    if (e > best_eff) {
      best_eff = e;
      best_delta = d;
      best = std::move(c);
    }
  };
  for (double d : deltas) attempt(d);
  if (best)
    for (double div : {2.0, 4.0, 8.0}) attempt(best_delta / div);
  return best;
}

}  // namespace

void separateCmir(const CutRows& rows, const MirPoint& p, double integrality_tol,
                  const MirOptions& opt, std::vector<Cut>& out) {
  const int n = rows.numColumns();
  std::vector<char> complement_upper(n, 0);
  for (int j = 0; j < n; ++j)
    complement_upper[j] = rows.isInteger(j) && std::isfinite(p.up[j]) &&
                          (!std::isfinite(p.lo[j]) || p.x[j] > 0.5 * (p.lo[j] + p.up[j]));
  Aggregation agg(n);
  std::vector<char> used(rows.numModelRows(), 0);
  std::vector<int> used_list;
  // the tight side of row i at x (the finite one closest to the activity)
  auto tightSide = [&](int i, double act, bool& upper_side) {
    const double rl = rows.lower(i), ru = rows.upper(i);
    if (!std::isfinite(rl) && !std::isfinite(ru)) return false;
    upper_side = !std::isfinite(rl) || (std::isfinite(ru) && ru - act <= act - rl);
    return true;
  };
  int starts = 0;
  for (int i = 0; i < rows.numModelRows() && starts < opt.max_starts; ++i) {
    const auto cols = rows.cols(i);
    bool fractional = false;
    for (int j : cols)
      if (rows.isInteger(j) && std::abs(p.x[j] - std::round(p.x[j])) > integrality_tol)
        fractional = true;
    if (!fractional) continue;
    ++starts;
    const double act = rows.activity(i, p.x);
    bool upper_side;
    if (!tightSide(i, act, upper_side)) continue;
    const bool equality = rows.lower(i) == rows.upper(i);
    for (double lambda : {1.0, -1.0}) {
      if (lambda < 0 && !equality) break;  // an inequality row is read through its tight side
      agg.clear();
      for (int r : used_list) used[r] = 0;
      used_list.clear();
      agg.addRow(rows, i, upper_side ? lambda : -lambda, upper_side);
      used[i] = 1;
      used_list.push_back(i);
      for (int round = 0; round <= opt.max_aggregations; ++round) {
        if (auto c = bestDivisor(agg, rows, p, complement_upper, integrality_tol, opt)) {
          out.push_back(std::move(*c));
          break;
        }
        if (round == opt.max_aggregations) break;
        // the continuous column farthest from its bounds
        int pick = -1;
        double dist = 1e-6;
        for (int j : agg.support) {
          if (rows.isInteger(j) || std::abs(agg.alpha[j]) < 1e-9) continue;
          const double d = std::min(p.x[j] - p.lo[j], p.up[j] - p.x[j]);
          if (d > dist) { dist = d; pick = j; }
        }
        if (pick < 0) break;
        // the tightest unused row through it
        int best_row = -1;
        bool best_side = true;
        double best_slack = core::kInf, best_coef = 0.0;
        for (int r : rows.rowsOfColumn(pick)) {
          if (used[r]) continue;
          const double a = rows.activity(r, p.x);
          bool side;
          if (!tightSide(r, a, side)) continue;
          const double slack = side ? rows.upper(r) - a : a - rows.lower(r);
          if (slack < best_slack) {
            double coef = 0.0;
            const auto rc = rows.cols(r);
            const auto rv = rows.values(r);
            for (std::size_t k = 0; k < rc.size(); ++k)
              if (rc[k] == pick) coef = rv[k];
            if (std::abs(coef) < 1e-9) continue;
            best_row = r;
            best_side = side;
            best_slack = slack;
            best_coef = coef;
          }
        }
        if (best_row < 0) break;
        agg.addRow(rows, best_row, -agg.alpha[pick] / best_coef, best_side);
        agg.alpha[pick] = 0.0;  // eliminated (exactly, up to rounding covered by the margin)
        used[best_row] = 1;
        used_list.push_back(best_row);
      }
    }
  }
}

}  // namespace discern::milp
