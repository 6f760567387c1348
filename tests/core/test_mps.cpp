// Tests of the MPS reader and writer (core/mps.hpp): every format rule on small inline texts,
// every error path (message names file, line and field), the Netlib and MIPLIB 3 files (sizes
// against independent catalogues), round trips read -> write -> read, and the SOS files.
#include <string>
#include <unistd.h>  // getpid: per-process temporary names (parallel test runs)
#include <zlib.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "core/error.hpp"
#include "core/mps.hpp"
#include "same_model.hpp"

using namespace discern::core;
using discern::test::requireSameModel;
namespace fs = std::filesystem;

namespace {

const std::string kData = DISCERN_DATA_DIR;
const std::string kFixtures = std::string(DISCERN_TEST_DIR) + "/core/data";

/// Reads MPS text and requires an InputError whose message names source, line and field.
void requireError(const std::string& text, long line, const std::string& field,
                  const std::string& words) {
  try {
    readMpsString(text, "case.mps");
    FAIL("no error for:\n" << text);
  } catch (const InputError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(e.file() == "case.mps");
    CHECK(e.line() == line);
    CHECK(e.field() == field);
    CHECK(what.find("case.mps:" + std::to_string(line) + ":") != std::string::npos);
    CHECK(what.find("field '" + field + "'") != std::string::npos);
    CHECK(what.find(words) != std::string::npos);
  }
}

/// A(i, j) of a model's matrix (0 when absent).
double coefficient(const Model& m, int i, int j) {
  const SparseMatrix& a = m.matrix();
  for (int k = a.start[j]; k < a.start[j + 1]; ++k)
    if (a.index[k] == i) return a.value[k];
  return 0.0;
}

int col(const Model& m, const std::string& name) {
  auto j = m.findColumn(name);
  REQUIRE(j.has_value());
  return *j;
}
int row(const Model& m, const std::string& name) {
  auto i = m.findRow(name);
  REQUIRE(i.has_value());
  return *i;
}

std::vector<std::string> filesIn(const std::string& dir, const std::string& suffix) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string p = e.path().string();
    if (p.size() >= suffix.size() &&
        p.compare(p.size() - suffix.size(), suffix.size(), suffix) == 0)
      out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string stem(const std::string& path) {
  std::string s = fs::path(path).filename().string();
  return s.substr(0, s.find('.'));
}

const char* kSmall = R"(* a small LP with every row type
NAME          SMALL
ROWS
 N  cost
 L  lim
 G  low
 E  bal
 N  spare
COLUMNS
    x         cost      1            lim       2
    x         bal       1            spare     9
    y         cost      -1.5
    y         low       1            bal       -1
RHS
    RHS       lim       10           low       -2
    RHS       bal       0.5          spare     4
ENDATA
)";

}  // namespace

// ---- the format rules --------------------------------------------------------------------------

TEST_CASE("free MPS: rows, columns, rhs and default bounds", "[mps]") {
  const Model m = readMpsString(kSmall);
  CHECK(m.name() == "SMALL");
  CHECK(m.objectiveName() == "cost");
  CHECK(m.sense() == ObjectiveSense::Minimize);
  REQUIRE(m.numRows() == 3);  // the second N row 'spare' is dropped
  REQUIRE(m.numColumns() == 2);
  CHECK_FALSE(m.findRow("spare"));
  CHECK(m.rowNames() == std::vector<std::string>{"lim", "low", "bal"});
  CHECK(m.columnNames() == std::vector<std::string>{"x", "y"});
  CHECK(m.cost() == std::vector<double>{1.0, -1.5});
  CHECK(m.rowLower() == std::vector<double>{-kInf, -2.0, 0.5});
  CHECK(m.rowUpper() == std::vector<double>{10.0, kInf, 0.5});
  CHECK(m.colLower() == std::vector<double>{0.0, 0.0});
  CHECK(m.colUpper() == std::vector<double>{kInf, kInf});
  CHECK(m.matrix().nonzeros() == 4);
  CHECK(coefficient(m, 0, 0) == 2.0);
  CHECK(coefficient(m, 2, 0) == 1.0);
  CHECK(coefficient(m, 1, 1) == 1.0);
  CHECK(coefficient(m, 2, 1) == -1.0);
  CHECK(m.objectiveConstant() == 0.0);
  CHECK(m.numIntegers() == 0);
}

TEST_CASE("RHS on the objective row gives the objective constant -RHS", "[mps]") {
  const Model m = readMpsString(
      "NAME\nROWS\n N obj\n L c\nCOLUMNS\n x obj 1 c 1\nRHS\n RHS obj 2.5 c 1\nENDATA\n");
  CHECK(m.name().empty());
  CHECK(m.objectiveConstant() == -2.5);
  CHECK(m.rowUpper()[0] == 1.0);
  const double x[] = {1.0};
  CHECK(m.objectiveValue(x) == Approx(-1.5));
}

TEST_CASE("RANGES follow the sign rules of each row type", "[mps]") {
  const Model m = readMpsString(R"(NAME R
ROWS
 N obj
 E ePlus
 E eMinus
 E eZero
 L l
 G g
 L lNeg
 G gNeg
COLUMNS
 x obj 1 ePlus 1
 x eMinus 1 eZero 1
 x l 1 g 1
 x lNeg 1 gNeg 1
RHS
 RHS ePlus 10 eMinus 10
 RHS eZero 10 l 10
 RHS g 10 lNeg 10
 RHS gNeg 10
RANGES
 RNG ePlus 4 eMinus -4
 RNG eZero 0 l 4
 RNG g 4 lNeg -4
 RNG gNeg -4
ENDATA
)");
  const std::map<std::string, std::pair<double, double>> expected = {
      {"ePlus", {10, 14}}, {"eMinus", {6, 10}}, {"eZero", {10, 10}}, {"l", {6, 10}},
      {"g", {10, 14}},     {"lNeg", {6, 10}},   {"gNeg", {10, 14}}};
  for (const auto& [name, bounds] : expected) {
    INFO(name);
    CHECK(m.rowLower()[row(m, name)] == bounds.first);
    CHECK(m.rowUpper()[row(m, name)] == bounds.second);
  }
}

