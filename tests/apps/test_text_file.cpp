// Output files written whole or not at all (apps/text_file.hpp): the temporary file has a
// unique name beside the target, so a user's file of any fixed name is never touched; nothing
// stays behind without a commit; the finished file has the mode of a newly created file.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "tests/support/read_file.hpp"
#include "apps/text_file.hpp"
#include "core/error.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using discern::apps::OutputFile;

namespace {

using discern::test::slurp;

std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

}  // namespace

TEST_CASE("text file: a user's OUT.tmp survives, no temporary file stays", "[apps][text_file]") {
  const discern::test::TempDir dir("text_file_tmp");
  fs::create_directories(dir.path());
  const std::string out = dir.path() + "/out.csv";
  std::ofstream(out + ".tmp") << "user data";
  discern::apps::writeTextFile(out, "a,b\n1,2\n");
  CHECK(slurp(out) == "a,b\n1,2\n");
  CHECK(slurp(out + ".tmp") == "user data");
  CHECK(listing(dir.path()) == std::set<std::string>{"out.csv", "out.csv.tmp"});
  discern::apps::writeTextFile(out, "replaced\n");  // over an existing file
  CHECK(slurp(out) == "replaced\n");
  CHECK(listing(dir.path()).size() == 2);
}

TEST_CASE("text file: without commit nothing is written; names are unique", "[apps][text_file]") {
  const discern::test::TempDir dir("text_file_commit");
  fs::create_directories(dir.path());
  const std::string out = dir.path() + "/model.json";
  {
    OutputFile a(out), b(out);
    CHECK(a.temporaryPath() != b.temporaryPath());
    CHECK(fs::path(a.temporaryPath()).parent_path() == fs::path(out).parent_path());
    a.write("{}");
    CHECK(listing(dir.path()).size() == 2);  // the two temporary files
  }
  CHECK(listing(dir.path()).empty());
  const std::string p = discern::apps::reserveTemporaryFile(dir.path(), "fig1", ".png");
  const std::string q = discern::apps::reserveTemporaryFile(dir.path(), "fig1", ".png");
  CHECK(p != q);
  CHECK(fs::path(p).extension() == ".png");
  CHECK(fs::exists(p));
}

TEST_CASE("text file: the mode of a new file, errors name the target", "[apps][text_file]") {
  const discern::test::TempDir dir("text_file_mode");
  fs::create_directories(dir.path());
  const std::string out = dir.path() + "/t.txt";
  discern::apps::writeTextFile(out, "x");
  const mode_t mask = ::umask(0);
  ::umask(mask);
  struct stat st {};
  REQUIRE(::stat(out.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == (0666 & ~mask));
  try {
    discern::apps::writeTextFile(dir.path() + "/no_such_folder/t.txt", "x");
    FAIL("no error");
  } catch (const discern::core::InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("no_such_folder/t.txt") && Catch::Contains("cannot write file"));
  }
}
