// The feasibility pump (milp/feasibility_pump.hpp) on seeded random MILPs.
//  - Feasible by construction: a planted point (binaries in choice rows, general integers,
//    continuous columns, an SOS-1 set holding at it) lies inside every row's range. Every point
//    the pump returns must pass the independent incumbent check, it must find one on most
//    models, and on some of them the nearest rounding of the root LP point has no continuous
//    completion (checked on its own by lp::solve), so the pump did more than round.
//  - Infeasible by construction: a parity row (sum of 2 b_k equals an odd number) whose LP
//    relaxation is feasible. The pump must never return a point there.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/model.hpp"
#include "lp/solver.hpp"
#include "milp/domain_propagation.hpp"
#include "milp/feasibility_pump.hpp"
#include "milp/sos_branching.hpp"
#include "nearest_rounding.hpp"
#include "tests/support/milp_checks.hpp"

using namespace discern;
using core::kInf;

namespace {

struct Planted {
  core::Model model;
  std::vector<double> point;
};

Planted plantedProblem(std::mt19937& rng) {
  auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  auto real = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  Planted p;
  core::Model& m = p.model;
  const int groups = uni(2, 5), width = uni(2, 4), ngen = uni(0, 3), ncont = uni(3, 8);
  for (int g = 0; g < groups; ++g) {
    std::vector<int> cols;
    const int on = uni(0, width - 1);
    for (int k = 0; k < width; ++k) {
      cols.push_back(m.addColumn("b" + std::to_string(g) + "_" + std::to_string(k), 0, 1,
                                 uni(-2, 2), core::VarType::Integer));
      p.point.push_back(k == on ? 1.0 : 0.0);
    }
    m.addRow("choice" + std::to_string(g), 1, 1, cols, std::vector<double>(width, 1.0));
  }
  for (int k = 0; k < ngen; ++k) {
    m.addColumn("g" + std::to_string(k), -3, 4, uni(-2, 2), core::VarType::Integer);
    p.point.push_back(uni(-3, 4));
  }
  std::vector<int> conts;
  for (int k = 0; k < ncont; ++k) {
    conts.push_back(m.addColumn("c" + std::to_string(k), 0.0, 10.0, uni(-2, 2)));
    p.point.push_back(real(0.0, 10.0));
  }
  // An SOS-1 set over the first three continuous columns, holding at the point.
  if (uni(0, 1)) {
    const int keep = uni(0, 2);
    for (int k = 0; k < 3; ++k)
      if (k != keep) p.point[conts[k]] = 0.0;
    m.addSos(core::SosType::One, "s", {conts[0], conts[1], conts[2]}, {1.0, 2.0, 3.0});
  }
  // Rows through the point, with a little room on one or both sides.
  const int rows = uni(4, 10);
  for (int i = 0; i < rows; ++i) {
    std::vector<int> cols;
    std::vector<double> vals;
    double activity = 0.0;
    for (int j = 0; j < m.numColumns(); ++j) {
      if (uni(0, 2) != 0) continue;
      const int whole = uni(-5, 5);
      const double a = whole + 0.25 * uni(0, 3);
      if (a == 0.0) continue;
      cols.push_back(j);
      vals.push_back(a);
      activity += a * p.point[j];
    }
    if (cols.size() < 2) continue;
    const double room_up = real(0.0, 1.0), room_down = real(0.0, 1.0);
    const int kind = uni(0, 2);  // <=, >=, ranged
    m.addRow("r" + std::to_string(i), kind == 0 ? -kInf : activity - room_down,
             kind == 1 ? kInf : activity + room_up, cols, vals);
  }
  return p;
}

/// An LP-feasible, integer-infeasible model: sum_k 2 b_k = 2 K + 1 over binaries, with more
/// rows that tie continuous columns to the binaries.
core::Model parityProblem(std::mt19937& rng) {
  auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  core::Model m;
  const int nb = uni(3, 8);
  std::vector<int> bins;
  for (int k = 0; k < nb; ++k)
    bins.push_back(m.addColumn("b" + std::to_string(k), 0, 1, uni(-2, 2), core::VarType::Integer));
  const double rhs = 2.0 * uni(0, nb - 1) + 1.0;
  m.addRow("parity", rhs, rhs, bins, std::vector<double>(nb, 2.0));
  for (int k = 0; k < uni(1, 4); ++k) {
    const int c = m.addColumn("c" + std::to_string(k), 0.0, 5.0, uni(-2, 2));
    const int b = bins[uni(0, nb - 1)];
    m.addRow("link" + std::to_string(k), -kInf, 0.0, {c, b}, {1.0, -5.0});  // c <= 5 b
  }
  return m;
}

struct PumpRun {
  bool lp_optimal = false;
  std::optional<std::vector<double>> point;
  std::vector<double> root_x;
};

PumpRun runPump(const core::Model& m) {
  PumpRun run;
  lp::Options lpo;
  const lp::Result root = lp::solve(m, lpo);
  if (root.status != core::Status::Optimal) return run;
  run.lp_optimal = true;
  run.root_x = root.x;
  milp::Options opt;
  milp::DomainPropagator propagator(m, opt);
  std::vector<char> is_int(m.numColumns());
  for (int j = 0; j < m.numColumns(); ++j) is_int[j] = m.types()[j] == core::VarType::Integer;
  const std::vector<milp::SosSetView> sos = milp::buildSosViews(m);
  const milp::PumpContext ctx{m, is_int, sos, opt, lpo, &propagator, 1.0, 10.0};
  run.point = milp::feasibilityPump(ctx, m.colLower(), m.colUpper(), root.x, 100000);
  return run;
}

/// Whether the nearest rounding of x has a continuous completion, solved from scratch.
bool roundingCompletes(const core::Model& m, const std::vector<double>& x) {
  return lp::solve(test::nearestRoundingModel(m, x)).status == core::Status::Optimal;
}

}  // namespace

TEST_CASE("feasibility pump: verified points on planted models, more than rounding finds",
          "[milp][heuristics]") {
  std::mt19937 rng(20261217);
  int trials = 0, found = 0, beyond_rounding = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Planted p = plantedProblem(rng);
    INFO("trial " << trial);
    REQUIRE(test::pointHolds(p.model, p.point));  // the construction holds
    const PumpRun run = runPump(p.model);
    REQUIRE(run.lp_optimal);  // the planted point is LP feasible, and every column is boxed
    ++trials;
    if (!run.point) continue;
    ++found;
    CHECK(test::pointHolds(p.model, *run.point));
    if (!roundingCompletes(p.model, run.root_x)) ++beyond_rounding;
  }
  INFO("found " << found << " of " << trials << ", " << beyond_rounding << " beyond rounding");
  CHECK(found >= trials * 8 / 10);  // 261 of 300 when written
  CHECK(beyond_rounding >= 60);    // 131 when written
}

TEST_CASE("feasibility pump: never a point on integer-infeasible models", "[milp][heuristics]") {
  std::mt19937 rng(4711);
  int lp_feasible = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const core::Model m = parityProblem(rng);
    INFO("trial " << trial);
    const PumpRun run = runPump(m);
    if (!run.lp_optimal) continue;
    ++lp_feasible;
    CHECK_FALSE(run.point.has_value());
  }
  CHECK(lp_feasible >= 150);  // the relaxations are feasible: the pump was really run
}
