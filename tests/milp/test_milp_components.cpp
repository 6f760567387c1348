// The pieces of the tree search on their own: incumbent check, SOS branching split, domain
// propagation (rows, SOS), pseudocost scores, node queue order.
#include <catch2/catch.hpp>

#include <vector>

#include "core/model.hpp"
#include "milp/domain_propagation.hpp"
#include "milp/incumbent_check.hpp"
#include "milp/node_queue.hpp"
#include "milp/pseudocosts.hpp"
#include "milp/sos_branching.hpp"

using namespace discern;
using core::kInf;

TEST_CASE("incumbent check: bounds, rows, integrality, SOS-1, SOS-2", "[milp]") {
  core::Model m;
  const int a = m.addColumn("a", 0, 1, 0, core::VarType::Integer);
  const int b = m.addColumn("b", 0, 5, 0);
  const int c = m.addColumn("c", -2, 5, 0);
  m.addRow("r", -kInf, 4, {a, b}, {1, 1});
  m.addSos(core::SosType::One, "s1", {a, c}, {1, 2});
  m.addSos(core::SosType::Two, "s2", {a, b, c}, {1, 2, 3});
  CHECK(milp::checkIncumbent(m, std::vector<double>{0, 3, 0}).ok);
  CHECK_FALSE(milp::checkIncumbent(m, std::vector<double>{0, 4.1, 0}).ok);       // row
  CHECK_FALSE(milp::checkIncumbent(m, std::vector<double>{0.5, 1, 0}).ok);       // integrality
  CHECK_FALSE(milp::checkIncumbent(m, std::vector<double>{1, 0, -1}).ok);        // SOS-1 {a, c}
  CHECK_FALSE(milp::checkIncumbent(m, std::vector<double>{0, 0, -2.5}).ok);      // bound
  CHECK(milp::checkIncumbent(m, std::vector<double>{0, 1, 2}).ok);               // SOS-2 adjacent b, c
  const auto r = milp::checkIncumbent(m, std::vector<double>{1, 0, 0});
  CHECK(r.ok);
  // SOS-2 non-adjacent: a and c nonzero (and SOS-1 too)
  const auto bad = milp::checkIncumbent(m, std::vector<double>{1, 0, 1});
  CHECK_FALSE(bad.ok);
  CHECK(bad.violated_sos >= 0);
}

TEST_CASE("SOS branching splits at the weighted centre", "[milp]") {
  core::Model m;
  for (int j = 0; j < 5; ++j) m.addColumn("x" + std::to_string(j), 0, 1, 0);
  m.addSos(core::SosType::One, "s", {0, 1, 2, 3, 4}, {1, 2, 3, 4, 5});
  const auto sets = milp::buildSosViews(m);
  SECTION("SOS-1: x = (0.5, 0, 0, 0, 0.5): centre 3, both children cut x off") {
    const std::vector<double> x = {0.5, 0, 0, 0, 0.5};
    const milp::SosBranch b = milp::selectSosBranch(sets, x, 1e-9);
    REQUIRE(b.set == 0);
    REQUIRE(b.split == 2);
    REQUIRE(b.left_zero == std::vector<int>{3, 4});
    REQUIRE(b.right_zero == std::vector<int>{0, 1, 2});
  }
  SECTION("a satisfied set is not branched on") {
    const std::vector<double> x = {0, 0, 0.7, 0, 0};
    REQUIRE(milp::selectSosBranch(sets, x, 1e-9).set == -1);
  }
  SECTION("SOS-2: x_r stays free in both children") {
    core::Model m2;
    for (int j = 0; j < 5; ++j) m2.addColumn("x" + std::to_string(j), 0, 1, 0);
    m2.addSos(core::SosType::Two, "s", {0, 1, 2, 3, 4}, {1, 2, 3, 4, 5});
    const auto s2 = milp::buildSosViews(m2);
    const std::vector<double> x = {0.5, 0, 0, 0, 0.5};
    const milp::SosBranch b = milp::selectSosBranch(s2, x, 1e-9);
    REQUIRE(b.set == 0);
    REQUIRE(b.split == 2);
    REQUIRE(b.left_zero == std::vector<int>{3, 4});
    REQUIRE(b.right_zero == std::vector<int>{0, 1});
    const std::vector<double> adjacent = {0, 0.3, 0.7, 0, 0};
    REQUIRE(milp::selectSosBranch(s2, adjacent, 1e-9).set == -1);
  }
  SECTION("two-member SOS-1 {a, s}: a = 0 | s = 0") {
    core::Model m3;
    m3.addColumn("a", 0, 1, 0);
    m3.addColumn("s", 0, 10, 0);
    m3.addSos(core::SosType::One, "p", {0, 1}, {1, 2});
    const auto s3 = milp::buildSosViews(m3);
    const milp::SosBranch b = milp::selectSosBranch(s3, std::vector<double>{0.4, 3}, 1e-9);
    REQUIRE(b.left_zero == std::vector<int>{1});
    REQUIRE(b.right_zero == std::vector<int>{0});
  }
}

