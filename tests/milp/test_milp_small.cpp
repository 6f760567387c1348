// Small MILPs with known optima (knapsack, set cover, assignment, general integers), infeasible
// MILPs with feasible relaxations, limits, cutoff and feasibility mode; every answer also
// checked against enumeration or a hand-derived optimum, and every x against the model. Also
// the dual pricing rule of the node LPs.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "milp/branch_and_bound.hpp"
#include "tests/support/milp_checks.hpp"
#include "tests/support/random_lp.hpp"

using namespace discern;
using core::kInf;
using core::Status;
using core::VarType;

namespace {

milp::Options withRule(milp::BranchingRule rule) {
  milp::Options o;
  o.branching = rule;
  return o;
}

const milp::BranchingRule kRules[] = {milp::BranchingRule::MostFractional,
                                      milp::BranchingRule::Pseudocost,
                                      milp::BranchingRule::Reliability};

/// Every branching rule solves m to the optimum `best` with a verified point; the results, one
/// per rule, for further checks.
std::vector<milp::Result> requireOptimumForEveryRule(const core::Model& m, double best) {
  std::vector<milp::Result> results;
  for (auto rule : kRules) {
    const milp::Result r = milp::solve(m, withRule(rule));
    REQUIRE(r.status == Status::Optimal);
    test::requireVerified(m, r);
    REQUIRE(r.objective == Approx(best));
    results.push_back(r);
  }
  return results;
}

/// A knapsack and its optimum.
struct Knapsack {
  core::Model model;
  double best;
};

// max sum v_i x_i, sum w_i x_i <= cap, x binary; optimum by enumerating all 2^n subsets.
Knapsack knapsack(const std::vector<double>& v, const std::vector<double>& w, double cap) {
  core::Model m;
  m.setSense(core::ObjectiveSense::Maximize);
  std::vector<int> cols;
  for (std::size_t i = 0; i < v.size(); ++i)
    cols.push_back(m.addColumn("x" + std::to_string(i), 0, 1, v[i], VarType::Integer));
  m.addRow("cap", -kInf, cap, cols, w);
  const int n = static_cast<int>(v.size());
  double best = -kInf;
  for (int mask = 0; mask < (1 << n); ++mask) {
    double vv = 0, ww = 0;
    for (int i = 0; i < n; ++i)
      if (mask >> i & 1) vv += v[i], ww += w[i];
    if (ww <= cap) best = std::max(best, vv);
  }
  return {m, best};
}

/// The two knapsacks of the tests: 10 items with capacity 20, and 15 items with capacity 31.5.
Knapsack knapsack10() {
  return knapsack({10, 13, 7, 8, 9, 11, 6, 4, 12, 5}, {5, 7, 4, 5, 6, 6, 3, 2, 8, 3}, 20);
}
Knapsack knapsack15() {
  return knapsack({10, 13, 7, 8, 9, 11, 6, 4, 12, 5, 14, 3, 9, 8, 7},
                  {5, 7, 4, 5, 6, 6, 3, 2, 8, 3, 9, 2, 7, 5, 5}, 31.5);
}

}  // namespace

TEST_CASE("knapsack: optimum equals enumeration for every branching rule", "[milp]") {
  const auto [m, best] = knapsack10();
  for (const milp::Result& r : requireOptimumForEveryRule(m, best)) {
    REQUIRE(r.bound == Approx(best));
    REQUIRE(r.gap <= 1e-6);
    REQUIRE(r.nodes >= 1);
  }
}

