// Cutting planes must never cut off a feasible integer point. Gomory mixed-integer and c-MIR
// cuts of small random MILPs (integer and continuous columns) are checked against every
// integer assignment found by enumeration: with the integer columns fixed, the largest value of
// the cut's left-hand side over the remaining LP (solved independently) must not exceed its
// right-hand side. Two rounds are separated, the second from a tableau that contains the cuts
// of the first. On MIPLIB instances the root cuts must hold at an optimal point computed
// without cuts; the cut pool and the MIR formula are checked on hand-computed cases.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/mps.hpp"
#include "lp/solver.hpp"
#include "milp/branch_and_bound.hpp"
#include "milp/cut_pool.hpp"
#include "milp/cut_rows.hpp"
#include "milp/gomory_cuts.hpp"
#include "milp/mir_cuts.hpp"
#include "tests/support/milp_checks.hpp"
#include "tests/support/test_data.hpp"

using namespace discern;
using core::kInf;

namespace {

/// A random MILP: 2-4 integer columns in small boxes, 0-2 continuous columns in [0, 4] (or
/// with one infinite side), 2-4 rows with coefficients in [-6, 6] and mixed senses.
core::Model randomModel(std::mt19937& rng) {
  auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  auto real = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  core::Model m;
  const int ni = uni(2, 4), nc = uni(0, 2);
  for (int j = 0; j < ni; ++j) {
    const int l = uni(-2, 0);
    m.addColumn("i" + std::to_string(j), l, l + uni(1, 3), uni(-5, 5), core::VarType::Integer);
  }
  for (int j = 0; j < nc; ++j)
    m.addColumn("c" + std::to_string(j), 0.0, uni(0, 3) == 0 ? kInf : 4.0, real(-3, 3));
  const int n = ni + nc, rows = uni(2, 4);
  for (int i = 0; i < rows; ++i) {
    std::vector<int> idx;
    std::vector<double> val;
    for (int j = 0; j < n; ++j) {
      if (uni(0, 3) == 0) continue;
      idx.push_back(j);
      val.push_back(j < ni ? uni(-6, 6) : real(-4, 4));
    }
    if (idx.empty()) continue;
    const double rhs = real(-3, 8);
    switch (uni(0, 3)) {
      case 0: m.addRow("r" + std::to_string(i), rhs - real(0, 4), kInf, idx, val); break;
      case 1: m.addRow("r" + std::to_string(i), rhs, rhs, idx, val); break;
      default: m.addRow("r" + std::to_string(i), -kInf, rhs, idx, val); break;
    }
  }
  // keep the LP bounded: the continuous columns without an upper bound get a budget row
  std::vector<int> all;
  std::vector<double> ones;
  for (int j = ni; j < n; ++j) { all.push_back(j); ones.push_back(1.0); }
  if (!all.empty()) m.addRow("budget", -kInf, 6.0, all, ones);
  m.setSense(uni(0, 1) ? core::ObjectiveSense::Maximize : core::ObjectiveSense::Minimize);
  return m;
}

/// Every integer assignment in the box (integer columns of m).
void forEachIntegerPoint(const core::Model& m, const std::function<void(const std::vector<double>&)>& f) {
  std::vector<int> ints;
  for (int j = 0; j < m.numColumns(); ++j)
    if (m.types()[j] == core::VarType::Integer) ints.push_back(j);
  std::vector<double> v(m.numColumns(), 0.0);
  std::function<void(std::size_t)> rec = [&](std::size_t k) {
    if (k == ints.size()) { f(v); return; }
    const int j = ints[k];
    for (double a = m.colLower()[j]; a <= m.colUpper()[j]; a += 1.0) {
      v[j] = a;
      rec(k + 1);
    }
  };
  rec(0);
}

/// The largest violation of `cut` over the mixed-integer feasible points of m: for every
/// integer assignment, max cut.lhs over the LP of the continuous columns (an independent LP
/// solve with the cut as objective).
double worstViolation(const core::Model& m, const milp::Cut& cut, int& feasible_points) {
  core::Model q = m;
  for (int j = 0; j < q.numColumns(); ++j) q.setCost(j, 0.0);
  for (std::size_t k = 0; k < cut.cols.size(); ++k) q.setCost(cut.cols[k], cut.values[k]);
  q.setSense(core::ObjectiveSense::Maximize);
  lp::Options lo;
  lo.presolve = false;
  double worst = -kInf;
  feasible_points = 0;
  forEachIntegerPoint(m, [&](const std::vector<double>& v) {
    core::Model fixed = q;
    for (int j = 0; j < m.numColumns(); ++j)
      if (m.types()[j] == core::VarType::Integer) fixed.setColumnBounds(j, v[j], v[j]);
    const lp::Result r = lp::solve(fixed, lo);
    if (r.status == core::Status::Infeasible) return;
    REQUIRE(r.status == core::Status::Optimal);
    ++feasible_points;
    worst = std::max(worst, r.objective - cut.upper);
  });
  return worst;
}

}  // namespace

