#pragma once
/// \file read_file.hpp
/// The whole content of a file as a string (empty when it cannot be opened), for tests that
/// compare written files.
///
/// \code
///   CHECK(discern::test::slurp(path) == expected);
/// \endcode
#include <fstream>
#include <sstream>
#include <string>

namespace discern::test {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace discern::test
