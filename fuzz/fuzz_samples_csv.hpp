#pragma once
/// \file fuzz_samples_csv.hpp
/// Fuzz check: the sample CSV reader (abstraction/csv.cpp). The first byte picks one of
/// the column choices below (names as in the seed files tests/cli/abstract/*.csv, constant or
/// per-row noise, ',' or ';'); the rest is the file. Bad input must throw core::InputError and
/// nothing else; a sample set it accepts holds only finite values and noise bounds >= 0, one
/// input per named input column.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "abstraction/csv.hpp"
#include "core/error.hpp"
#include "core/line_reader.hpp"
#include "fuzz/fuzz_check.hpp"

namespace discern::fuzz {

/// The column choice picked by the first byte of an input.
inline abstraction::CsvColumns csvColumnChoice(std::uint8_t pick) {
  abstraction::CsvColumns c;
  switch (pick % 4) {
    case 0: c.inputs = {"x"}; c.output = "y"; break;
    case 1: c.inputs = {"x"}; c.output = "y"; c.eps_p_column = "eps_p"; break;
    case 2: c.inputs = {"a", "b"}; c.output = "f"; c.eps_q = 0.01; c.eps_p = 0.01; break;
    default: c.inputs = {"x", "y"}; c.output = "p"; c.eps_q_column = "eps_q";
             c.eps_p_column = "eps_p"; break;
  }
  if (pick & 4) c.delimiter = ';';
  return c;
}

/// Runs one input: false if the reader rejected it with core::InputError, true if it accepted
/// it and every promise held; throws InvariantBroken (or anything else) on a finding.
inline bool fuzzSamplesCsv(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return false;
  const abstraction::CsvColumns columns = csvColumnChoice(data[0]);
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  core::StringLineReader in(text, "fuzz.csv");
  abstraction::SampleSet s;
  try {
    s = abstraction::readSamplesCsv(in, columns);
  } catch (const core::InputError&) {
    return false;
  }
  fuzz::require(s.dim() == static_cast<int>(columns.inputs.size()), "sample dimension");
  fuzz::require(s.inputs().size() == s.size() * columns.inputs.size(), "input storage size");
  for (double v : s.inputs()) fuzz::require(std::isfinite(v), "input not finite");
  for (std::size_t j = 0; j < s.size(); ++j) {
    fuzz::require(std::isfinite(s.p(j)), "output not finite");
    fuzz::require(std::isfinite(s.epsQ(j)) && s.epsQ(j) >= 0.0, "eps_q");
    fuzz::require(std::isfinite(s.epsP(j)) && s.epsP(j) >= 0.0, "eps_p");
  }
  return true;
}

}  // namespace discern::fuzz
