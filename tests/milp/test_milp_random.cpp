// Seeded random tiny MILPs (binaries, general integers with negative bounds, continuous
// columns, SOS-1 and a few SOS-2 sets, <=, >=, = and ranged rows, min and max) solved by the
// branch-and-bound and by brute-force enumeration (brute_force_milp.hpp): the same status, the
// same optimum, and a point that passes the independent point check. The three branching rules
// and the switches (propagation, heuristics) take turns, so each is compared with enumeration.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "brute_force_milp.hpp"
#include "core/model.hpp"
#include "milp/incumbent_check.hpp"
#include "milp/solver.hpp"
#include "tests/support/milp_checks.hpp"

using namespace discern;
using core::kInf;
using core::Status;

namespace {

struct Sizes {
  int binaries = 3, generals = 2, continuous = 3, rows = 4, sos = 2;
  bool loose = false;  ///< rows keep the reference point feasible
};

core::Model randomMilp(std::mt19937& rng, bool with_sos2, Sizes z = {}) {
  auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  core::Model m;
  m.setSense(uni(0, 1) ? core::ObjectiveSense::Maximize : core::ObjectiveSense::Minimize);
  const int nbin = uni(0, z.binaries), ngen = uni(0, z.generals), ncont = uni(0, z.continuous);
  for (int k = 0; k < nbin; ++k) m.addColumn("b" + std::to_string(k), 0, 1, uni(-5, 5), core::VarType::Integer);
  for (int k = 0; k < ngen; ++k) m.addColumn("g" + std::to_string(k), uni(-2, 0), uni(1, 2), uni(-5, 5), core::VarType::Integer);
  for (int k = 0; k < ncont; ++k) m.addColumn("c" + std::to_string(k), uni(0, 1) ? -2.5 : 0.0, uni(1, 4) + 0.5, uni(-5, 5));
  const int n = m.numColumns();
  if (n == 0) m.addColumn("b", 0, 1, 1, core::VarType::Integer);
  const int cols = m.numColumns();
  // a random reference point keeps roughly half of the instances feasible
  std::vector<double> ref(cols);
  for (int j = 0; j < cols; ++j) {
    const double lo = m.colLower()[j], up = m.colUpper()[j];
    ref[j] = m.types()[j] == core::VarType::Integer ? uni(static_cast<int>(lo), static_cast<int>(up))
                                                     : lo + (up - lo) * uni(0, 10) / 10.0;
  }
  const int rows = uni(1, z.rows);
  for (int i = 0; i < rows; ++i) {
    std::vector<int> idx;
    std::vector<double> val;
    double act = 0;
    for (int j = 0; j < cols; ++j)
      if (uni(0, 2) > 0) {
        const int a = uni(-4, 4);
        if (a == 0) continue;
        idx.push_back(j);
        val.push_back(a);
        act += a * ref[j];
      }
    double shift = uni(-2, 3) * 0.5;
    if (z.loose) shift = std::abs(shift) + 0.5;
    switch (z.loose ? uni(0, 1) : uni(0, 3)) {
      case 0: m.addRow("r" + std::to_string(i), -kInf, act + shift, idx, val); break;
      case 1: m.addRow("r" + std::to_string(i), act - shift, kInf, idx, val); break;
      case 2: m.addRow("r" + std::to_string(i), act + shift * 0.5, act + shift * 0.5, idx, val); break;
      default: m.addRow("r" + std::to_string(i), act - 1.5, act + shift, idx, val); break;
    }
  }
  const int nsos = cols >= 2 ? uni(0, z.sos) : 0;
  for (int s = 0; s < nsos; ++s) {
    const int len = uni(2, std::min(cols, 4));
    std::vector<int> members(cols);
    for (int j = 0; j < cols; ++j) members[j] = j;
    std::shuffle(members.begin(), members.end(), rng);
    members.resize(len);
    std::vector<double> w;
    for (int k = 0; k < len; ++k) w.push_back(k + 1);
    const bool two = with_sos2 && len >= 3 && uni(0, 1);
    m.addSos(two ? core::SosType::Two : core::SosType::One, "s" + std::to_string(s), members, w);
  }
  return m;
}

}  // namespace