TEST_CASE("BOUNDS: every bound type", "[mps]") {
  const Model m = readMpsString(R"(NAME B
ROWS
 N obj
 L c
COLUMNS
 up obj 1 c 1
 lo c 1
 fx c 1
 fr c 1
 mi c 1
 pl c 1
 bv c 1
 li c 1
 ui c 1
 upneg c 1
 loupneg c 1
 mixed c 1
 big c 1
RHS
 RHS c 1
BOUNDS
 UP BND up 4
 LO BND lo -2.5
 FX BND fx 3
 FR BND fr
 MI BND mi
 UP BND mi 7
 PL BND pl
 BV BND bv
 LI BND li -3
 UI BND ui 8
 UP BND upneg -2
 LO BND loupneg -5
 UP BND loupneg -1
 UP BND mixed 1
 LO BND mixed 2
 UP BND mixed 3
 UP BND big 1e30
 LO BND big -1e+31
ENDATA
)");
  auto bounds = [&](const char* name) {
    const int j = col(m, name);
    return std::make_pair(m.colLower()[j], m.colUpper()[j]);
  };
  using P = std::pair<double, double>;
  CHECK(bounds("up") == P{0, 4});
  CHECK(bounds("lo") == P{-2.5, kInf});
  CHECK(bounds("fx") == P{3, 3});
  CHECK(bounds("fr") == P{-kInf, kInf});
  CHECK(bounds("mi") == P{-kInf, 7});
  CHECK(bounds("pl") == P{0, kInf});
  CHECK(bounds("bv") == P{0, 1});
  CHECK(bounds("li") == P{-3, kInf});
  CHECK(bounds("ui") == P{0, 8});
  CHECK(bounds("upneg") == P{-kInf, -2});  // UP < 0 with default lower 0: lower = -inf
  CHECK(bounds("loupneg") == P{-5, -1});   // lower was set explicitly: kept
  CHECK(bounds("mixed") == P{2, 3});       // checked after all of BOUNDS, not per line
  CHECK(bounds("big") == P{-kInf, kInf});  // |value| >= 1e30 is infinite
  CHECK(m.types()[col(m, "bv")] == VarType::Integer);
  CHECK(m.types()[col(m, "li")] == VarType::Integer);
  CHECK(m.types()[col(m, "ui")] == VarType::Integer);
  CHECK(m.types()[col(m, "up")] == VarType::Continuous);
  CHECK(m.numIntegers() == 3);
}

TEST_CASE("BOUNDS, RHS and RANGES lines may omit the set name; other sets are ignored", "[mps]") {
  const Model m = readMpsString(R"(NAME S
ROWS
 N obj
 L a
 L b
COLUMNS
 x a 1 b 1
 y a 1
RHS
 a 3
 RHS b 4
 OTHER a 100
RANGES
 b 1
BOUNDS
 UP x 5
 UP BND y 6
 UP OTHER y 50
 FR x
ENDATA
)");
  CHECK(m.rowUpper() == std::vector<double>{3, 4});
  CHECK(m.rowLower() == std::vector<double>{-kInf, 3});
  CHECK(m.colLower() == std::vector<double>{-kInf, 0});
  CHECK(m.colUpper() == std::vector<double>{kInf, 6});
}

TEST_CASE("OBJSENSE on the same line, on the next line, in every spelling", "[mps]") {
  const std::string body = "ROWS\n N obj\nCOLUMNS\n x obj 1\nENDATA\n";
  CHECK(readMpsString("NAME a\nOBJSENSE\n    MAX\n" + body).sense() == ObjectiveSense::Maximize);
  CHECK(readMpsString("NAME a\nOBJSENSE\n    MAXIMIZE\n" + body).sense() ==
        ObjectiveSense::Maximize);
  CHECK(readMpsString("NAME a\nOBJSENSE MAX\n" + body).sense() == ObjectiveSense::Maximize);
  CHECK(readMpsString("OBJSENSE    MAXIMIZE\n" + body).sense() == ObjectiveSense::Maximize);
  CHECK(readMpsString("NAME a\nOBJSENSE\n    MIN\n" + body).sense() == ObjectiveSense::Minimize);
  CHECK(readMpsString("NAME a\nOBJSENSE MINIMIZE\n" + body).sense() == ObjectiveSense::Minimize);
  CHECK(readMpsString("NAME a\n" + body).sense() == ObjectiveSense::Minimize);
}

TEST_CASE("OBJNAME picks the objective among several N rows", "[mps]") {
  const Model m = readMpsString(
      "NAME a\nOBJNAME second\nROWS\n N first\n N second\n L c\nCOLUMNS\n x first 1 second 2\n"
      " x c 1\nRHS\n RHS first 5 second 7\nENDATA\n");
  CHECK(m.objectiveName() == "second");
  CHECK(m.cost()[0] == 2.0);
  CHECK(m.objectiveConstant() == -7.0);
  CHECK(m.numRows() == 1);
}

TEST_CASE("MARKER INTORG/INTEND: integer columns without bounds are binary", "[mps]") {
  const Model m = readMpsString(R"(NAME I
ROWS
 N obj
 L c
COLUMNS
 c0 obj 1 c 1
 M1 'MARKER' 'INTORG'
 i1 obj 1 c 1
 i2 c 1
 i3 c 1
 M2 'MARKER' 'INTEND'
 c1 c 1
 MARKER                 'MARKER'                 'INTORG'
 i4 c 1
 MARKER                 'MARKER'                 'INTEND'
RHS
 RHS c 10
BOUNDS
 UP BND i2 5
 LO BND i3 -2
ENDATA
)");
  using T = VarType;
  CHECK(m.types() == std::vector<T>{T::Continuous, T::Integer, T::Integer, T::Integer,
                                    T::Continuous, T::Integer});
  CHECK(m.colUpper()[col(m, "i1")] == 1.0);  // no bounds entry: binary
  CHECK(m.colUpper()[col(m, "i4")] == 1.0);
  CHECK(m.colUpper()[col(m, "i2")] == 5.0);  // bounds entry: general integer
  CHECK(m.colLower()[col(m, "i3")] == -2.0);
  CHECK(m.colUpper()[col(m, "i3")] == kInf);
  CHECK(m.colUpper()[col(m, "c0")] == kInf);  // continuous columns keep [0, inf]
  CHECK(m.colUpper()[col(m, "c1")] == kInf);
}

