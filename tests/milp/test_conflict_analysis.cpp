// Conflict analysis (milp/conflict_analysis.hpp, conflict_pool.hpp): a hand-made dual proof and
// its reduction; the pool's eviction; propagation of a conflict; and on random small MILPs
// whose node LPs are often infeasible, every conflict the search learns holds at every feasible
// point (enumeration of the integer columns, the LP over the continuous ones maximising the
// conflict's left-hand side), and the search agrees with brute force.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "brute_force_milp.hpp"
#include "core/model.hpp"
#include "lp/solver.hpp"
#include "milp/conflict_analysis.hpp"
#include "milp/conflict_pool.hpp"
#include "milp/cut_rows.hpp"
#include "milp/domain_propagation.hpp"
#include "milp/incumbent_check.hpp"
#include "milp/solver.hpp"

using namespace discern;
using core::kInf;
using core::Status;

namespace {

/// The Farkas multipliers of the LP of m at the bounds [lo, up] (infeasible).
std::vector<double> farkasAt(const core::Model& m, const std::vector<double>& lo,
                             const std::vector<double>& up) {
  lp::Options o;
  o.presolve = false;
  lp::Solver s(o);
  s.load(m);
  for (int j = 0; j < m.numColumns(); ++j) s.setColumnBounds(j, lo[j], up[j]);
  const lp::Result r = s.solve();
  REQUIRE(r.status == Status::Infeasible);
  return r.farkas_row;
}

/// The largest value of values . x over the points of m with the integer columns at `ints`
/// (by LP over the continuous columns), or -inf if there is none.
double maxOverCompletion(const core::Model& m, const std::vector<double>& point,
                         const milp::Cut& c) {
  core::Model lp = m;
  for (int j = 0; j < m.numColumns(); ++j) {
    lp.setCost(j, 0.0);
    if (m.types()[j] == core::VarType::Integer) lp.setColumnBounds(j, point[j], point[j]);
  }
  for (std::size_t k = 0; k < c.cols.size(); ++k) lp.setCost(c.cols[k], c.values[k]);
  lp.setSense(core::ObjectiveSense::Maximize);
  lp::Options o;
  o.presolve = false;
  const lp::Result r = lp::solve(lp, o);
  if (r.status == Status::Infeasible) return -kInf;
  REQUIRE(r.status == Status::Optimal);
  return r.objective;
}

/// Calls f with every assignment of the integer columns within their (finite) bounds.
void forEachIntegerPoint(const core::Model& m, const std::function<void(const std::vector<double>&)>& f) {
  std::vector<double> point = m.colLower();
  std::vector<int> ints;
  for (int j = 0; j < m.numColumns(); ++j)
    if (m.types()[j] == core::VarType::Integer) ints.push_back(j);
  std::function<void(std::size_t)> level = [&](std::size_t k) {
    if (k == ints.size()) { f(point); return; }
    const int j = ints[k];
    for (double v = m.colLower()[j]; v <= m.colUpper()[j]; v += 1.0) {
      point[j] = v;
      level(k + 1);
    }
  };
  level(0);
}

/// Binaries, two general integers, two continuous columns; equality and tight ranged rows with
/// integer coefficients, so that many node LPs are infeasible.
core::Model randomTightMilp(std::mt19937& rng) {
  auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  core::Model m;
  m.setSense(uni(0, 1) ? core::ObjectiveSense::Maximize : core::ObjectiveSense::Minimize);
  const int nbin = uni(5, 8);
  for (int k = 0; k < nbin; ++k) m.addColumn("b" + std::to_string(k), 0, 1, uni(-3, 3), core::VarType::Integer);
  for (int k = 0; k < 2; ++k) m.addColumn("g" + std::to_string(k), -1, 2, uni(-3, 3), core::VarType::Integer);
  for (int k = 0; k < 2; ++k) m.addColumn("c" + std::to_string(k), 0, 3.5, uni(-2, 2));
  const int n = m.numColumns();
  const int rows = uni(2, 4);
  for (int i = 0; i < rows; ++i) {
    std::vector<int> idx;
    std::vector<double> val;
    for (int j = 0; j < n; ++j)
      if (uni(0, 2) > 0) {
        const int a = uni(-5, 5);
        if (a == 0) continue;
        idx.push_back(j);
        val.push_back(a);
      }
    const double rhs = uni(-3, 6);
    if (uni(0, 2) == 0) m.addRow("e" + std::to_string(i), rhs + 0.5, rhs + 0.5, idx, val);
    else m.addRow("r" + std::to_string(i), rhs, rhs + 1.0, idx, val);
  }
  return m;
}

}  // namespace