TEST_CASE("random tiny MILPs agree with brute-force enumeration", "[milp][random]") {
  std::mt19937 rng(20261214);
  int feasible = 0, infeasible = 0, with_sos = 0;
  const int kInstances = 1000;
  for (int t = 0; t < kInstances; ++t) {
    const core::Model m = randomMilp(rng, t % 4 == 3);
    const test::BruteForce ref = test::bruteForceMilp(m);
    milp::Options o;
    o.branching = t % 3 == 0 ? milp::BranchingRule::MostFractional
                : t % 3 == 1 ? milp::BranchingRule::Pseudocost
                             : milp::BranchingRule::Reliability;
    o.propagation = t % 5 != 0;
    o.diving = t % 2 == 0;
    o.rounding = t % 7 != 0;
    o.sos_first = t % 6 != 1;
    o.sos_strong_candidates = t % 8 == 5 ? 0 : t % 8 == 6 ? 6 : 2;
    const milp::Result r = milp::solve(m, o);
    // The dives stay within their quota of the other LP iterations (none when disabled).
    CHECK(r.dive_lp_iterations <=
          static_cast<std::int64_t>(o.dive_iteration_quota *
                                    static_cast<double>(r.lp_iterations - r.dive_lp_iterations)) +
              o.dive_iteration_offset);
    if (!o.diving) CHECK(r.dive_lp_iterations == 0);
    INFO("instance " << t << ": " << m.numColumns() << " columns, " << m.numRows() << " rows, "
                     << m.sosSets().size() << " SOS; status " << core::toString(r.status));
    with_sos += !m.sosSets().empty();
    test::requireAgreesWithEnumeration(m, r, ref.feasible, ref.objective);
    (ref.feasible ? feasible : infeasible)++;
    // the bound closes the gap
    if (ref.feasible) REQUIRE(r.bound == Approx(ref.objective).margin(1e-5));
  }
  WARN("feasible " << feasible << ", infeasible " << infeasible << ", with SOS " << with_sos);
  // the generator must exercise both answers and the SOS sets
  CHECK(feasible >= kInstances / 5);
  CHECK(infeasible >= kInstances / 10);
  CHECK(with_sos >= kInstances / 4);
}

TEST_CASE("random small pure-integer MILPs with SOS sets need a tree and agree with enumeration",
          "[milp][random]") {
  std::mt19937 rng(7);
  int branched = 0, feasible = 0;
  const int kInstances = 200;
  for (int t = 0; t < kInstances; ++t) {
    const core::Model m = randomMilp(rng, t % 3 == 0, Sizes{7, 3, 0, 6, 3, true});
    const test::BruteForce ref = test::bruteForceMilp(m);
    milp::Options o;
    o.branching = t % 2 ? milp::BranchingRule::Reliability : milp::BranchingRule::MostFractional;
    o.diving = t % 4 == 0;
    // SOS-1 clique cuts close many of these at the root; they stay off here so that the tree
    // (SOS branching, strong branching on sets) is exercised (they are on in the test above).
    o.sos_clique_cuts = false;
    o.round_and_resolve = false;  // likewise: it often finds the optimum at the root
    o.zero_start_rounding = false;  // (its second root point, too)
    o.probing = false;            // and probing often fixes the binaries that would branch
    const milp::Result r = milp::solve(m, o);
    INFO("instance " << t << ": " << m.numColumns() << " columns, " << m.numRows() << " rows, "
                     << m.sosSets().size() << " SOS; status " << core::toString(r.status));
    branched += r.nodes > 1;
    test::requireAgreesWithEnumeration(m, r, ref.feasible, ref.objective);
    feasible += ref.feasible;
  }
  WARN("branched " << branched << ", feasible " << feasible << " of " << kInstances);
  CHECK(branched >= kInstances / 6);
  CHECK(feasible >= kInstances / 5);
}
