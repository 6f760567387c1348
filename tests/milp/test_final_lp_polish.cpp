// The final LP polish (milp/final_lp_polish.hpp): the incumbent's integer part fixed, its
// continuous part re-solved exactly. Checked on hand-made models whose exact completions are
// known by hand. (The branch-and-bound applies it to every incumbent it returns, so the
// brute-force comparisons of test_milp_random.cpp cover it as well.)
#include <catch2/catch.hpp>

#include <cmath>

#include "core/model.hpp"
#include "milp/final_lp_polish.hpp"
#include "tests/support/milp_checks.hpp"

using namespace discern;
using core::kInf;

TEST_CASE("final LP polish: a point leaning on a row by 1e-7 comes back exact", "[milp]") {
  // min -x - y,  0.001 x + y <= 1.005,  x in [0, 10],  y binary. With y = 1 the best x is 5.
  core::Model m;
  const int x = m.addColumn("x", 0.0, 10.0, -1.0);
  const int y = m.addColumn("y", 0.0, 1.0, -1.0, core::VarType::Integer);
  m.addRow("r", -kInf, 1.005, {x, y}, {0.001, 1.0});
  const std::vector<double> leaning = {5.0001, 1.0};  // row 1.0050001: inside a 1e-6 tolerance
  REQUIRE(test::pointHolds(m, leaning));
  const auto p = milp::finalLpPolish(m, leaning, 1e-9, 10.0);
  REQUIRE(p);
  CHECK(std::abs((*p)[x] - 5.0) <= 1e-9);
  CHECK((*p)[y] == 1.0);
  CHECK(m.objectiveValue(*p) == Approx(-6.0).margin(1e-9));
  CHECK(m.objectiveValue(*p) > m.objectiveValue(leaning));  // the honest value is worse
}

TEST_CASE("final LP polish keeps the integer part and the SOS support", "[milp]") {
  // min -x1 - 2 x2 + y,  x1 + x2 <= 4 + y,  SOS-1 {x1, x2},  y integer in [0, 3].
  core::Model m;
  const int x1 = m.addColumn("x1", 0.0, 10.0, -1.0);
  const int x2 = m.addColumn("x2", 0.0, 10.0, -2.0);
  const int y = m.addColumn("y", 0.0, 3.0, 1.0, core::VarType::Integer);
  m.addRow("r", -kInf, 4.0, {x1, x2, y}, {1.0, 1.0, -1.0});
  m.addSos(core::SosType::One, "s", {x1, x2}, {1.0, 2.0});
  // an incumbent with x2 = 0 (the worse member) and y = 2: its best completion is x1 = 6
  const std::vector<double> point = {3.0, 0.0, 2.0};
  const auto p = milp::finalLpPolish(m, point, 1e-9, 10.0);
  REQUIRE(p);
  CHECK((*p)[y] == 2.0);
  CHECK((*p)[x2] == 0.0);
  CHECK(std::abs((*p)[x1] - 6.0) <= 1e-9);
  CHECK(test::pointHolds(m, *p));
}

TEST_CASE("final LP polish has nothing to do without continuous columns", "[milp]") {
  core::Model m;
  const int a = m.addColumn("a", 0.0, 1.0, 1.0, core::VarType::Integer);
  m.addRow("r", 1.0, kInf, {a}, {1.0});
  CHECK_FALSE(milp::finalLpPolish(m, {1.0}, 1e-9, 10.0));
}
