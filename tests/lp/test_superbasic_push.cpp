// The zero-cost start at x_N = 0 and the push to a vertex (lp/superbasic_push.hpp). Checked by
// the state's own invariants after the push (no superbasic variable left, x_B = -B^{-1} N x_N
// recomputed from fresh factors, every bound held), by the certificate checker on lp::solve's
// answers, and against the solve without the start (same status on every LP).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/model.hpp"
#include "lp/certificate_checker.hpp"
#include "lp/dual_simplex.hpp"
#include "lp/lp_problem.hpp"
#include "lp/simplex_state.hpp"
#include "lp/solver.hpp"
#include "lp/superbasic_push.hpp"
#include "random_lp.hpp"

using namespace discern;
using core::Status;

namespace {

/// x_{t+1} = a x_t + w_t with |w_t| <= w_box, y_t = x_t + v_t with |v_t| <= v_box, the outputs
/// y_t of a simulated trajectory from x_0 = x0 (feasible, unless `shift` moves the second half
/// of the outputs out of reach). States in [-10, 10]: every box holds 0, and 0 is close to
/// feasible when x0 and the noise are small, as in the detection LPs of discrimination/.
core::Model noisyChain(std::mt19937& rng, int steps, double x0, double shift) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double a = 0.95, w_box = 0.1, v_box = 0.05;
  core::Model m;
  std::vector<int> x(steps), w(steps), v(steps);
  for (int t = 0; t < steps; ++t) {
    x[t] = m.addColumn("", -10.0, 10.0, 0.0);
    w[t] = m.addColumn("", -w_box, w_box, 0.0);
    v[t] = m.addColumn("", -v_box, v_box, 0.0);
  }
  double state = x0;
  for (int t = 0; t < steps; ++t) {
    const double y = state + v_box * u(rng) + (t > steps / 2 ? shift : 0.0);
    m.addRow("", y, y, {x[t], v[t]}, {1.0, 1.0});
    if (t + 1 < steps) m.addRow("", 0.0, 0.0, {x[t + 1], x[t], w[t]}, {1.0, -a, -1.0});
    state = a * state + w_box * u(rng);
  }
  return m;
}

/// The model with every column shifted (x = z + s_j) so that 0 lies strictly inside each box
/// that is not fixed: its middle, or 1 inside a finite bound of a half-open one.
core::Model shiftedIntoBoxes(core::Model m) {
  const int n = m.numColumns();
  std::vector<double> shift(n, 0.0);
  for (int j = 0; j < n; ++j) {
    const double l = m.colLower()[j], u = m.colUpper()[j];
    if (l == u) continue;
    if (std::isfinite(l) && std::isfinite(u)) shift[j] = 0.5 * (l + u);
    else if (std::isfinite(l)) shift[j] = l + 1.0;
    else if (std::isfinite(u)) shift[j] = u - 1.0;
  }
  std::vector<double> activity(m.numRows(), 0.0);
  const core::SparseMatrix& a = m.matrix();
  for (int j = 0; j < n; ++j)
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) activity[a.index[k]] += a.value[k] * shift[j];
  for (int j = 0; j < n; ++j) m.setColumnBounds(j, m.colLower()[j] - shift[j], m.colUpper()[j] - shift[j]);
  for (int i = 0; i < m.numRows(); ++i)
    m.setRowBounds(i, m.rowLower()[i] - activity[i], m.rowUpper()[i] - activity[i]);
  for (int j = 0; j < n; ++j) m.setCost(j, 0.0);
  return m;
}

/// Dual phase 2 from the slack basis with the superbasic start placed unconditionally, then the
/// push. Returns the dual's outcome; `placed` and `pivots` report the start and the push.
lp::SimplexOutcome startDualPush(const core::Model& m, lp::SimplexState& s, int& placed, int& pivots) {
  s.load(lp::LpProblem::fromModel(m));
  lp::Options options;
  lp::SolveBudget budget;
  budget.time_limit = 60;
  budget.iteration_limit = 100000;
  s.refactorize();
  s.placeNonbasicAtBounds();
  placed = lp::placeSuperbasic(s);
  s.computeDuals();
  lp::DualSimplex dual(s, options, budget);
  const lp::SimplexOutcome out = dual.runPhase2();
  pivots = out == lp::SimplexOutcome::Optimal ? lp::pushSuperbasics(s, options) : 0;
  return out;
}

