#pragma once
/// \file netlib_optima.hpp
/// Test-only: the reference optima of ../shared/data/netlib/OPTIMA.txt.
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace discern::test {

inline const std::string kNetlibDir = std::string(DISCERN_DATA_DIR) + "/netlib/";

/// name -> optimum including the objective constant (the exact column; OPTIMA.txt's exact values
/// ignore the constant of e226, which the clp column includes).
inline std::map<std::string, double> netlibOptima() {
  std::ifstream in(kNetlibDir + "OPTIMA.txt");
  std::map<std::string, double> optima;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string name, exact, clp;
    ss >> name >> exact >> clp;
    optima[name] = exact == "NA" ? std::stod(clp) : std::stod(exact);
  }
  optima["e226"] += 7.113;  // the RHS on the objective row: constant -(-7.113)
  return optima;
}

}  // namespace discern::test
