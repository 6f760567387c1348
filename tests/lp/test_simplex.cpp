// Small LPs with known answers, and seeded random LPs, solved by lp::Solver and passed through
// the independent certificate checker.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/model.hpp"
#include "lp/certificate_checker.hpp"
#include "lp/solver.hpp"
#include "tests/support/random_lp.hpp"

using namespace discern;
using core::kInf;
using core::Status;

namespace {

lp::Result solveChecked(const core::Model& m, lp::Options opt = {}) {
  lp::Result r = lp::solve(m, opt);
  const lp::CheckReport rep = lp::checkResult(m, r);
  INFO(rep.summary());
  CHECK(rep.ok);
  return r;
}

/// Every option combination a test LP is run with: both pricing rules, with and without
/// perturbation and scaling.
std::vector<lp::Options> optionVariants() {
  std::vector<lp::Options> v;
  for (auto pricing : {lp::DualPricing::SteepestEdge, lp::DualPricing::Devex, lp::DualPricing::Dantzig})
    for (bool perturb : {true, false}) {
      lp::Options o;
      o.pricing = pricing;
      o.perturb_costs = perturb;
      v.push_back(o);
    }
  return v;
}

/// The warm solve of `solver` (whose LP has been changed into m) passes the certificate checker
/// and agrees with a cold solve of m.
void warmMatchesCold(lp::Solver& solver, const core::Model& m) {
  const lp::Result warm = solver.solve();
  const lp::Result cold = solveChecked(m);
  const lp::CheckReport rep = lp::checkResult(m, warm);
  INFO(rep.summary());
  CHECK(rep.ok);
  REQUIRE(warm.status == cold.status);
  if (cold.status == Status::Optimal) CHECK(warm.objective == Approx(cold.objective).epsilon(1e-9));
}

/// The same path: iterations and point.
bool samePath(const lp::Result& a, const lp::Result& b) {
  return a.iterations == b.iterations && a.x == b.x;
}

}  // namespace

TEST_CASE("a 2-variable LP with a known optimum", "[simplex]") {
  // max 3x + 2y  s.t. x + y <= 4, x + 3y <= 7, x <= 3, x, y >= 0  ->  x = 3, y = 1, obj 11.
  core::Model m;
  m.setSense(core::ObjectiveSense::Maximize);
  const int x = m.addColumn("x", 0, 3, 3);
  const int y = m.addColumn("y", 0, kInf, 2);
  m.addRow("c1", -kInf, 4, {x, y}, {1, 1});
  m.addRow("c2", -kInf, 7, {x, y}, {1, 3});
  for (const auto& opt : optionVariants()) {
    const lp::Result r = solveChecked(m, opt);
    REQUIRE(r.status == Status::Optimal);
    CHECK(r.objective == Approx(11.0));
    CHECK(r.x[0] == Approx(3.0));
    CHECK(r.x[1] == Approx(1.0));
    // Dual of c1 is 2 (the y column is tight on c1 only), in the max sign convention.
    CHECK(r.row_dual[0] == Approx(2.0));
  }
}

TEST_CASE("Beale's cycling example is solved", "[simplex][degenerate]") {
  // Beale (1955): min -3/4 x4 + 150 x5 - 1/50 x6 + 6 x7 with three degenerate rows; optimum
  // -1/20 at x4 = 1/25, x6 = 1, x7 = 0 (Chvatal, Linear Programming, p. 31).
  core::Model m;
  const int x4 = m.addColumn("x4", 0, kInf, -0.75);
  const int x5 = m.addColumn("x5", 0, kInf, 150);
  const int x6 = m.addColumn("x6", 0, kInf, -0.02);
  const int x7 = m.addColumn("x7", 0, kInf, 6);
  m.addRow("r1", -kInf, 0, {x4, x5, x6, x7}, {0.25, -60, -0.04, 9});
  m.addRow("r2", -kInf, 0, {x4, x5, x6, x7}, {0.5, -90, -0.02, 3});
  m.addRow("r3", -kInf, 1, {x6}, {1});
  for (const auto& opt : optionVariants()) {
    const lp::Result r = solveChecked(m, opt);
    REQUIRE(r.status == Status::Optimal);
    CHECK(r.objective == Approx(-0.05));
  }
}