TEST_CASE("SOS section: headers with priorities, members with and without set names", "[mps]") {
  const Model m = readMpsString(R"(NAME S
ROWS
 N obj
COLUMNS
 a obj 1
 b obj 1
 c obj 1
 d obj 1
SOS
 S1 SOS       first     3
    a         1
    b         2.5
 S2 SOS second
    second    c         10
    second    d         20
    second    a         30
ENDATA
)");
  REQUIRE(m.sosSets().size() == 2);
  const SosSet& s1 = m.sosSets()[0];
  CHECK(s1.type == SosType::One);
  CHECK(s1.name == "first");
  CHECK(s1.priority == 3);
  CHECK(s1.columns == std::vector<int>{0, 1});
  CHECK(s1.weights == std::vector<double>{1.0, 2.5});
  const SosSet& s2 = m.sosSets()[1];
  CHECK(s2.type == SosType::Two);
  CHECK(s2.priority == 0);
  CHECK(s2.columns == std::vector<int>{2, 3, 0});
  CHECK(s2.weights == std::vector<double>{10, 20, 30});
  CHECK(m.isMip());
}

TEST_CASE("comments with tabs, blank lines, tabs between fields, CRLF endings", "[mps]") {
  const Model m = readMpsString(
      "* comment\twith a tab\r\n\r\nNAME\tT\r\nROWS\r\n N\tobj\r\n   \r\n G\tc\r\n"
      "*\t\tindented comment\r\nCOLUMNS\r\n\tx\tobj\t+2\tc\t1.\r\nRHS\r\n\tRHS\tc\t.5\r\n"
      "ENDATA\r\nanything after ENDATA is ignored\r\n");
  CHECK(m.name() == "T");
  CHECK(m.cost()[0] == 2.0);
  CHECK(m.rowLower()[0] == 0.5);
  CHECK(m.rowNames()[0] == "c");
}

TEST_CASE("fixed-column MPS: blanks inside names and blank set names (fixture file)", "[mps]") {
  const Model m = readMps(kFixtures + "/fixed_spaces.mps");
  CHECK(m.name() == "FIXED");
  CHECK(m.rowNames() == std::vector<std::string>{"LIM 1", "LIM 2", "BAL"});
  CHECK(m.columnNames() == std::vector<std::string>{"X ONE", "Y TWO"});
  CHECK(m.cost() == std::vector<double>{1.0, 2.0});
  CHECK(m.objectiveConstant() == 3.0);
  CHECK(m.rowLower() == std::vector<double>{-kInf, 1.0, 0.0});
  CHECK(m.rowUpper() == std::vector<double>{4.0, kInf, 2.0});
  CHECK(m.colLower() == std::vector<double>{0.0, -kInf});
  CHECK(m.colUpper() == std::vector<double>{3.0, kInf});
  CHECK(coefficient(m, row(m, "LIM 1"), 0) == 1.0);
  CHECK(coefficient(m, row(m, "BAL"), 1) == -1.0);
  CHECK(m.matrix().nonzeros() == 4);
}

TEST_CASE("fixed-column MPS reads to the same model as its free-format twin", "[mps]") {
  // The twin spells each name with '_' for the blank and names every set: requireSameModel
  // compares names with blanks read as '_'.
  requireSameModel(readMps(kFixtures + "/fixed_spaces.mps"),
                   readMps(kFixtures + "/fixed_spaces_free.mps"));
}

namespace {
/// fixed_spaces.mps with line `line` (1-based) replaced by `text`.
std::string fixedSpacesWith(int line, const std::string& text) {
  std::ifstream in(kFixtures + "/fixed_spaces.mps");
  std::string out, l;
  for (int k = 1; std::getline(in, l); ++k) out += (k == line ? text : l) + "\n";
  return out;
}

/// requireError, and the error also names the column.
void requireErrorAt(const std::string& text, long line, long column, const std::string& field,
                    const std::string& words) {
  requireError(text, line, field, words);
  try {
    readMpsString(text, "case.mps");
  } catch (const InputError& e) {
    CHECK(e.column() == column);
    CHECK(std::string(e.what()).find("case.mps:" + std::to_string(line) + ":" +
                                     std::to_string(column) + ":") != std::string::npos);
  }
}
}  // namespace

// A number field is a number from its first character to its last, in both readings of a line:
// what the free split rejects is never read as a shorter number by the fixed columns.
TEST_CASE("MPS numbers: the whole field, within the range of double", "[mps][errors]") {
  const std::string head = "NAME e\nROWS\n N obj\n L c\nCOLUMNS\n x obj 1 c 1\n";  // lines 1-6
  SECTION("free lines (not of fixed layout) report the free reading") {
    // 1e400 ends at column 37, past field 4 (25-36): cut there it would read as 1e40.
    requireError(head + "RHS\n    RHS       c                   1e400\nENDATA\n", 8, "value",
                 "bad number '1e400' (out of the range of double)");
    requireError(head + "RHS\n    RHS       c                 3.0.1\nENDATA\n", 8, "value",
                 "bad number '3.0.1'");
    requireError(head + " y c 1e-400\nENDATA\n", 7, "value", "out of the range of double");
    requireError(head + " y c -1e309\nENDATA\n", 7, "value", "out of the range of double");
    requireError(head + "BOUNDS\n UP BND x 2.5e\nENDATA\n", 8, "value", "bad number '2.5e'");
    requireError(head + "RANGES\n RNG c 0x10\nENDATA\n", 8, "value", "bad number '0x10'");
  }
  SECTION("fixed lines: a value running past its field is an error naming the column") {
    // Line 15 of fixed_spaces.mps is "              LIM 1               4.   LIM 2 ...".
    requireErrorAt(fixedSpacesWith(15, "              LIM 1               4.00000000001"), 15,
                   37, "fixed columns",
                   "'4.00000000001' (columns 35-47) runs past field 4 (columns 25-36)");
    requireErrorAt(fixedSpacesWith(13, "    Y TWO     BAL              -1e400"), 13, 37,
                   "fixed columns", "'-1e400' (columns 32-37) runs past field 4");
    requireErrorAt(fixedSpacesWith(13, "    Y TWO     BAL                -1.0.1"), 13, 37,
                   "fixed columns", "'-1.0.1' (columns 34-39) runs past field 4");
    // Text after the last field of a section, or in a field the section does not use.
    requireErrorAt(fixedSpacesWith(6, " L  LIM 1    x"), 6, 14, "fixed columns",
                   "'x' at column 14 lies outside the fixed MPS fields (columns 2-3, 5-12)");
    requireErrorAt(fixedSpacesWith(21, " MI           Y TWO                 7"), 21, 37,
                   "fixed columns",
                   "'7' at column 37 lies outside the fixed MPS fields (columns 2-3, 5-12, "
                   "15-22, 25-36)");
    requireErrorAt(
        fixedSpacesWith(16, "              COST               -3.                          junk"),
        16, 63, "fixed columns", "'junk' at column 63 lies outside the fixed MPS fields");
  }
  SECTION("fixed lines: a value inside its field must parse as a whole") {
    requireError(fixedSpacesWith(13, "    Y TWO     BAL            -1e400"), 13, "value",
                 "bad number '-1e400' (out of the range of double)");
    requireError(fixedSpacesWith(13, "    Y TWO     BAL            -1.0.1"), 13, "value",
                 "bad number '-1.0.1'");
    requireError(fixedSpacesWith(13, "    Y TWO     BAL            -1 0"), 13, "value",
                 "bad number '-1 0'");
  }
  SECTION("values that fill their field exactly still read") {
    const Model m = readMpsString(fixedSpacesWith(13, "    Y TWO     BAL       -1.000000000"));
    CHECK(coefficient(m, row(m, "BAL"), col(m, "Y TWO")) == -1.0);
  }
}

