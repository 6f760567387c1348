#pragma once
/// \file fuzz_mps_reader.hpp
/// Fuzz check: the MPS reader (core/mps_reader.cpp) on arbitrary text. Bad input must
/// throw core::InputError and nothing else; a model it accepts must satisfy checkModel, and
/// writing it as MPS and reading that back must give a model of the same shape (the writer's
/// round-trip promise, core/mps.hpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "core/mps.hpp"
#include "fuzz/fuzz_check.hpp"

namespace discern::fuzz {

/// Runs one input: false if the reader rejected it with core::InputError, true if it accepted
/// it and every promise held; throws InvariantBroken (or anything else) on a finding.
inline bool fuzzMpsReader(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  core::Model m;
  try {
    m = core::readMpsString(text, "fuzz.mps");
  } catch (const core::InputError& e) {
    fuzz::checkRejection(e);
    return false;
  }
  fuzz::checkModel(m);
  const core::Model back = core::readMpsString(core::writeMpsString(m), "roundtrip.mps");
  fuzz::require(back.numRows() == m.numRows() && back.numColumns() == m.numColumns() &&
                    back.matrix().nonzeros() == m.matrix().nonzeros() &&
                    back.sosSets().size() == m.sosSets().size() &&
                    back.numIntegers() == m.numIntegers(),
                "MPS round trip changed the shape");
  return true;
}

}  // namespace discern::fuzz
