// A short subset of MIPLIB 3 (each instance well under a few seconds here) solved to the
// reference optimum of miplib3/OPTIMA.txt, with the point verified against the model as read
// from the file (milp/point_check.hpp).
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "core/mps.hpp"
#include "milp/branch_and_bound.hpp"
#include "tests/support/milp_checks.hpp"
#include "tests/support/test_data.hpp"

using namespace discern;

TEST_CASE("MIPLIB 3 subset solved to the reference optimum", "[milp][miplib][miplib3-data]") {
  for (const char* name : {"p0033", "flugpl", "egout", "enigma", "lseu", "mod008", "stein27", "gt2",
                           "misc03"}) {
    const core::Model m = core::readMps(test::miplibFile(name));
    REQUIRE(m.isMip());
    milp::Options o;
    o.time_limit = 30;  // a guard: each takes well under a few seconds
    const milp::Result r = test::checkMiplibSolve(name, m, o);
    REQUIRE(r.nodes >= 1);
    REQUIRE(r.lp_iterations > 0);
  }
}

// The dives of lseu and stein27 (trees of over a thousand nodes, a dive every 20) stay within
// Options::dive_iteration_quota of the other LP iterations; with a quota of 0 and an offset of
// 50 they take at most 50 iterations in all, and the optimum is the same.
TEST_CASE("MIPLIB 3 dives keep to their LP iteration quota", "[milp][miplib][miplib3-data]") {
  for (const char* name : {"lseu", "stein27"}) {
    const core::Model m = core::readMps(test::miplibFile(name));
    for (const bool tight : {false, true}) {
      milp::Options o;
      o.time_limit = 30;
      if (tight) {
        o.dive_iteration_quota = 0.0;
        o.dive_iteration_offset = 50;
      }
      const milp::Result r = test::checkMiplibSolve(name, m, o);
      INFO(name << ", tight " << tight << ": dives " << r.dive_lp_iterations << " of "
                << r.lp_iterations << " iterations, " << r.nodes << " nodes");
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
TEST_CASE("MIPLIB 3 trees are repeatable: node probing's budget is counted work",
          "[milp][miplib][miplib3-data]") {
  for (const char* name : {"misc03", "p0201"}) {
    const core::Model m = core::readMps(test::miplibFile(name));
    milp::Options o;
    o.time_limit = 60;
    const milp::Result a = test::checkMiplibSolve(name, m, o);
    const milp::Result b = test::checkMiplibSolve(name, m, o);
    INFO(name << ": nodes " << a.nodes << " / " << b.nodes << ", node probings "
              << a.node_probings << " / " << b.node_probings << ", work " << a.node_probing_work
              << " / " << b.node_probing_work);
    CHECK(a.node_probings > 0);
    CHECK(a.node_probing_work > 0);
    CHECK(a.nodes == b.nodes);
    CHECK(a.lp_iterations == b.lp_iterations);
    CHECK(a.node_probings == b.node_probings);
    CHECK(a.node_probing_work == b.node_probing_work);
    CHECK(a.objective == b.objective);

    o.probing_node_work_share = 0.0;
    const milp::Result off = test::checkMiplibSolve(name, m, o);
    CHECK(off.node_probings == 0);
    CHECK(off.node_probing_work == 0);

    o.probing_node_work_share = 0.01;
    const milp::Result small = test::checkMiplibSolve(name, m, o);
    INFO("share 0.01: node probings " << small.node_probings << ", work " << small.node_probing_work);
    CHECK(small.node_probing_work < a.node_probing_work);
  }
}