TEST_CASE("MPS quadratic sections are rejected", "[mps][errors]") {
  const std::string head = "NAME e\nROWS\n N obj\n L c\nCOLUMNS\n x obj 1 c 1\n";  // lines 1-6
  for (const char* section : {"QUADOBJ", "QMATRIX", "QSECTION"})
    requireError(head + section + "\n x x 1\nENDATA\n", 7, "section",
                 "quadratic objectives are not supported (" + std::string(section) + " section)");
  requireError(head + "QCMATRIX c\n x x 1\nENDATA\n", 7, "section",
               "quadratic constraints are not supported");
}

// Sizes from the Netlib index (netlib.org/lp/data/readme): rows including the objective,
// columns, nonzeros including the objective row.
TEST_CASE("the five fixed-format Netlib files", "[mps][netlib][netlib-data]") {
  struct Size {
    const char* name;
    int rows, cols, nonzeros;
  };
  const Size sizes[] = {{"blend", 75, 83, 521},
                        {"dfl001", 6072, 12230, 41873},
                        {"forplan", 162, 421, 4916},
                        {"gfrd-pnc", 617, 1092, 3467},
                        {"sierra", 1228, 2036, 9252}};
  for (const Size& s : sizes) {
    INFO(s.name);
    const Model m = readMps(kData + "/netlib/" + s.name + ".mps.gz");
    int cost_nonzeros = 0;
    for (double c : m.cost()) cost_nonzeros += (c != 0.0);
    CHECK(m.numRows() + 1 == s.rows);
    CHECK(m.numColumns() == s.cols);
    CHECK(m.matrix().nonzeros() + cost_nonzeros == s.nonzeros);
  }
  // Spot checks of values that only the fixed split gets right.
  const Model f = readMps(kData + "/netlib/forplan.mps.gz");
  CHECK(f.rowUpper()[row(f, "AZ 100")] == 2800.0);
  CHECK(f.rowLower()[row(f, "LTSYCT")] == 10.0);  // G row with RANGES 284990
  CHECK(f.rowUpper()[row(f, "LTSYCT")] == 285000.0);
  CHECK(f.colUpper()[col(f, "DEDO3 11")] == 200000.0);
  const Model b = readMps(kData + "/netlib/blend.mps.gz");
  CHECK(b.rowUpper()[row(b, "65")] == 23.26);  // blank RHS set name
  CHECK(b.rowUpper()[row(b, "72")] == 10.0);
}

// ---- errors ------------------------------------------------------------------------------------

