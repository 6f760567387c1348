// The shared command-line checks (apps/cli_options.hpp): numbers refused with the option named
// and a readable range (never the 309 digits of DBL_MAX), counts written with an exponent read
// as integers, NaN and infinity refused where a finite number is needed; same-path detection
// through "..", symbolic and hard links; output paths checked before any work.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/cli_options.hpp"
#include "core/error.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace discern::apps;

namespace {

/// Parses `args` with one option --n checked by `v`; returns "ok VALUE" or the error message.
template <class T>
std::string parseWith(const CLI::Validator& v, const std::string& value) {
  CLI::App app{"t"};
  T n{};
  app.add_option("--n", n)->transform(v);
  try {
    app.parse(std::vector<std::string>{value, "--n"});  // CLI11 takes the arguments reversed
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  std::ostringstream s;
  s << "ok " << n;
  return s.str();
}

bool hasLongNumber(const std::string& s) { return std::regex_search(s, std::regex("[0-9]{20}")); }

}  // namespace

TEST_CASE("cli options: integer counts", "[apps][cli]") {
  const CLI::Validator threads = integerAtLeast(0, std::numeric_limits<int>::max(), "0: all cores");
  CHECK(parseWith<int>(threads, "3") == "ok 3");
  CHECK(parseWith<int>(threads, "0") == "ok 0");
  CHECK(parseWith<int>(integerAtLeast(1), "1e8") == "ok 100000000");  // an exponent, integral value
  CHECK(parseWith<std::int64_t>(integerAtLeast(0, std::numeric_limits<std::int64_t>::max()), "1e15") ==
        "ok 1000000000000000");
  const std::string negative = parseWith<int>(threads, "-3");
  CHECK(negative == "--n: expected an integer >= 0 (0: all cores), got '-3'");
  for (const std::string bad : {"99999999999", "1e400", "1.5", "abc", "", "nan", "inf", "1e300"}) {
    const std::string m = parseWith<int>(integerAtLeast(1), bad);
    INFO(bad << ": " << m);
    CHECK_THAT(m, Catch::StartsWith("--n: expected an integer >= 1, got '"));
    CHECK(!hasLongNumber(m));
  }
  CHECK(parseWith<int>(integerAtLeast(1, 10), "11") == "--n: expected an integer in [1, 10], got '11'");
  CHECK_THAT(parseWith<int>(integerAtLeast(1), "\x01\xff"), Catch::Contains("\\x01\\xff"));
}

TEST_CASE("cli options: finite numbers", "[apps][cli]") {
  CHECK(parseWith<double>(numberAtLeast(0.0), "0") == "ok 0");
  CHECK(parseWith<double>(numberAtLeast(0.0), "2.5e-3") == "ok 0.0025");
  for (const std::string bad : {"-1", "nan", "-nan", "inf", "1e400", "x", "1e5x"}) {
    const std::string m = parseWith<double>(numberAtLeast(0.0), bad);
    INFO(bad);
    CHECK(m == "--n: expected a finite number >= 0, got '" + bad + "'");
    CHECK(!hasLongNumber(m));
  }
  CHECK(parseWith<double>(numberAtLeast(0.0, true), "0") == "--n: expected a finite number > 0, got '0'");
  CHECK(parseWith<double>(numberAtLeast(0.0, true, 1.0), "1.5") == "--n: expected a number in (0, 1], got '1.5'");
  // Every finite number (intent --w-pos): the range reads "a finite number", not -1.79769e+308.
  const CLI::Validator any = numberAtLeast(-std::numeric_limits<double>::max());
  CHECK(parseWith<double>(any, "-2") == "ok -2");
  CHECK(parseWith<double>(any, "-inf") == "--n: expected a finite number, got '-inf'");
}

TEST_CASE("cli options: time limits, threads, the log options", "[apps][cli]") {
  CLI::App app{"t"};
  double seconds = 0;
  int threads = -1;
  LogSettings log;
  addTimeLimitOption(app, seconds, "s");
  addThreadsOption(app, threads, "workers");
  addLogOptions(app, log, true);
  app.parse(std::vector<std::string>{"0.5", "--progress-seconds", "2", "--threads", "inf", "--time-limit"});
  CHECK(seconds == std::numeric_limits<double>::infinity());
  CHECK(threads == 2);
  CHECK(log.progress_seconds == 0.5);
  CLI::App bad{"t"};
  addTimeLimitOption(bad, seconds, "s");
  CHECK_THROWS_WITH(bad.parse(std::vector<std::string>{"nan", "--time-limit"}),
                    Catch::Contains("--time-limit: expected a number of seconds >= 0"));
  CLI::App both{"t"};
  addLogOptions(both, log);
  CHECK_THROWS_AS(both.parse(std::vector<std::string>{"--quiet", "info", "--log-level"}), CLI::ParseError);
}

TEST_CASE("cli options: the same file under other names", "[apps][cli]") {
  const discern::test::TempDir dir("cli_same_path");
  fs::create_directories(dir.path() + "/sub");
  const std::string a = dir.path() + "/a.csv", b = dir.path() + "/b.csv";
  std::ofstream(a) << "x\n";
  std::ofstream(b) << "x\n";
  fs::create_symlink(a, dir.path() + "/link.csv");
  fs::create_hard_link(a, dir.path() + "/hard.csv");
  CHECK(samePath(a, a));
  CHECK(samePath(a, dir.path() + "/sub/../a.csv"));
  CHECK(samePath(a, dir.path() + "/link.csv"));
  CHECK(samePath(a, dir.path() + "/hard.csv"));
  CHECK(!samePath(a, b));
  CHECK(samePath(dir.path() + "/new.json", dir.path() + "/sub/../new.json"));  // neither exists
  CHECK_THROWS_WITH(checkOutputPath(dir.path() + "/link.csv", {a}),
                    Catch::Contains("link.csv") && Catch::Contains("is the input file '" + a + "'"));
  CHECK_NOTHROW(checkOutputPath(b, {a}));
  CHECK_THROWS_WITH(checkOutputPath(dir.path() + "/none/x.json"), Catch::Contains("none") && Catch::Contains("does not exist"));
  CHECK_THROWS_WITH(checkOutputPath(dir.path() + "/sub"), Catch::Contains("is a directory"));
  CHECK_THROWS_AS(prepareOutputFolder(a + "/x", "--out"), discern::core::InputError);  // a file in the way
  CHECK_NOTHROW(prepareOutputFolder(dir.path() + "/new/folder", "--out"));
  CHECK(fs::is_directory(dir.path() + "/new/folder"));
  CHECK(fs::is_empty(dir.path() + "/new/folder"));  // the probe file is gone
}