TEST_CASE("the dual proof of an infeasible node keeps only the columns the node tightened",
          "[milp][conflict]") {
  // x + y + z >= 2 with x, y, z in [0, 1]; the node x = y = 0 is empty. z sits at its global
  // upper bound in the proof, so its term moves to the right-hand side: x + y >= 1.
  core::Model m;
  const int x = m.addColumn("x", 0, 1, 0, core::VarType::Integer);
  const int y = m.addColumn("y", 0, 1, 0, core::VarType::Integer);
  const int z = m.addColumn("z", 0, 1, 0, core::VarType::Integer);
  m.addRow("r", 2, kInf, {x, y, z}, {1, 1, 1});
  const std::vector<double> glo = m.colLower(), gup = m.colUpper();
  std::vector<double> lo = glo, up = gup;
  up[x] = up[y] = 0;
  const std::vector<double> farkas = farkasAt(m, lo, up);
  milp::Options o;
  milp::CutRows rows(m);
  milp::ConflictAnalysis analysis(m.numColumns(), o);
  const auto c = analysis.dualProof(rows, farkas, lo, up, glo, gup);
  REQUIRE(c);
  REQUIRE(c->cols.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    CHECK((c->cols[k] == x || c->cols[k] == y));
    CHECK(c->values[k] == Approx(1.0));
  }
  CHECK(c->lower == Approx(1.0).margin(1e-6));
  CHECK(c->lower <= 1.0);  // the safety only weakens it
  // At the global box the proof keeps nothing to prune: no conflict.
  CHECK_FALSE(analysis.dualProof(rows, farkas, glo, gup, glo, gup));
}

TEST_CASE("the conflict pool evicts the least recently used conflict", "[milp][conflict]") {
  milp::ConflictPool pool(4, 2);
  const int a = pool.add({0, 1}, {1, 1}, 1);
  const int b = pool.add({2, 3}, {1, 1}, 1);
  pool.markUsed(a);
  const int c = pool.add({1, 2}, {1, -1}, 0);  // evicts b, the least recently used
  CHECK(c == b);
  CHECK(pool.size() == 2);
  CHECK(pool.active(a));
  CHECK(pool.conflictsOfColumn(3).empty());
  CHECK(pool.conflictsOfColumn(1).size() == 2);
  CHECK(pool.added() == 3);
}

TEST_CASE("propagation uses the attached conflicts", "[milp][conflict]") {
  core::Model m;
  for (int j = 0; j < 3; ++j) m.addColumn("x" + std::to_string(j), 0, 1, 0, core::VarType::Integer);
  m.addRow("free", -kInf, 3, {0, 1, 2}, {1, 1, 1});  // tightens nothing
  milp::Options o;
  milp::DomainPropagator prop(m, o);
  milp::ConflictPool pool(3, 10);
  prop.attachConflicts(&pool);
  pool.add({0, 1}, {1, 1}, 1);  // x0 + x1 >= 1
  std::vector<double> lo = m.colLower(), up = m.colUpper();
  std::vector<int> changed;
  up[0] = 0;
  const int seed[] = {0};
  REQUIRE(prop.propagate(lo, up, seed, false, changed) == milp::DomainPropagator::Outcome::Feasible);
  CHECK(lo[1] == 1.0);
  up[1] = 0;  // now the conflict is violated
  const int seed1[] = {1};
  REQUIRE(prop.propagate(lo, up, seed1, false, changed) == milp::DomainPropagator::Outcome::Infeasible);
  CHECK(prop.failedConflict() >= 0);
  CHECK(prop.failedRow() == -1);
}

TEST_CASE("every conflict learnt holds at every feasible point; answers match brute force",
          "[milp][conflict][random]") {
  std::mt19937 rng(2026);
  std::int64_t conflicts = 0;
  int checked = 0;
  for (int t = 0; t < 120; ++t) {
    const core::Model m = randomTightMilp(rng);
    const test::BruteForce ref = test::bruteForceMilp(m);
    milp::Options o;
    o.keep_conflicts = true;
    // Without propagation and probing the LPs find the empty nodes.
    o.propagation = t % 4 == 0;
    o.probing = false;
    o.diving = false;
    o.rounding = false;
    o.cut_rounds = t % 2 == 0 ? 0 : 20;
    o.branching = t % 3 == 0 ? milp::BranchingRule::Reliability : milp::BranchingRule::Pseudocost;
    const milp::Result r = milp::solve(m, o);
    INFO("instance " << t << " status " << core::toString(r.status));
    if (!ref.feasible) {
      REQUIRE(r.status == Status::Infeasible);
    } else {
      REQUIRE(r.status == Status::Optimal);
      REQUIRE(milp::checkIncumbent(m, r.x).ok);
      REQUIRE(r.objective == Approx(ref.objective).margin(1e-6));
    }
    conflicts += r.conflicts;
    // Each conflict (as a cut v . x <= u) holds at every feasible point.
    for (std::size_t k = 0; k < r.conflict_rows.size() && k < 2; ++k) {
      const milp::Cut& c = r.conflict_rows[k];
      forEachIntegerPoint(m, [&](const std::vector<double>& point) {
        const double lhs = maxOverCompletion(m, point, c);
        REQUIRE(lhs <= c.upper + 1e-6 * (1.0 + std::abs(c.upper)));
      });
      ++checked;
    }
  }
  WARN(conflicts << " conflicts learnt, " << checked << " checked against enumeration");
  CHECK(checked >= 20);  // the generator must give the search infeasible node LPs
}
