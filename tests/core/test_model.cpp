// Tests of core::Model: validation of every mutator (NaN, lower > upper, infinite bounds on the
// wrong side, unknown indices, duplicate names) and the constraint matrix it builds.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/model.hpp"

using namespace discern::core;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Requires an InputError whose message contains `words`.
template <class F>
void requireInputError(F&& f, const std::string& words) {
  try {
    f();
    FAIL("no error");
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(std::string(e.what()).find(words) != std::string::npos);
  }
}

double dense(const SparseMatrix& a, int i, int j) {
  for (int k = a.start[j]; k < a.start[j + 1]; ++k)
    if (a.index[k] == i) return a.value[k];
  return 0.0;
}
}  // namespace

TEST_CASE("columns: bounds, costs and names are validated", "[model]") {
  Model m;
  CHECK(m.addColumn("x", 0, 1, 2) == 0);
  requireInputError([&] { m.addColumn("a", kNaN, 1, 0); }, "NaN");
  requireInputError([&] { m.addColumn("b", 0, kNaN, 0); }, "NaN");
  requireInputError([&] { m.addColumn("c", 2, 1, 0); }, "exceeds upper bound");
  requireInputError([&] { m.addColumn("d", kInf, kInf, 0); }, "+inf");
  requireInputError([&] { m.addColumn("e", -kInf, -kInf, 0); }, "-inf");
  requireInputError([&] { m.addColumn("f", 0, 1, kNaN); }, "not finite");
  requireInputError([&] { m.addColumn("g", 0, 1, kInf); }, "not finite");
  requireInputError([&] { m.addColumn("x", 0, 1, 0); }, "duplicate column name");
  CHECK(m.numColumns() == 1);  // failed calls add nothing
  CHECK(m.addColumn("", 0, 1, 0) == 1);
  CHECK(m.columnNames()[1] == "C1");  // generated name
  requireInputError([&] { m.setColumnBounds(0, 3, 2); }, "exceeds");
  requireInputError([&] { m.setColumnBounds(5, 0, 1); }, "unknown column 5");
  requireInputError([&] { m.setCost(0, kNaN); }, "not finite");
  requireInputError([&] { m.setCost(-1, 1); }, "unknown column -1");
  requireInputError([&] { m.setType(2, VarType::Integer); }, "unknown column 2");
  requireInputError([&] { m.setObjectiveConstant(kInf); }, "not finite");
  m.setColumnBounds(0, -kInf, kInf);
  CHECK(m.colLower()[0] == -kInf);
  CHECK(m.colUpper()[0] == kInf);
}

TEST_CASE("rows: bounds, indices, lengths and names are validated", "[model]") {
  Model m;
  const int x = m.addColumn("x", 0, kInf, 1);
  CHECK(m.addRow("r", 1, 2, {x}, {3.0}) == 0);
  requireInputError([&] { m.addRow("a", kNaN, 1); }, "NaN");
  requireInputError([&] { m.addRow("b", 2, 1); }, "exceeds upper bound");
  requireInputError([&] { m.addRow("c", 0, 1, {x, x}, {1.0}); }, "differ in length");
  requireInputError([&] { m.addRow("d", 0, 1, {7}, {1.0}); }, "unknown column 7");
  requireInputError([&] { m.addRow("e", 0, 1, {x}, {kNaN}); }, "not finite");
  requireInputError([&] { m.addRow("r", 0, 1); }, "duplicate row name");
  CHECK(m.numRows() == 1);
  CHECK(m.matrix().nonzeros() == 1);  // failed rows left no entries behind
  requireInputError([&] { m.addCoefficient(1, x, 1.0); }, "unknown row 1");
  requireInputError([&] { m.addCoefficient(0, 1, 1.0); }, "unknown column 1");
  requireInputError([&] { m.addCoefficient(0, x, kInf); }, "not finite");
  requireInputError([&] { m.setRowBounds(0, 5, 4); }, "exceeds");
  requireInputError([&] { m.setRowBounds(3, 0, 1); }, "unknown row 3");
  CHECK(m.findRow("r") == 0);
  CHECK_FALSE(m.findRow("nope"));
  CHECK(m.findColumn("x") == 0);
  CHECK_FALSE(m.findColumn("r"));
}

TEST_CASE("SOS sets are validated", "[model]") {
  Model m;
  const int a = m.addColumn("a", 0, 1, 0), b = m.addColumn("b", 0, 1, 0);
  requireInputError([&] { m.addSos(SosType::One, "s", {a, b}, {1.0}); }, "differ in length");
  requireInputError([&] { m.addSos(SosType::One, "s", {a, a}, {1.0, 2.0}); }, "repeated member");
  requireInputError([&] { m.addSos(SosType::One, "s", {a, b}, {1.0, 1.0}); }, "repeated weight");
  requireInputError([&] { m.addSos(SosType::One, "s", {a, 9}, {1.0, 2.0}); }, "unknown column 9");
  requireInputError([&] { m.addSos(SosType::Two, "s", {a, b}, {1.0, kNaN}); }, "not finite");
  CHECK(m.sosSets().empty());
  CHECK_FALSE(m.isMip());
  CHECK(m.addSos(SosType::Two, "", {b, a}, {1.0, 2.0}, 4) == 0);
  CHECK(m.sosSets()[0].name == "SOS0");
  CHECK(m.sosSets()[0].priority == 4);
  CHECK(m.isMip());
  CHECK(m.numIntegers() == 0);
}

TEST_CASE("the matrix: rows and coefficients in CSC, duplicates summed, rebuilt after changes",
          "[model]") {
  Model m;
  const int x = m.addColumn("x", 0, kInf, 1);
  const int y = m.addColumn("y", 0, kInf, 2, VarType::Integer);
  const int z = m.addColumn("z", 0, kInf, 0);
  m.addRow("r0", -kInf, 4, {x, z}, {1.0, 2.0});
  m.addRow("r1", 1, kInf, {y}, {-1.0});
  m.addCoefficient(0, x, 0.5);  // summed with the 1.0 above
  m.addCoefficient(1, z, 3.0);
  m.addCoefficient(1, y, 1.0);  // cancels the -1.0: dropped
  const SparseMatrix& a = m.matrix();
  CHECK(a.rows == 2);
  CHECK(a.cols == 3);
  CHECK(a.nonzeros() == 3);
  CHECK(dense(a, 0, x) == 1.5);
  CHECK(dense(a, 1, y) == 0.0);
  CHECK(dense(a, 0, z) == 2.0);
  CHECK(dense(a, 1, z) == 3.0);
  CHECK(a.start == std::vector<int>{0, 1, 1, 3});
  CHECK(a.index == std::vector<int>{0, 0, 1});  // rows sorted within a column

  const int w = m.addColumn("w", 0, 1, 0);
  m.addRow("r2", 0, 0, {w, x}, {4.0, 5.0});
  const SparseMatrix& b = m.matrix();
  CHECK(b.rows == 3);
  CHECK(b.cols == 4);
  CHECK(dense(b, 2, w) == 4.0);
  CHECK(dense(b, 2, x) == 5.0);
  CHECK(m.numIntegers() == 1);
  CHECK(m.isMip());

  m.setObjectiveConstant(10.0);
  const double point[] = {1.0, 2.0, 3.0, 4.0};
  CHECK(m.objectiveValue(point) == 1.0 * 1 + 2.0 * 2 + 10.0);
}
