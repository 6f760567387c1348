// The round-and-resolve heuristic (milp/round_and_resolve.hpp) on seeded random small MILPs
// with binaries, general integers, continuous columns, a choice row and SOS-1 sets. Its answer
// is checked against an independent computation: the same model with every integer column fixed
// at its nearest rounding of the LP value and every SOS settled on its heaviest member, solved
// from scratch by lp::solve. Whenever that fixed LP is feasible, the heuristic must find a point
// with exactly that rounding (propagation is sound, so it never undoes a step then); every point
// it returns must pass the incumbent check; and some points must come from repaired roundings
// (fixed LP infeasible), or the propagation repair would be untested.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/model.hpp"
#include "lp/solver.hpp"
#include "milp/domain_propagation.hpp"
#include "milp/node_lp.hpp"
#include "milp/round_and_resolve.hpp"
#include "milp/sos_branching.hpp"
#include "nearest_rounding.hpp"
#include "tests/support/milp_checks.hpp"

using namespace discern;
using core::kInf;

namespace {

core::Model randomModeProblem(std::mt19937& rng) {
  auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  core::Model m;
  const int nbin = uni(2, 6), ngen = uni(0, 2), ncont = uni(1, 4);
  std::vector<int> bins;
  for (int k = 0; k < nbin; ++k)
    bins.push_back(m.addColumn("b" + std::to_string(k), 0, 1, uni(-3, 3), core::VarType::Integer));
  for (int k = 0; k < ngen; ++k)
    m.addColumn("g" + std::to_string(k), -2, 3, uni(-3, 3), core::VarType::Integer);
  std::vector<int> conts;
  for (int k = 0; k < ncont; ++k)
    conts.push_back(m.addColumn("c" + std::to_string(k), 0.0, 5.0, uni(-3, 3)));
  // a choice among the first binaries: exactly one mode
  const int choice = std::min(nbin, uni(2, 4));
  m.addRow("choice", 1, 1, std::vector<int>(bins.begin(), bins.begin() + choice),
           std::vector<double>(choice, 1.0));
  // rows linking modes and continuous states
  const int rows = uni(1, 4);
  for (int i = 0; i < rows; ++i) {
    std::vector<int> cols;
    std::vector<double> vals;
    for (int j = 0; j < m.numColumns(); ++j) {
      if (uni(0, 2) != 0) continue;
      cols.push_back(j);
      // One draw per statement: the order of operands is unspecified, and g++ and clang++
      // differ (the models would depend on the compiler).
      const int whole = uni(-4, 4);
      vals.push_back(whole + 0.5 * uni(0, 1));
    }
    if (cols.empty()) continue;
    const double upper = uni(1, 8);
    const double lower = uni(0, 1) ? -kInf : -uni(1, 6);
    m.addRow("r" + std::to_string(i), lower, upper, cols, vals);
  }
  if (ncont >= 2 && uni(0, 1)) {
    std::vector<double> w;
    for (int k = 0; k < ncont; ++k) w.push_back(k + 1.0);
    m.addSos(core::SosType::One, "s", conts, w);
  }
  return m;
}

}  // namespace

TEST_CASE("round and resolve: finds every feasible nearest rounding, and only feasible points",
          "[milp][heuristics]") {
  std::mt19937 rng(20261215);
  int found = 0, refused = 0, repaired = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const core::Model m = randomModeProblem(rng);
    INFO("trial " << trial);
    milp::Options opt;
    lp::Options lpo;
    lpo.presolve = false;
    milp::NodeLp node_lp(m, lpo);
    const lp::Result root = node_lp.solve(kInf, 100000);
    if (root.status != core::Status::Optimal) continue;

    milp::DomainPropagator propagator(m, opt);
    std::vector<char> is_int(m.numColumns());
    for (int j = 0; j < m.numColumns(); ++j) is_int[j] = m.types()[j] == core::VarType::Integer;
    const std::vector<milp::SosSetView> sos = milp::buildSosViews(m);
    milp::DiveContext ctx{node_lp, propagator, is_int, sos, opt, 1.0, kInf, 10.0};
    const auto point = milp::roundAndResolve(ctx, m.colLower(), m.colUpper(), root.x, opt.dive_iterations);

    const core::Model fixed = test::nearestRoundingModel(m, root.x);
    const lp::Result reference = lp::solve(fixed);
    if (reference.status == core::Status::Optimal) {
      REQUIRE(point);
      for (int j = 0; j < m.numColumns(); ++j)
        if (is_int[j]) CHECK(std::abs((*point)[j] - fixed.colLower()[j]) <= 1e-9);
    }
    if (point) {
      ++found;
      CHECK(test::pointHolds(m, *point));
      if (reference.status != core::Status::Optimal) ++repaired;
    } else {
      ++refused;
    }
  }
  // Both outcomes occur, so both directions were tested.
  INFO("found " << found << ", of them repaired " << repaired << ", none " << refused);
  CHECK(found > 20);
  CHECK(repaired > 0);
  CHECK(refused > 5);
}

// The one-at-a-time roundings stop at Options::round_and_resolve_work coefficients read by their
// propagation (checked every 64 steps), not at a time: 200 binaries b_j, each tied to a
// continuous c_j in [0, 1] by b_j - c_j = 0 and to its neighbour by b_j + b_{j+1} <= 1.5 (so
// every rounding propagates), all at 0.5 in the given point. With the default budget a point
// comes back (and passes the check); with a budget of 0 the roundings stop at step 64, and the
// same call twice gives the same answer.
TEST_CASE("round and resolve: the roundings' budget is counted propagation work", "[milp][heuristics]") {
  core::Model m;
  const int n = 200;
  for (int j = 0; j < n; ++j) m.addColumn("b" + std::to_string(j), 0, 1, 0.0, core::VarType::Integer);
  for (int j = 0; j < n; ++j) m.addColumn("c" + std::to_string(j), 0.0, 1.0, 0.0);
  for (int j = 0; j < n; ++j) m.addRow("link" + std::to_string(j), 0, 0, {j, n + j}, {1.0, -1.0});
  for (int j = 0; j + 1 < n; ++j) m.addRow("pair" + std::to_string(j), -kInf, 1.5, {j, j + 1}, {1.0, 1.0});
  std::vector<double> x(2 * n, 0.5);
  std::vector<char> is_int(2 * n, 0);
  for (int j = 0; j < n; ++j) is_int[j] = 1;
  const std::vector<milp::SosSetView> sos = milp::buildSosViews(m);
  lp::Options lpo;
  lpo.presolve = false;
  for (const double budget : {3e8, 0.0}) {
    INFO("budget " << budget);
    milp::Options opt;
    opt.round_and_resolve_work = budget;
    milp::NodeLp node_lp(m, lpo);
    REQUIRE(node_lp.solve(kInf, 100000).status == core::Status::Optimal);
    milp::DomainPropagator propagator(m, opt);
    milp::DiveContext ctx{node_lp, propagator, is_int, sos, opt, 1.0, kInf, 10.0};
    const auto first = milp::roundAndResolve(ctx, m.colLower(), m.colUpper(), x, 100000);
    const std::int64_t work = propagator.work();
    const auto second = milp::roundAndResolve(ctx, m.colLower(), m.colUpper(), x, 100000);
    CHECK(first.has_value() == second.has_value());
    CHECK(propagator.work() == 2 * work);  // the same steps again
    if (budget > 0.0) {
      REQUIRE(first);
      CHECK(test::pointHolds(m, *first));
    } else {
      CHECK_FALSE(first);
    }
  }
}