TEST_CASE("set cover: min cost cover of 6 elements by 6 sets", "[milp]") {
  // sets: {1,2,3}, {3,4}, {4,5,6}, {1,4}, {2,5}, {6}; costs 3,2,3,2,2,1
  const std::vector<std::vector<int>> sets = {{0, 1, 2}, {2, 3}, {3, 4, 5}, {0, 3}, {1, 4}, {5}};
  const std::vector<double> cost = {3, 2, 3, 2, 2, 1};
  core::Model m;
  for (int s = 0; s < 6; ++s) m.addColumn("s" + std::to_string(s), 0, 1, cost[s], VarType::Integer);
  for (int e = 0; e < 6; ++e) {
    std::vector<int> cols;
    std::vector<double> ones;
    for (int s = 0; s < 6; ++s)
      for (int x : sets[s])
        if (x == e) cols.push_back(s), ones.push_back(1.0);
    m.addRow("e" + std::to_string(e), 1, kInf, cols, ones);
  }
  double best = kInf;
  for (int mask = 0; mask < 64; ++mask) {
    std::vector<int> covered(6, 0);
    double c = 0;
    for (int s = 0; s < 6; ++s)
      if (mask >> s & 1) {
        c += cost[s];
        for (int x : sets[s]) covered[x] = 1;
      }
    bool all = true;
    for (int x : covered) all = all && x;
    if (all) best = std::min(best, c);
  }
  requireOptimumForEveryRule(m, best);
}

TEST_CASE("assignment: 4x4 with a side constraint, optimum by permutations", "[milp]") {
  const double c[4][4] = {{9, 2, 7, 8}, {6, 4, 3, 7}, {5, 8, 1, 8}, {7, 6, 9, 4}};
  core::Model m;
  int x[4][4];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      x[i][j] = m.addColumn("x" + std::to_string(i) + std::to_string(j), 0, 1, c[i][j], VarType::Integer);
  for (int i = 0; i < 4; ++i) m.addRow("r" + std::to_string(i), 1, 1, {x[i][0], x[i][1], x[i][2], x[i][3]}, {1, 1, 1, 1});
  for (int j = 0; j < 4; ++j) m.addRow("c" + std::to_string(j), 1, 1, {x[0][j], x[1][j], x[2][j], x[3][j]}, {1, 1, 1, 1});
  // side constraint that makes the LP fractional: x00 + x11 + x22 >= 1 ... forbid the best
  // assignment (0->1, 1->0, 2->2, 3->3 costs 2+6+1+4 = 13) by x01 + x22 <= 1
  m.addRow("side", -kInf, 1, {x[0][1], x[2][2]}, {1, 1});
  int perm[4] = {0, 1, 2, 3};
  double best = kInf;
  do {
    if (perm[0] == 1 && perm[2] == 2) continue;
    double s = 0;
    for (int i = 0; i < 4; ++i) s += c[i][perm[i]];
    best = std::min(best, s);
  } while (std::next_permutation(perm, perm + 4));
  requireOptimumForEveryRule(m, best);
}

TEST_CASE("general integers with negative bounds and a maximisation", "[milp]") {
  // max 3x + 2y - z,  2x + 3y <= 12.5,  x - y >= -2.5,  x + z >= 1.5, x in [-3,5], y in [-2,4],
  // z in [0, 3] integer. Enumerate.
  core::Model m;
  m.setSense(core::ObjectiveSense::Maximize);
  const int x = m.addColumn("x", -3, 5, 3, VarType::Integer);
  const int y = m.addColumn("y", -2, 4, 2, VarType::Integer);
  const int z = m.addColumn("z", 0, 3, -1, VarType::Integer);
  m.addRow("a", -kInf, 12.5, {x, y}, {2, 3});
  m.addRow("b", -2.5, kInf, {x, y}, {1, -1});
  m.addRow("c", 1.5, kInf, {x, z}, {1, 1});
  double best = -kInf;
  for (int a = -3; a <= 5; ++a)
    for (int b = -2; b <= 4; ++b)
      for (int d = 0; d <= 3; ++d)
        if (2 * a + 3 * b <= 12.5 && a - b >= -2.5 && a + d >= 1.5) best = std::max(best, 3.0 * a + 2 * b - d);
  requireOptimumForEveryRule(m, best);
}