TEST_CASE("errors name the file, the line and the field", "[mps][errors]") {
  const std::string head = "NAME e\nROWS\n N obj\n L c\nCOLUMNS\n x obj 1 c 1\n";  // lines 1-6
  SECTION("unknown row in COLUMNS") {
    requireError(head + " y nope 1\nENDATA\n", 7, "row name", "unknown row 'nope'");
  }
  SECTION("unknown row in RHS") {
    requireError(head + "RHS\n RHS nope 1\nENDATA\n", 8, "row name", "unknown row 'nope'");
  }
  SECTION("unknown row in a 5-field RHS line whose second field is a number") {
    requireError(head + "RHS\n c 1 x 2 y\nENDATA\n", 8, "row name", "unknown row '1'");
  }
  SECTION("unknown row in RANGES") {
    requireError(head + "RANGES\n RNG nope 1\nENDATA\n", 8, "row name", "unknown row 'nope'");
  }
  SECTION("unknown column in BOUNDS") {
    requireError(head + "BOUNDS\n UP BND nope 1\nENDATA\n", 8, "column name",
                 "unknown column 'nope'");
  }
  SECTION("unknown column in SOS") {
    requireError(head + "SOS\n S1 SOS s 1\n nope 1\nENDATA\n", 9, "column name",
                 "unknown column 'nope'");
  }
  SECTION("bad number") {
    requireError(head + " y c 1.2.3\nENDATA\n", 7, "value", "bad number '1.2.3'");
    requireError(head + "RHS\n RHS c abc\nENDATA\n", 8, "value", "bad number 'abc'");
    requireError(head + "BOUNDS\n UP BND x 1x\nENDATA\n", 8, "value", "bad number '1x'");
  }
  SECTION("NaN") {
    requireError(head + " y c nan\nENDATA\n", 7, "value", "NaN");
    requireError(head + "RHS\n RHS c NaN\nENDATA\n", 8, "value", "NaN");
    requireError(head + "BOUNDS\n UP BND x nan\nENDATA\n", 8, "value", "NaN");
    requireError(head + "SOS\n S1 SOS s 1\n x nan\nENDATA\n", 9, "weight", "NaN");
  }
  SECTION("infinite coefficient") {
    requireError(head + " y c inf\nENDATA\n", 7, "value", "not finite");
  }
  SECTION("missing fields") {
    requireError(head + " y c\nENDATA\n", 7, "fields", "expected 3 or 5 fields");
    requireError("NAME e\nROWS\n N\nENDATA\n", 3, "row", "expected 2 fields");
    requireError(head + "BOUNDS\n UP BND x\nENDATA\n", 8, "value", "missing value");
    requireError(head + "RHS\n RHS c\nENDATA\n", 8, "value", "missing value");
  }
  SECTION("unknown section") {
    requireError(head + "RHSS\nENDATA\n", 7, "section", "unknown section 'RHSS'");
  }
  SECTION("data line outside a section") {
    requireError("NAME e\n x obj 1\n", 2, "section", "outside any section");
  }
  SECTION("unknown bound type") {
    requireError(head + "BOUNDS\n XX BND x 1\nENDATA\n", 8, "bound type",
                 "unknown bound type 'XX'");
  }
  SECTION("unknown row type") {
    requireError("NAME e\nROWS\n Q r\nENDATA\n", 3, "row type", "unknown row type 'Q'");
  }
  SECTION("duplicate names") {
    requireError("NAME e\nROWS\n N obj\n L c\n G c\nENDATA\n", 5, "row name",
                 "duplicate row name 'c'");
    requireError("NAME e\nROWS\n N obj\n L obj\nENDATA\n", 4, "row name",
                 "duplicate row name 'obj'");
    requireError(head + " y c 1\n x c 2\nENDATA\n", 8, "column name", "duplicate column name 'x'");
    requireError(head + " x c 2\nENDATA\n", 7, "row name", "duplicate entry for row 'c'");
    requireError(head + "SOS\n S1 SOS s\n x 1\n S2 SOS s\nENDATA\n", 10, "SOS name",
                 "duplicate SOS set name 's'");
  }
  SECTION("lower > upper after bounds") {
    requireError(head + "BOUNDS\n UP BND x 1\n LO BND x 2\nENDATA\n", 9, "bounds of column 'x'",
                 "exceeds upper bound");
    requireError(head + "BOUNDS\n FX BND x inf\nENDATA\n", 8, "bounds of column 'x'", "+inf");
  }
  SECTION("bad OBJSENSE and marker") {
    requireError("NAME e\nOBJSENSE\n    UP\n", 3, "OBJSENSE", "expected MAX");
    requireError(head + " M 'MARKER' 'INTBEGIN'\nENDATA\n", 7, "marker", "'INTORG' or 'INTEND'");
  }
  SECTION("SOS errors") {
    requireError(head + "SOS\n x 1\nENDATA\n", 8, "SOS header", "before any");
    requireError(head + "SOS\n S1 SOS s 1\n x 1\n x 2\nENDATA\n", 10, "column name", "repeated");
    requireError(head + " y c 1\nSOS\n S1 SOS s 1\n x 1\n y 1\nENDATA\n", 11, "weight", "repeated");
    requireError(head + "SOS\n S1 SOS s p\nENDATA\n", 8, "priority", "bad SOS priority 'p'");
  }
  SECTION("file ends before ENDATA") { requireError(head, 6, "ENDATA", "before ENDATA"); }
}

