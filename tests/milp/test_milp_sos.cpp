// SOS-1 and SOS-2 handled natively: hand-made sets checked against enumeration of their
// supports (brute_force_milp.hpp), members with negative lower bounds and members that cannot
// be zero, and the SCIP SOS instances of the shared sos/ set against its OPTIMA.txt.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "brute_force_milp.hpp"
#include "core/lp_format_reader.hpp"
#include "core/model.hpp"
#include "core/mps.hpp"
#include "milp/branch_and_bound.hpp"
#include "tests/support/milp_checks.hpp"
#include "tests/support/test_data.hpp"

using namespace discern;
using core::kInf;
using core::Status;

namespace {

void requireMatchesEnumeration(const core::Model& m) {
  const test::BruteForce ref = test::bruteForceMilp(m);
  for (auto rule : {milp::BranchingRule::MostFractional, milp::BranchingRule::Reliability}) {
    milp::Options o;
    o.branching = rule;
    test::requireAgreesWithEnumeration(m, milp::solve(m, o), ref.feasible, ref.objective);
  }
}

/// Columns x, y in [-box, box] with costs (cx, cy) and three modes k: a selector a_k in {0, 1}
/// and a slack s_k in [0, slack_max] in an SOS-1 set {a_k, s_k}, so that where a_k = 1 the
/// slack is 0 and mode row k (added by the test, with s_k in it) holds as written.
struct ModePairs {
  core::Model m;
  int x, y, a[3], s[3];
};
ModePairs modePairs(double box, double cx, double cy, double slack_max) {
  ModePairs p;
  p.x = p.m.addColumn("x", -box, box, cx);
  p.y = p.m.addColumn("y", -box, box, cy);
  for (int k = 0; k < 3; ++k) {
    p.a[k] = p.m.addColumn("a" + std::to_string(k), 0, 1, 0, core::VarType::Integer);
    p.s[k] = p.m.addColumn("s" + std::to_string(k), 0, slack_max, 0);
  }
  for (int k = 0; k < 3; ++k)
    p.m.addSos(core::SosType::One, "p" + std::to_string(k), {p.a[k], p.s[k]}, {1, 2});
  return p;
}

}  // namespace

TEST_CASE("SOS-1: the LP puts mass on two members; enumeration decides", "[milp][sos]") {
  // max 2x0 + 3x1 + 2.5x2,  x0 + x1 + x2 <= 2,  x1 <= 1.2, each in [0, 1.5]; SOS1 {x0, x1, x2}
  core::Model m;
  m.setSense(core::ObjectiveSense::Maximize);
  const int a = m.addColumn("x0", 0, 1.5, 2);
  const int b = m.addColumn("x1", 0, 1.2, 3);
  const int c = m.addColumn("x2", 0, 1.5, 2.5);
  m.addRow("sum", -kInf, 2, {a, b, c}, {1, 1, 1});
  m.addSos(core::SosType::One, "s", {a, b, c}, {1, 2, 3});
  requireMatchesEnumeration(m);
  const milp::Result r = milp::solve(m);
  REQUIRE(r.objective == Approx(3.75));  // x2 = 1.5
  REQUIRE(r.pruned_sos + r.pruned_infeasible + r.pruned_bound + r.pruned_feasible >= 2);
}

TEST_CASE("SOS-1 with negative lower bounds: fixing to zero, not to a bound", "[milp][sos]") {
  // min x0 + x1 - x2 with x0 in [-3, 2], x1 in [-1, 4], x2 in [-2, 5]; x0 + x1 + x2 >= -1.5
  core::Model m;
  const int a = m.addColumn("x0", -3, 2, 1);
  const int b = m.addColumn("x1", -1, 4, 1);
  const int c = m.addColumn("x2", -2, 5, -1);
  m.addRow("r", -1.5, kInf, {a, b, c}, {1, 1, 1});
  m.addRow("q", -kInf, 3, {a, c}, {-1, 1});
  m.addSos(core::SosType::One, "s", {a, b, c}, {1, 2, 3});
  requireMatchesEnumeration(m);
}

TEST_CASE("SOS-1 with a member that cannot be zero forces the others to zero", "[milp][sos]") {
  core::Model m;
  m.setSense(core::ObjectiveSense::Maximize);
  const int a = m.addColumn("a", 0.5, 1, 1);   // a > 0 always
  const int b = m.addColumn("b", 0, 3, 5);
  const int c = m.addColumn("c", 0, 3, 4);
  m.addRow("r", -kInf, 4, {a, b, c}, {1, 1, 1});
  m.addSos(core::SosType::One, "s", {a, b, c}, {1, 2, 3});
  const milp::Result r = milp::solve(m);
  REQUIRE(r.status == Status::Optimal);
  REQUIRE(r.objective == Approx(1.0));
  REQUIRE(r.x[b] == 0.0);
  REQUIRE(r.x[c] == 0.0);
  requireMatchesEnumeration(m);
  SECTION("two such members: infeasible, though the LP is feasible") {
    m.setColumnBounds(b, 0.1, 3);
    const milp::Result r2 = milp::solve(m);
    REQUIRE(r2.status == Status::Infeasible);
    REQUIRE(r2.pruned_sos + r2.pruned_propagation >= 1);
  }
}