TEST_CASE("an infeasible LP returns a Farkas certificate", "[simplex][infeasible]") {
  // x + y >= 3 with x, y in [0, 1].
  core::Model m;
  const int x = m.addColumn("x", 0, 1, 1);
  const int y = m.addColumn("y", 0, 1, 1);
  m.addRow("c", 3, kInf, {x, y}, {1, 1});
  for (const auto& opt : optionVariants()) {
    const lp::Result r = solveChecked(m, opt);
    REQUIRE(r.status == Status::Infeasible);
    REQUIRE(r.farkas_row.size() == 1);
    CHECK(r.farkas_row[0] > 0);
  }
}

TEST_CASE("an infeasible LP with free variables and equalities", "[simplex][infeasible]") {
  // x - y = 1, x - y = 2 (free x, y): the rows contradict each other.
  core::Model m;
  const int x = m.addColumn("x", -kInf, kInf, 1);
  const int y = m.addColumn("y", -kInf, kInf, 0);
  m.addRow("a", 1, 1, {x, y}, {1, -1});
  m.addRow("b", 2, 2, {x, y}, {1, -1});
  const lp::Result r = solveChecked(m);
  CHECK(r.status == Status::Infeasible);
}

TEST_CASE("an unbounded LP returns a primal ray", "[simplex][unbounded]") {
  // min -x - y s.t. x - y <= 1, x, y >= 0: the ray (1, 1) improves without end.
  core::Model m;
  const int x = m.addColumn("x", 0, kInf, -1);
  const int y = m.addColumn("y", 0, kInf, -1);
  m.addRow("c", -kInf, 1, {x, y}, {1, -1});
  for (const auto& opt : optionVariants()) {
    const lp::Result r = solveChecked(m, opt);
    REQUIRE(r.status == Status::Unbounded);
    REQUIRE(r.primal_ray.size() == 2);
    CHECK(-r.primal_ray[0] - r.primal_ray[1] < 0);
  }
}

TEST_CASE("free variables, ranged rows and fixed variables", "[simplex]") {
  // min x + 2y - z, 1 <= x + y + z <= 5 (ranged), -2 <= x - z <= 2 (ranged), z fixed at 1,
  // x free, y >= 0, x >= -1 via a row:  x - z >= -2  ->  x >= -1. Optimum: x = -1, y = 0 ... but
  // x + y + z >= 1 needs x + y >= 0, so x = 0, y = 0 (y costs more): obj -1.
  core::Model m;
  const int x = m.addColumn("x", -kInf, kInf, 1);
  const int y = m.addColumn("y", 0, kInf, 2);
  const int z = m.addColumn("z", 1, 1, -1);
  m.addRow("sum", 1, 5, {x, y, z}, {1, 1, 1});
  m.addRow("diff", -2, 2, {x, z}, {1, -1});
  for (const auto& opt : optionVariants()) {
    const lp::Result r = solveChecked(m, opt);
    REQUIRE(r.status == Status::Optimal);
    CHECK(r.objective == Approx(-1.0));
    CHECK(r.x[0] == Approx(0.0).margin(1e-9));
    CHECK(r.x[2] == Approx(1.0));
  }
}

TEST_CASE("the empty problem and a problem with no rows", "[simplex]") {
  core::Model empty;
  lp::Result r = solveChecked(empty);
  CHECK(r.status == Status::Optimal);
  CHECK(r.objective == 0.0);

  core::Model bounds_only;
  bounds_only.addColumn("a", -1, 2, 3);   // at -1
  bounds_only.addColumn("b", -1, 2, -1);  // at 2
  bounds_only.setObjectiveConstant(10);
  r = solveChecked(bounds_only);
  REQUIRE(r.status == Status::Optimal);
  CHECK(r.objective == Approx(10 - 3 - 2));

  core::Model unbounded;
  unbounded.addColumn("a", -kInf, 0, 1);
  r = solveChecked(unbounded);
  CHECK(r.status == Status::Unbounded);
}

