// Tests of the strict rules of the CPLEX LP format reader (core/lp_format_reader.hpp): what it
// does not support (quadratic terms and sections) and what is malformed (names with illegal
// characters, two terms without an operator, numbers that are not numbers as a whole, text after
// a right-hand side) are errors naming file, line, column and field; the valid forms read as
// the format defines them; and LP text written here from Netlib and MIPLIB models reads to the
// same model as the MPS reader gives (an independent path through names, numbers and bounds).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "core/lp_format_reader.hpp"
#include "core/mps.hpp"
#include "same_model.hpp"

using namespace discern::core;
using discern::test::requireSameModel;

namespace {

const std::string kData = DISCERN_DATA_DIR;

/// Reads LP text and requires an InputError at (line, column) whose message names the field
/// and holds `words`.
void requireLpError(const std::string& text, long line, long column, const std::string& field,
                    const std::string& words) {
  try {
    readLpString(text, "case.lp");
    FAIL("no error for:\n" << text);
  } catch (const InputError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(e.line() == line);
    CHECK(e.column() == column);
    CHECK(e.field() == field);
    const std::string where = "case.lp:" + std::to_string(line) + ":" +
                              (column > 0 ? std::to_string(column) + ":" : "");
    CHECK(what.rfind(where + " field '" + field + "': ", 0) == 0);
    CHECK(what.find(words) != std::string::npos);
  }
}

/// An LP text with `objective` as objective and `rows` as constraints (lines 1-4 are fixed:
/// "Minimize", " obj: ...", "Subject To", then the rows from line 4).
std::string lp(const std::string& objective, const std::string& rows = " c: x >= 0\n") {
  return "Minimize\n obj: " + objective + "\nSubject To\n" + rows + "End\n";
}

/// A double in the shortest decimal text that reads back to it.
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// `m` in LP format: every column in the objective (in order, so that the LP reader creates
/// them in the same order), rows as "name: terms op rhs", bounds as "lo <= x <= up", integers in
/// General. Ranged rows cannot be written (the format has none) and are not in the models used.
std::string toLpText(const Model& m) {
  std::string t = m.sense() == ObjectiveSense::Maximize ? "Maximize\n" : "Minimize\n";
  t += " " + m.objectiveName() + ":";
  auto term = [&](double a, const std::string& name) {
    t += (a < 0 ? " - " : " + ") + number(std::fabs(a)) + " " + name;
  };
  for (int j = 0; j < m.numColumns(); ++j) term(m.cost()[j], m.columnNames()[j]);
  if (m.objectiveConstant() != 0.0) t += " + " + number(m.objectiveConstant());
  t += "\nSubject To\n";
  const SparseMatrix rows = m.matrix().transposed();
  for (int i = 0; i < m.numRows(); ++i) {
    t += " " + m.rowNames()[i] + ":";
    for (int k = rows.start[i]; k < rows.start[i + 1]; ++k)
      term(rows.value[k], m.columnNames()[rows.index[k]]);
    const double lo = m.rowLower()[i], up = m.rowUpper()[i];
    REQUIRE((lo == up || lo == -kInf || up == kInf));
    t += lo == up ? " = " + number(lo) : lo == -kInf ? " <= " + number(up) : " >= " + number(lo);
    t += "\n";
  }
  t += "Bounds\n";
  auto bound = [](double v) {
    return v == kInf ? std::string("+inf") : v == -kInf ? "-inf" : number(v);
  };
  for (int j = 0; j < m.numColumns(); ++j)
    t += " " + bound(m.colLower()[j]) + " <= " + m.columnNames()[j] + " <= " +
         bound(m.colUpper()[j]) + "\n";
  t += "General\n";
  for (int j = 0; j < m.numColumns(); ++j)
    if (m.types()[j] == VarType::Integer) t += " " + m.columnNames()[j] + "\n";
  return t + "End\n";
}

}  // namespace

