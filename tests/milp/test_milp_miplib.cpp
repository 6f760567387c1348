// A short subset of MIPLIB 3 (each instance well under a few seconds here) solved to the
// reference optimum of ../shared/data/miplib3/OPTIMA.txt, with the point verified against the
// model as read from the file.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/mps.hpp"
#include "milp/branch_and_bound.hpp"
#include "milp/incumbent_check.hpp"

using namespace discern;

namespace {

std::map<std::string, double> readOptima(const std::string& path) {
  std::map<std::string, double> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string name, status, value;
    ss >> name >> status >> value;
    if (status == "opt") out[name] = std::stod(value);
  }
  return out;
}

}  // namespace

TEST_CASE("MIPLIB 3 subset solved to the reference optimum", "[milp][miplib]") {
  const std::string dir = std::string(DISCERN_DATA_DIR) + "/miplib3";
  const auto optima = readOptima(dir + "/OPTIMA.txt");
  REQUIRE(optima.size() > 20);
  for (const char* name : {"p0033", "flugpl", "egout", "enigma", "lseu", "mod008", "stein27", "gt2",
                           "misc03"}) {
    INFO(name);
    const core::Model m = core::readMps(dir + "/" + name + ".mps.gz");
    REQUIRE(m.isMip());
    milp::Options o;
    o.time_limit = 30;  // a guard: each takes well under a few seconds
    const milp::Result r = milp::solve(m, o);
    INFO("status " << core::toString(r.status) << ", nodes " << r.nodes << ", " << r.seconds << " s");
    REQUIRE(r.status == core::Status::Optimal);
    const milp::IncumbentCheck c = milp::checkIncumbent(m, r.x);
    INFO(c.message);
    REQUIRE(c.ok);
    const double ref = optima.at(name);
    REQUIRE(std::abs(r.objective - ref) <= 1e-6 * std::max(1.0, std::abs(ref)));
    REQUIRE(r.bound <= r.objective + 1e-6 * std::max(1.0, std::abs(ref)));
    REQUIRE(r.nodes >= 1);
    REQUIRE(r.lp_iterations > 0);
  }
}
