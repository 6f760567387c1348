#pragma once
/// \file fuzz_lp_format_reader.hpp
/// Fuzz check: the CPLEX LP format reader (core/lp_format_reader.cpp) on arbitrary text.
/// Bad input must throw core::InputError (with a printable message) and nothing else; a model it
/// accepts must satisfy checkModel, hold only names the format allows (isLpName), and survive
/// an MPS round trip with the same shape.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.hpp"
#include "core/lp_format_reader.hpp"
#include "core/mps.hpp"
#include "fuzz/fuzz_check.hpp"

namespace discern::fuzz {

/// A name of the CPLEX LP format (core/lp_format_reader.hpp): 1 to 255 letters, digits and
/// !"#$%&()/,.;?@_`'{}|~, not starting with a digit or a period.
inline bool isLpName(std::string_view name) {
  constexpr std::string_view symbols = "!\"#$%&()/,.;?@_`'{}|~";
  auto allowed = [&](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           (c != '\0' && symbols.find(c) != std::string_view::npos);
  };
  if (name.empty() || name.size() > 255 || (name[0] >= '0' && name[0] <= '9') || name[0] == '.')
    return false;
  for (char c : name)
    if (!allowed(c)) return false;
  return true;
}

/// Runs one input: false if the reader rejected it with core::InputError, true if it accepted
/// it and every promise held; throws InvariantBroken (or anything else) on a finding.
inline bool fuzzLpFormatReader(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  core::Model m;
  try {
    m = core::readLpString(text, "fuzz.lp");
  } catch (const core::InputError& e) {
    fuzz::checkRejection(e);
    return false;
  }
  fuzz::checkModel(m);
  for (const std::string& name : m.columnNames())
    fuzz::require(isLpName(name), "column name not an LP name");
  for (const std::string& name : m.rowNames())
    fuzz::require(isLpName(name), "row name not an LP name");
  const core::Model back = core::readMpsString(core::writeMpsString(m), "roundtrip.mps");
  fuzz::require(back.numRows() == m.numRows() && back.numColumns() == m.numColumns() &&
                    back.matrix().nonzeros() == m.matrix().nonzeros() &&
                    back.sosSets().size() == m.sosSets().size() &&
                    back.numIntegers() == m.numIntegers(),
                "MPS round trip of an LP-format model changed the shape");
  return true;
}

}  // namespace discern::fuzz
