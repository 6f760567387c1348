// Tests of core::FileLineReader (core/line_reader.hpp): plain files (read in blocks and cut by
// the reader) and gzip files (read with gzgets) give the same lines, also for lines longer than
// gzgets' 4096-byte buffer, CRLF endings, a missing final newline and NUL bytes.
#include <unistd.h>  // getpid: per-process temporary names (parallel test runs)
#include <zlib.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/line_reader.hpp"

using namespace discern::core;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> readLines(const std::string& path) {
  FileLineReader in(path);
  std::vector<std::string> lines;
  std::string line;
  while (in.next(line)) {
    lines.push_back(line);
    REQUIRE(in.lineNumber() == static_cast<long>(lines.size()));
  }
  return lines;
}

/// Writes `bytes` as a plain file and as a gzip file; returns the lines read from each.
std::pair<std::vector<std::string>, std::vector<std::string>> readBothWays(
    const std::string& bytes) {
  const fs::path dir =
      fs::temp_directory_path() / ("discern_test_line_reader_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string plain = (dir / "lines.txt").string(), packed = (dir / "lines.txt.gz").string();
  std::ofstream(plain, std::ios::binary) << bytes;
  gzFile f = gzopen(packed.c_str(), "wb");
  REQUIRE(f != nullptr);
  REQUIRE(gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size())) ==
          static_cast<int>(bytes.size()));
  gzclose(f);
  auto result = std::make_pair(readLines(plain), readLines(packed));
  fs::remove_all(dir);
  return result;
}

}  // namespace

TEST_CASE("FileLineReader: plain and gzip files give the same lines", "[line_reader]") {
  const std::string long_line(10000, 'x');
  const std::string bytes = "a\r\nb\n\n" + long_line + "\n" + std::string(4095, 'y') + "\nlast";
  const auto [plain, packed] = readBothWays(bytes);
  const std::vector<std::string> expected{"a", "b", "", long_line, std::string(4095, 'y'), "last"};
  CHECK(plain == expected);
  CHECK(packed == expected);
}

// gzgets fills a 4096-byte buffer and strlen measures it, so a NUL byte drops the rest of its
// piece, newline included; the plain-file path reproduces that.
TEST_CASE("FileLineReader: a NUL byte drops the rest of its piece", "[line_reader]") {
  std::string bytes("ab\0cd\nef\n", 9);
  bytes += std::string(5000, 'z') + std::string(1, '\0') + "tail\nnext\n";
  const auto [plain, packed] = readBothWays(bytes);
  CHECK(plain == packed);
  REQUIRE(plain.size() == 2);
  CHECK(plain[0] == "abef");
  // Its pieces: 4095 z | 905 z, NUL, "tail\n" (cut at the NUL: no newline) | "next\n".
  CHECK(plain[1] == std::string(5000, 'z') + "next");
}

TEST_CASE("FileLineReader: a large plain file crosses many read blocks", "[line_reader]") {
  std::string bytes;
  std::vector<std::string> expected;
  for (int k = 0; k < 60000; ++k) {
    expected.push_back("line " + std::to_string(k) + std::string(k % 37, '.'));
    bytes += expected.back() + (k % 5 == 0 ? "\r\n" : "\n");
  }
  const auto [plain, packed] = readBothWays(bytes);
  CHECK(plain == expected);
  CHECK(packed == expected);
}

TEST_CASE("FileLineReader: empty files and missing files", "[line_reader]") {
  const auto [plain, packed] = readBothWays("");
  CHECK(plain.empty());
  CHECK(packed.empty());
  CHECK_THROWS_AS(FileLineReader("/nonexistent/discern/file.txt"), InputError);
}
