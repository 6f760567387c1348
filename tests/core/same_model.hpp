#pragma once
/// \file same_model.hpp
/// requireSameModel: Catch2 checks that two models agree in everything (sizes, sense, objective,
/// bounds, types, names, matrix, SOS sets), for the reader tests.
///
/// \code
///   discern::test::requireSameModel(readMps("fixed.mps"), readMps("free_twin.mps"));
/// \endcode
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "core/model.hpp"

namespace discern::test {

inline std::string sanitized(std::string s) {
  for (char& c : s)
    if (c == ' ') c = '_';
  return s;
}

/// Everything of two models must agree; b's names are a's with blanks replaced by '_'.
inline void requireSameModel(const core::Model& a, const core::Model& b) {
  REQUIRE(a.numRows() == b.numRows());
  REQUIRE(a.numColumns() == b.numColumns());
  CHECK(a.sense() == b.sense());
  CHECK(a.objectiveConstant() == b.objectiveConstant());
  CHECK(sanitized(a.objectiveName()) == b.objectiveName());
  CHECK(a.colLower() == b.colLower());
  CHECK(a.colUpper() == b.colUpper());
  CHECK(a.cost() == b.cost());
  CHECK(a.types() == b.types());
  CHECK(a.rowLower() == b.rowLower());
  CHECK(a.rowUpper() == b.rowUpper());
  std::vector<std::string> columns = a.columnNames(), rows = a.rowNames();
  for (auto& n : columns) n = sanitized(n);
  for (auto& n : rows) n = sanitized(n);
  CHECK(columns == b.columnNames());
  CHECK(rows == b.rowNames());
  CHECK(a.matrix().start == b.matrix().start);
  CHECK(a.matrix().index == b.matrix().index);
  CHECK(a.matrix().value == b.matrix().value);
  REQUIRE(a.sosSets().size() == b.sosSets().size());
  for (std::size_t k = 0; k < a.sosSets().size(); ++k) {
    CHECK(a.sosSets()[k].type == b.sosSets()[k].type);
    CHECK(a.sosSets()[k].name == b.sosSets()[k].name);
    CHECK(a.sosSets()[k].columns == b.sosSets()[k].columns);
    CHECK(a.sosSets()[k].weights == b.sosSets()[k].weights);
    CHECK(a.sosSets()[k].priority == b.sosSets()[k].priority);
  }
}

}  // namespace discern::test