TEST_CASE("domain propagation: activity bounds, integer rounding, SOS fixing", "[milp]") {
  core::Model m;
  const int x = m.addColumn("x", 0, 10, 0, core::VarType::Integer);
  const int y = m.addColumn("y", 0, 10, 0);
  const int z = m.addColumn("z", -3, 3, 0);
  m.addRow("r1", -kInf, 7.5, {x, y}, {2, 1});   // 2x + y <= 7.5
  m.addRow("r2", 2, kInf, {x, y}, {1, 1});      // x + y >= 2
  m.addSos(core::SosType::One, "s", {y, z}, {1, 2});
  milp::Options o;
  milp::DomainPropagator p(m, o);
  std::vector<double> lo = m.colLower(), up = m.colUpper();
  std::vector<int> changed;
  REQUIRE(p.propagate(lo, up, {}, true, changed) == milp::DomainPropagator::Outcome::Feasible);
  CHECK(up[x] == 3);           // floor(7.5 / 2)
  CHECK(up[y] == Approx(7.5));
  SECTION("y forced positive fixes z to zero") {
    lo[y] = 1.0;
    const int seed[] = {y};
    REQUIRE(p.propagate(lo, up, seed, false, changed) == milp::DomainPropagator::Outcome::Feasible);
    CHECK(lo[z] == 0.0);
    CHECK(up[z] == 0.0);
    CHECK(up[x] == 3);  // 2x <= 6.5
  }
  SECTION("x fixed to 0 forces y >= 2, which fixes z") {
    up[x] = 0;
    const int seed[] = {x};
    REQUIRE(p.propagate(lo, up, seed, false, changed) == milp::DomainPropagator::Outcome::Feasible);
    CHECK(lo[y] == Approx(2));
    CHECK(up[z] == 0.0);
  }
  SECTION("y and z both forced nonzero: SOS infeasible") {
    lo[y] = 1.0;
    lo[z] = 1.0;
    const int seed[] = {y, z};
    REQUIRE(p.propagate(lo, up, seed, false, changed) == milp::DomainPropagator::Outcome::InfeasibleSos);
  }
  SECTION("row infeasible") {
    lo[x] = 3;
    lo[y] = 2;
    const int seed[] = {x, y};
    REQUIRE(p.propagate(lo, up, seed, false, changed) == milp::DomainPropagator::Outcome::Infeasible);
  }
}

TEST_CASE("pseudocosts and the node queue", "[milp]") {
  milp::Pseudocosts pc(3, 1.0, 0.01);
  CHECK(pc.value(0, true) == 1.0);  // nothing observed: 1
  pc.update(0, true, 4.0);
  pc.update(0, false, 2.0);
  pc.update(1, true, 2.0);
  CHECK(pc.value(0, true) == 4.0);
  CHECK(pc.value(2, true) == 3.0);  // average of the observed
  CHECK(pc.score(0, 0.5) == Approx(2.0 * 1.0));
  // conflicts decide between columns of the same gains (2 has 0's pseudocosts), and only there
  pc.update(2, true, 4.0);
  pc.update(2, false, 2.0);
  for (int k = 0; k < 3; ++k) {
    pc.addConflict(2, true);
    pc.addConflict(2, false);
    pc.addConflict(1, true);
    pc.addConflict(1, false);
  }
  CHECK(pc.score(2, 0.5) > pc.score(0, 0.5));
  CHECK(pc.score(2, 0.5) == Approx(pc.score(0, 0.5)).epsilon(1e-5));
  CHECK(pc.score(1, 0.5) < pc.score(0, 0.5));  // (0.5 * 2) * (0.5 * 2) = 1 < 2

  CHECK_FALSE(pc.reliable(0, 2));
  milp::NodeQueue q;
  for (double b : {3.0, 1.0, 2.0, 1.0}) {
    milp::Node n;
    n.bound = b;
    n.depth = static_cast<int>(b * 10) + static_cast<int>(q.size());
    q.push(n);
  }
  CHECK(q.bestBound() == 1.0);
  const milp::Node first = q.pop();
  CHECK(first.bound == 1.0);
  CHECK(first.depth == 13);  // ties: deeper first
  CHECK(q.pop().bound == 1.0);
  CHECK(q.pop().bound == 2.0);
  CHECK(q.pop().bound == 3.0);
  CHECK(q.empty());
}