TEST_CASE("two-member SOS-1 pairs (a, s) with binaries: indicator-like switching", "[milp][sos]") {
  // Modes: x - y >= 1, x + y >= 2, y >= 3; at least 2 of the 3 hold.
  ModePairs p = modePairs(5, 1, 2, 20);
  const int x = p.x, y = p.y;
  core::Model& m = p.m;
  m.addRow("m0", 1, kInf, {x, y, p.s[0]}, {1, -1, 1});  // x - y >= 1   (if a0)
  m.addRow("m1", 2, kInf, {x, y, p.s[1]}, {1, 1, 1});   // x + y >= 2   (if a1)
  m.addRow("m2", 3, kInf, {y, p.s[2]}, {1, 1});         // y >= 3       (if a2)
  m.addRow("two", 2, kInf, {p.a[0], p.a[1], p.a[2]}, {1, 1, 1});
  requireMatchesEnumeration(m);
  SECTION("feasibility mode finds a verified point") { test::requireFeasibilityModePoint(m); }
}

TEST_CASE("SOS-2: piecewise-linear approximation, enumeration decides", "[milp][sos]") {
  // f on breakpoints t = 0..4 with values (0, 3, 1, 4, 2): x = sum t_k l_k, f = sum f_k l_k,
  // sum l_k = 1, SOS2 {l_k}; min f - 0.8 x subject to x >= 1.3, x <= 3.6.
  const double fv[5] = {0, 3, 1, 4, 2};
  core::Model m;
  std::vector<int> l;
  for (int k = 0; k < 5; ++k) l.push_back(m.addColumn("l" + std::to_string(k), 0, 1, fv[k] - 0.8 * k));
  std::vector<double> ones(5, 1.0), t = {0, 1, 2, 3, 4};
  m.addRow("convex", 1, 1, l, ones);
  m.addRow("xlo", 1.3, 3.6, l, t);
  m.addSos(core::SosType::Two, "f", l, {0, 1, 2, 3, 4});
  requireMatchesEnumeration(m);
  const milp::Result r = milp::solve(m);
  REQUIRE(r.status == Status::Optimal);
  // at x = 2: f = 1, value 1 - 1.6 = -0.6
  REQUIRE(r.objective == Approx(-0.6));
}

namespace {

/// A SCIP SOS instance of the shared set (MPS or LP format by its suffix) solved to the optimum
/// of sos/OPTIMA.txt, with a verified point.
void solveSosInstance(const std::string& file) {
  const core::Model m = file.ends_with(".lp") ? core::readLp(test::sosFile(file))
                                              : core::readMps(test::sosFile(file));
  REQUIRE_FALSE(m.sosSets().empty());
  milp::Options o;
  o.time_limit = 60;  // a guard; each takes a few seconds at most
  test::checkSolveAtReference(file, m, o, test::sosOptima().at(file));
}

}  // namespace

TEST_CASE("SCIP SOS instances (MPS): sos1a, sos2a", "[milp][sos][sos-data]") {
  for (const char* file : {"sos1a.mps", "sos2a.mps"}) solveSosInstance(file);
}

TEST_CASE("SCIP SOS instances (LP format): findRoot, pcu_0.1, pcu_0.01", "[milp][sos][sos-data]") {
  for (const char* file : {"findRoot.lp", "pcu_0.1.lp", "pcu_0.01.lp"}) solveSosInstance(file);
}

// 32 SOS-1 pairs {x free, z binary}: about 1e5 nodes, a few seconds.
TEST_CASE("SCIP SOS instance sparse2.lp (32 SOS-1 pairs)", "[milp][sos][sos-data]") {
  solveSosInstance("sparse2.lp");
}

TEST_CASE("SOS-1 pairs: an infeasible switching system, LP relaxation feasible", "[milp][sos]") {
  // All three modes required: x - y >= 1, x + y <= 2, y >= 3 cannot hold together.
  ModePairs p = modePairs(10, 0, 0, 30);
  const int x = p.x, y = p.y;
  core::Model& m = p.m;
  m.addRow("m0", 1, kInf, {x, y, p.s[0]}, {1, -1, 1});
  m.addRow("m1", -kInf, 2, {x, y, p.s[1]}, {1, 1, -1});
  m.addRow("m2", 3, kInf, {y, p.s[2]}, {1, 1});
  m.addRow("all", 2.5, kInf, {p.a[0], p.a[1], p.a[2]}, {1, 1, 1});
  REQUIRE(lp::solve(m).status == Status::Optimal);  // the relaxation is feasible
  REQUIRE_FALSE(test::bruteForceMilp(m).feasible);
  for (int k : {0, 2}) {
    milp::Options o;
    o.feasibility_mode = true;
    o.sos_strong_candidates = k;
    const milp::Result r = milp::solve(m, o);
    REQUIRE(r.status == Status::Infeasible);
    REQUIRE_FALSE(r.has_solution);
    REQUIRE(r.open_nodes == 0);
    REQUIRE(r.nodes >= 1);
    REQUIRE(r.pruned_infeasible + r.pruned_propagation + r.pruned_sos >= 1);
  }
}