TEST_CASE("MIR formula on a hand-computed row", "[milp][cuts]") {
  // 2 x1 + 3 x2 - y <= 4.5, x integer in [0, 3], y in [0, 10]; delta 1, both at the lower bound:
  // f = 1/2; coefficients floor(2) + 0 = 2, floor(3) = 3, y: -1 / (1 - 1/2) = -2; rhs 4:
  //   2 x1 + 3 x2 - 2 y <= 4.
  core::Model m;
  m.addColumn("x1", 0, 3, 0, core::VarType::Integer);
  m.addColumn("x2", 0, 3, 0, core::VarType::Integer);
  m.addColumn("y", 0, 10, 0);
  m.addRow("r", -kInf, 4.5, {0, 1, 2}, {2.0, 3.0, -1.0});
  milp::CutRows rows(m);
  milp::Aggregation agg(3);
  REQUIRE(agg.addRow(rows, 0, 1.0, true));
  const std::vector<double> x{0.75, 1.0, 0.0}, lo = m.colLower(), up = m.colUpper();
  const std::vector<char> comp(3, 0);
  milp::MirOptions o;
  o.rhs_safety = 0.0;
  // the row's slack t = 4.5 - (2 x1 + 3 x2 - y) is continuous with coefficient +1: dropped
  const auto cut = milp::mirCut(agg, rows, milp::MirPoint{x, lo, up}, 1.0, comp, o);
  REQUIRE(cut);
  std::map<int, double> c;
  for (std::size_t k = 0; k < cut->cols.size(); ++k) c[cut->cols[k]] = cut->values[k];
  CHECK(c[0] == Approx(2.0));
  CHECK(c[1] == Approx(3.0));
  CHECK(c[2] == Approx(-2.0));
  CHECK(cut->upper == Approx(4.0));
  // x1 complemented at its upper bound: x1 = 3 - z, -2 z + 3 x2 - y <= -1.5, f = 1/2:
  // z: floor(-2) = -2, x2: 3, y: -2, rhs -2  =>  2 x1 + 3 x2 - 2 y <= 4 again (here: same cut)
  const std::vector<char> comp1{1, 0, 0};
  const auto cut1 = milp::mirCut(agg, rows, milp::MirPoint{x, lo, up}, 1.0, comp1, o);
  REQUIRE(cut1);
  CHECK(cut1->upper == Approx(4.0));
}