TEST_CASE("warm start after bound and cost changes matches a cold solve", "[simplex][warm]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  core::Model m;
  const int n = 12, rows = 8;
  for (int j = 0; j < n; ++j) m.addColumn("", 0, 10, u(rng));
  for (int i = 0; i < rows; ++i) {
    std::vector<int> c;
    std::vector<double> v;
    for (int j = 0; j < n; ++j)
      if (u(rng) > 0) c.push_back(j), v.push_back(u(rng));
    m.addRow("", -5, 5, c, v);
  }
  lp::Solver solver;
  solver.load(m);
  lp::Result r = solver.solve();
  REQUIRE(r.status == Status::Optimal);
  for (int round = 0; round < 20; ++round) {
    const int j = round % n;
    const double lo = std::floor(u(rng) * 3 + 3), up = lo + 1 + std::abs(u(rng)) * 4;
    m.setColumnBounds(j, lo, up);
    solver.setColumnBounds(j, lo, up);
    if (round % 3 == 0) {
      const double c = u(rng);
      m.setCost((j + 5) % n, c);
      solver.setCost((j + 5) % n, c);
    }
    warmMatchesCold(solver, m);
  }
}

TEST_CASE("seeded random LPs pass the certificate checker", "[simplex][random]") {
  std::mt19937 rng(12345);
  test::OutcomeTally tally;
  for (int trial = 0; trial < 300; ++trial) {
    core::Model m = test::randomLp(rng, trial);
    if (trial % 2) m.setSense(core::ObjectiveSense::Maximize);
    lp::Options opt;
    opt.pricing = trial % 3 == 0 ? lp::DualPricing::Devex : lp::DualPricing::SteepestEdge;
    const lp::Result r = lp::solve(m, opt);
    const lp::CheckReport rep = lp::checkResult(m, r);
    INFO("trial " << trial << ": " << rep.summary());
    REQUIRE(rep.ok);
    REQUIRE((r.status == Status::Optimal || r.status == Status::Infeasible ||
             r.status == Status::Unbounded));
    tally.count(r.status);
  }
  // The generator makes all three outcomes; a solver that always said one thing would fail here.
  CHECK(tally.optimal > 30);
  CHECK(tally.infeasible > 10);
  CHECK(tally.unbounded > 10);
}

TEST_CASE("restoring a saved basis resumes where it was", "[simplex][warm]") {
  const core::Model m = [] {
    core::Model model;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int j = 0; j < 15; ++j) model.addColumn("", 0, 5, u(rng));
    for (int i = 0; i < 10; ++i) {
      std::vector<int> c;
      std::vector<double> v;
      for (int j = 0; j < 15; ++j)
        if (u(rng) > 0) c.push_back(j), v.push_back(u(rng));
      model.addRow("", -3, 3, c, v);
    }
    return model;
  }();
  lp::Options opt;
  opt.presolve = false;
  lp::Solver solver(opt);
  solver.load(m);
  const lp::Result first = solver.solve();
  REQUIRE(first.status == Status::Optimal);
  const lp::Basis saved = solver.basis();
  // The current basis given back: nothing to do, not even a refactorization.
  solver.setBasis(saved);
  const lp::Result again = solver.solve();
  CHECK(again.iterations == 0);
  CHECK(again.objective == Approx(first.objective).epsilon(1e-12));
  // Move away (a bound change), then restore the bounds and the saved basis: optimal at once.
  solver.setColumnBounds(0, 1, 1);
  const lp::Result moved = solver.solve();
  REQUIRE(moved.status != Status::NotSolved);
  solver.setColumnBounds(0, 0, 5);
  solver.setBasis(saved);
  const lp::Result restored = solver.solve();
  REQUIRE(restored.status == Status::Optimal);
  CHECK(restored.iterations == 0);
  CHECK(restored.objective == Approx(first.objective).epsilon(1e-9));
  const lp::CheckReport rep = lp::checkResult(m, restored);
  INFO(rep.summary());
  CHECK(rep.ok);
}