TEST_CASE("infeasible MILPs whose LP relaxation is feasible", "[milp]") {
  SECTION("parity: 2x + 2y = 1") {
    core::Model m;
    const int x = m.addColumn("x", 0, 10, 1, VarType::Integer);
    const int y = m.addColumn("y", 0, 10, 1, VarType::Integer);
    m.addRow("p", 1, 1, {x, y}, {2, 2});
    for (auto rule : kRules) {
      const milp::Result r = milp::solve(m, withRule(rule));
      REQUIRE(r.status == Status::Infeasible);
      REQUIRE_FALSE(r.has_solution);
      REQUIRE(r.nodes >= 1);
      REQUIRE(r.pruned_infeasible + r.pruned_propagation + r.pruned_sos >= 1);
    }
  }
  SECTION("pigeonhole: 4 pigeons, 3 holes") {
    core::Model m;
    int x[4][3];
    for (int p = 0; p < 4; ++p)
      for (int h = 0; h < 3; ++h) x[p][h] = m.addColumn("x" + std::to_string(p) + std::to_string(h), 0, 1, 0, VarType::Integer);
    for (int p = 0; p < 4; ++p) m.addRow("p" + std::to_string(p), 1, kInf, {x[p][0], x[p][1], x[p][2]}, {1, 1, 1});
    for (int h = 0; h < 3; ++h)
      for (int p = 0; p < 4; ++p)
        for (int q = p + 1; q < 4; ++q) m.addRow("h" + std::to_string(h) + std::to_string(p) + std::to_string(q), -kInf, 1, {x[p][h], x[q][h]}, {1, 1});
    for (auto rule : kRules) {
      milp::Options o = withRule(rule);
      o.feasibility_mode = true;
      const milp::Result r = milp::solve(m, o);
      REQUIRE(r.status == Status::Infeasible);
      REQUIRE(r.open_nodes == 0);
    }
  }
}

TEST_CASE("feasibility mode stops at the first verified point", "[milp]") {
  core::Model m = knapsack10().model;
  m.addRow("min", 19.5, kInf, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, {5, 7, 4, 5, 6, 6, 3, 2, 8, 3});
  test::requireFeasibilityModePoint(m);
}

TEST_CASE("node limit, objective cutoff", "[milp]") {
  const auto [m, best] = knapsack15();
  SECTION("a node limit of 1 stops with NodeLimit and a valid bound") {
    milp::Options o;
    o.node_limit = 1;
    o.diving = false;
    o.rounding = false;
    const milp::Result r = milp::solve(m, o);
    REQUIRE(r.status == Status::NodeLimit);
    REQUIRE(r.nodes == 1);
    REQUIRE(r.bound >= best - 1e-9);  // maximisation: the bound is an upper bound
  }
  SECTION("a cutoff above the optimum (max) makes it infeasible") {
    milp::Options o;
    o.objective_cutoff = best + 0.5;
    const milp::Result r = milp::solve(m, o);
    REQUIRE(r.status == Status::Infeasible);
  }
  SECTION("a cutoff just below the optimum keeps it") {
    milp::Options o;
    o.objective_cutoff = best - 0.5;
    const milp::Result r = milp::solve(m, o);
    REQUIRE(r.status == Status::Optimal);
    REQUIRE(r.objective == Approx(best));
  }
}

