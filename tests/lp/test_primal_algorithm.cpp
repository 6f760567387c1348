// The primal simplex algorithm of cold starts (lp::Algorithm::Primal): primal phase 1 on the sum
// of infeasibilities (lp/primal_phase1.hpp), then primal phase 2. Checked against the dual
// simplex (same status and optimum), the certificate checker, Netlib reference optima, and, for
// phase 1's own Farkas row, by evaluating the certificate's condition directly.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>

#include "core/model.hpp"
#include "core/mps.hpp"
#include "lp/certificate_checker.hpp"
#include "lp/lp_problem.hpp"
#include "lp/primal_phase1.hpp"
#include "lp/simplex_state.hpp"
#include "lp/solver.hpp"

using namespace discern;
using core::Status;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

lp::Options primalOptions() {
  lp::Options opt;
  opt.algorithm = lp::Algorithm::Primal;
  return opt;
}

/// A random LP of the kind of test_simplex.cpp's generator: all three outcomes occur.
core::Model randomLp(std::mt19937& rng, int trial, bool zero_cost) {
  std::uniform_real_distribution<double> u(-1, 1);
  core::Model m;
  const int n = 2 + trial % 9, rows = 1 + trial % 7;
  for (int j = 0; j < n; ++j) {
    const double kind = u(rng);
    double lo = -kInf, up = kInf;
    if (kind < -0.5) lo = std::round(u(rng) * 3);
    else if (kind < 0.0) lo = std::round(u(rng) * 3), up = lo + std::round(1 + 3 * std::abs(u(rng)));
    else if (kind < 0.3) up = std::round(u(rng) * 3);
    else if (kind < 0.4) lo = up = std::round(u(rng) * 3);
    m.addColumn("", lo, up, zero_cost ? 0.0 : std::round(u(rng) * 5));
  }
  for (int i = 0; i < rows; ++i) {
    std::vector<int> c;
    std::vector<double> v;
    for (int j = 0; j < n; ++j)
      if (u(rng) > -0.2) c.push_back(j), v.push_back(std::round(u(rng) * 4));
    const double kind = u(rng), b = std::round(u(rng) * 6);
    if (kind < -0.3) m.addRow("", -kInf, b, c, v);
    else if (kind < 0.3) m.addRow("", b, kInf, c, v);
    else if (kind < 0.6) m.addRow("", b, b + std::round(2 * std::abs(u(rng))), c, v);
    else m.addRow("", b, b, c, v);
  }
  return m;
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

std::map<std::string, double> netlibOptima() {
  std::ifstream in(std::string(DISCERN_DATA_DIR) + "/netlib/OPTIMA.txt");
  std::map<std::string, double> optima;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string name, exact, clp;
    ss >> name >> exact >> clp;
    optima[name] = exact == "NA" ? std::stod(clp) : std::stod(exact);
  }
  return optima;
}

}  // namespace

TEST_CASE("primal algorithm: random LPs agree with the dual simplex and pass the checker",
          "[primal][random]") {
  std::mt19937 rng(2026);
  int optimal = 0, infeasible = 0, unbounded = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const core::Model m = randomLp(rng, trial, trial % 4 == 0);
    const lp::Result primal = lp::solve(m, primalOptions());
    const lp::Result dual = lp::solve(m);
    const lp::CheckReport rep = lp::checkResult(m, primal);
    INFO("trial " << trial << ": " << rep.summary());
    REQUIRE(rep.ok);
    REQUIRE(primal.status == dual.status);
    if (dual.status == Status::Optimal)
      CHECK(primal.objective == Approx(dual.objective).epsilon(1e-9).margin(1e-9));
    optimal += primal.status == Status::Optimal;
    infeasible += primal.status == Status::Infeasible;
    unbounded += primal.status == Status::Unbounded;
  }
  CHECK(optimal > 30);
  CHECK(infeasible > 10);
  CHECK(unbounded > 10);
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
    lp::SolveBudget budget;
    budget.time_limit = 60;
    budget.iteration_limit = 100000;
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

TEST_CASE("primal algorithm: Netlib subset at the reference optima", "[primal][netlib]") {
  const auto optima = netlibOptima();
  const auto name = GENERATE(as<std::string>{}, "afiro", "sc50a", "sc50b", "adlittle", "blend",
                             "share2b", "kb2", "sc105", "stocfor1", "recipe", "israel", "scagr7",
                             "boeing1", "brandy", "bore3d");
  const core::Model model =
      core::readMps(std::string(DISCERN_DATA_DIR) + "/netlib/" + name + ".mps.gz");
  const lp::Result r = lp::solve(model, primalOptions());
  INFO(name);
  REQUIRE(r.status == Status::Optimal);
  const double ref = optima.at(name);
  CHECK(std::abs(r.objective - ref) / std::max(1.0, std::abs(ref)) <= 1e-6);
  const lp::CheckReport rep = lp::checkResult(model, r);
  INFO(rep.summary());
  CHECK(rep.ok);
}
