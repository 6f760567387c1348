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
#include "milp/incumbent_check.hpp"
#include "milp/solver.hpp"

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

/// |objective - reference| within 1e-6 relative (to max(1, |reference|)).
bool atReference(double objective, double reference) {
  return std::abs(objective - reference) <= 1e-6 * std::max(1.0, std::abs(reference));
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
    REQUIRE(atReference(r.objective, ref));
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
      CHECK(atReference(r.objective, optima.at(name)));
      CHECK(r.dive_lp_iterations > 0);
      const auto others = static_cast<double>(r.lp_iterations - r.dive_lp_iterations);
      CHECK(r.dive_lp_iterations <=
            static_cast<std::int64_t>(o.dive_iteration_quota * others) + o.dive_iteration_offset);
      if (tight) CHECK(r.dive_lp_iterations <= 50);
    }
  }
}

// Node probing's budget is counted work (Options::probing_node_work_share), not time: the same
// model solved twice takes the same tree (nodes, iterations, probing rounds and their work),
// whatever else the machine runs. misc03 and p0201 probe below the root (hundreds of rounds);
// a share of 0 switches node probing off, and a small share gives it less work than the default.
TEST_CASE("MIPLIB 3 trees are repeatable: node probing's budget is counted work", "[milp][miplib]") {
  const std::string dir = std::string(DISCERN_DATA_DIR) + "/miplib3";
  const auto optima = readOptima(dir + "/OPTIMA.txt");
  for (const char* name : {"misc03", "p0201"}) {
    INFO(name);
    const core::Model m = core::readMps(dir + "/" + name + ".mps.gz");
    milp::Options o;
    o.time_limit = 60;
    const milp::Result a = milp::solve(m, o);
    const milp::Result b = milp::solve(m, o);
    INFO("nodes " << a.nodes << " / " << b.nodes << ", node probings " << a.node_probings
                  << " / " << b.node_probings << ", work " << a.node_probing_work << " / "
                  << b.node_probing_work);
    REQUIRE(a.status == core::Status::Optimal);
    REQUIRE(b.status == core::Status::Optimal);
    CHECK(a.node_probings > 0);
    CHECK(a.node_probing_work > 0);
    CHECK(a.nodes == b.nodes);
    CHECK(a.lp_iterations == b.lp_iterations);
    CHECK(a.node_probings == b.node_probings);
    CHECK(a.node_probing_work == b.node_probing_work);
    CHECK(a.objective == b.objective);

    o.probing_node_work_share = 0.0;
    const milp::Result off = milp::solve(m, o);
    REQUIRE(off.status == core::Status::Optimal);
    CHECK(off.node_probings == 0);
    CHECK(off.node_probing_work == 0);
    CHECK(atReference(off.objective, optima.at(name)));

    o.probing_node_work_share = 0.01;
    const milp::Result small = milp::solve(m, o);
    REQUIRE(small.status == core::Status::Optimal);
    INFO("share 0.01: node probings " << small.node_probings << ", work " << small.node_probing_work);
    CHECK(small.node_probing_work < a.node_probing_work);
    CHECK(atReference(small.objective, optima.at(name)));
  }
}