#include <random>

#include "lp/solver.hpp"
#include "milp/coefficient_tightening.hpp"
#include "milp/cover_cuts.hpp"

namespace {
// all 0/1 points of n columns
bool rowsHold(const core::Model& m, const std::vector<double>& x) {
  std::vector<double> act(m.numRows(), 0.0);
  m.matrix().multiplyAdd(x, act);
  for (int i = 0; i < m.numRows(); ++i)
    if (act[i] < m.rowLower()[i] - 1e-9 || act[i] > m.rowUpper()[i] + 1e-9) return false;
  return true;
}
}  // namespace

TEST_CASE("cover cuts are valid for every 0/1 point and cut the LP point off", "[milp]") {
  std::mt19937 rng(3);
  int cuts_seen = 0;
  for (int t = 0; t < 60; ++t) {
    core::Model m;
    const int n = 6;
    std::vector<int> cols;
    std::vector<double> w;
    for (int j = 0; j < n; ++j) {
      cols.push_back(m.addColumn("x" + std::to_string(j), 0, 1, 0, core::VarType::Integer));
      const int a = std::uniform_int_distribution<int>(-6, 9)(rng);
      w.push_back(a == 0 ? 1 : a);
    }
    m.addRow("k", -kInf, std::uniform_int_distribution<int>(3, 12)(rng), cols, w);
    std::vector<double> x(n);
    for (double& v : x) v = std::uniform_int_distribution<int>(0, 4)(rng) / 4.0;
    milp::CoverSeparator sep(m);
    std::vector<milp::Cut> cuts;
    sep.separate(x, m.colLower(), m.colUpper(), 1e-6, 10, cuts);
    for (const milp::Cut& c : cuts) {
      ++cuts_seen;
      double lhs = 0;
      for (std::size_t k = 0; k < c.cols.size(); ++k) lhs += c.values[k] * x[c.cols[k]];
      CHECK(lhs > c.upper + 1e-6);  // violated by x
      for (int mask = 0; mask < (1 << n); ++mask) {
        std::vector<double> p(n);
        for (int j = 0; j < n; ++j) p[j] = mask >> j & 1;
        if (!rowsHold(m, p)) continue;
        double v = 0;
        for (std::size_t k = 0; k < c.cols.size(); ++k) v += c.values[k] * p[c.cols[k]];
        REQUIRE(v <= c.upper + 1e-9);  // valid for every feasible 0/1 point
      }
    }
  }
  CHECK(cuts_seen >= 10);
}

TEST_CASE("coefficient tightening keeps the 0/1 points and tightens the LP", "[milp]") {
  std::mt19937 rng(11);
  int changed_total = 0;
  for (int t = 0; t < 60; ++t) {
    core::Model m;
    m.setSense(core::ObjectiveSense::Maximize);
    const int n = 5;
    for (int j = 0; j < n; ++j)
      m.addColumn("x" + std::to_string(j), 0, 1, std::uniform_int_distribution<int>(1, 5)(rng), core::VarType::Integer);
    m.addColumn("y", 0, 2, 1);  // a continuous column in the rows
    for (int i = 0; i < 2; ++i) {
      std::vector<int> cols;
      std::vector<double> w;
      for (int j = 0; j <= n; ++j) {
        cols.push_back(j);
        w.push_back(std::uniform_int_distribution<int>(-8, 8)(rng));
      }
      if (i == 0) m.addRow("le", -kInf, std::uniform_int_distribution<int>(0, 8)(rng), cols, w);
      else m.addRow("ge", std::uniform_int_distribution<int>(-8, 0)(rng), kInf, cols, w);
    }
    int changed = 0;
    const core::Model tight = milp::tightenCoefficients(m, changed);
    changed_total += changed;
    for (int mask = 0; mask < (1 << n); ++mask)
      for (double y : {0.0, 0.5, 1.0, 1.5, 2.0}) {
        std::vector<double> p(n + 1);
        for (int j = 0; j < n; ++j) p[j] = mask >> j & 1;
        p[n] = y;
        REQUIRE(rowsHold(m, p) == rowsHold(tight, p));
      }
    const lp::Result a = lp::solve(m), b = lp::solve(tight);
    if (a.status == core::Status::Optimal && b.status == core::Status::Optimal)
      CHECK(b.objective <= a.objective + 1e-7);  // max: the tightened relaxation is smaller
  }
  CHECK(changed_total >= 5);
}
