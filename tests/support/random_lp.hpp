#pragma once
/// \file random_lp.hpp
/// Test-only: the seeded random LPs of the simplex tests, small (2-10 columns, 1-7 rows) with
/// integer data, every kind of column bound and row (<=, >=, ranged, =), so that optimal,
/// infeasible and unbounded LPs all occur.
#include <cmath>
#include <random>
#include <vector>

#include "core/model.hpp"
#include "core/status.hpp"

namespace discern::test {

/// LP number `trial` of the stream `rng`: its size cycles with trial; zero_cost leaves the
/// objective 0 (a feasibility LP).
inline core::Model randomLp(std::mt19937& rng, int trial, bool zero_cost = false) {
  std::uniform_real_distribution<double> u(-1, 1);
  constexpr double inf = core::kInf;
  core::Model m;
  const int n = 2 + trial % 9, rows = 1 + trial % 7;
  for (int j = 0; j < n; ++j) {
    const double kind = u(rng);
    double lo = -inf, up = inf;
    if (kind < -0.5) lo = std::round(u(rng) * 3);
    else if (kind < 0.0) lo = std::round(u(rng) * 3), up = lo + std::round(1 + 3 * std::abs(u(rng)));
    else if (kind < 0.3) up = std::round(u(rng) * 3);
    else if (kind < 0.4) lo = up = std::round(u(rng) * 3);
    const double cost = std::round(u(rng) * 5);
    m.addColumn("", lo, up, zero_cost ? 0.0 : cost);
  }
  for (int i = 0; i < rows; ++i) {
    std::vector<int> c;
    std::vector<double> v;
    for (int j = 0; j < n; ++j)
      if (u(rng) > -0.2) c.push_back(j), v.push_back(std::round(u(rng) * 4));
    const double kind = u(rng), b = std::round(u(rng) * 6);
    if (kind < -0.3) m.addRow("", -inf, b, c, v);
    else if (kind < 0.3) m.addRow("", b, inf, c, v);
    else if (kind < 0.6) m.addRow("", b, b + std::round(2 * std::abs(u(rng))), c, v);
    else m.addRow("", b, b, c, v);
  }
  return m;
}

/// How many solves ended optimal, infeasible and unbounded: the generator makes all three, and
/// the tests check that each occurred (a solver that always said one thing would fail there).
struct OutcomeTally {
  int optimal = 0, infeasible = 0, unbounded = 0;
  void count(core::Status s) {
    optimal += s == core::Status::Optimal;
    infeasible += s == core::Status::Infeasible;
    unbounded += s == core::Status::Unbounded;
  }
};

/// Two random chains x_{t+1} - a x_t in [lo, lo + 0.5], y likewise, and |x_t - y_t| <= 0.3: a
/// staircase like the detection LPs, with many bases and many ties. Costs 1 on about 40% of
/// the columns (dual degenerate: ties to break), or none when zero_cost.
inline core::Model twoChainStaircase(std::mt19937& rng, int steps, bool zero_cost) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 2 * steps;
  std::vector<double> cost(n);
  for (double& c : cost) c = u(rng) > 0.6 ? 1.0 : 0.0;
  std::vector<double> a(n), lo(n);
  for (int k = 0; k < n; ++k) a[k] = 0.9 + 0.2 * u(rng), lo[k] = -0.5 + 0.5 * u(rng);
  core::Model m;
  for (int j = 0; j < n; ++j) m.addColumn("", -5.0, 5.0, zero_cost ? 0.0 : cost[j]);
  for (int c = 0; c < 2; ++c)
    for (int t = 0; t + 1 < steps; ++t) {
      const int k = c * steps + t;
      m.addRow("", lo[k], lo[k] + 0.5, {k + 1, k}, {1.0, -a[k]});
    }
  for (int t = 0; t < steps; ++t) m.addRow("", -0.3, 0.3, {t, steps + t}, {1.0, -1.0});
  return m;
}

}  // namespace discern::test
