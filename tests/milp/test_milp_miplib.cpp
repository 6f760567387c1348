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

// The dives of lseu and stein27 (trees of over a thousand nodes, a dive every 20) stay within
// Options::dive_iteration_quota of the other LP iterations; with a quota of 0 and an offset of
// 50 they take at most 50 iterations in all, and the optimum is the same.
TEST_CASE("MIPLIB 3 dives keep to their LP iteration quota", "[milp][miplib]") {
  const std::string dir = std::string(DISCERN_DATA_DIR) + "/miplib3";
  const auto optima = readOptima(dir + "/OPTIMA.txt");
  for (const char* name : {"lseu", "stein27"}) {
    INFO(name);
    const core::Model m = core::readMps(dir + "/" + name + ".mps.gz");
    for (const bool tight : {false, true}) {
      milp::Options o;
      o.time_limit = 30;
      if (tight) {
        o.dive_iteration_quota = 0.0;
        o.dive_iteration_offset = 50;
      }
      const milp::Result r = milp::solve(m, o);
      INFO("tight " << tight << ": dives " << r.dive_lp_iterations << " of " << r.lp_iterations
                    << " iterations, " << r.nodes << " nodes");
      REQUIRE(r.status == core::Status::Optimal);
      CHECK(std::abs(r.objective - optima.at(name)) <= 1e-6 * std::max(1.0, std::abs(optima.at(name))));
      CHECK(r.dive_lp_iterations > 0);
      const auto others = static_cast<double>(r.lp_iterations - r.dive_lp_iterations);
      CHECK(r.dive_lp_iterations <=
            static_cast<std::int64_t>(o.dive_iteration_quota * others) + o.dive_iteration_offset);
      if (tight) CHECK(r.dive_lp_iterations <= 50);
    }
  }
}
