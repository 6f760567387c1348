// Tests of core::NameIndex (core/name_index.hpp): indices in order of addition, duplicates
// refused, lookups by string_view, and the table growing far past its first size.
#include <catch2/catch.hpp>
#include <string>
#include <string_view>

#include "core/name_index.hpp"

using namespace discern::core;

TEST_CASE("NameIndex: add, find, duplicates", "[name_index]") {
  NameIndex names;
  CHECK(names.size() == 0);
  CHECK(names.find("x") == -1);  // an empty index has no table yet
  CHECK(names.add("x") == 0);
  CHECK(names.add("y") == 1);
  CHECK(names.add("x") == -1);  // already there: nothing added
  CHECK(names.size() == 2);
  CHECK(names.find("y") == 1);
  CHECK(names.find("z") == -1);
  CHECK(names.contains("x"));
  CHECK_FALSE(names.contains("X"));  // case matters
  CHECK(names.names() == std::vector<std::string>{"x", "y"});

  // A piece of a longer string is looked up as it is, without copying it first.
  const std::string line = " x  y ";
  CHECK(names.find(std::string_view(line).substr(4, 1)) == 1);
  // The empty name and names with blanks are names like any other.
  CHECK(names.add("") == 2);
  CHECK(names.add("LIM 1") == 3);
  CHECK(names.find("") == 2);
  CHECK(names.find("LIM 1") == 3);
}

TEST_CASE("NameIndex: many names, the table grows and keeps every index", "[name_index]") {
  NameIndex names;
  const int n = 100000;
  for (int k = 0; k < n; ++k) REQUIRE(names.add("R" + std::to_string(k)) == k);
  for (int k = 0; k < n; ++k) REQUIRE(names.find("R" + std::to_string(k)) == k);
  for (int k = 0; k < n; k += 997) REQUIRE(names.add("R" + std::to_string(k)) == -1);
  CHECK(names.find("R" + std::to_string(n)) == -1);
  CHECK(names.size() == n);
  CHECK(names.names()[12345] == "R12345");

  const NameIndex copy = names;  // a value type: the copy answers on its own
  CHECK(copy.find("R777") == 777);
}
