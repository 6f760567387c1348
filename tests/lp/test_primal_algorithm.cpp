// The primal simplex algorithm of cold starts (lp::Algorithm::Primal): primal phase 1 on the sum
// of infeasibilities (lp/primal_phase1.hpp), then primal phase 2. Checked against the dual
// simplex (same status and optimum), the certificate checker, Netlib reference optima, and, for
// phase 1's own Farkas row, by evaluating the certificate's condition directly.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "core/model.hpp"
#include "lp/certificate_checker.hpp"
#include "lp/lp_problem.hpp"
#include "lp/primal_phase1.hpp"
#include "lp/simplex_state.hpp"
#include "lp/solver.hpp"
#include "slack_basis_start.hpp"
#include "tests/support/lp_checks.hpp"

using namespace discern;
using core::Status;

namespace {

lp::Options primalOptions() {
  lp::Options opt;
  opt.algorithm = lp::Algorithm::Primal;
  return opt;
}

/// A staircase feasibility LP like the detection LPs of discrimination/: states x_t in a box,
/// x_{t+1} - a x_t in [lo, hi], and outputs x_t within `band` of a measured y_t. The y_t come from
/// a simulated trajectory, so the LP is feasible unless `shift` moves the measurements out of
/// reach (then the band constraints of the last steps cannot all hold).
core::Model staircase(std::mt19937& rng, int steps, double shift) {
  std::uniform_real_distribution<double> u(0, 1);
  const double a = 0.9, lo = -0.2, hi = 0.3, band = 0.05;
  core::Model m;
  std::vector<double> y(steps);
  double x = 1.0;
  for (int t = 0; t < steps; ++t) {
    m.addColumn("", -10.0, 10.0, 0.0);
    y[t] = x + (2 * u(rng) - 1) * band + (t > steps / 2 ? shift : 0.0);
    x = a * x + lo + (hi - lo) * u(rng);
  }
  for (int t = 0; t + 1 < steps; ++t) m.addRow("", lo, hi, {t + 1, t}, {1.0, -a});
  for (int t = 0; t < steps; ++t) m.addRow("", y[t] - band, y[t] + band, {t}, {1.0});
  return m;
}

}  // namespace

TEST_CASE("primal algorithm: random LPs agree with the dual simplex and pass the checker",
          "[primal][random]") {
  test::checkAgreeOnRandomLps(2026, 400, 4, primalOptions(), lp::Options{});
}

TEST_CASE("primal algorithm: staircase feasibility LPs, feasible and infeasible",
          "[primal][feasibility]") {
  std::mt19937 rng(7);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int steps = 20 + 10 * (trial % 8);
    const double shift = trial % 2 ? 2.0 : 0.0;
    const core::Model m = staircase(rng, steps, shift);
    for (bool presolve : {true, false}) {
      lp::Options opt = primalOptions();
      opt.presolve = presolve;
      const lp::Result r = lp::solve(m, opt);
      const lp::CheckReport rep = lp::checkResult(m, r);
      INFO("trial " << trial << " steps " << steps << " shift " << shift << ": " << rep.summary());
      REQUIRE(rep.ok);
      REQUIRE(r.status == lp::solve(m).status);
      // A shift of 2 puts the measurements beyond the reach of the dynamics after half the steps.
      REQUIRE(r.status == (shift > 0 ? Status::Infeasible : Status::Optimal));
      feasible += r.status == Status::Optimal;
      infeasible += r.status == Status::Infeasible;
    }
  }
  CHECK(feasible == 40);
  CHECK(infeasible == 40);
}

TEST_CASE("primal phase 1 alone: a feasible basis, or a Farkas row that proves infeasibility",
          "[primal][phase1]") {
  std::mt19937 rng(99);
  int proofs = 0, feasible = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const core::Model model = staircase(rng, 15 + trial % 20, trial % 3 == 0 ? 1.5 : 0.0);
    const lp::LpProblem p = lp::LpProblem::fromModel(model);
    lp::SimplexState s;
    s.load(p);
    lp::Options opt;
    lp::SolveBudget budget = test::iterationBudget(100000);
    lp::PrimalPhase1 phase1(s, opt, budget);
    const lp::SimplexOutcome o = phase1.run();
    INFO("trial " << trial);
    REQUIRE((o == lp::SimplexOutcome::Optimal || o == lp::SimplexOutcome::Infeasible));
    if (o == lp::SimplexOutcome::Optimal) {
      // Fresh values of the final basis: every basic variable within its bounds.
      s.refactorize();
      s.computePrimal();
      CHECK(s.maxPrimalInfeasibility() <= opt.primal_feasibility_tol);
      ++feasible;
      continue;
    }
    // z_v = y^T a_v over the columns of [A I]; every v with [A I] v = 0 has z^T v = 0, so
    // max over the bounds of z^T v < 0 proves that no v within the bounds exists.
    const std::vector<double>& y = phase1.farkasRow();
    REQUIRE(static_cast<int>(y.size()) == s.m);
    double best = 0.0;
    for (int v = 0; v < s.n + s.m; ++v) {
      double z = 0.0;
      if (v < s.n) {
        for (int k = s.a.start[v]; k < s.a.start[v + 1]; ++k) z += y[s.a.index[k]] * s.a.value[k];
      } else {
        z = y[v - s.n];
      }
      if (z > 0) best += z * s.upper[v];
      else if (z < 0) best += z * s.lower[v];
      REQUIRE(std::isfinite(best));
    }
    CHECK(best < -1e-6);
    ++proofs;
  }
  CHECK(proofs >= 15);
  CHECK(feasible >= 30);
}

TEST_CASE("primal algorithm: Netlib subset at the reference optima",
          "[primal][netlib][netlib-data]") {
  const auto name = GENERATE(as<std::string>{}, "afiro", "sc50a", "sc50b", "adlittle", "blend",
                             "share2b", "kb2", "sc105", "stocfor1", "recipe", "israel", "scagr7",
                             "boeing1", "brandy", "bore3d");
  test::checkNetlibSolve(name, primalOptions());
}
