// The zero-start rounding of the root (milp::Options::zero_start_rounding): round-and-resolve
// from the root LP solved with the columns without cost at 0 inside their bounds
// (lp::SuperbasicStart::Always). On piecewise-affine noisy chains like the detection MILPs (a
// region binary per step, big-M rows; states and noise in boxes around 0; outputs from a
// simulated run, so every instance is feasible) it must never change an answer, its points must pass the
// incumbent check (milp::solve verifies every incumbent; the test checks the point once more
// by its own residuals), and with the other heuristics off and the root LP started at the
// bounds it must find points at the first node where the LP alone does not.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "core/model.hpp"
#include "milp/solver.hpp"

using namespace discern;

namespace {

/// A piecewise-affine chain: x_{t+1} = a x_t + h0 + w_t where x_t < 0 and a x_t + h1 + w_t where
/// x_t >= 0 (b_t = 1 marks the second region, by big-M rows), y_t = x_t + v_t, |w_t| <= box,
/// |v_t| <= v_box, and the y_t of a simulated run. The measurement noise is wide enough that
/// propagation leaves the regions open, and the big-M rows make the LP relaxation fractional.
core::Model switchedChain(std::mt19937& rng, int steps) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double a = 0.9, h0 = 0.3, h1 = -0.3, box = 0.05, v_box = 0.5, big = 25.0, lim = 10.0;
  core::Model m;
  std::vector<int> x(steps), w(steps), v(steps), b(steps);
  for (int t = 0; t < steps; ++t) {
    x[t] = m.addColumn("x" + std::to_string(t), -lim, lim, 0.0);
    w[t] = m.addColumn("w" + std::to_string(t), -box, box, 0.0);
    v[t] = m.addColumn("v" + std::to_string(t), -v_box, v_box, 0.0);
    b[t] = m.addColumn("b" + std::to_string(t), 0.0, 1.0, 0.0, core::VarType::Integer);
  }
  double state = u(rng);
  for (int t = 0; t < steps; ++t) {
    const std::string k = std::to_string(t);
    const double y = state + v_box * u(rng);
    m.addRow("y" + k, y, y, {x[t], v[t]}, {1.0, 1.0});
    m.addRow("r0" + k, -core::kInf, 0.0, {x[t], b[t]}, {1.0, -lim});  // b = 0: x <= 0
    m.addRow("r1" + k, -lim, core::kInf, {x[t], b[t]}, {1.0, -lim});  // b = 1: x >= 0
    if (t + 1 < steps) {  // |x_{t+1} - a x_t - w_t - h_i| <= big where region i is not active
      m.addRow("f0" + k, -core::kInf, h0, {x[t + 1], x[t], w[t], b[t]}, {1.0, -a, -1.0, -big});
      m.addRow("g0" + k, h0, core::kInf, {x[t + 1], x[t], w[t], b[t]}, {1.0, -a, -1.0, big});
      m.addRow("f1" + k, -core::kInf, h1 + big, {x[t + 1], x[t], w[t], b[t]}, {1.0, -a, -1.0, big});
      m.addRow("g1" + k, h1 - big, core::kInf, {x[t + 1], x[t], w[t], b[t]}, {1.0, -a, -1.0, -big});
    }
    state = a * state + (state >= 0.0 ? h1 : h0) + box * u(rng);
  }
  return m;
}

/// Largest violation of a row or a bound, and of integrality, at point p.
double worstViolation(const core::Model& m, const std::vector<double>& p) {
  double worst = 0.0;
  const core::SparseMatrix& a = m.matrix();
  std::vector<double> activity(m.numRows(), 0.0);
  for (int j = 0; j < m.numColumns(); ++j) {
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) activity[a.index[k]] += a.value[k] * p[j];
    worst = std::max({worst, m.colLower()[j] - p[j], p[j] - m.colUpper()[j]});
    if (m.types()[j] == core::VarType::Integer) worst = std::max(worst, std::abs(p[j] - std::round(p[j])));
  }
  for (int i = 0; i < m.numRows(); ++i)
    worst = std::max({worst, m.rowLower()[i] - activity[i], activity[i] - m.rowUpper()[i]});
  return worst;
}

/// The first node alone in feasibility mode, with the other first-node heuristics off and the
/// root LP started at the bounds: only the LP itself (if integral) or the zero start can give
/// the point.
milp::Options firstNodeOptions() {
  milp::Options o;
  o.node_limit = 1;
  o.feasibility_mode = true;
  o.feasibility_pump = false;
  o.diving = false;
  o.rounding = false;
  o.round_and_resolve = false;
  o.lp.superbasic_start = lp::SuperbasicStart::Off;
  return o;
}

}  // namespace

TEST_CASE("zero-start rounding: finds first-node points on switched chains, changes no answer",
          "[milp][heuristic]") {
  std::mt19937 rng(1914);
  int found_with = 0, found_without = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const core::Model m = switchedChain(rng, 10 + trial);
    const milp::Options first_node = firstNodeOptions();
    milp::Options without = first_node;
    without.zero_start_rounding = false;
    const milp::Result with_it = milp::solve(m, first_node);
    const milp::Result plain = milp::solve(m, without);
    INFO("trial " << trial);
    if (with_it.status == core::Status::Feasible || with_it.status == core::Status::Optimal) {
      ++found_with;
      REQUIRE(worstViolation(m, with_it.x) <= 1e-6);
    }
    if (plain.status == core::Status::Feasible || plain.status == core::Status::Optimal) ++found_without;
    // The full search (feasible by construction) agrees either way.
    milp::Options full;
    full.feasibility_mode = true;
    const milp::Result a = milp::solve(m, full);
    full.zero_start_rounding = false;
    const milp::Result b = milp::solve(m, full);
    REQUIRE(a.status == core::Status::Feasible);
    REQUIRE(b.status == core::Status::Feasible);
  }
  INFO("first-node points: " << found_with << " with, " << found_without << " without");
  CHECK(found_with > found_without);
}

TEST_CASE("zero-start rounding: skipped when the slack basis is not dual feasible",
          "[milp][heuristic]") {
  // Two more columns: z with cost 1 and no lower bound, held up by z >= |u| - 3 with u free
  // (two rows that interval propagation cannot turn into a bound on z): the slack basis
  // (d = c) is not dual feasible, the LP would need dual phase 1 and the start would not be
  // taken, so the heuristic must not solve its LP. Without z it does (more iterations).
  std::mt19937 rng(7);
  milp::Options on = firstNodeOptions();
  on.feasibility_mode = false;  // z's cost counts
  milp::Options off = on;
  off.zero_start_rounding = false;
  int skipped = 0, run = 0;
  for (int trial = 0; trial < 10; ++trial) {
    core::Model m = switchedChain(rng, 20 + trial);
    const milp::Result a = milp::solve(m, on), b = milp::solve(m, off);
    run += a.lp_iterations > b.lp_iterations;
    const int z = m.addColumn("z", -core::kInf, core::kInf, 1.0);
    const int u = m.addColumn("u", -core::kInf, core::kInf, 0.0);
    m.addRow("zu", -3.0, core::kInf, {z, u}, {1.0, -1.0});
    m.addRow("zv", -3.0, core::kInf, {z, u}, {1.0, 1.0});
    const milp::Result c = milp::solve(m, on), d = milp::solve(m, off);
    INFO("trial " << trial);
    skipped += c.lp_iterations == d.lp_iterations;
    REQUIRE(c.status == d.status);
  }
  CHECK(run >= 5);  // where the root LP alone gives no point
  CHECK(skipped == 10);
}
