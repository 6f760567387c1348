// The bound a MILP solve reports is a proven one, also when the search stops early: in
// feasibility mode at the first point, and at a node limit. It never passes the optimum
// (brute-force enumeration, or MIPLIB's reference optimum), and the gap follows from it.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "brute_force_milp.hpp"
#include "core/model.hpp"
#include "core/mps.hpp"
#include "milp/incumbent_check.hpp"
#include "milp/solver.hpp"

using namespace discern;
using core::kInf;
using core::Status;

namespace {

/// The bound lies on the far side of the optimum from the point, and the gap is
/// |objective - bound| / max(1, |objective|).
void requireHonest(const milp::Result& r, double optimum, bool maximize) {
  REQUIRE(r.has_solution);
  const double tol = 1e-6 * std::max(1.0, std::abs(optimum));
  if (maximize) {
    REQUIRE(r.bound >= optimum - tol);
    REQUIRE(r.objective <= optimum + tol);
  } else {
    REQUIRE(r.bound <= optimum + tol);
    REQUIRE(r.objective >= optimum - tol);
  }
  const double gap = std::abs(r.objective - r.bound) / std::max(1.0, std::abs(r.objective));
  REQUIRE(r.gap == Approx(gap).margin(1e-12));
}

/// Knapsack-like rows over binaries with a few general integers: the root heuristics find a
/// point long before the optimum is proven.
core::Model randomKnapsacks(std::mt19937& rng) {
  auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  core::Model m;
  m.setSense(uni(0, 1) ? core::ObjectiveSense::Maximize : core::ObjectiveSense::Minimize);
  const int n = uni(6, 10);
  for (int j = 0; j < n; ++j)
    m.addColumn("x" + std::to_string(j), 0, j % 4 == 3 ? 3 : 1, uni(1, 20),
                core::VarType::Integer);
  for (int i = 0; i < 3; ++i) {
    std::vector<int> cols;
    std::vector<double> values;
    double sum = 0.0;
    for (int j = 0; j < n; ++j) {
      if (uni(0, 3) == 0) continue;
      cols.push_back(j);
      values.push_back(uni(1, 9));
      sum += values.back() * m.colUpper()[j];
    }
    const double rhs = std::floor(sum / 2) + 0.5;
    if (m.sense() == core::ObjectiveSense::Maximize) m.addRow("r" + std::to_string(i), -kInf, rhs, cols, values);
    else m.addRow("r" + std::to_string(i), rhs, kInf, cols, values);
  }
  return m;
}

}  // namespace

TEST_CASE("feasibility mode reports a proven bound, not the incumbent", "[milp][bound]") {
  std::mt19937 rng(4711);
  int early = 0;  // solves whose first point is not proven optimal
  for (int t = 0; t < 60; ++t) {
    const core::Model m = randomKnapsacks(rng);
    const test::BruteForce ref = test::bruteForceMilp(m);
    if (!ref.feasible) continue;
    milp::Options o;
    o.feasibility_mode = true;
    const milp::Result r = milp::solve(m, o);
    INFO("instance " << t);
    REQUIRE(r.status == Status::Feasible);
    REQUIRE(milp::checkIncumbent(m, r.x).ok);
    requireHonest(r, ref.objective, m.sense() == core::ObjectiveSense::Maximize);
    early += r.gap > 1e-6;
  }
  // the generator must give points that the bound does not prove optimal
  CHECK(early >= 5);
}

TEST_CASE("a node limit reports a proven bound", "[milp][bound]") {
  std::mt19937 rng(815);
  for (int t = 0; t < 30; ++t) {
    const core::Model m = randomKnapsacks(rng);
    const test::BruteForce ref = test::bruteForceMilp(m);
    if (!ref.feasible) continue;
    milp::Options o;
    o.node_limit = 2;
    const milp::Result r = milp::solve(m, o);
    INFO("instance " << t << " status " << core::toString(r.status));
    if (!r.has_solution) continue;
    requireHonest(r, ref.objective, m.sense() == core::ObjectiveSense::Maximize);
  }
}

TEST_CASE("stein27 in feasibility mode: the bound stays below the optimum 18", "[milp][bound]") {
  const std::string file = std::string(DISCERN_DATA_DIR) + "/miplib3/stein27.mps.gz";
  const core::Model m = core::readMps(file);
  milp::Options o;
  o.feasibility_mode = true;
  const milp::Result r = milp::solve(m, o);
  REQUIRE(r.status == Status::Feasible);
  REQUIRE(milp::checkIncumbent(m, r.x).ok);
  requireHonest(r, 18.0, false);  // the MIPLIB 3 reference optimum
  // the root LP bound of stein27 is 9 (MIPLIB 3 catalogue): at least that is proven
  REQUIRE(r.bound >= 9.0 - 1e-6);
}
