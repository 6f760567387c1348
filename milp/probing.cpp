#include "milp/probing.hpp"

#include <algorithm>
#include <cmath>

namespace discern::milp {

Prober::Prober(DomainPropagator& propagator, const std::vector<char>& is_int,
               double min_tightening)
    : propagator_(propagator), is_int_(is_int), min_tightening_(min_tightening) {
  side_index_[0].assign(is_int.size(), -1);
  side_index_[1].assign(is_int.size(), -1);
}

std::vector<int> Prober::binariesToProbe(const std::vector<double>& x,
                                            const std::vector<double>& lo,
                                            const std::vector<double>& up,
                                            double integrality_tol, int limit,
                                            bool with_integral) const {
  std::vector<std::pair<double, int>> order;
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (!is_int_[j] || lo[j] != 0.0 || up[j] != 1.0) continue;
    const double f = x[j] - std::floor(x[j]);
    if (f > integrality_tol && f < 1.0 - integrality_tol)
      order.push_back({-std::min(f, 1.0 - f), static_cast<int>(j)});
    else if (with_integral)
      order.push_back({1.0, static_cast<int>(j)});  // integral in x: after every fractional one
  }
  std::sort(order.begin(), order.end());
  std::vector<int> cols;
  for (std::size_t k = 0; k < order.size() && static_cast<int>(k) < limit; ++k)
    cols.push_back(order[k].second);
  return cols;
}

Prober::Side Prober::probeSide(int j, double value, std::vector<double>& lo,
                               std::vector<double>& up) {
  Side s;
  changed_.assign(1, j);
  work_lo_[j] = work_up_[j] = value;
  const int seed[1] = {j};
  s.feasible = propagator_.propagate(work_lo_, work_up_, seed, false, changed_) ==
               DomainPropagator::Outcome::Feasible;
  if (s.feasible) {
    // The columns this side moved (changed_ may repeat one), with their domains on this side.
    for (const int c : changed_)
      if (c != j && (work_lo_[c] != lo[c] || work_up_[c] != up[c])) s.cols.push_back(c);
    std::sort(s.cols.begin(), s.cols.end());
    s.cols.erase(std::unique(s.cols.begin(), s.cols.end()), s.cols.end());
    for (const int c : s.cols) {
      s.lo.push_back(work_lo_[c]);
      s.up.push_back(work_up_[c]);
    }
  }
  for (const int c : changed_) work_lo_[c] = lo[c], work_up_[c] = up[c];  // undo the side
  return s;
}

bool Prober::fix(int j, double value, std::vector<double>& lo, std::vector<double>& up) {
  changed_.assign(1, j);
  lo[j] = up[j] = value;
  const int seed[1] = {j};
  const bool ok = propagator_.propagate(lo, up, seed, false, changed_) ==
                  DomainPropagator::Outcome::Feasible;
  for (const int c : changed_) work_lo_[c] = lo[c], work_up_[c] = up[c];
  return ok;
}

void Prober::learn(int j, const Side& s0, const Side& s1, std::vector<double>& lo,
                   std::vector<double>& up, const std::vector<double>* x, double min_violation,
                   std::vector<Cut>* cuts, ProbingOutcome& out) {
  for (int k = 0; k < 2; ++k) {
    const Side& s = k == 0 ? s0 : s1;
    for (std::size_t t = 0; t < s.cols.size(); ++t) side_index_[k][s.cols[t]] = static_cast<int>(t);
  }
  std::vector<int> cols = s0.cols;
  cols.insert(cols.end(), s1.cols.begin(), s1.cols.end());
  std::sort(cols.begin(), cols.end());
  cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
  for (const int c : cols) {
    const int i0 = side_index_[0][c], i1 = side_index_[1][c];
    const double l0 = i0 >= 0 ? s0.lo[i0] : lo[c], u0 = i0 >= 0 ? s0.up[i0] : up[c];
    const double l1 = i1 >= 0 ? s1.lo[i1] : lo[c], u1 = i1 >= 0 ? s1.up[i1] : up[c];
    // The union of the two sides' domains.
    const double l = std::min(l0, l1), u = std::max(u0, u1);
    const double step = is_int_[c] ? 0.0 : min_tightening_ * std::max(1.0, up[c] - lo[c]);
    if (l > lo[c] + step || u < up[c] - step) {
      lo[c] = work_lo_[c] = std::max(lo[c], l);
      up[c] = work_up_[c] = std::min(up[c], u);
      ++out.tightened;
    }
    if (x == nullptr || cuts == nullptr) continue;
    const double xc = (*x)[c], xj = (*x)[j];
    // x_c - (u1 - u0) x_j <= u0
    if (std::isfinite(u0) && std::isfinite(u1) && u0 != u1) {
      const double violation = xc - (u1 - u0) * xj - u0;
      if (violation > min_violation * (1.0 + std::abs(u0))) {
        cuts->push_back(Cut{{c, j}, {1.0, -(u1 - u0)}, u0});
        ++out.cuts;
      }
    }
    // -x_c + (l1 - l0) x_j <= -l0
    if (std::isfinite(l0) && std::isfinite(l1) && l0 != l1) {
      const double violation = -xc + (l1 - l0) * xj + l0;
      if (violation > min_violation * (1.0 + std::abs(l0))) {
        cuts->push_back(Cut{{c, j}, {-1.0, l1 - l0}, -l0});
        ++out.cuts;
      }
    }
  }
  for (const int c : s0.cols) side_index_[0][c] = -1;
  for (const int c : s1.cols) side_index_[1][c] = -1;
}

ProbingOutcome Prober::probe(std::vector<double>& lo, std::vector<double>& up,
                             const std::vector<int>& cols, const std::vector<double>* x,
                             double min_violation, std::vector<Cut>* cuts) {
  ProbingOutcome out;
  work_lo_ = lo;
  work_up_ = up;
  for (const int j : cols) {
    if (lo[j] == up[j]) continue;  // fixed by an earlier probe
    ++out.probed;
    const Side s0 = probeSide(j, 0.0, lo, up);
    const Side s1 = probeSide(j, 1.0, lo, up);
    if (!s0.feasible && !s1.feasible) {
      out.infeasible = true;
      return out;
    }
    if (!s0.feasible || !s1.feasible) {
      ++out.fixed;
      if (!fix(j, s0.feasible ? 0.0 : 1.0, lo, up)) {
        out.infeasible = true;
        return out;
      }
      continue;
    }
    learn(j, s0, s1, lo, up, x, min_violation, cuts, out);
  }
  return out;
}

}  // namespace discern::milp
