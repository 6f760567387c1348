// Clique (bound) cuts of the SOS-1 conflict graph (milp/sos_clique_cuts.hpp): a hand-computed
// triangle of pairs; on random conflict graphs every cut is checked against the maximum of its
// left-hand side over all SOS-feasible points of the box (enumeration of the independent sets);
// random small transportation problems with exclusionary pairs solved with and without the cuts
// against enumeration of the SOS supports; and SCIP's tpesc.lp against OPTIMA.txt.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "brute_force_milp.hpp"
#include "core/lp_format_reader.hpp"
#include "core/model.hpp"
#include "milp/branch_and_bound.hpp"
#include "milp/sos_clique_cuts.hpp"
#include "tests/support/milp_checks.hpp"
#include "tests/support/test_data.hpp"

using namespace discern;
using core::kInf;
using core::Status;

namespace {

/// max over the SOS-feasible points of the box [lo, up] of c . x: the points with at most one
/// nonzero per SOS-1 set form the union over the independent sets S of the boxes with x_j = 0
/// off S, so the maximum is the best S of sum_{j in S} max(c_j lo_j, c_j up_j, 0)
/// (0 is in every member's range in these tests).
double maxOverSosPoints(const milp::Cut& cut, const core::Model& m) {
  const int k = static_cast<int>(cut.cols.size());
  double best = 0.0;
  for (int mask = 0; mask < (1 << k); ++mask) {
    bool independent = true;
    for (const core::SosSet& s : m.sosSets()) {
      int in = 0;
      for (int q = 0; q < k; ++q)
        if ((mask >> q & 1) &&
            std::find(s.columns.begin(), s.columns.end(), cut.cols[q]) != s.columns.end())
          ++in;
      if (in > 1) independent = false;
    }
    if (!independent) continue;
    double v = 0.0;
    for (int q = 0; q < k; ++q)
      if (mask >> q & 1) {
        const int j = cut.cols[q];
        v += std::max({cut.values[q] * m.colLower()[j], cut.values[q] * m.colUpper()[j], 0.0});
      }
    best = std::max(best, v);
  }
  return best;
}

double lhs(const milp::Cut& c, const std::vector<double>& x) {
  double s = 0.0;
  for (std::size_t q = 0; q < c.cols.size(); ++q) s += c.values[q] * x[c.cols[q]];
  return s;
}

}  // namespace

TEST_CASE("SOS-1 clique cut of a triangle of pairs: hand-computed", "[milp][sos][cuts]") {
  core::Model m;
  const int a = m.addColumn("a", 0, 2, 0);
  const int b = m.addColumn("b", 0, 4, 0);
  const int c = m.addColumn("c", -5, 0, 0);   // nonpositive member: scaled by 1 / l_c
  const int d = m.addColumn("d", -1, 1, 0);   // 0 strictly inside its range: never in a cut
  m.addSos(core::SosType::One, "ab", {a, b}, {1, 2});
  m.addSos(core::SosType::One, "bc", {b, c}, {1, 2});
  m.addSos(core::SosType::One, "ac", {a, c}, {1, 2});
  m.addSos(core::SosType::One, "ad", {a, d}, {1, 2});
  const milp::SosCliqueSeparator sep(m, 64);
  REQUIRE(sep.active());
  CHECK(sep.neighbours(a) == std::vector<int>{b, c, d});
  CHECK(sep.adjacent(b, c));
  CHECK_FALSE(sep.adjacent(b, d));

  // every pair cut holds with equality (x_a/2 + x_b/4 = 1 ...), the triangle is violated:
  // 1/2 + 1/2 + 1/2 = 3/2 > 1
  const std::vector<double> x{1.0, 2.0, -2.5, 1.0};
  std::vector<milp::Cut> cuts;
  sep.separate(x, m.colLower(), m.colUpper(), 1e-4, 10, cuts);
  REQUIRE(cuts.size() == 1);
  const milp::Cut& cut = cuts.front();
  REQUIRE(cut.cols == std::vector<int>{a, b, c});
  CHECK(cut.values[0] == Approx(0.5));
  CHECK(cut.values[1] == Approx(0.25));
  CHECK(cut.values[2] == Approx(-0.2));
  CHECK(cut.upper == 1.0);
  CHECK(lhs(cut, x) == Approx(1.5));
  CHECK(maxOverSosPoints(cut, m) == Approx(1.0));

  // the same point with b at zero: a + c gives 1/2 + 1/2 = 1, no violation
  std::vector<milp::Cut> none;
  sep.separate({1.0, 0.0, -2.5, 1.0}, m.colLower(), m.colUpper(), 1e-4, 10, none);
  CHECK(none.empty());
}

