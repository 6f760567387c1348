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
#include "slack_basis_start.hpp"
#include "tests/support/random_lp.hpp"

using namespace discern;
using core::Status;

namespace {

/// x_{t+1} = a x_t + w_t (a = 0.95 unless given) with |w_t| <= w_box, y_t = x_t + v_t with |v_t| <= v_box, the outputs
/// y_t of a simulated trajectory from x_0 = x0 (feasible, unless `shift` moves the second half
/// of the outputs out of reach). States in [-10, 10]: every box holds 0, and 0 is close to
/// feasible when x0 and the noise are small, as in the detection LPs of discrimination/.
core::Model noisyChain(std::mt19937& rng, int steps, double x0, double shift, double a = 0.95) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double w_box = 0.1, v_box = 0.05;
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
/// that is not fixed: its middle, or 1 inside a finite bound of a half-open one. Without
/// `keep_costs` every cost becomes 0; with it, every other column's.
core::Model shiftedIntoBoxes(core::Model m, bool keep_costs = false) {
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
  for (int j = 0; j < n; ++j)
    if (!keep_costs || j % 2 == 0) m.setCost(j, 0.0);
  return m;
}

/// Dual phase 2 from the slack basis, made dual feasible by bound flips (false if it is not),
/// with the superbasic start placed unconditionally, then the push. `out` is the dual's outcome;
/// `placed` and `pivots` report the start and the push.
bool startDualPush(const core::Model& m, lp::SimplexState& s, lp::SimplexOutcome& out, int& placed,
                   int& pivots) {
  test::loadAtSlackBasis(s, lp::LpProblem::fromModel(m));
  lp::Options options;
  options.perturb_costs = false;
  lp::SolveBudget budget = test::iterationBudget(100000);
  if (s.maxDualInfeasibility(true) > options.dual_feasibility_tol) return false;
  s.flipBoxedToDualFeasible(options.dual_feasibility_tol);
  placed = lp::placeSuperbasic(s);
  lp::DualSimplex dual(s, options, budget);
  out = dual.runPhase2();
  pivots = 0;
  if (out == lp::SimplexOutcome::Optimal) REQUIRE(lp::pushSuperbasics(s, options, budget, pivots) == lp::SimplexOutcome::Optimal);
  return true;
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

/// An optimal answer is a vertex: as many basic variables as rows, and every nonbasic column at
/// the bound its status names (so none was left inside its box by the start); only a free
/// column may be nonbasic at 0.
void requireVertexAnswer(const core::Model& m, const lp::Result& r) {
  int basic = 0;
  for (lp::BasisStatus st : r.basis.rows) basic += st == lp::BasisStatus::Basic;
  for (int j = 0; j < m.numColumns(); ++j) {
    INFO("column " << j);
    const lp::BasisStatus st = r.basis.columns[j];
    basic += st == lp::BasisStatus::Basic;
    if (st == lp::BasisStatus::Free) {
      REQUIRE(std::isinf(m.colLower()[j]));
      REQUIRE(std::isinf(m.colUpper()[j]));
      REQUIRE(r.x[j] == 0.0);
    }
    if (st == lp::BasisStatus::AtLower) REQUIRE(r.x[j] == Approx(m.colLower()[j]).margin(1e-9));
    if (st == lp::BasisStatus::AtUpper) REQUIRE(r.x[j] == Approx(m.colUpper()[j]).margin(1e-9));
  }
  REQUIRE(basic == m.numRows());
}

/// lp::solve with the start taken unconditionally (Always), as the default rule says (Auto), and
/// without it (Off): every answer must pass the certificate checker, the optimal ones must be
/// vertices, and all three must agree on the status and the optimum. Returns Auto's answer.
lp::Result solveWithAndWithout(const core::Model& m) {
  lp::Options plain, always;
  plain.superbasic_start = lp::SuperbasicStart::Off;
  always.superbasic_start = lp::SuperbasicStart::Always;
  const lp::Result without = lp::solve(m, plain);
  lp::Result with;
  for (const lp::Options& options : {always, lp::Options{}}) {
    with = lp::solve(m, options);
    const lp::CheckReport rep = lp::checkResult(m, with);
    INFO("start " << static_cast<int>(options.superbasic_start) << ": " << rep.summary());
    REQUIRE(rep.ok);
    REQUIRE(with.status == without.status);
    if (with.status == Status::Optimal) {
      requireVertexAnswer(m, with);
      CHECK(with.objective == Approx(without.objective).epsilon(1e-7).margin(1e-7));
    }
  }
  return with;
}

}  // namespace

TEST_CASE("superbasic push: noisy chains end at a feasible vertex", "[superbasic]") {
  std::mt19937 rng(14);
  for (int trial = 0; trial < 20; ++trial) {
    const core::Model m = noisyChain(rng, 20 + 5 * trial, 0.3, 0.0);
    lp::SimplexState s;
    lp::SimplexOutcome out{};
    int placed = 0, pivots = 0;
    REQUIRE(startDualPush(m, s, out, placed, pivots));
    REQUIRE(out == lp::SimplexOutcome::Optimal);
    CHECK(placed == m.numColumns());  // every box holds 0
    CHECK(pivots > 0);
    requireFeasibleVertex(s, 1e-7);
  }
}

TEST_CASE("superbasic push: random LPs shifted so that 0 is in every box", "[superbasic][random]") {
  // The push itself on LPs far from 0: placed unconditionally, the dual then the push. Every
  // feasible LP must end at a feasible vertex with the optimum of lp::solve without the start
  // (half of the columns keep their costs: d_j = 0 must hold for the superbasic ones
  // throughout), and the statuses agree.
  std::mt19937 rng(2026);
  int feasible = 0, infeasible = 0, with_costs = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const bool keep_costs = trial % 2 == 1;
    const core::Model m = shiftedIntoBoxes(test::randomLp(rng, trial, !keep_costs), keep_costs);
    lp::SimplexState s;
    lp::SimplexOutcome out{};
    int placed = 0, pivots = 0;
    if (!startDualPush(m, s, out, placed, pivots)) continue;  // needs dual phase 1
    lp::Options plain;
    plain.superbasic_start = lp::SuperbasicStart::Off;
    const lp::Result reference = lp::solve(m, plain);
    INFO("trial " << trial);
    if (out == lp::SimplexOutcome::Optimal) {
      ++feasible;
      with_costs += keep_costs && placed > 0;
      REQUIRE(reference.status == Status::Optimal);
      requireFeasibleVertex(s, 1e-6);
      CHECK(s.objective(s.original_cost) ==
            Approx(reference.objective).epsilon(1e-7).margin(1e-7));
    } else {
      REQUIRE(out == lp::SimplexOutcome::Infeasible);
      REQUIRE(reference.status == Status::Infeasible);
      ++infeasible;
    }
  }
  CHECK(feasible > 50);
  CHECK(infeasible > 20);
  CHECK(with_costs >= 15);
}

