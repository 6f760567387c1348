// Indicator constraints (z = v => lo <= a x <= up) solved natively (SOS-1 pair with a slack)
// and by big-M rows must give the optimum of an independent enumeration: every assignment of
// the integer columns, with the indicators whose binary sits at its active value added as
// rows and the continuous columns left to an LP. The points are checked against the original
// model, indicators included.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "lp/solver.hpp"
#include "milp/branch_and_bound.hpp"
#include "milp/incumbent_check.hpp"
#include "milp/indicator_reformulation.hpp"
#include "tests/support/milp_checks.hpp"

using namespace discern;
using core::kInf;

namespace {

struct Reference {
  bool feasible = false;
  double objective = 0.0;
};

/// Enumeration over the integer columns; the continuous ones by an LP per assignment.
Reference enumerate(const core::Model& m) {
  std::vector<int> ints;
  for (int j = 0; j < m.numColumns(); ++j)
    if (m.types()[j] == core::VarType::Integer) ints.push_back(j);
  Reference best;
  const bool maximize = m.sense() == core::ObjectiveSense::Maximize;
  std::vector<double> v(m.numColumns(), 0.0);
  lp::Options lo;
  lo.presolve = false;
  std::function<void(std::size_t)> rec = [&](std::size_t k) {
    if (k < ints.size()) {
      const int j = ints[k];
      for (double a = m.colLower()[j]; a <= m.colUpper()[j]; a += 1.0) {
        v[j] = a;
        rec(k + 1);
      }
      return;
    }
    core::Model q;
    q.setSense(m.sense());
    for (int j = 0; j < m.numColumns(); ++j) {
      const bool integer = m.types()[j] == core::VarType::Integer;
      q.addColumn(m.columnNames()[j], integer ? v[j] : m.colLower()[j],
                  integer ? v[j] : m.colUpper()[j], m.cost()[j]);
    }
    const core::SparseMatrix rows = m.matrix().transposed();
    for (int i = 0; i < m.numRows(); ++i) {
      std::vector<int> c(rows.index.begin() + rows.start[i], rows.index.begin() + rows.start[i + 1]);
      std::vector<double> a(rows.value.begin() + rows.start[i], rows.value.begin() + rows.start[i + 1]);
      q.addRow("", m.rowLower()[i], m.rowUpper()[i], c, a);
    }
    for (const core::IndicatorConstraint& ic : m.indicators())
      if (v[ic.binary] == ic.active_value) q.addRow("", ic.lower, ic.upper, ic.columns, ic.values);
    const lp::Result r = lp::solve(q, lo);
    if (r.status != core::Status::Optimal) return;
    if (!best.feasible || (maximize ? r.objective > best.objective : r.objective < best.objective)) {
      best.feasible = true;
      best.objective = r.objective;
    }
  };
  rec(0);
  return best;
}

/// 2-3 binaries z, 1-2 general integers in [-2, 2], 1-3 continuous columns (some without an
/// upper bound), 0-2 rows, 2-4 indicators with random sides and active values.
core::Model randomIndicatorModel(std::mt19937& rng) {
  auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  auto real = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  core::Model m;
  const int nz = uni(2, 3), ni = uni(1, 2), nc = uni(1, 3);
  for (int j = 0; j < nz; ++j) m.addColumn("z" + std::to_string(j), 0, 1, uni(-3, 3), core::VarType::Integer);
  for (int j = 0; j < ni; ++j) m.addColumn("i" + std::to_string(j), -2, 2, uni(-2, 2), core::VarType::Integer);
  for (int j = 0; j < nc; ++j)
    m.addColumn("c" + std::to_string(j), 0, uni(0, 2) == 0 ? kInf : uni(2, 6), real(-2, 2));
  const int n = nz + ni + nc;
  auto randomRow = [&](std::vector<int>& cols, std::vector<double>& vals) {
    cols.clear();
    vals.clear();
    for (int j = nz; j < n; ++j)
      if (uni(0, 2) != 0) {
        cols.push_back(j);
        vals.push_back(uni(-4, 4) + (j >= nz + ni ? real(-0.5, 0.5) : 0.0));
      }
    if (cols.empty()) { cols.push_back(n - 1); vals.push_back(1.0); }
  };
  std::vector<int> cols;
  std::vector<double> vals;
  for (int i = uni(0, 2); i > 0; --i) {
    randomRow(cols, vals);
    m.addRow("", -kInf, real(2, 8), cols, vals);
  }
  // keep the objective bounded: sum of the continuous columns at most 10
  std::vector<int> cc;
  std::vector<double> ones;
  for (int j = nz + ni; j < n; ++j) { cc.push_back(j); ones.push_back(1.0); }
  m.addRow("budget", -kInf, 10.0, cc, ones);
  const int nind = uni(2, 4);
  for (int k = 0; k < nind; ++k) {
    randomRow(cols, vals);
    const double rhs = real(-2, 4);
    const int side = uni(0, 2);
    const double lo = side == 0 ? -kInf : rhs, up = side == 1 ? kInf : rhs + (side == 2 ? real(0, 2) : 0.0);
    m.addIndicator("ind" + std::to_string(k), uni(0, nz - 1), uni(0, 1), lo, up, cols, vals);
  }
  // a quarter of the models force every binary to 1: all indicators active (often infeasible)
  if (uni(0, 3) == 0) {
    std::vector<int> zs;
    std::vector<double> w;
    for (int j = 0; j < nz; ++j) { zs.push_back(j); w.push_back(1.0); }
    m.addRow("all_on", nz, nz, zs, w);
  }
  m.setSense(uni(0, 1) ? core::ObjectiveSense::Maximize : core::ObjectiveSense::Minimize);
  return m;
}

}  // namespace

