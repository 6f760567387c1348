#pragma once
/// \file same_inclusion_model.hpp
/// Catch2 checks that two inclusion models (discrimination/inclusion_model.hpp) are equal field
/// by field, matrices exactly: for round trips through files (JSON, saved model sets).
///
/// \code
///   discern::test::requireSameModel(read_back, original);
/// \endcode
#include <catch2/catch.hpp>

#include "discrimination/inclusion_model.hpp"

namespace discern::test {

inline void requireSameBox(const discrimination::Box& a, const discrimination::Box& b) {
  REQUIRE(a.lo.size() == b.lo.size());
  CHECK(a.lo == b.lo);
  CHECK(a.hi == b.hi);
}

inline void requireSameModel(const discrimination::InclusionModel& a, const discrimination::InclusionModel& b) {
  CHECK(a.name == b.name);
  CHECK(a.state_names == b.state_names);
  CHECK(a.output_names == b.output_names);
  CHECK(a.C == b.C);
  requireSameBox(a.W, b.W);
  requireSameBox(a.V, b.V);
  requireSameBox(a.domain, b.domain);
  REQUIRE(a.regions.size() == b.regions.size());
  for (std::size_t r = 0; r < a.regions.size(); ++r) {
    CHECK(a.regions[r].S == b.regions[r].S);
    CHECK(a.regions[r].beta == b.regions[r].beta);
    CHECK(a.regions[r].A_lo == b.regions[r].A_lo);
    CHECK(a.regions[r].A_up == b.regions[r].A_up);
    CHECK(a.regions[r].h_lo == b.regions[r].h_lo);
    CHECK(a.regions[r].h_up == b.regions[r].h_up);
  }
  REQUIRE(a.constraint_regions.size() == b.constraint_regions.size());
  for (std::size_t r = 0; r < a.constraint_regions.size(); ++r) {
    CHECK(a.constraint_regions[r].G == b.constraint_regions[r].G);
    CHECK(a.constraint_regions[r].g == b.constraint_regions[r].g);
    CHECK(a.constraint_regions[r].B == b.constraint_regions[r].B);
    CHECK(a.constraint_regions[r].b == b.constraint_regions[r].b);
  }
}

}  // namespace discern::test
