// SampleSet, CSV read/write (columns by name, errors with file, line, column; the reader of
// core/csv_table.hpp), input scaling.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <string>

#include "abstraction/csv.hpp"
#include "abstraction/input_scaling.hpp"
#include "abstraction/sample_set.hpp"
#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "core/line_reader.hpp"

using namespace discern;
using namespace discern::abstraction;

namespace {

SampleSet readText(const std::string& text, const CsvColumns& cols) {
  core::StringLineReader in(text, "mem.csv");
  return readSamplesCsv(in, cols);
}

CsvColumns xyz() {
  CsvColumns c;
  c.inputs = {"y", "x"};
  c.output = "z";
  return c;
}

/// The InputError of reading `text`, checked to name file, line and column.
void expectError(const std::string& text, long line, const std::string& field, const CsvColumns& cols = xyz()) {
  try {
    readText(text, cols);
    FAIL("no error for:\n" << text);
  } catch (const core::InputError& e) {
    INFO(e.what());
    CHECK(e.file() == "mem.csv");
    CHECK(e.line() == line);
    CHECK(e.field() == field);
    CHECK(std::string(e.what()).find("mem.csv:" + std::to_string(line)) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("CSV columns are chosen by name, in the order asked", "[abstraction][csv]") {
  const SampleSet s = readText("x, y ,z,other\n1,2,3,a\n# comment\n\n4,5,6,b\n", xyz());
  REQUIRE(s.size() == 2);
  REQUIRE(s.dim() == 2);
  CHECK(s.q(0)[0] == 2.0);  // y first
  CHECK(s.q(0)[1] == 1.0);
  CHECK(s.p(1) == 6.0);
  CHECK(s.epsQ(0) == 0.0);
  CHECK(s.input_names == std::vector<std::string>{"y", "x"});
}

TEST_CASE("CSV noise columns and defaults", "[abstraction][csv]") {
  CsvColumns c = xyz();
  c.eps_p_column = "ep";
  c.eps_q = 0.25;
  const SampleSet s = readText("x,y,z,ep\n1,2,3,0.5\n", c);
  CHECK(s.epsP(0) == 0.5);
  CHECK(s.epsQ(0) == 0.25);
  expectError("x,y,z,ep\n1,2,3,-1\n", 2, "ep", c);
}

TEST_CASE("Malformed CSV is rejected with file, line and column", "[abstraction][csv]") {
  expectError("x,y,z\n1,2,3\n1,abc,3\n", 3, "y");
  expectError("x,y,z\n1,2,nan\n", 2, "z");
  expectError("x,y,z\n1,2,inf\n", 2, "z");
  expectError("x,y,z\n1,2,3x\n", 2, "z");
  expectError("x,y,z\n1,,3\n", 2, "y");
  expectError("x,y,w\n1,2,3\n", 1, "z");         // missing column
  expectError("x,q,z\n1,2,3\n", 1, "y");
  try {
    readText("x,y,z\n1,2,3\n1,2\n", xyz());
    FAIL("short line accepted");
  } catch (const core::InputError& e) {
    CHECK(e.line() == 3);
  }
  CHECK_THROWS_AS(readSamplesCsv("/nonexistent/dir/file.csv", xyz()), core::InputError);
}

TEST_CASE("CSV header: a UTF-8 byte order mark is dropped, a repeated name is an error", "[abstraction][csv]") {
  const SampleSet s = readText("\xEF\xBB\xBFx,y,z\n1,2,3\n", xyz());
  REQUIRE(s.size() == 1);
  CHECK(s.q(0)[0] == 2.0);
  CHECK(s.q(0)[1] == 1.0);
  CHECK(s.p(0) == 3.0);
  // The mark only counts at the very start of the file: later, it is part of the name "x".
  expectError("# comment\n\xEF\xBB\xBFx,y,z\n1,2,3\n", 2, "x");
  expectError("x,y,z,y\n1,2,3,4\n", 1, "y");
  expectError("\xEF\xBB\xBFz,x,x\n1,2,3\n", 1, "x");
  expectError("x,y,z\n1,2,3,4\n", 2, "");  // more fields than the header
  expectError("x,y,z\n\n1,2\n", 3, "z");   // fewer: the first missing column is named
}

TEST_CASE("CsvReader: columns by name, empty fields, blanks as separators, extra fields", "[abstraction][csv]") {
  const std::string text = "t,y,note\n0,1.5,a\n1,,b\n";
  core::StringLineReader in(text, "traj.csv");
  core::CsvReader rows(in);
  CHECK(rows.headerLine() == 1);
  const int y = rows.column("y");
  CHECK(rows.findColumn("z") == -1);
  CHECK_THROWS_WITH(rows.column("z"), Catch::Contains("traj.csv:1:") && Catch::Contains("'z'"));
  REQUIRE(rows.next());
  CHECK(rows.number(y) == 1.5);
  CHECK(rows.integer(rows.column("t")) == 0);
  CHECK_THROWS_WITH(rows.number(rows.column("note")), Catch::Contains("traj.csv:2:") && Catch::Contains("'note'"));
  REQUIRE(rows.next());
  CHECK(rows.empty(y));
  CHECK_THROWS_WITH(rows.number(y), Catch::Contains("traj.csv:3:") && Catch::Contains("'y'"));
  CHECK_FALSE(rows.next());

  // NGSIM-style text: runs of blanks, more fields than the header allowed when asked.
  const std::string blanks = "Vehicle_ID  Frame_ID\n  7   12  extra\n";
  core::StringLineReader in2(blanks, "ngsim.txt");
  core::CsvOptions o;
  o.delimiter = 0;
  o.exact_fields = false;
  core::CsvReader r2(in2, o);
  REQUIRE(r2.header() == std::vector<std::string>{"Vehicle_ID", "Frame_ID"});
  REQUIRE(r2.next());
  CHECK(r2.integer(r2.column("Frame_ID")) == 12);
  CHECK(r2.fields() == 3);

  const std::string blank_lines = "\n  \n";
  core::StringLineReader empty(blank_lines, "empty.csv");
  CHECK_THROWS_WITH(core::CsvReader{empty}, Catch::Contains("empty.csv") && Catch::Contains("no header"));
}

TEST_CASE("CSV write then read is exact", "[abstraction][csv]") {
  SampleSet s(2);
  s.input_names = {"a", "b"};
  s.output_name = "f";
  s.add({0.1, 1.0 / 3.0}, -2.5e-7, 0.01, 0.02);
  s.add({1e10, -7.0}, 3.14159265358979, 0.0, 0.5);
  const std::string tmp =
      (std::filesystem::temp_directory_path() / ("discern_abs_roundtrip_" + std::to_string(::getpid()) + ".csv")).string();
  writeSamplesCsv(tmp, s);
  CsvColumns c;
  c.inputs = {"a", "b"};
  c.output = "f";
  c.eps_q_column = "eps_q";
  c.eps_p_column = "eps_p";
  const SampleSet r = readSamplesCsv(tmp, c);
  std::remove(tmp.c_str());
  REQUIRE(r.size() == 2);
  for (std::size_t j = 0; j < 2; ++j) {
    for (int k = 0; k < 2; ++k) CHECK(r.q(j)[k] == s.q(j)[k]);
    CHECK(r.p(j) == s.p(j));
    CHECK(r.epsQ(j) == s.epsQ(j));
    CHECK(r.epsP(j) == s.epsP(j));
  }
}

TEST_CASE("SampleSet rejects NaN and negative noise", "[abstraction][samples]") {
  SampleSet s(1);
  CHECK_THROWS_AS(s.add({std::nan("")}, 1.0), core::InputError);
  CHECK_THROWS_AS(s.add({1.0}, 1.0, -1.0), core::InputError);
  CHECK_THROWS_AS(s.add({1.0, 2.0}, 1.0), core::InputError);
  CHECK(s.empty());
}

TEST_CASE("Input scaling: data range by default, raw and user scales as options", "[abstraction][scaling]") {
  SampleSet s(2);
  s.add({10.0, 0.0}, 1.0, 0.5);
  s.add({30.0, 0.5}, 2.0, 0.0);
  s.add({20.0, 0.25}, 3.0, 0.0);
  const InputScaling d = InputScaling::fromData(s, ScalingMode::DataRange);
  CHECK(d.scale == std::vector<double>{20.0, 0.5});
  CHECK(d.offset == std::vector<double>{10.0, 0.0});
  const SampleSet t = d.apply(s);
  CHECK(t.q(1)[0] == 1.0);
  CHECK(t.q(1)[1] == 1.0);
  CHECK(t.q(2)[0] == 0.5);
  CHECK(t.epsQ(0) == Approx(0.5 / 0.5));  // divided by the smallest scale
  std::vector<double> back(2);
  d.toRaw(t.q(2), back.data());
  CHECK(back[0] == Approx(20.0));
  const InputScaling raw = InputScaling::fromData(s, ScalingMode::Raw);
  CHECK(raw.apply(s).q(1)[0] == 30.0);
  const InputScaling user = InputScaling::fromData(s, ScalingMode::User, {2.0, 4.0});
  CHECK(user.apply(s).q(1)[0] == 15.0);
  CHECK_THROWS_AS(InputScaling::fromData(s, ScalingMode::User, {2.0}), core::InputError);
  CHECK_THROWS_AS(InputScaling::fromData(s, ScalingMode::User, {2.0, 0.0}), core::InputError);
}
