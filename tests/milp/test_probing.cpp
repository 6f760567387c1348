// Probing on binaries (milp/probing.hpp): a hand-computed fixing and a hand-computed implied
// bound cut; on random small mixed-binary models, every fixing, tightened bound and cut is
// checked against enumeration of the binaries (each assignment's continuous polytope solved by
// LP: the cut's left-hand side maximised, each column's range minimised and maximised); and
// branch-and-bound with probing on and off against brute force.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "brute_force_milp.hpp"
#include "core/model.hpp"
#include "lp/solver.hpp"
#include "milp/branch_and_bound.hpp"
#include "milp/domain_propagation.hpp"
#include "milp/probing.hpp"
#include "tests/support/milp_checks.hpp"

using namespace discern;
using core::kInf;
using core::Status;

namespace {

std::vector<char> integerMask(const core::Model& m) {
  std::vector<char> is_int(m.numColumns());
  for (int j = 0; j < m.numColumns(); ++j) is_int[j] = m.types()[j] == core::VarType::Integer;
  return is_int;
}

/// x_c in [0, 10], binary a: x <= 2 + 8 (1 - a) and x >= 5 a. With a = 1, x <= 2 and x >= 5:
/// empty, so probing fixes a = 0.
TEST_CASE("probing fixes a binary whose one side is empty", "[milp][probing]") {
  core::Model m;
  const int x = m.addColumn("x", 0, 10, 0);
  const int a = m.addColumn("a", 0, 1, 0, core::VarType::Integer);
  m.addRow("up", -kInf, 10, {x, a}, {1, 8});   // x + 8 a <= 10
  m.addRow("lo", 0, kInf, {x, a}, {1, -5});    // x - 5 a >= 0
  milp::Options o;
  milp::DomainPropagator prop(m, o);
  const std::vector<char> is_int = integerMask(m);
  milp::Prober prober(prop, is_int, 1e-3);
  std::vector<double> lo = m.colLower(), up = m.colUpper();
  const milp::ProbingOutcome out = prober.probe(lo, up, {a}, nullptr, 0.0, nullptr);
  CHECK_FALSE(out.infeasible);
  CHECK(out.fixed == 1);
  CHECK(lo[a] == 0.0);
  CHECK(up[a] == 0.0);
}

/// y, z in [0, 20], binary a: y <= 10 - 7 a, z <= y + 1. Side a = 0: z <= 11; side a = 1:
/// y <= 3, z <= 4. The implied bound cut on z is z <= 11 - 7 a, violated by (a, y, z) =
/// (0.5, 6.5, 7.5 + 3) at 11 - 3.5 = 7.5 < 10.5.
TEST_CASE("probing gives the implied bound cut of a two-step chain", "[milp][probing]") {
  core::Model m;
  const int y = m.addColumn("y", 0, 20, 0);
  const int z = m.addColumn("z", 0, 20, 0);
  const int a = m.addColumn("a", 0, 1, 0, core::VarType::Integer);
  m.addRow("y", -kInf, 10, {y, a}, {1, 7});
  m.addRow("z", -kInf, 1, {z, y}, {1, -1});
  milp::Options o;
  milp::DomainPropagator prop(m, o);
  std::vector<double> lo = m.colLower(), up = m.colUpper();
  std::vector<int> changed;
  REQUIRE(prop.propagate(lo, up, {}, true, changed) == milp::DomainPropagator::Outcome::Feasible);
  const std::vector<char> is_int = integerMask(m);
  milp::Prober prober(prop, is_int, 1e-3);
  const std::vector<double> x{6.5, 10.5, 0.5};
  std::vector<milp::Cut> cuts;
  const milp::ProbingOutcome out = prober.probe(lo, up, {a}, &x, 1e-6, &cuts);
  CHECK(out.fixed == 0);
  bool found = false;
  for (const milp::Cut& c : cuts) {
    if (c.cols.size() != 2 || c.cols[0] != z || c.cols[1] != a) continue;
    found = true;
    CHECK(c.values[0] == Approx(1.0));
    CHECK(c.values[1] == Approx(7.0));  // z - (4 - 11) a <= 11
    CHECK(c.upper == Approx(11.0));
  }
  CHECK(found);
  CHECK(up[z] == Approx(11.0));  // the union of the two sides: z <= max(11, 4)
}

/// A random model: nb binaries, nc continuous columns in boxes, rows of big-M type
/// (continuous part + M a <= rhs + M) and plain mixed rows.
core::Model randomMixedBinary(std::mt19937& rng) {
  auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  core::Model m;
  const int nb = uni(1, 4), nc = uni(2, 4);
  for (int k = 0; k < nc; ++k) m.addColumn("c" + std::to_string(k), -uni(0, 5), uni(1, 8), uni(-3, 3));
  for (int k = 0; k < nb; ++k) m.addColumn("b" + std::to_string(k), 0, 1, uni(-3, 3), core::VarType::Integer);
  const int rows = uni(2, 6);
  for (int i = 0; i < rows; ++i) {
    std::vector<int> idx;
    std::vector<double> val;
    for (int k = 0; k < nc; ++k)
      if (uni(0, 2) > 0) idx.push_back(k), val.push_back(uni(-3, 3));
    const int b = nc + uni(0, nb - 1);
    const double big_m = uni(1, 12);
    idx.push_back(b);
    val.push_back(uni(0, 1) ? big_m : -big_m);
    const double rhs = uni(-4, 8);
    if (uni(0, 2) == 0) m.addRow("r" + std::to_string(i), rhs - uni(2, 10), rhs, idx, val);
    else m.addRow("r" + std::to_string(i), -kInf, rhs, idx, val);
  }
  return m;
}

/// Max (sign +1) or min (-1) of c . x over the model with the binaries fixed to `bits`;
/// nullopt-like NaN if that polytope is empty.
double optimiseWithBinaries(const core::Model& m, const std::vector<int>& bins, int bits,
                            const std::vector<int>& cols, const std::vector<double>& coef) {
  lp::Options lpo;
  lpo.presolve = false;
  lp::Solver s(lpo);
  core::Model copy = m;
  for (int j = 0; j < copy.numColumns(); ++j) copy.setCost(j, 0.0);
  for (std::size_t k = 0; k < cols.size(); ++k) copy.setCost(cols[k], -coef[k]);  // min -c.x
  s.load(copy);
  for (std::size_t k = 0; k < bins.size(); ++k) {
    const double v = (bits >> k) & 1;
    s.setColumnBounds(bins[k], v, v);
  }
  const lp::Result r = s.solve();
  if (r.status == Status::Infeasible) return std::nan("");
  REQUIRE(r.status == Status::Optimal);
  return -r.objective;
}

TEST_CASE("probing's fixings, bounds and cuts hold at every feasible point of random models",
          "[milp][probing]") {
  std::mt19937 rng(11);
  int fixed = 0, tightened = 0, cuts_checked = 0, infeasible = 0;
  for (int t = 0; t < 150; ++t) {
    const core::Model m = randomMixedBinary(rng);
    std::vector<int> bins;
    for (int j = 0; j < m.numColumns(); ++j)
      if (m.types()[j] == core::VarType::Integer) bins.push_back(j);
    milp::Options o;
    milp::DomainPropagator prop(m, o);
    std::vector<double> lo = m.colLower(), up = m.colUpper();
    std::vector<int> changed;
    if (prop.propagate(lo, up, {}, true, changed) != milp::DomainPropagator::Outcome::Feasible)
      continue;
    // the LP point of the relaxation, if any, to separate cuts at
    lp::Options lpo;
    lpo.presolve = false;
    lp::Solver relax(lpo);
    relax.load(m);
    const lp::Result root = relax.solve();
    std::vector<double> x = root.status == Status::Optimal ? root.x
                                                           : std::vector<double>(m.numColumns(), 0.5);
    const std::vector<char> is_int = integerMask(m);
    milp::Prober prober(prop, is_int, 0.0);
    std::vector<milp::Cut> cuts;
    const milp::ProbingOutcome out = prober.probe(lo, up, bins, &x, 1e-9, &cuts);
    INFO("instance " << t);
    const int assignments = 1 << bins.size();
    bool any_feasible = false;
    for (int bits = 0; bits < assignments; ++bits) {
      // is the assignment feasible at all?
      if (std::isnan(optimiseWithBinaries(m, bins, bits, {}, {}))) continue;
      any_feasible = true;
      REQUIRE_FALSE(out.infeasible);
      for (std::size_t k = 0; k < bins.size(); ++k) {  // fixings and binary bounds
        const double v = (bits >> k) & 1;
        CHECK(v >= lo[bins[k]]);
        CHECK(v <= up[bins[k]]);
      }
      for (int c = 0; c < m.numColumns(); ++c) {  // every column's range within its bounds
        if (is_int[c]) continue;
        CHECK(optimiseWithBinaries(m, bins, bits, {c}, {1.0}) <= up[c] + 1e-7);
        CHECK(-optimiseWithBinaries(m, bins, bits, {c}, {-1.0}) >= lo[c] - 1e-7);
      }
      for (const milp::Cut& cut : cuts) {  // no feasible point violates a cut
        CHECK(optimiseWithBinaries(m, bins, bits, cut.cols, cut.values) <= cut.upper + 1e-7);
        ++cuts_checked;
      }
    }
    if (!any_feasible && out.infeasible) ++infeasible;
    fixed += out.fixed;
    tightened += out.tightened;
  }
  WARN("fixed " << fixed << ", tightened " << tightened << ", cut checks " << cuts_checked
                << ", proved infeasible " << infeasible);
  CHECK(fixed > 0);
  CHECK(tightened > 0);
  CHECK(cuts_checked > 0);
}

TEST_CASE("branch-and-bound with probing on and off agrees with brute force", "[milp][probing]") {
  std::mt19937 rng(12);
  for (int t = 0; t < 100; ++t) {
    const core::Model m = randomMixedBinary(rng);
    const test::BruteForce ref = test::bruteForceMilp(m);
    for (const bool probing : {true, false}) {
      milp::Options o;
      o.probing = probing;
      const milp::Result r = milp::solve(m, o);
      INFO("instance " << t << " probing " << probing << " status " << core::toString(r.status));
      test::requireAgreesWithEnumeration(m, r, ref.feasible, ref.objective);
    }
  }
}

}  // namespace
