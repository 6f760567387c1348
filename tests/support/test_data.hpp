#pragma once
/// \file test_data.hpp
/// Test-only: the files of the shared test sets in DISCERN_DATA_DIR (netlib/, miplib3/, sos/,
/// each with its OPTIMA.txt) and their reference optima.
///
/// A test case that reads a set carries its tag: [netlib-data], [miplib3-data] or [sos-data].
/// tests/CMakeLists.txt registers the tagged cases only when the set's folder exists at
/// configure time; for a missing set it registers one entry per test program that ctest reports
/// as skipped, with the reason. So a case never passes without its data, and a missing file in
/// a present set fails the case (the readers throw).
///
/// \code
///   TEST_CASE("...", "[netlib-data]") {
///     const core::Model model = core::readMps(test::netlibFile("afiro"));
///     const double ref = test::netlibOptima().at("afiro").of(model.objectiveConstant());
///   }
/// \endcode
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "tests/support/reference_optima.hpp"

namespace discern::test {

/// DISCERN_DATA_DIR/relative.
inline std::string dataFile(std::string_view relative) {
  return std::string(DISCERN_DATA_DIR) + "/" + std::string(relative);
}

/// A Netlib LP by name: netlib/NAME.mps.gz.
inline std::string netlibFile(std::string_view name) {
  return dataFile("netlib/" + std::string(name) + ".mps.gz");
}

/// A MIPLIB 3 instance by name: miplib3/NAME.mps.gz.
inline std::string miplibFile(std::string_view name) {
  return dataFile("miplib3/" + std::string(name) + ".mps.gz");
}

/// A file of the SOS set by its file name (sos1a.mps, tpesc.lp, ...).
inline std::string sosFile(std::string_view file) { return dataFile("sos/" + std::string(file)); }

/// The files of a set (e.g. "netlib") whose names end in `suffix` and whose size is at most
/// `max_bytes`, in name order.
inline std::vector<std::string> dataFiles(
    std::string_view set, std::string_view suffix,
    std::uintmax_t max_bytes = std::numeric_limits<std::uintmax_t>::max()) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dataFile(set))) {
    const std::string path = entry.path().string();
    if (path.ends_with(suffix) && entry.file_size() <= max_bytes) files.push_back(path);
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// The tables of netlib/, miplib3/ and sos/OPTIMA.txt (read once).
inline const OptimaTable& netlibOptima() {
  static const OptimaTable table = readNetlibOptima(dataFile("netlib/OPTIMA.txt"));
  return table;
}
inline const OptimaTable& miplibOptima() {
  static const OptimaTable table = readMiplibOptima(dataFile("miplib3/OPTIMA.txt"));
  return table;
}
inline const OptimaTable& sosOptima() {
  static const OptimaTable table = readSosOptima(dataFile("sos/OPTIMA.txt"));
  return table;
}

}  // namespace discern::test