TEST_CASE("superbasic start: lp::solve with costs on some columns agrees without the start",
          "[superbasic][random]") {
  std::mt19937 rng(77);
  for (int trial = 0; trial < 200; ++trial) {
    INFO("trial " << trial);
    solveWithAndWithout(shiftedIntoBoxes(test::randomLp(rng, trial, false), true));
  }
}

TEST_CASE("superbasic start: taken where 0 is nearly feasible, not where the bounds are closer",
          "[superbasic]") {
  std::mt19937 rng(3);
  lp::SimplexState s;
  // Near 0: the outputs stay within 1 of 0, the states' bounds are 10 away.
  s.load(lp::LpProblem::fromModel(noisyChain(rng, 50, 0.5, 0.0)));
  s.placeNonbasicAtBounds();
  CHECK(lp::superbasicStartPays(s, lp::Options{}));
  // A random walk (a = 1) that stays near the states' lower bound -10: at the bounds the rows
  // miss by about 0.5 and 0.1, at 0 the output rows by about 9.5.
  core::Model far = noisyChain(rng, 50, -9.5, 0.0, 1.0);
  s.load(lp::LpProblem::fromModel(far));
  s.placeNonbasicAtBounds();
  CHECK_FALSE(lp::superbasicStartPays(s, lp::Options{}));
}

TEST_CASE("superbasic start: lp::solve answers pass the checker and agree without the start",
          "[superbasic]") {
  std::mt19937 rng(99);
  int infeasible = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const double shift = trial % 3 == 0 ? 3.0 : 0.0;  // out of reach of the noise: infeasible
    const core::Model m = noisyChain(rng, 30 + 10 * trial, 0.2, shift);
    INFO("trial " << trial);
    const lp::Result with = solveWithAndWithout(m);
    if (with.status == Status::Infeasible) ++infeasible;
  }
  CHECK(infeasible == 10);
}