/// After the push: a vertex (every nonbasic variable at a bound, or a free one at 0), the basic
/// values those of fresh factors, and every variable within its bounds.
void requireFeasibleVertex(lp::SimplexState& s, double tol) {
  int basic = 0;
  for (int v = 0; v < s.numVariables(); ++v) {
    if (s.position[v] >= 0) {
      ++basic;
      continue;
    }
    REQUIRE_FALSE(s.isSuperbasic(v));
    REQUIRE(s.x[v] == s.boundValue(v));
  }
  REQUIRE(basic == s.m);
  const std::vector<double> updated = s.x;
  s.refactorize();
  s.computePrimal();
  for (int v = 0; v < s.numVariables(); ++v) {
    INFO("variable " << v);
    REQUIRE(s.x[v] == Approx(updated[v]).margin(1e-7));
    REQUIRE(s.x[v] >= s.lower[v] - tol);
    REQUIRE(s.x[v] <= s.upper[v] + tol);
  }
}

}  // namespace

TEST_CASE("superbasic push: noisy chains end at a feasible vertex", "[superbasic]") {
  std::mt19937 rng(14);
  for (int trial = 0; trial < 20; ++trial) {
    const core::Model m = noisyChain(rng, 20 + 5 * trial, 0.3, 0.0);
    lp::SimplexState s;
    int placed = 0, pivots = 0;
    REQUIRE(startDualPush(m, s, placed, pivots) == lp::SimplexOutcome::Optimal);
    CHECK(placed == m.numColumns());  // every box holds 0
    CHECK(pivots > 0);
    requireFeasibleVertex(s, 1e-7);
  }
}

TEST_CASE("superbasic push: random LPs shifted so that 0 is in every box", "[superbasic][random]") {
  // The push itself on LPs far from 0: placed unconditionally, the dual then the push; every
  // feasible LP must end at a feasible vertex, and the status agrees with lp::solve without the
  // start.
  std::mt19937 rng(2026);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const core::Model m = shiftedIntoBoxes(test::randomLp(rng, trial, true));
    lp::SimplexState s;
    int placed = 0, pivots = 0;
    const lp::SimplexOutcome out = startDualPush(m, s, placed, pivots);
    lp::Options plain;
    plain.superbasic_start = false;
    const lp::Result reference = lp::solve(m, plain);
    INFO("trial " << trial);
    if (out == lp::SimplexOutcome::Optimal) {
      ++feasible;
      REQUIRE(reference.status == Status::Optimal);
      requireFeasibleVertex(s, 1e-6);
    } else {
      REQUIRE(out == lp::SimplexOutcome::Infeasible);
      REQUIRE(reference.status == Status::Infeasible);
      ++infeasible;
    }
  }
  CHECK(feasible > 50);
  CHECK(infeasible > 20);
}

TEST_CASE("superbasic start: taken where 0 is nearly feasible, not where the bounds are closer",
          "[superbasic]") {
  std::mt19937 rng(3);
  lp::SimplexState s;
  // Near 0: the outputs stay within 1 of 0, the states' bounds are 10 away.
  s.load(lp::LpProblem::fromModel(noisyChain(rng, 50, 0.5, 0.0)));
  s.placeNonbasicAtBounds();
  CHECK(lp::superbasicStartPays(s, 1e-7));
  // The same chain with its outputs near the states' lower bound -10.
  core::Model far = noisyChain(rng, 50, -9.5, 0.0);
  s.load(lp::LpProblem::fromModel(far));
  s.placeNonbasicAtBounds();
  CHECK_FALSE(lp::superbasicStartPays(s, 1e-7));
}

TEST_CASE("superbasic start: lp::solve answers pass the checker and agree without the start",
          "[superbasic]") {
  std::mt19937 rng(99);
  int infeasible = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const double shift = trial % 3 == 0 ? 3.0 : 0.0;  // out of reach of the noise: infeasible
    const core::Model m = noisyChain(rng, 30 + 10 * trial, 0.2, shift);
    lp::Options plain;
    plain.superbasic_start = false;
    const lp::Result with = lp::solve(m);
    const lp::Result without = lp::solve(m, plain);
    const lp::CheckReport rep = lp::checkResult(m, with);
    INFO("trial " << trial << ": " << rep.summary());
    REQUIRE(rep.ok);
    REQUIRE(with.status == without.status);
    if (with.status == Status::Infeasible) ++infeasible;
    // The answer is a vertex: as many basic variables as rows, no column left off its bounds.
    if (with.status == Status::Optimal) {
      int basic = 0;
      for (lp::BasisStatus st : with.basis.columns) basic += st == lp::BasisStatus::Basic;
      for (lp::BasisStatus st : with.basis.rows) basic += st == lp::BasisStatus::Basic;
      CHECK(basic == m.numRows());
      for (lp::BasisStatus st : with.basis.columns) CHECK(st != lp::BasisStatus::Free);
    }
  }
  CHECK(infeasible == 10);
}
