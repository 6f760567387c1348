#pragma once
// Brute-force reference for tiny MILPs: enumerates every value of every integer column (finite
// bounds) and every allowed support of every SOS set (SOS-1: one member may be nonzero; SOS-2:
// one adjacent pair), fixes the rest to zero and solves the LP of the continuous columns (or,
// without continuous columns, evaluates the point). The best value over all is the optimum.
#include <cmath>
#include <functional>
#include <vector>

#include "core/model.hpp"
#include "lp/solver.hpp"

namespace discern::test {

struct BruteForce {
  bool feasible = false;
  double objective = 0.0;  ///< model's sense
  long combinations = 0;
};

inline BruteForce bruteForceMilp(const core::Model& m) {
  const int n = m.numColumns();
  const bool maximize = m.sense() == core::ObjectiveSense::Maximize;
  std::vector<int> ints;
  bool has_cont = false;
  for (int j = 0; j < n; ++j) {
    if (m.types()[j] == core::VarType::Integer) ints.push_back(j);
    else has_cont = true;
  }
  const auto& sets = m.sosSets();
  std::vector<double> lo(n), up(n);
  BruteForce best;
  lp::Options lpo;
  lpo.presolve = false;
  lp::Solver solver(lpo);
  solver.load(m);
  std::vector<double> point(n);
  auto evaluate = [&]() {
    ++best.combinations;
    for (int j = 0; j < n; ++j)
      if (lo[j] > up[j]) return;
    double value;
    if (has_cont) {
      for (int j = 0; j < n; ++j) solver.setColumnBounds(j, lo[j], up[j]);
      const lp::Result r = solver.solve();
      if (r.status != core::Status::Optimal) return;
      value = r.objective;
    } else {
      for (int j = 0; j < n; ++j) point[j] = lo[j];
      std::vector<double> act(m.numRows(), 0.0);
      m.matrix().multiplyAdd(point, act);
      for (int i = 0; i < m.numRows(); ++i)
        if (act[i] < m.rowLower()[i] - 1e-9 || act[i] > m.rowUpper()[i] + 1e-9) return;
      value = m.objectiveValue(point);
    }
    if (!best.feasible || (maximize ? value > best.objective : value < best.objective)) {
      best.feasible = true;
      best.objective = value;
    }
  };
  // SOS level: choose a support window per set, zero the rest
  std::function<void(std::size_t)> sos_level = [&](std::size_t s) {
    if (s == sets.size()) { evaluate(); return; }
    const core::SosSet& set = sets[s];
    std::vector<int> order(set.columns.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return set.weights[a] < set.weights[b]; });
    const int len = static_cast<int>(order.size());
    const int width = set.type == core::SosType::One ? 1 : 2;
    const int windows = std::max(1, len - width + 1);
    for (int w = 0; w < windows; ++w) {
      std::vector<double> slo = lo, sup = up;
      for (int k = 0; k < len; ++k) {
        if (k >= w && k < w + width) continue;
        const int j = set.columns[order[k]];
        lo[j] = std::max(lo[j], 0.0);
        up[j] = std::min(up[j], 0.0);
      }
      sos_level(s + 1);
      lo = slo;
      up = sup;
    }
  };
  std::function<void(std::size_t)> int_level = [&](std::size_t k) {
    if (k == ints.size()) { sos_level(0); return; }
    const int j = ints[k];
    const double a = std::ceil(m.colLower()[j] - 1e-9), b = std::floor(m.colUpper()[j] + 1e-9);
    for (double v = a; v <= b; v += 1.0) {
      lo[j] = up[j] = v;
      int_level(k + 1);
    }
  };
  lo = m.colLower();
  up = m.colUpper();
  int_level(0);
  return best;
}

}  // namespace discern::test