TEST_CASE("indicator model: hand-checked optimum in both formulations", "[milp][indicator]") {
  // max x + y,  x, y in [0, 5] continuous, z binary with cost -1 (max):
  //   z = 1 -> x + y <= 3,  z = 0 -> x <= 1 and y <= 1 (two indicators),
  //   and  x + y >= 2.5 + 0.5 z ... keep it simple: the best is z = 1, x + y = 3, obj 3 - 1 = 2
  //   versus z = 0: x = y = 1, obj 2 - 0 = 2; a cost of -0.5 on z makes z = 1 best (2.5).
  core::Model m;
  const int x = m.addColumn("x", 0, 5, 1.0);
  const int y = m.addColumn("y", 0, 5, 1.0);
  const int z = m.addColumn("z", 0, 1, -0.5, core::VarType::Integer);
  m.setSense(core::ObjectiveSense::Maximize);
  m.addIndicator("on", z, 1, -kInf, 3.0, {x, y}, {1.0, 1.0});
  m.addIndicator("offx", z, 0, -kInf, 1.0, {x}, {1.0});
  m.addIndicator("offy", z, 0, -kInf, 1.0, {y}, {1.0});
  for (bool big_m : {false, true}) {
    milp::Options o;
    o.indicator_big_m = big_m;
    const milp::Result r = milp::solve(m, o);
    INFO("big-M " << big_m);
    REQUIRE(r.status == core::Status::Optimal);
    CHECK(r.objective == Approx(2.5));
    CHECK(r.x[z] == 1.0);
    CHECK(r.x[x] + r.x[y] == Approx(3.0));
    test::requireVerified(m, r);
    CHECK((big_m ? r.indicators_big_m : r.indicators_native) == 3);
  }
  // the incumbent check sees a violated active indicator
  CHECK_FALSE(milp::checkIncumbent(m, std::vector<double>{2.0, 2.0, 1.0}).ok);
  CHECK(milp::checkIncumbent(m, std::vector<double>{5.0, 0.5, 1.0}).violated_indicator == 0);
  CHECK(milp::checkIncumbent(m, std::vector<double>{1.0, 1.0, 0.0}).ok);
}

TEST_CASE("random indicator models: SOS-1 form, big-M form and enumeration agree",
          "[milp][indicator]") {
  std::mt19937 rng(99);
  int feasible = 0, infeasible = 0, big_m_used = 0, native_kept = 0;
  const int kInstances = 600;
  for (int t = 0; t < kInstances; ++t) {
    const core::Model m = randomIndicatorModel(rng);
    const Reference ref = enumerate(m);
    for (bool big_m : {false, true}) {
      milp::Options o;
      o.indicator_big_m = big_m;
      o.diving = t % 2 == 0;
      o.time_limit = 30;  // a guard: each takes milliseconds
      const milp::Result r = milp::solve(m, o);
      INFO("instance " << t << " big-M " << big_m << " status " << core::toString(r.status));
      if (big_m) { big_m_used += r.indicators_big_m > 0; native_kept += r.indicators_native > 0; }
      test::requireAgreesWithEnumeration(m, r, ref.feasible, ref.objective);
    }
    (ref.feasible ? feasible : infeasible)++;
  }
  WARN("feasible " << feasible << ", infeasible " << infeasible << ", big-M used " << big_m_used
                   << ", native kept under big-M (infinite M) " << native_kept);
  CHECK(feasible >= kInstances / 3);
  CHECK(infeasible >= kInstances / 50);
  CHECK(big_m_used >= kInstances / 3);
  CHECK(native_kept >= kInstances / 10);
}

TEST_CASE("indicator reformulation: literal for active value 0, slack sides", "[milp][indicator]") {
  core::Model m;
  const int x = m.addColumn("x", 0, 10, 1.0);
  const int z = m.addColumn("z", 0, 1, 0.0, core::VarType::Integer);
  m.addIndicator("a", z, 0, 2.0, kInf, {x}, {1.0});  // z = 0 -> x >= 2
  m.addIndicator("b", z, 0, -kInf, 8.0, {x}, {1.0}); // z = 0 -> x <= 8 (shares the literal)
  const milp::IndicatorReformulation r = milp::reformulateIndicators(m, false, 1e6);
  CHECK(r.native == 2);
  CHECK(r.original_columns == 2);
  // one complement binary w, two slacks; one row z + w = 1 and two indicator rows
  CHECK(r.model.numColumns() == 5);
  CHECK(r.model.numRows() == 3);
  CHECK(r.model.sosSets().size() == 2);
  CHECK(r.model.indicators().empty());
  // the slack of "x >= 2" may only go negative, the one of "x <= 8" only positive
  const int sa = *r.model.findColumn("a~slack"), sb = *r.model.findColumn("b~slack");
  CHECK(r.model.colLower()[sa] == -kInf);
  CHECK(r.model.colUpper()[sa] == 0.0);
  CHECK(r.model.colLower()[sb] == 0.0);
  CHECK(r.model.colUpper()[sb] == kInf);
  // min x: z = 1 frees x (x = 0); force z = 0: x = 2
  milp::Options o;
  milp::Result res = milp::solve(m, o);
  REQUIRE(res.status == core::Status::Optimal);
  CHECK(res.objective == Approx(0.0));
  m.setColumnBounds(z, 0, 0);
  res = milp::solve(m, o);
  REQUIRE(res.status == core::Status::Optimal);
  CHECK(res.objective == Approx(2.0));
}
