#pragma once
/// \file fuzz_check.hpp
/// Shared pieces of the fuzz checks: a broken invariant throws InvariantBroken (in a libFuzzer
/// target the uncaught exception aborts, so libFuzzer records the input as a crash; in the
/// regression test tests/apps/test_fuzz_regressions.cpp Catch2 reports it), the invariants
/// every model read from a file must satisfy, and those of every rejection.
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "core/model.hpp"

namespace discern::fuzz {

/// A reader accepted an input but the result breaks one of its promises.
struct InvariantBroken : std::logic_error {
  explicit InvariantBroken(const std::string& what) : std::logic_error("fuzz invariant broken: " + what) {}
};

inline void require(bool ok, const char* what) {
  if (!ok) throw InvariantBroken(what);
}

/// What the readers promise about a model they return without throwing (core/model.hpp: every
/// mutator rejects NaN and lower > upper): no NaN anywhere, lower <= upper for columns and rows,
/// a lower bound never +inf and an upper bound never -inf, SOS members inside the model.
inline void checkModel(const core::Model& m) {
  for (int j = 0; j < m.numColumns(); ++j) {
    const double lo = m.colLower()[j], up = m.colUpper()[j];
    require(!std::isnan(lo) && !std::isnan(up) && lo <= up, "column bounds");
    require(lo != core::kInf && up != -core::kInf, "column bound infinite on the wrong side");
    require(std::isfinite(m.cost()[j]), "cost not finite");
  }
  for (int i = 0; i < m.numRows(); ++i) {
    const double lo = m.rowLower()[i], up = m.rowUpper()[i];
    require(!std::isnan(lo) && !std::isnan(up) && lo <= up, "row bounds");
  }
  require(std::isfinite(m.objectiveConstant()), "objective constant not finite");
  const core::SparseMatrix& a = m.matrix();
  require(a.rows == m.numRows() && a.cols == m.numColumns(), "matrix shape");
  for (double v : a.value) require(std::isfinite(v) && v != 0.0, "matrix entry not finite or zero");
  for (const core::SosSet& s : m.sosSets()) {
    require(s.columns.size() == s.weights.size(), "SOS sizes");
    for (int c : s.columns) require(c >= 0 && c < m.numColumns(), "SOS member index");
  }
}

/// What every rejection promises (core/error.hpp): what() is printable UTF-8, so input bytes
/// quoted in it were escaped (printableText leaves printable text as it is).
inline void checkRejection(const core::InputError& e) {
  const std::string what = e.what();
  require(core::printableText(what) == what, "error message not printable UTF-8");
}

}  // namespace discern::fuzz