TEST_CASE("a missing file and a truncated gzip file give InputError",
          "[mps][errors][netlib-data]") {
  const std::string missing = kFixtures + "/no_such_file.mps";
  try {
    readMps(missing);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find(missing) != std::string::npos);
    CHECK(e.field() == "file");
  }
  // A gzip file cut in half: its text ends early, so either the read or the parse must fail.
  const fs::path dir = fs::temp_directory_path() / ("discern_test_mps_trunc_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string whole = (dir / "whole.mps.gz").string();
  writeMps(readMps(kData + "/netlib/afiro.mps.gz"), whole);
  std::ifstream in(whole, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = (dir / "cut.mps.gz").string();
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  CHECK_THROWS_AS(readMps(cut), InputError);
  fs::remove_all(dir);
}

// ---- whole test sets ----------------------------------------------------------------------------

TEST_CASE("every Netlib file reads and survives read -> write -> read unchanged",
          "[mps][netlib][netlib-data]") {
  const auto files = filesIn(kData + "/netlib", ".mps.gz");
  REQUIRE(files.size() >= 70);
  int renamed = 0;
  for (const std::string& path : files) {
    INFO(path);
    const Model a = readMps(path);
    CHECK(a.numRows() > 0);
    CHECK(a.numColumns() > 0);
    const Model b = readMpsString(writeMpsString(a), "roundtrip");
    requireSameModel(a, b);
    for (const auto& n : a.columnNames()) renamed += (n.find(' ') != std::string::npos);
  }
  CHECK(renamed > 0);  // forplan's column names with blanks were replaced and compared
  // e226 is the one Netlib problem with an objective constant (RHS -7.113 on the objective row).
  CHECK(readMps(kData + "/netlib/e226.mps.gz").objectiveConstant() == 7.113);
}

TEST_CASE("every MIPLIB 3 file matches the row/column/integer counts of OPTIMA.txt",
          "[mps][miplib][miplib3-data]") {
  std::ifstream optima(kData + "/miplib3/OPTIMA.txt");
  REQUIRE(optima.good());
  std::map<std::string, std::array<int, 3>> counts;  // name -> rows, cols, int
  std::string line;
  while (std::getline(optima, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string w; fields >> w;) f.push_back(w);
    REQUIRE(f.size() >= 6);  // name status [optimum] rows cols int lp_relaxation
    const std::size_t n = f.size();
    counts[f[0]] = {std::stoi(f[n - 4]), std::stoi(f[n - 3]), std::stoi(f[n - 2])};
  }
  const auto files = filesIn(kData + "/miplib3", ".mps.gz");
  REQUIRE(files.size() == counts.size());
  for (const std::string& path : files) {
    INFO(path);
    const Model m = readMps(path);
    REQUIRE(counts.count(stem(path)) == 1);
    const auto& c = counts[stem(path)];
    CHECK(m.numRows() == c[0]);
    CHECK(m.numColumns() == c[1]);
    CHECK(m.numIntegers() == c[2]);
    CHECK(m.sense() == ObjectiveSense::Minimize);
    requireSameModel(m, readMpsString(writeMpsString(m), "roundtrip"));
  }
}

TEST_CASE("the SOS files sos1a.mps and sos2a.mps", "[mps][sos][sos-data]") {
  const Model a = readMps(kData + "/sos/sos1a.mps");
  CHECK(a.name() == "SOS1A");
  CHECK(a.sense() == ObjectiveSense::Maximize);
  CHECK(a.cost() == std::vector<double>{0.9, 1.0, 1.1});
  CHECK(a.colUpper() == std::vector<double>{0.8, 0.6, 0.6});
  CHECK(a.rowUpper() == std::vector<double>{1.0});
  REQUIRE(a.sosSets().size() == 1);
  CHECK(a.sosSets()[0].type == SosType::One);
  CHECK(a.sosSets()[0].priority == 1);
  CHECK(a.sosSets()[0].columns == std::vector<int>{0, 1, 2});
  CHECK(a.sosSets()[0].weights == std::vector<double>{1, 2, 3});
  // The documented optimum 0.72 (s1 = 0.8) is feasible here and its value is 0.72.
  const double best[] = {0.8, 0.0, 0.0};
  CHECK(a.objectiveValue(best) == Approx(0.72));
  requireSameModel(a, readMpsString(writeMpsString(a)));

  const Model b = readMps(kData + "/sos/sos2a.mps");
  CHECK(b.sense() == ObjectiveSense::Minimize);
  REQUIRE(b.numColumns() == 7);
  REQUIRE(b.numRows() == 5);
  CHECK(b.colLower()[col(b, "s1")] == 0.8);
  CHECK(b.colLower()[col(b, "x7")] == -kInf);
  CHECK(b.colUpper()[col(b, "x8")] == kInf);
  CHECK(b.rowLower()[row(b, "e6")] == -1.3);
  CHECK(b.rowLower()[row(b, "e7")] == 1.3);
  CHECK(b.rowUpper()[row(b, "e7")] == kInf);
  REQUIRE(b.sosSets().size() == 1);
  CHECK(b.sosSets()[0].type == SosType::Two);
  CHECK(b.sosSets()[0].weights == std::vector<double>{1, 2, 3});
  requireSameModel(b, readMpsString(writeMpsString(b)));
}

// ---- the writer ---------------------------------------------------------------------------------

TEST_CASE("writer: every feature survives a round trip", "[mps][writer]") {
  Model m;
  m.setName("all features");
  m.setSense(ObjectiveSense::Maximize);
  m.setObjectiveName("profit");
  m.setObjectiveConstant(-4.25);
  const int x = m.addColumn("x", -kInf, kInf, 1.0);                  // FR
  const int y = m.addColumn("y", -kInf, -3.0, 0.5);                  // MI + UP
  const int z = m.addColumn("z", 0.0, 1.0, 0.0, VarType::Integer);   // BV
  const int w = m.addColumn("w", 0.0, kInf, 2.0, VarType::Integer);  // PL (else binary)
  const int v = m.addColumn("v", -2.0, 7.0, 0.0, VarType::Integer);  // LO + UP
  const int u = m.addColumn("u", 0.1, 0.1, 0.0);                     // FX
  const int e = m.addColumn("empty", 0.0, kInf, 0.0);                // no entries at all
  const int t = m.addColumn("t", -5.0, -1.0, 1.0);                   // LO + UP, both < 0
  m.addRow("eq", 2.0, 2.0, {x, y}, {1.0, -1.0});
  m.addRow("le", -kInf, 9.0, {z, w}, {3.0, 4.0});
  m.addRow("ge", -1.0, kInf, {v, u, t}, {1.0, 1.0, 1.0});
  m.addRow("range", 0.1, 0.3, {x, w}, {1e-3, 2.0});
  m.addRow("range2", -1e-17, 1.0 / 3.0, {x}, {1.0});
  m.addRow("free", -kInf, kInf, {y}, {1.0});
  m.addRow("range3", -1e-3, 1e7 + 0.1, {y}, {1.0});
  // lower + (upper - lower) != upper here, only the L form reads back exactly.
  m.addRow("range4", -0.5189292690574687, -0.0008689422815203738, {y}, {1.0});
  m.addSos(SosType::One, "s1", {z, w}, {1.0, 2.0}, 5);
  m.addSos(SosType::Two, "s2", {x, y, v}, {0.5, 1.5, 2.5});
  const std::string text = writeMpsString(m);
  INFO(text);
  const Model r = readMpsString(text, "written");
  CHECK(r.name() == "all_features");
  requireSameModel(m, r);
  CHECK(r.findColumn("empty") == e);
  CHECK(text.find("OBJSENSE") != std::string::npos);
  CHECK(text.find("RANGES") != std::string::npos);
  CHECK(text.find(" BV BND  z") != std::string::npos);
  CHECK(text.find(" PL BND  w") != std::string::npos);
}

TEST_CASE("writer: ranges no double can represent exactly are off by at most one ulp",
          "[mps][writer]") {
  // Here neither lower + (upper - lower) nor upper - (upper - lower) gives the other bound back.
  const std::pair<double, double> pairs[] = {{-8582235045.635724, 971504344.1930748},
                                             {-5.611636047206422e-05, 5.239835411813897e-06}};
  for (const auto& [lo, up] : pairs) {
    REQUIRE(lo + (up - lo) != up);
    REQUIRE(up - (up - lo) != lo);
    Model m;
    const int x = m.addColumn("x", 0, 1, 1);
    m.addRow("r", lo, up, {x}, {1.0});
    const Model r = readMpsString(writeMpsString(m));
    const double ulp = std::nextafter(std::max(std::fabs(lo), std::fabs(up)), kInf) -
                       std::max(std::fabs(lo), std::fabs(up));
    CHECK((r.rowLower()[0] == lo || r.rowUpper()[0] == up));  // one bound is exact
    CHECK(std::fabs(r.rowLower()[0] - lo) <= ulp);
    CHECK(std::fabs(r.rowUpper()[0] - up) <= ulp);
  }
}

TEST_CASE("writer: blanks in names become '_', collisions get a suffix", "[mps][writer]") {
  Model m;
  m.setObjectiveName("c");  // same as a constraint: the objective is renamed
  const int a = m.addColumn("a b", 0, 1, 1);
  const int b = m.addColumn("a_b", 0, 1, 1);
  m.addRow("c", -kInf, 1, {a, b}, {1, 1});
  m.addRow("r 1", -kInf, 1, {a}, {1});
  const Model r = readMpsString(writeMpsString(m));
  CHECK(r.columnNames() ==
        std::vector<std::string>{"a_b~1", "a_b"});  // unchanged names keep theirs
  CHECK(r.rowNames() == std::vector<std::string>{"c", "r_1"});
  CHECK(r.objectiveName() == "c~1");
  CHECK(r.cost() == std::vector<double>{1, 1});
  CHECK(r.matrix().nonzeros() == 3);
}

TEST_CASE("writeMps: gzip by suffix, temporary file renamed, nothing left on failure",
          "[mps][writer][netlib-data]") {
  const fs::path dir = fs::temp_directory_path() / ("discern_test_mps_write_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Model m = readMps(kData + "/netlib/afiro.mps.gz");

  const std::string gz = (dir / "afiro.mps.gz").string();
  writeMps(m, gz);
  {
    std::ifstream in(gz, std::ios::binary);
    unsigned char magic[2] = {0, 0};
    in.read(reinterpret_cast<char*>(magic), 2);
    CHECK(magic[0] == 0x1f);  // gzip magic number
    CHECK(magic[1] == 0x8b);
  }
  requireSameModel(m, readMps(gz));

  const std::string plain = (dir / "afiro.mps").string();
  std::ofstream(plain) << "old content";
  writeMps(m, plain);  // replaces the old file
  std::ifstream in(plain);
  std::string first;
  std::getline(in, first);
  CHECK(first.rfind("NAME", 0) == 0);
  requireSameModel(m, readMps(plain));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file();
  CHECK(files == 2);  // no temporary files left behind

  const std::string bad = (dir / "no_such_dir" / "x.mps").string();
  CHECK_THROWS_AS(writeMps(m, bad), InputError);
  CHECK_FALSE(fs::exists(dir / "no_such_dir"));
  fs::remove_all(dir);
}

// ---- the CPLEX LP format reader (core/lp_format_reader.hpp) ------------------------------------

#include "core/lp_format_reader.hpp"

namespace {
void requireLpError(const std::string& text, long line, const std::string& field,
                    const std::string& words) {
  try {
    readLpString(text, "case.lp");
    FAIL("no error for:\n" << text);
  } catch (const InputError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(e.line() == line);
    CHECK(what.find("case.lp:" + std::to_string(line) + ":") != std::string::npos);
    CHECK(what.find("field '" + field + "'") != std::string::npos);
    CHECK(what.find(words) != std::string::npos);
  }
}
}  // namespace

TEST_CASE("LP format: objective, rows, bounds, integers, SOS", "[lp]") {
  const Model m = readLpString(R"(\ a comment
Maximize
 profit: 2 x + 3y - z + 1.5 \ trailing comment
Subject To
 c1: x + y <= 4
 c2: x - 2 y
     >= -2
 - z + 3 =< +5
 c4: 2 x + 2 x = 6
Bounds
 0 <= x <= 3
 y >= -1
 z free
 -inf <= w <= 8
 10 >= v
 u = 2.5
General
 y
Binary
 b
SOS
 s1: S1:: x:1 y:2
 S2:: y:1 z:2
   w:3
End
)");
  CHECK(m.sense() == ObjectiveSense::Maximize);
  CHECK(m.objectiveName() == "profit");
  CHECK(m.objectiveConstant() == 1.5);
  CHECK(m.columnNames() == std::vector<std::string>{"x", "y", "z", "w", "v", "u", "b"});
  CHECK(m.cost() == std::vector<double>{2, 3, -1, 0, 0, 0, 0});
  REQUIRE(m.numRows() == 4);
  CHECK(m.rowNames() == std::vector<std::string>{"c1", "c2", "R2", "c4"});
  CHECK(m.rowLower() == std::vector<double>{-kInf, -2, -kInf, 6});
  CHECK(m.rowUpper() == std::vector<double>{4, kInf, 2, 6});  // -z + 3 <= 5: -z <= 2
  CHECK(coefficient(m, 1, 1) == -2.0);
  CHECK(coefficient(m, 2, 2) == -1.0);
  CHECK(coefficient(m, 3, 0) == 4.0);  // repeated terms are summed
  CHECK(m.colLower() == std::vector<double>{0, -1, -kInf, -kInf, 0, 2.5, 0});
  CHECK(m.colUpper() == std::vector<double>{3, kInf, kInf, 8, 10, 2.5, 1});
  using T = VarType;
  CHECK(m.types() == std::vector<T>{T::Continuous, T::Integer, T::Continuous, T::Continuous,
                                    T::Continuous, T::Continuous, T::Integer});
  REQUIRE(m.sosSets().size() == 2);
  CHECK(m.sosSets()[0].name == "s1");
  CHECK(m.sosSets()[0].columns == std::vector<int>{0, 1});
  CHECK(m.sosSets()[1].type == SosType::Two);
  CHECK(m.sosSets()[1].columns == std::vector<int>{1, 2, 3});
  CHECK(m.sosSets()[1].weights == std::vector<double>{1, 2, 3});
}

TEST_CASE("LP format: errors name the file, the line and the field", "[lp][errors]") {
  requireLpError("x + y\nMinimize\nEnd\n", 1, "section", "before the objective");
  requireLpError("Minimize\n x\nSubject To\n c: x + y\nEnd\n", 5, "constraint 'c'",
                 "missing comparison");
  requireLpError("Minimize\n x\nSubject To\n c: x <= y\nEnd\n", 4, "constraint 'c'",
                 "expected a number");
  requireLpError("Minimize\n x\nSubject To\n c: x <= 1\n c: x >= 0\nEnd\n", 5, "constraint 'c'",
                 "duplicate row name");
  requireLpError("Minimize\n x\nBounds\n x <= -1\nEnd\n", 4, "bounds of 'x'",
                 "lower bound exceeds");
  requireLpError("Minimize\n x\nSOS\n S3:: x:1\nEnd\n", 4, "SOS", "expected S1 or S2");
  requireLpError("Minimize\n x\nSOS\n S1:: x:1 q:2\nEnd\n", 4, "SOS", "unknown column 'q'");
  requireLpError("Minimize\n x\nSemi-continuous\n x\nEnd\n", 3, "section", "not supported");
  requireLpError("Minimize\n x\n", 2, "End", "before End");
}

// Sizes from the comments of sos/OPTIMA.txt; tpesc's "6695 rows" count the
// 6630 SOS1 sets as constraints (65 linear rows + 6630).
TEST_CASE("LP format: the SOS test files", "[lp][sos][sos-data]") {
  struct Expect {
    const char* file;
    ObjectiveSense sense;
    int rows, cols, sos1, sos2;
  };
  const Expect expected[] = {{"sparse2.lp", ObjectiveSense::Maximize, 32, 64, 32, 0},
                             {"tpesc.lp", ObjectiveSense::Minimize, 6695 - 6630, 750, 6630, 0},
                             {"findRoot.lp", ObjectiveSense::Maximize, -1, -1, 0, 1},
                             {"pcu_0.01.lp", ObjectiveSense::Minimize, -1, -1, 0, 15},
                             {"pcu_0.1.lp", ObjectiveSense::Minimize, -1, -1, 0, 15}};
  for (const Expect& e : expected) {
    INFO(e.file);
    const Model m = readLp(kData + "/sos/" + e.file);
    CHECK(m.sense() == e.sense);
    if (e.rows >= 0) CHECK(m.numRows() == e.rows);
    if (e.cols >= 0) CHECK(m.numColumns() == e.cols);
    int sos1 = 0, sos2 = 0;
    for (const SosSet& s : m.sosSets()) (s.type == SosType::One ? sos1 : sos2) += 1;
    CHECK(sos1 == e.sos1);
    CHECK(sos2 == e.sos2);
    // The MPS writer carries everything the LP file held.
    requireSameModel(m, readMpsString(writeMpsString(m)));
  }
  // sparse2: 32 SOS1 pairs {x#i free, z#i integer [0,1]}.
  const Model s = readLp(kData + "/sos/sparse2.lp");
  const int x1 = col(s, "x#1"), z1 = col(s, "z#1");
  CHECK(s.colLower()[x1] == -kInf);
  CHECK(s.colUpper()[x1] == kInf);
  CHECK(s.types()[z1] == VarType::Integer);
  CHECK(s.colUpper()[z1] == 1.0);
  CHECK(s.sosSets()[0].columns == std::vector<int>{x1, z1});
  CHECK(s.numIntegers() == 32);
  // findRoot: one SOS2 with weights 0..N over all N+1 columns.
  const Model f = readLp(kData + "/sos/findRoot.lp");
  REQUIRE(f.sosSets().size() == 1);
  const SosSet& set = f.sosSets()[0];
  CHECK(set.name == "SOS2");
  REQUIRE(static_cast<int>(set.columns.size()) == f.numColumns());
  for (std::size_t k = 0; k < set.weights.size(); ++k)
    CHECK(set.weights[k] == static_cast<double>(k));
  // tpesc header: 750 variables, all continuous.
  CHECK(readLp(kData + "/sos/tpesc.lp").numIntegers() == 0);
}

// ---- robustness ---------------------------------------------------------------------------------

namespace {
/// Applies `count` random edits (delete, insert, replace a character; cut the text) to `text`
/// and parses each result: a parse either succeeds or throws InputError, nothing else.
template <class Parse>
void requireOnlyInputErrors(const std::string& text, int count, unsigned seed, Parse parse) {
  std::mt19937 gen(seed);
  const std::string alphabet = " \t\n*:+-.0123456789eEinfINFNaSOBDMXUPLGR'";
  int failures = 0;
  for (int k = 0; k < count; ++k) {
    std::string t = text;
    const int edits = 1 + static_cast<int>(gen() % 3);
    for (int e = 0; e < edits && !t.empty(); ++e) {
      const std::size_t at = gen() % t.size();
      const char c = alphabet[gen() % alphabet.size()];
      switch (gen() % 4) {
        case 0:
          t.erase(at, 1);
          break;
        case 1:
          t.insert(t.begin() + static_cast<long>(at), c);
          break;
        case 2:
          t[at] = c;
          break;
        default:
          t.resize(at);
          break;
      }
    }
    try {
      parse(t);
    } catch (const InputError&) {
      ++failures;
    } catch (const std::exception& e) {
      FAIL("not an InputError: " << e.what() << "\n" << t);
    }
  }
  CHECK(failures > 0);  // the edits did reach the error paths
}
}  // namespace

TEST_CASE("randomly damaged files give InputError, never a crash",
          "[mps][lp][errors][netlib-data][sos-data]") {
  std::string afiro = writeMpsString(readMps(kData + "/netlib/afiro.mps.gz"));
  requireOnlyInputErrors(afiro, 1500, 1, [](const std::string& t) { readMpsString(t); });
  std::ifstream fixed(kFixtures + "/fixed_spaces.mps");
  const std::string fixed_text((std::istreambuf_iterator<char>(fixed)),
                               std::istreambuf_iterator<char>());
  requireOnlyInputErrors(fixed_text, 1500, 2, [](const std::string& t) { readMpsString(t); });
  std::ifstream sos(kData + "/sos/sos2a.mps");
  const std::string sos_text((std::istreambuf_iterator<char>(sos)),
                             std::istreambuf_iterator<char>());
  requireOnlyInputErrors(sos_text, 1500, 3, [](const std::string& t) { readMpsString(t); });
  const std::string lp =
      "Maximize\n obj: 2 x + 3 y\nSubject To\n c1: x + y <= 4\n c2: x - y >= -2\nBounds\n"
      " 0 <= x <= 3\n y free\nGeneral\n y\nSOS\n s: S1:: x:1 y:2\nEnd\n";
  requireOnlyInputErrors(lp, 1500, 4, [](const std::string& t) { readLpString(t); });
}