TEST_CASE("SOS-1 clique cuts hold at every SOS-feasible point of random conflict graphs",
          "[milp][sos][cuts]") {
  std::mt19937 rng(11);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int cuts_total = 0, violated_pairs = 0;
  for (int t = 0; t < 300; ++t) {
    core::Model m;
    const int n = uni(3, 9);
    for (int j = 0; j < n; ++j) {
      const int kind = uni(0, 6);  // mostly nonnegative, some nonpositive, mixed and fixed
      const double lo = kind == 4 ? -uni(1, 6) : kind == 5 ? -uni(1, 3) : 0.0;
      const double up = kind == 4 ? 0.0 : kind == 6 ? 0.0 : uni(1, 8) * 0.5;
      m.addColumn("x" + std::to_string(j), lo, kind == 6 && uni(0, 1) ? 2.0 : up, 0);
    }
    const int pairs = uni(1, 2 * n);
    for (int p = 0; p < pairs; ++p) {
      const int i = uni(0, n - 1), j = uni(0, n - 1);
      if (i != j) m.addSos(core::SosType::One, "p" + std::to_string(p), {i, j}, {1, 2});
    }
    if (uni(0, 2) == 0 && n >= 4)  // a set of three; with max_set 2 it is checked whole
      m.addSos(core::SosType::One, "t", {0, 1, 2}, {1, 2, 3});
    if (m.sosSets().empty()) continue;
    const milp::SosCliqueSeparator sep(m, t % 2 ? 64 : 2);
    std::vector<double> x(n);
    for (int j = 0; j < n; ++j)
      x[j] = m.colLower()[j] + (m.colUpper()[j] - m.colLower()[j]) * uni(0, 10) / 10.0;
    std::vector<milp::Cut> cuts;
    const double tol = 1e-4;
    sep.separate(x, m.colLower(), m.colUpper(), tol, 1000, cuts);
    for (const milp::Cut& c : cuts) {
      INFO("instance " << t);
      REQUIRE(c.cols.size() >= 2);
      CHECK(lhs(c, x) > c.upper + tol);                      // cuts x off
      CHECK(maxOverSosPoints(c, m) <= c.upper + 1e-12);      // keeps every SOS point
    }
    cuts_total += static_cast<int>(cuts.size());
    // a violated pair cut (both members one-signed) must lead to some cut: the clique grown
    // from its heavier member weighs at least as much
    bool pair_violated = false;
    for (const core::SosSet& s : m.sosSets()) {
      if (s.columns.size() != 2) continue;
      double w = 0.0;
      bool usable = true;
      for (int j : s.columns) {
        const double l = m.colLower()[j], u = m.colUpper()[j];
        if (l >= 0 && u > 0) w += x[j] / u;
        else if (u <= 0 && l < 0) w += x[j] / l;
        else usable = false;
      }
      pair_violated = pair_violated || (usable && w > 1.0 + tol);
    }
    if (pair_violated && t % 2) {
      ++violated_pairs;
      INFO("instance " << t);
      CHECK_FALSE(cuts.empty());
    }
  }
  CHECK(cuts_total >= 50);
  CHECK(violated_pairs >= 20);
}

namespace {
/// Transportation with exclusionary side constraints: sources i ship s_i, destinations j
/// receive d_j (balanced), x_ij in [0, min(s_i, d_j)], cost c_ij; for a conflicting pair of
/// sources (a, b) and every destination j, SOS-1 {x_aj, x_bj}.
core::Model exclusionTransport(std::mt19937& rng, int sources, int dests) {
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  core::Model m;
  m.setSense(uni(0, 3) == 0 ? core::ObjectiveSense::Maximize : core::ObjectiveSense::Minimize);
  std::vector<int> supply(sources), demand(dests, 0);
  int total = 0;
  for (int i = 0; i < sources; ++i) total += supply[i] = uni(2, 9);
  for (int q = 0; q < total; ++q) ++demand[uni(0, dests - 1)];
  std::vector<std::vector<int>> col(sources, std::vector<int>(dests));
  for (int i = 0; i < sources; ++i)
    for (int j = 0; j < dests; ++j)
      col[i][j] = m.addColumn("x" + std::to_string(i) + "_" + std::to_string(j), 0,
                              std::min(supply[i], demand[j]), uni(1, 9));
  for (int i = 0; i < sources; ++i)
    m.addRow("s" + std::to_string(i), supply[i], supply[i], col[i],
             std::vector<double>(dests, 1.0));
  for (int j = 0; j < dests; ++j) {
    std::vector<int> idx;
    for (int i = 0; i < sources; ++i) idx.push_back(col[i][j]);
    if (demand[j] > 0)
      m.addRow("d" + std::to_string(j), demand[j], demand[j], idx,
               std::vector<double>(sources, 1.0));
  }
  for (int a = 0; a < sources; ++a)
    for (int b = a + 1; b < sources; ++b)
      if (uni(0, 2) > 0)
        for (int j = 0; j < dests; ++j)
          m.addSos(core::SosType::One, "e" + std::to_string(a) + std::to_string(b) + std::to_string(j),
                   {col[a][j], col[b][j]}, {1, 2});
  return m;
}
}  // namespace

TEST_CASE("transportation with exclusionary SOS-1 pairs: clique cuts on and off agree with "
          "enumeration", "[milp][sos][cuts]") {
  std::mt19937 rng(5);
  int feasible = 0, with_cuts = 0;
  for (int t = 0; t < 40; ++t) {
    const core::Model m = exclusionTransport(rng, 3 + t % 2, 3);
    if (m.sosSets().size() > 7) continue;  // enumeration: 3^sets LPs
    const test::BruteForce ref = test::bruteForceMilp(m);
    for (bool cliques : {true, false}) {
      milp::Options o;
      o.sos_clique_cuts = cliques;
      const milp::Result r = milp::solve(m, o);
      INFO("instance " << t << " cliques " << cliques << " status " << core::toString(r.status));
      test::requireAgreesWithEnumeration(m, r, ref.feasible, ref.objective);
      if (!ref.feasible) continue;
      if (cliques && r.cuts_added > 0) ++with_cuts;
      if (!cliques) CHECK(r.cuts_added == 0);
    }
    feasible += ref.feasible;
  }
  CHECK(feasible >= 10);
  CHECK(with_cuts >= 5);
}

TEST_CASE("SCIP SOS instance tpesc.lp (6630 overlapping SOS-1 pairs)", "[milp][sos][sos-data]") {
  const core::Model m = core::readLp(test::sosFile("tpesc.lp"));
  REQUIRE(m.sosSets().size() == 6630);
  milp::Options o;
  o.time_limit = 300;  // a guard; with the clique cuts it takes seconds
  test::checkSolveAtReference("tpesc.lp", m, o, test::sosOptima().at("tpesc.lp"));
}