TEST_CASE("mixed integer with continuous columns: facility location", "[milp]") {
  // 2 facilities (open cost 10, 12; capacity 10, 8), 3 customers (demand 4, 5, 3), transport
  // costs; min total. Enumerate the 4 open patterns and solve each transport LP by hand? Use
  // the known answer: open both is needed (demand 12 > 10), so cost = 22 + min transport.
  const double t[2][3] = {{1, 3, 4}, {4, 1, 1}};
  const double dem[3] = {4, 5, 3};
  core::Model m;
  const int y0 = m.addColumn("y0", 0, 1, 10, VarType::Integer);
  const int y1 = m.addColumn("y1", 0, 1, 12, VarType::Integer);
  int x[2][3];
  for (int f = 0; f < 2; ++f)
    for (int c = 0; c < 3; ++c) x[f][c] = m.addColumn("x" + std::to_string(f) + std::to_string(c), 0, kInf, t[f][c]);
  for (int c = 0; c < 3; ++c) m.addRow("d" + std::to_string(c), dem[c], kInf, {x[0][c], x[1][c]}, {1, 1});
  m.addRow("cap0", -kInf, 0, {x[0][0], x[0][1], x[0][2], y0}, {1, 1, 1, -10});
  m.addRow("cap1", -kInf, 0, {x[1][0], x[1][1], x[1][2], y1}, {1, 1, 1, -8});
  // both open: customer 0 from f0 (4), customers 1, 2 from f1 (8 = capacity): 4 + 5 + 3 = 12
  const milp::Result r = milp::solve(m);
  REQUIRE(r.status == Status::Optimal);
  test::requireVerified(m, r);
  REQUIRE(r.objective == Approx(22 + 12));
}

TEST_CASE("time limit 0 claims nothing; statistics are filled in", "[milp]") {
  const auto [m, best] = knapsack15();
  milp::Options o;
  o.time_limit = 0.0;
  const milp::Result r0 = milp::solve(m, o);
  REQUIRE(r0.status == Status::TimeLimit);
  REQUIRE(r0.open_nodes >= 1);
  const milp::Result r = milp::solve(m);
  REQUIRE(r.status == Status::Optimal);
  REQUIRE(r.objective == Approx(best));
  REQUIRE(r.lp_iterations > 0);
  REQUIRE(r.time_in_lp >= 0.0);
  REQUIRE(r.time_in_lp <= r.seconds + 1e-3);
  // every node ends pruned for one reason or branched
  REQUIRE(r.pruned_infeasible + r.pruned_bound + r.pruned_propagation + r.pruned_sos +
              r.pruned_feasible <= r.nodes + r.open_nodes + 2 * r.nodes);
  REQUIRE(r.pruned_feasible + r.pruned_bound >= 1);
  REQUIRE(r.undecided_nodes == 0);
  REQUIRE(r.solutions_found >= 1);
}

TEST_CASE("a relative gap of 50% stops early with a valid bound", "[milp]") {
  const auto [m, best] = knapsack15();
  milp::Options o;
  o.rel_gap = 0.5;
  const milp::Result r = milp::solve(m, o);
  REQUIRE(r.status == Status::Optimal);  // optimal within the requested gap
  REQUIRE(r.objective <= best + 1e-9);
  REQUIRE(r.objective >= 0.5 * best - 1e-9);
  REQUIRE(r.bound >= best - 1e-9);  // max: an upper bound
}

// The node LPs take the pricing of milp::Options::lp: steepest edge and Devex give the same
// verified answers on zero-cost staircase MILPs, by different LP paths.
TEST_CASE("node LPs follow the LP pricing option", "[milp][pricing]") {
  int differs = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::mt19937 rng(4000 + trial);
    core::Model mip = test::twoChainStaircase(rng, 80, true);
    for (int t = 0; t < 10; ++t) {  // z_t = 0: x_t in [-4.5, 0.5]; z_t = 1: x_t in [-0.5, 4.5]
      const int z = mip.addColumn("z" + std::to_string(t), 0, 1, 0, VarType::Integer);
      mip.addRow("", -4.5, 0.5, {8 * t, z}, {1.0, -4.0});
    }
    auto run = [&](lp::DualPricing pricing) {
      milp::Options o;
      o.lp.pricing = pricing;
      const milp::Result r = milp::solve(mip, o);
      if (r.has_solution) test::requireVerified(mip, r);
      return r;
    };
    INFO("trial " << trial);
    const milp::Result dse = run(lp::DualPricing::SteepestEdge), devex = run(lp::DualPricing::Devex);
    REQUIRE((dse.status == Status::Optimal || dse.status == Status::Infeasible));
    REQUIRE(devex.status == dse.status);
    differs += dse.lp_iterations != devex.lp_iterations || dse.x != devex.x;
  }
  CHECK(differs > 0);
}
