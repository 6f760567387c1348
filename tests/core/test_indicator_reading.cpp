// Indicator constraints in the CPLEX LP format ("c: z = 1 -> x + y <= 3") and in MPS (CPLEX's
// INDICATORS section "IF row column value"): read, written, read back unchanged; malformed
// input raises InputError naming the line.
#include <catch2/catch.hpp>

#include <string>

#include "core/error.hpp"
#include "core/lp_format_reader.hpp"
#include "core/model.hpp"
#include "core/mps.hpp"

using namespace discern::core;

namespace {

const char* kLp = R"(\ two indicators on one binary
Maximize
 obj: x + 2 y - 3 z
Subject To
 c0: x + y <= 10
 on: z = 1 -> x + y <= 3
 off: z = 0 -> x - y >= -1
 r2: 2 x - y >= -5
Bounds
 x <= 6
 y <= 6
Binary
 z
End
)";

void requireSameIndicators(const Model& a, const Model& b) {
  REQUIRE(a.indicators().size() == b.indicators().size());
  for (std::size_t k = 0; k < a.indicators().size(); ++k) {
    const IndicatorConstraint& p = a.indicators()[k];
    const IndicatorConstraint& q = b.indicators()[k];
    CHECK(p.name == q.name);
    CHECK(a.columnNames()[p.binary] == b.columnNames()[q.binary]);
    CHECK(p.active_value == q.active_value);
    CHECK(p.lower == q.lower);
    CHECK(p.upper == q.upper);
    REQUIRE(p.columns.size() == q.columns.size());
    for (std::size_t t = 0; t < p.columns.size(); ++t) {
      CHECK(a.columnNames()[p.columns[t]] == b.columnNames()[q.columns[t]]);
      CHECK(p.values[t] == q.values[t]);
    }
  }
}

}  // namespace

TEST_CASE("LP format: indicator constraints", "[core][indicator]") {
  const Model m = readLpString(kLp, "ind.lp");
  REQUIRE(m.numRows() == 2);  // c0 and r2; the indicators are not rows
  REQUIRE(m.indicators().size() == 2);
  const IndicatorConstraint& on = m.indicators()[0];
  CHECK(on.name == "on");
  CHECK(m.columnNames()[on.binary] == "z");
  CHECK(on.active_value == 1);
  CHECK(on.lower == -kInf);
  CHECK(on.upper == 3.0);
  CHECK(on.columns.size() == 2);
  const IndicatorConstraint& off = m.indicators()[1];
  CHECK(off.active_value == 0);
  CHECK(off.lower == -1.0);
  CHECK(off.upper == kInf);
  CHECK(off.values[1] == -1.0);
  CHECK(m.isMip());
}

TEST_CASE("MPS: INDICATORS section written and read back", "[core][indicator]") {
  const Model m = readLpString(kLp, "ind.lp");
  const std::string text = writeMpsString(m);
  CHECK(text.find("INDICATORS\n") != std::string::npos);
  CHECK(text.find(" IF  on  z  1\n") != std::string::npos);
  CHECK(text.find(" IF  off  z  0\n") != std::string::npos);
  const Model back = readMpsString(text, "ind.mps");
  CHECK(back.numRows() == m.numRows());
  CHECK(back.numColumns() == m.numColumns());
  CHECK(back.rowNames() == m.rowNames());
  requireSameIndicators(m, back);
  // a second round trip gives the same text
  CHECK(writeMpsString(back) == text);
}

TEST_CASE("MPS: hand-written CPLEX INDICATORS file, ranged indicator row", "[core][indicator]") {
  const std::string text =
      "NAME ind\n"
      "ROWS\n N obj\n L lim\n E eq\n G rg\n"
      "COLUMNS\n"
      "    MARKER 'MARKER' 'INTORG'\n"
      "    b obj 1 lim 1\n"
      "    MARKER 'MARKER' 'INTEND'\n"
      "    x obj 1 lim 1\n    x eq 1\n    x rg 1\n"
      "    y eq 1 rg -1\n"
      "RHS\n    RHS lim 4 eq 2\n    RHS rg -1\n"
      "RANGES\n    RNG rg 3\n"
      "BOUNDS\n BV BND b\n UP BND x 5\n UP BND y 5\n"
      "INDICATORS\n IF eq b 1\n IF rg b 0\n"
      "ENDATA\n";
  const Model m = readMpsString(text, "hand.mps");
  REQUIRE(m.numRows() == 1);
  CHECK(m.rowNames()[0] == "lim");
  REQUIRE(m.indicators().size() == 2);
  CHECK(m.indicators()[0].name == "eq");
  CHECK(m.indicators()[0].lower == 2.0);
  CHECK(m.indicators()[0].upper == 2.0);
  CHECK(m.indicators()[1].lower == -1.0);
  CHECK(m.indicators()[1].upper == 2.0);
  CHECK(m.indicators()[1].active_value == 0);
  requireSameIndicators(m, readMpsString(writeMpsString(m), "again.mps"));
}

TEST_CASE("indicator input errors name the line", "[core][indicator]") {
  // the indicator column is not binary
  const std::string not_binary = "Minimize\n x + y\nSubject To\n c: y = 1 -> x >= 2\nEnd\n";
  try {
    readLpString(not_binary, "bad.lp");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.line() == 4);
    INFO(e.what());
    CHECK(std::string(e.what()).find("not binary") != std::string::npos);
  }
  CHECK_THROWS_AS(readLpString("Minimize\n x\nSubject To\n c: z = 2 -> x >= 2\nBinary\n z\nEnd\n", "v.lp"),
                  InputError);
  const std::string base =
      "NAME t\nROWS\n N obj\n L r\nCOLUMNS\n    MARKER 'MARKER' 'INTORG'\n    b r 1\n"
      "    MARKER 'MARKER' 'INTEND'\n    x r 1\nRHS\n    RHS r 1\nINDICATORS\n";
  try {
    readMpsString(base + " IF nosuch b 1\nENDATA\n", "i.mps");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.line() == 13);
    CHECK(std::string(e.what()).find("nosuch") != std::string::npos);
  }
  CHECK_THROWS_AS(readMpsString(base + " IF r b 3\nENDATA\n", "i.mps"), InputError);
  CHECK_THROWS_AS(readMpsString(base + " IF r x 1\nENDATA\n", "i.mps"), InputError);  // x not binary
  CHECK_THROWS_AS(readMpsString(base + " IF r b\nENDATA\n", "i.mps"), InputError);
  // model-level checks
  Model m;
  const int x = m.addColumn("x", 0, 1, 0);
  const int z = m.addColumn("z", 0, 1, 0, VarType::Integer);
  m.addRow("r", 0, 1, {x}, {1.0});
  CHECK_THROWS_AS(m.addIndicator("r", z, 1, 0, 1, {x}, {1.0}), InputError);   // name taken
  CHECK_THROWS_AS(m.addIndicator("i", x, 1, 0, 1, {x}, {1.0}), InputError);   // continuous
  CHECK_THROWS_AS(m.addIndicator("i", z, 1, 2, 1, {x}, {1.0}), InputError);   // lower > upper
  CHECK_THROWS_AS(m.addIndicator("i", z, 1, 0, 1, {x, x}, {1.0, 1.0}), InputError);
  m.addIndicator("i", z, 1, 0, 1, {x}, {1.0});
  CHECK_THROWS_AS(m.addRow("i", 0, 1, {x}, {1.0}), InputError);
}