TEST_CASE("LP format: quadratic objectives and constraints are rejected", "[lp][errors]") {
  requireLpError(lp("x^2"), 2, 8, "objective", "quadratic objectives are not supported");
  requireLpError(lp("x + [ x ^ 2 ] / 2"), 2, 11, "objective",
                 "quadratic objectives are not supported (found '[')");
  requireLpError(lp("x + [ 2 x * y ] / 2"), 2, 11, "objective",
                 "quadratic objectives are not supported");
  requireLpError(lp("x", " q: x + [ x * y ] <= 4\n"), 4, 9, "Subject To",
                 "quadratic constraints are not supported (found '[')");
  requireLpError(lp("x", " q: x * y <= 4\n"), 4, 7, "Subject To",
                 "quadratic constraints are not supported (found '*')");
}

TEST_CASE("LP format: names hold letters, digits and the format's symbols only", "[lp]") {
  SECTION("every symbol of the format is part of a name") {
    const std::string symbols = "!\"#$%&()/,.;?@_`'{}|~";
    std::string objective;
    for (char c : symbols) objective += std::string(objective.empty() ? "" : " + ") + "a" + c + "z";
    const Model m = readLpString(lp(objective + " + " + symbols.substr(1)));
    REQUIRE(m.numColumns() == static_cast<int>(symbols.size()) + 2);  // + "x" of row c
    for (std::size_t k = 0; k < symbols.size(); ++k)
      CHECK(m.columnNames()[k] == "a" + std::string(1, symbols[k]) + "z");
    CHECK(m.columnNames()[symbols.size()] == symbols.substr(1));  // may start with a symbol
  }
  SECTION("other characters are errors pointing at them") {
    requireLpError(lp("x + y\xff"), 2, 12, "objective",
                   "'y\\xff' is not a name: character '\\xff'");
    requireLpError(lp("x + gr\xc3\xb6\xc3\x9f" "e"), 2, 13, "objective",
                   "'gr\xc3\xb6\xc3\x9f" "e' is not a name: character '\xc3\xb6'");
    requireLpError(lp("x + a\x01" "b"), 2, 12, "objective", "character '\\x01'");
    requireLpError(lp("x + a\fb"), 2, 12, "objective", "character '\\x0c'");
    requireLpError(lp("x", " c: x + \x7f <= 1\n"), 4, 9, "Subject To", "character '\\x7f'");
  }
  SECTION("a name must not start with a period or a digit") {
    requireLpError(lp("x + .y"), 2, 11, "objective",
                   "'.y' is not a name: a name must not start with a period");
    requireLpError(lp("x", " 2: x >= 1\n"), 4, 2, "Subject To",
                   "'2' is not a name: a name must not start with a digit");
    requireLpError(lp("x", " 2c: x >= 1\n"), 4, 2, "Subject To",
                   "'2c' is not a name: a name must not start with a digit");
    requireLpError(lp("x", " inf: x >= 1\n"), 4, 2, "Subject To", "'inf' is not a name");
  }
  SECTION("at most 255 characters") {
    const std::string longest(255, 'n');
    CHECK(readLpString(lp(longest)).columnNames()[0] == longest);
    requireLpError(lp("x + " + longest + "n"), 2, 11, "objective",
                   "name of 256 characters (at most 255)");
  }
}

TEST_CASE("LP format: terms after the first need an operator", "[lp][errors]") {
  requireLpError(lp("x", " c: x1 x2 <= 10\n"), 4, 8, "constraint 'c'",
                 "two terms without an operator: 'x2' follows 'x1'");
  requireLpError(lp("x y"), 2, 9, "objective", "'y' follows 'x'");
  requireLpError(lp("x 2"), 2, 9, "objective", "'2' follows 'x'");
  requireLpError(lp("2 3 x"), 2, 9, "objective", "'3' follows '2'");
  requireLpError(lp("x", " c: x\n y <= 10\n"), 5, 2, "constraint 'c'", "'y' follows 'x'");
  // With operators the same terms read; a coefficient may touch its name ("2x" is 2 x).
  const Model a = readLpString(lp("2x + 3.5y - .5e1z", " c: x1 + x2 <= 10\n"));
  const Model b = readLpString(lp("2 x + 3.5 y - 5 z", " c: x1 + x2 <= 10\n"));
  requireSameModel(a, b);
  CHECK(a.cost() == std::vector<double>{2, 3.5, -5, 0, 0});
}

