// SOS-1 and SOS-2 handled natively: hand-made sets checked against enumeration of their
// supports (brute_force_milp.hpp), members with negative lower bounds and members that cannot
// be zero, and the SCIP SOS instances of ../shared/data/sos/ against OPTIMA.txt.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "brute_force_milp.hpp"
#include "core/lp_format_reader.hpp"
#include "core/model.hpp"
#include "core/mps.hpp"
#include "milp/incumbent_check.hpp"
#include "milp/solver.hpp"

using namespace discern;
using core::kInf;
using core::Status;

namespace {

void requireVerified(const core::Model& m, const milp::Result& r) {
  REQUIRE(r.has_solution);
  const milp::IncumbentCheck c = milp::checkIncumbent(m, r.x);
  INFO(c.message);
  REQUIRE(c.ok);
}

void requireMatchesEnumeration(const core::Model& m) {
  const testing::BruteForce ref = testing::bruteForceMilp(m);
  for (auto rule : {milp::BranchingRule::MostFractional, milp::BranchingRule::Reliability}) {
    milp::Options o;
    o.branching = rule;
    const milp::Result r = milp::solve(m, o);
    if (!ref.feasible) {
      REQUIRE(r.status == Status::Infeasible);
      continue;
    }
    REQUIRE(r.status == Status::Optimal);
    requireVerified(m, r);
    REQUIRE(r.objective == Approx(ref.objective).margin(1e-6));
  }
}

std::string sosFile(const std::string& name) { return std::string(DISCERN_DATA_DIR) + "/sos/" + name; }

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
  // mode selectors a_k in {0,1}, slacks s_k >= 0, SOS1 {a_k, s_k}: when a_k = 1, row k holds
  // exactly (s_k = 0). Rows: x - y + s_0 >= 1 ... choose at least 2 of 3 modes.
  core::Model m;
  const int x = m.addColumn("x", -5, 5, 1);
  const int y = m.addColumn("y", -5, 5, 2);
  int a[3], s[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = m.addColumn("a" + std::to_string(k), 0, 1, 0, core::VarType::Integer);
    s[k] = m.addColumn("s" + std::to_string(k), 0, 20, 0);
  }
  m.addRow("m0", 1, kInf, {x, y, s[0]}, {1, -1, 1});    // x - y >= 1   (if a0)
  m.addRow("m1", 2, kInf, {x, y, s[1]}, {1, 1, 1});     // x + y >= 2   (if a1)
  m.addRow("m2", 3, kInf, {y, s[2]}, {1, 1});           // y >= 3       (if a2)
  m.addRow("two", 2, kInf, {a[0], a[1], a[2]}, {1, 1, 1});
  for (int k = 0; k < 3; ++k) m.addSos(core::SosType::One, "p" + std::to_string(k), {a[k], s[k]}, {1, 2});
  requireMatchesEnumeration(m);
  SECTION("feasibility mode finds a verified point") {
    milp::Options o;
    o.feasibility_mode = true;
    const milp::Result r = milp::solve(m, o);
    REQUIRE(r.status == Status::Feasible);
    requireVerified(m, r);
  }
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

TEST_CASE("SCIP SOS instances (MPS): sos1a, sos2a", "[milp][sos]") {
  struct Case { const char* file; double optimum; };
  for (Case c : {Case{"sos1a.mps", 0.72}, Case{"sos2a.mps", 0.1}}) {
    INFO(c.file);
    const core::Model m = core::readMps(sosFile(c.file));
    REQUIRE_FALSE(m.sosSets().empty());
    const milp::Result r = milp::solve(m);
    REQUIRE(r.status == Status::Optimal);
    requireVerified(m, r);
    REQUIRE(r.objective == Approx(c.optimum).epsilon(1e-6));
  }
}

namespace {
struct LpCase {
  const char* file;
  double optimum;
};
void solveLpCase(LpCase c) {
  INFO(c.file);
  const core::Model m = core::readLp(sosFile(c.file));
  REQUIRE_FALSE(m.sosSets().empty());
  milp::Options o;
  o.time_limit = 60;  // a guard; each takes a few seconds at most
  const milp::Result r = milp::solve(m, o);
  INFO("nodes " << r.nodes << " seconds " << r.seconds);
  REQUIRE(r.status == Status::Optimal);
  requireVerified(m, r);
  REQUIRE(r.objective == Approx(c.optimum).epsilon(1e-6));
}
}  // namespace

TEST_CASE("SCIP SOS instances (LP format): findRoot, pcu_0.1, pcu_0.01", "[milp][sos]") {
  for (LpCase c : {LpCase{"findRoot.lp", 1.0}, LpCase{"pcu_0.1.lp", 0.185145653},
                   LpCase{"pcu_0.01.lp", 0.167527525}})
    solveLpCase(c);
}

// 32 SOS-1 pairs {x free, z binary}: about 1e5 nodes, a few seconds.
TEST_CASE("SCIP SOS instance sparse2.lp (32 SOS-1 pairs)", "[milp][sos]") {
  solveLpCase({"sparse2.lp", 26.0});
}

TEST_CASE("SOS-1 pairs: an infeasible switching system, LP relaxation feasible", "[milp][sos]") {
  // all three modes required: x - y >= 1, x + y <= 2, y >= 3 cannot hold together
  core::Model m;
  const int x = m.addColumn("x", -10, 10, 0);
  const int y = m.addColumn("y", -10, 10, 0);
  int a[3], s[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = m.addColumn("a" + std::to_string(k), 0, 1, 0, core::VarType::Integer);
    s[k] = m.addColumn("s" + std::to_string(k), 0, 30, 0);
  }
  m.addRow("m0", 1, kInf, {x, y, s[0]}, {1, -1, 1});
  m.addRow("m1", -kInf, 2, {x, y, s[1]}, {1, 1, -1});
  m.addRow("m2", 3, kInf, {y, s[2]}, {1, 1});
  m.addRow("all", 2.5, kInf, {a[0], a[1], a[2]}, {1, 1, 1});
  for (int k = 0; k < 3; ++k) m.addSos(core::SosType::One, "p" + std::to_string(k), {a[k], s[k]}, {1, 2});
  REQUIRE(lp::solve(m).status == Status::Optimal);  // the relaxation is feasible
  REQUIRE_FALSE(testing::bruteForceMilp(m).feasible);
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