// The cost perturbation scales with the largest cost (HiGHS' rule): a feasibility LP, all costs
// zero, is solved unperturbed (every basis is dual feasible; the ratio test breaks its ties by
// pivot size), so switching the perturbation off changes nothing there, while on LPs with costs
// it does change the path.
TEST_CASE("a zero-cost LP is not perturbed, an LP with costs is", "[simplex][perturbation]") {
  int changed_with_costs = 0;
  for (int trial = 0; trial < 10; ++trial) {
    for (bool zero_cost : {true, false}) {
      std::mt19937 rng(77 + trial);  // the same chains with and without costs
      const core::Model m = test::twoChainStaircase(rng, 100, zero_cost);
      lp::Options on, off;
      on.presolve = off.presolve = false;
      off.perturb_costs = false;
      const lp::Result with = solveChecked(m, on), without = solveChecked(m, off);
      REQUIRE(with.status == without.status);
      if (zero_cost) CHECK(samePath(with, without));
      else changed_with_costs += !samePath(with, without);
    }
  }
  CHECK(changed_with_costs > 0);
}

// Every pricing rule solves the zero-cost and the costed staircases (certificates checked,
// statuses equal), and steepest edge and Devex take different paths there, so the option does
// switch the rule.
TEST_CASE("dual pricing rules: same answers, different paths", "[simplex][pricing]") {
  int differs = 0;
  for (int trial = 0; trial < 10; ++trial) {
    for (bool zero_cost : {true, false}) {
      std::mt19937 rng(500 + trial);
      const core::Model m = test::twoChainStaircase(rng, 100, zero_cost);
      lp::Options dse, devex, dantzig;
      dse.presolve = devex.presolve = dantzig.presolve = false;
      devex.pricing = lp::DualPricing::Devex;
      dantzig.pricing = lp::DualPricing::Dantzig;
      const lp::Result rs = solveChecked(m, dse), rd = solveChecked(m, devex),
                       rz = solveChecked(m, dantzig);
      REQUIRE(rd.status == rs.status);
      REQUIRE(rz.status == rs.status);
      if (rs.status == Status::Optimal) {
        CHECK(rd.objective == Approx(rs.objective).margin(1e-9));
        CHECK(rz.objective == Approx(rs.objective).margin(1e-9));
      }
      differs += !samePath(rd, rs);
    }
  }
  CHECK(differs > 0);
}

// The edge weights belong to a pricing rule (SimplexState::dual_weights_pricing): a warm start
// after the rule changed starts them afresh, and its answer matches a cold solve.
TEST_CASE("dual pricing rules: warm starts across a change of rule match cold solves", "[simplex][pricing][warm]") {
  const lp::DualPricing rules[] = {lp::DualPricing::Devex, lp::DualPricing::SteepestEdge,
                                   lp::DualPricing::Dantzig, lp::DualPricing::SteepestEdge};
  for (int trial = 0; trial < 6; ++trial) {
    std::mt19937 rng(900 + trial);
    core::Model m = test::twoChainStaircase(rng, 60, trial % 2 == 0);
    lp::Solver solver;
    solver.load(m);
    const lp::Result first = solver.solve();
    CHECK(lp::checkResult(m, first).ok);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (lp::DualPricing rule : rules) {
      solver.options().pricing = rule;
      const int j = static_cast<int>(std::abs(u(rng)) * (m.numColumns() - 1));
      const double lo = -5.0 + std::abs(u(rng)), up = 5.0 - std::abs(u(rng));
      m.setColumnBounds(j, lo, up);
      solver.setColumnBounds(j, lo, up);
      m.setCost(j, u(rng));
      solver.setCost(j, m.cost()[j]);
      warmMatchesCold(solver, m);
    }
  }
}