TEST_CASE("Gomory and c-MIR cuts never cut off a feasible mixed-integer point", "[milp][cuts]") {
  std::mt19937 rng(424242);
  int gomory = 0, cmir = 0, second_round = 0, checked_points = 0;
  milp::MirOptions opt;
  opt.min_efficacy = 1e-6;
  for (int t = 0; t < 400; ++t) {
    core::Model m = randomModel(rng);
    const core::Model original = m;
    milp::CutRows rows(m);
    for (int round = 0; round < 2; ++round) {
      lp::Options lo;
      lo.presolve = false;
      const lp::Result r = lp::solve(m, lo);
      if (r.status != core::Status::Optimal) break;
      const std::vector<double> lower = m.colLower(), upper = m.colUpper();
      const milp::MirPoint p{r.x, lower, upper};
      std::vector<milp::Cut> g, c;
      milp::separateGomory(rows, r.basis, p, 1e-6, 50, opt, g);
      milp::separateCmir(rows, p, 1e-6, opt, c);
      gomory += static_cast<int>(g.size());
      cmir += static_cast<int>(c.size());
      if (round == 1) second_round += static_cast<int>(g.size() + c.size());
      std::vector<milp::Cut> all = g;
      all.insert(all.end(), c.begin(), c.end());
      for (const milp::Cut& cut : all) {
        INFO("instance " << t << " round " << round);
        // violated by the LP point it was separated for
        CHECK(milp::cutViolation(cut, r.x) > 0.0);
        int pts = 0;
        const double worst = worstViolation(original, cut, pts);
        checked_points += pts;
        REQUIRE(worst <= 1e-7 * std::max(1.0, std::abs(cut.upper)));
      }
      for (const milp::Cut& cut : all) {
        m.addRow("", -kInf, cut.upper, cut.cols, cut.values);
        rows.addCut(cut);
      }
      if (all.empty()) break;
    }
  }
  WARN("gomory " << gomory << ", c-MIR " << cmir << ", second round " << second_round
                 << ", feasible points checked " << checked_points);
  CHECK(gomory >= 100);
  CHECK(cmir >= 50);
  CHECK(second_round >= 20);
}

TEST_CASE("cut pool drops duplicates and parallel cuts, keeps the most efficacious", "[milp][cuts]") {
  milp::CutPool pool;
  // x0 + x1 <= 1 (efficacy at (1, 1): 1/sqrt 2), its multiple 2 x0 + 2 x1 <= 2 (a duplicate),
  // x0 + 1.01 x1 <= 1 (nearly parallel, efficacy ~0.71), x0 <= 0.5 (efficacy 0.5)
  CHECK(pool.add({{0, 1}, {1.0, 1.0}, 1.0}));
  CHECK_FALSE(pool.add({{0, 1}, {2.0, 2.0}, 2.0}));
  CHECK(pool.add({{0, 1}, {1.0, 1.01}, 1.0}));
  CHECK(pool.add({{0}, {1.0}, 0.5}));
  CHECK(pool.size() == 3);
  const std::vector<double> x{1.0, 1.0};
  const auto chosen = pool.select(x, 10, 1e-4, 0.98);
  REQUIRE(chosen.size() == 2);  // the nearly parallel one waits in the pool
  CHECK(chosen[0].cols.size() == 2);
  CHECK(chosen[1].cols.size() == 1);
  CHECK(pool.size() == 1);
  // a point that satisfies the remaining cut takes nothing
  CHECK(pool.select({0.2, 0.2}, 10, 1e-4, 0.98).empty());
}

TEST_CASE("root cuts of MIPLIB instances hold at an optimal point found without cuts",
          "[milp][cuts][miplib][miplib3-data]") {
  int cuts = 0;
  for (const char* name : {"p0033", "lseu", "gt2", "mod008", "egout", "misc03", "flugpl", "stein27"}) {
    INFO(name);
    const core::Model m = core::readMps(test::miplibFile(name));
    milp::Options plain;
    plain.cover_cuts = plain.gomory_cuts = plain.mir_cuts = false;
    plain.time_limit = 120;
    const milp::Result opt = test::checkMiplibSolve(name, m, plain);
    milp::Options with;
    with.keep_root_cuts = true;
    with.node_limit = 1;  // the root with its cut rounds
    const milp::Result r = milp::solve(m, with);
    REQUIRE(r.root_cuts.size() == static_cast<std::size_t>(r.cuts_added));
    for (const milp::Cut& c : r.root_cuts) {
      const double v = milp::cutViolation(c, opt.x);
      REQUIRE(v <= 1e-6 * std::max(1.0, std::abs(c.upper)));
    }
    cuts += static_cast<int>(r.root_cuts.size());
  }
  WARN("root cuts checked: " << cuts);
  CHECK(cuts >= 100);
}