TEST_CASE("LP format: a number is a number as a whole, within the range of double",
          "[lp][errors]") {
  requireLpError(lp("3.0.1 x"), 2, 7, "objective", "bad number '3.0.1'");
  requireLpError(lp("1.5.x"), 2, 7, "objective", "bad number '1.5.x'");
  requireLpError(lp("1e400 x"), 2, 7, "objective",
                 "bad number '1e400' (out of the range of double)");
  requireLpError(lp("x", " c: x <= 1e400\n"), 4, 10, "Subject To", "bad number '1e400'");
  requireLpError(lp("x", " c: x >= 0\nBounds\n x <= 1e-400\n"), 6, 7, "Bounds",
                 "out of the range of double");
  // 1e30 and beyond, within the range of double, mean infinity in right-hand sides and bounds.
  const Model m = readLpString(lp("x", " c: x <= 1e300\nBounds\n x <= 1e30\n"));
  CHECK(m.rowUpper()[0] == kInf);
  CHECK(m.colUpper()[0] == kInf);
}

TEST_CASE("LP format: a constraint ends with its right-hand side", "[lp][errors]") {
  requireLpError(lp("x", " c: x + y <= 10 z\n"), 4, 17, "constraint 'c'",
                 "unexpected 'z' after the right-hand side");
  requireLpError(lp("x", " c: x <= 1 d: y >= 2\n"), 4, 12, "constraint 'c'", "unexpected 'd'");
  // The next constraint on the next line, and a constraint over several lines, read.
  const Model m = readLpString(lp("x", " c: x\n + y <= 10\n - z >= -1\n d: y >= 2\n"));
  REQUIRE(m.numRows() == 3);
  CHECK(m.rowNames() == std::vector<std::string>{"c", "R1", "d"});
  CHECK(m.rowUpper()[0] == 10);
  CHECK(m.rowLower()[1] == -1);
}

TEST_CASE("LP format: unsupported sections are named", "[lp][errors]") {
  for (const char* section : {"Lazy Constraints", "User Cuts", "General Constraints", "PWLObj"}) {
    INFO(section);
    try {
      readLpString("Minimize\n obj: x\nSubject To\n c: x >= 0\n" + std::string(section) +
                       "\n c2: x >= 1\nEnd\n",
                   "case.lp");
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK(e.line() == 5);
      CHECK(e.field() == "section");
      CHECK(std::string(e.what()).find("sections are not supported") != std::string::npos);
    }
  }
  requireLpError(lp("x", " c: x >= 0\nSemi-Continuous\n x\n"), 5, 0, "section",
                 "semi-continuous variables are not supported");
}

// The MPS reader gives each model; its LP text (toLpText, numbers in 17 digits) must read to
// the same model. The files have no ranged rows, and names that are valid LP names.
TEST_CASE("LP format: LP text of Netlib and MIPLIB models reads to the MPS reader's model",
          "[lp][netlib]") {
  for (const char* file : {"netlib/afiro", "netlib/sc50a", "netlib/sc50b", "netlib/kb2",
                           "netlib/sc105", "netlib/stocfor1", "netlib/israel", "netlib/recipe",
                           "miplib3/p0033", "miplib3/enigma", "miplib3/lseu", "miplib3/mod008"}) {
    INFO(file);
    const Model m = readMps(kData + "/" + file + ".mps.gz");
    const Model back = readLpString(toLpText(m), "written.lp");
    requireSameModel(m, back);
  }
}
