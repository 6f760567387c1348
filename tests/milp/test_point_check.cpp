// milp::checkPoint, the independent check of a MILP answer: every constraint type accepts a
// point that satisfies it and rejects one that violates it (the failure names the column, row,
// set or indicator), and on small random MILPs with indicators and SOS sets its verdict equals a
// hand-coded evaluation from the test's own dense data, over every point of a half-integer grid.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "milp/point_check.hpp"

using namespace discern;
using core::kInf;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool anyFailureMentions(const milp::PointCheckReport& r, const std::string& word) {
  for (const std::string& f : r.failures)
    if (f.find(word) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("point check: column bounds", "[point_check]") {
  core::Model m;
  m.addColumn("x", 0.0, 4.0, 1.0);
  m.addColumn("y", -kInf, 2.0, 0.0);
  CHECK(milp::checkPoint(m, std::vector<double>{4.0, -1e9}).ok);
  const auto above = milp::checkPoint(m, std::vector<double>{4.1, 0.0});
  CHECK_FALSE(above.ok);
  CHECK(anyFailureMentions(above, "column x"));
  CHECK(above.max_bound_violation == Approx(0.1 / 5.0));
  const auto below = milp::checkPoint(m, std::vector<double>{-0.5, 0.0});
  CHECK_FALSE(below.ok);
  CHECK(anyFailureMentions(below, "column x"));
  const auto y_up = milp::checkPoint(m, std::vector<double>{0.0, 3.0});
  CHECK_FALSE(y_up.ok);
  CHECK(anyFailureMentions(y_up, "column y"));
  // Within the relative tolerance: 1e-7 / (1 + 4) passes.
  CHECK(milp::checkPoint(m, std::vector<double>{4.0 + 1e-7, 0.0}).ok);
}

TEST_CASE("point check: rows recomputed as A x", "[point_check]") {
  core::Model m;
  const int x = m.addColumn("x", 0.0, 10.0, 1.0);
  const int y = m.addColumn("y", 0.0, 10.0, 1.0);
  m.addRow("cap", -kInf, 5.0, {x, y}, {1.0, 2.0});
  m.addRow("eq", 3.0, 3.0, {x, y}, {1.0, -1.0});
  CHECK(milp::checkPoint(m, std::vector<double>{3.0, 0.0}).ok);
  const auto cap = milp::checkPoint(m, std::vector<double>{5.0, 2.0});  // 9 > 5, eq holds
  CHECK_FALSE(cap.ok);
  CHECK(anyFailureMentions(cap, "row cap"));
  CHECK_FALSE(anyFailureMentions(cap, "row eq"));
  CHECK(cap.max_row_violation == Approx(4.0 / 6.0));
  const auto eq = milp::checkPoint(m, std::vector<double>{2.0, 0.0});
  CHECK_FALSE(eq.ok);
  CHECK(anyFailureMentions(eq, "row eq"));
}

TEST_CASE("point check: integrality", "[point_check]") {
  core::Model m;
  m.addColumn("n", 0.0, 5.0, 1.0, core::VarType::Integer);
  m.addColumn("c", 0.0, 5.0, 1.0);
  CHECK(milp::checkPoint(m, std::vector<double>{3.0, 2.5}).ok);
  CHECK(milp::checkPoint(m, std::vector<double>{3.0 + 1e-8, 2.5}).ok);
  const auto r = milp::checkPoint(m, std::vector<double>{2.5, 2.5});
  CHECK_FALSE(r.ok);
  CHECK(anyFailureMentions(r, "integer column n"));
  CHECK(r.max_integrality_violation == Approx(0.5));
}

TEST_CASE("point check: SOS-1 and SOS-2 in the order of the weights", "[point_check]") {
  core::Model m;
  for (const char* name : {"a", "b", "c", "d"}) m.addColumn(name, 0.0, 1.0, 0.0);
  m.addSos(core::SosType::One, "one", {0, 1, 2}, {1.0, 2.0, 3.0});
  CHECK(milp::checkPoint(m, std::vector<double>{0.0, 0.7, 0.0, 0.0}).ok);
  const auto two_nonzero = milp::checkPoint(m, std::vector<double>{0.5, 0.0, 0.5, 0.0});
  CHECK_FALSE(two_nonzero.ok);
  CHECK(anyFailureMentions(two_nonzero, "SOS-1 set one"));
  // Below sos_zero a member counts as zero.
  CHECK(milp::checkPoint(m, std::vector<double>{1e-12, 0.0, 0.5, 0.0}).ok);

  core::Model s;
  for (const char* name : {"a", "b", "c", "d"}) s.addColumn(name, 0.0, 1.0, 0.0);
  // Weight order: d (1), b (2), a (3), c (4): d-b, b-a, a-c are the adjacent pairs.
  s.addSos(core::SosType::Two, "two", {0, 1, 2, 3}, {3.0, 2.0, 4.0, 1.0});
  CHECK(milp::checkPoint(s, std::vector<double>{0.5, 0.5, 0.0, 0.0}).ok);  // b, a
  CHECK(milp::checkPoint(s, std::vector<double>{0.0, 0.3, 0.0, 0.7}).ok);  // d, b
  CHECK(milp::checkPoint(s, std::vector<double>{0.2, 0.0, 0.8, 0.0}).ok);  // a, c
  const auto apart = milp::checkPoint(s, std::vector<double>{0.0, 0.5, 0.5, 0.0});  // b, c
  CHECK_FALSE(apart.ok);
  CHECK(anyFailureMentions(apart, "SOS-2 set two"));
  CHECK(anyFailureMentions(apart, "not adjacent"));
  CHECK_FALSE(milp::checkPoint(s, std::vector<double>{0.2, 0.3, 0.0, 0.5}).ok);  // three
}

TEST_CASE("point check: indicator constraints", "[point_check]") {
  core::Model m;
  const int z = m.addColumn("z", 0.0, 1.0, 0.0, core::VarType::Integer);
  const int w = m.addColumn("w", 0.0, 1.0, 0.0, core::VarType::Integer);
  const int x = m.addColumn("x", 0.0, 10.0, 1.0);
  m.addIndicator("cap_if_z", z, 1, -kInf, 3.0, {x}, {1.0});   // z = 1 => x <= 3
  m.addIndicator("low_if_not_w", w, 0, 5.0, kInf, {x}, {1.0});  // w = 0 => x >= 5
  SECTION("active and satisfied") {
    const auto r = milp::checkPoint(m, std::vector<double>{1.0, 1.0, 2.0});
    CHECK(r.ok);
    CHECK(r.active_indicators == 1);
    CHECK(r.summary().find("2 indicators hold (1 active") != std::string::npos);
  }
  SECTION("active and violated is rejected, naming the indicator") {
    const auto r = milp::checkPoint(m, std::vector<double>{1.0, 1.0, 4.0});
    CHECK_FALSE(r.ok);
    CHECK(anyFailureMentions(r, "indicator cap_if_z"));
    CHECK(r.max_indicator_violation == Approx(1.0 / 4.0));
    CHECK(r.summary().find("indicator cap_if_z") != std::string::npos);
  }
  SECTION("inactive: the row is not imposed") {
    CHECK(milp::checkPoint(m, std::vector<double>{0.0, 1.0, 9.0}).ok);
  }
  SECTION("active value 0") {
    CHECK(milp::checkPoint(m, std::vector<double>{0.0, 0.0, 6.0}).ok);
    const auto r = milp::checkPoint(m, std::vector<double>{0.0, 0.0, 4.0});
    CHECK_FALSE(r.ok);
    CHECK(anyFailureMentions(r, "indicator low_if_not_w"));
  }
  SECTION("both active, both violated") {
    // z = 1 => x <= 3 and w = 0 => x >= 5 cannot both hold.
    const auto r = milp::checkPoint(m, std::vector<double>{1.0, 0.0, 4.0});
    CHECK_FALSE(r.ok);
    CHECK(r.failures.size() == 2);
    CHECK(r.summary().find("(and 1 more)") != std::string::npos);
  }
}

TEST_CASE("point check: objective and bound", "[point_check]") {
  core::Model m;
  const int x = m.addColumn("x", 0.0, 10.0, 2.0);
  const int y = m.addColumn("y", 0.0, 10.0, -1.0);
  (void)x, (void)y;
  m.setObjectiveConstant(5.0);
  const std::vector<double> p{3.0, 4.0};  // 2 * 3 - 4 + 5 = 7
  const auto ok = milp::checkPoint(m, p, 7.0, 6.0);
  CHECK(ok.ok);
  CHECK(ok.objective == Approx(7.0));
  const auto wrong_obj = milp::checkPoint(m, p, 7.01);
  CHECK_FALSE(wrong_obj.ok);
  CHECK(anyFailureMentions(wrong_obj, "reported objective"));
  // Minimisation: a bound above the point's objective is not a dual bound.
  const auto wrong_bound = milp::checkPoint(m, p, 7.0, 7.5);
  CHECK_FALSE(wrong_bound.ok);
  CHECK(anyFailureMentions(wrong_bound, "wrong side"));
  CHECK(milp::checkPoint(m, p, 7.0, -kInf).ok);
  CHECK(milp::checkPoint(m, p, kNaN, kNaN).ok);  // NaN: not checked
  CHECK_FALSE(milp::checkPoint(m, p, kNaN, kInf).ok);
  // Maximisation mirrors the bound's side.
  m.setSense(core::ObjectiveSense::Maximize);
  CHECK(milp::checkPoint(m, p, 7.0, 7.5).ok);
  CHECK_FALSE(milp::checkPoint(m, p, 7.0, 6.0).ok);
}

TEST_CASE("point check: malformed points", "[point_check]") {
  core::Model m;
  m.addColumn("x", 0.0, 1.0, 0.0);
  m.addColumn("y", 0.0, 1.0, 0.0);
  const auto short_point = milp::checkPoint(m, std::vector<double>{0.0});
  CHECK_FALSE(short_point.ok);
  CHECK(anyFailureMentions(short_point, "1 values for 2 columns"));
  const auto nan_point = milp::checkPoint(m, std::vector<double>{0.0, kNaN});
  CHECK_FALSE(nan_point.ok);
  CHECK(anyFailureMentions(nan_point, "column y is not finite"));
}

namespace {

// A small MILP held as dense data by the test, from which both the core::Model and the
// hand-coded evaluation are made.
struct DenseMilp {
  int n = 0;
  std::vector<double> lo, up, cost;
  std::vector<bool> integer;
  struct Row { std::vector<double> a; double lo, up; };
  std::vector<Row> rows;
  struct Indicator { int z, v; std::vector<double> a; double lo, up; };
  std::vector<Indicator> indicators;
  struct Sos { int type; std::vector<int> cols; std::vector<double> weights; };
  std::vector<Sos> sos;
};

DenseMilp randomMilp(std::mt19937& rng) {
  std::uniform_int_distribution<int> coef(-2, 2), bound(-2, 1), width(1, 3);
  DenseMilp d;
  d.n = std::uniform_int_distribution<int>(3, 4)(rng);
  for (int j = 0; j < d.n; ++j) {
    const bool binary = j < 2;
    d.lo.push_back(binary ? 0.0 : bound(rng));
    d.up.push_back(binary ? 1.0 : d.lo.back() + width(rng));
    d.integer.push_back(binary || std::bernoulli_distribution(0.5)(rng));
    d.cost.push_back(coef(rng));
  }
  auto randomRow = [&](double& lo, double& up) {
    std::vector<double> a(d.n);
    for (double& v : a) v = coef(rng);
    const int kind = std::uniform_int_distribution<int>(0, 2)(rng);
    const double b = std::uniform_int_distribution<int>(-2, 3)(rng);
    lo = kind == 1 ? -kInf : b;
    up = kind == 0 ? kInf : b + (kind == 2 ? 1.0 : 0.0);
    return a;
  };
  const int m = std::uniform_int_distribution<int>(0, 2)(rng);
  for (int i = 0; i < m; ++i) {
    DenseMilp::Row r;
    r.a = randomRow(r.lo, r.up);
    d.rows.push_back(r);
  }
  const int k = std::uniform_int_distribution<int>(1, 3)(rng);
  for (int i = 0; i < k; ++i) {
    DenseMilp::Indicator q;
    q.z = std::uniform_int_distribution<int>(0, 1)(rng);
    q.v = std::uniform_int_distribution<int>(0, 1)(rng);
    q.a = randomRow(q.lo, q.up);
    q.a[q.z] = 0.0;
    d.indicators.push_back(q);
  }
  if (std::bernoulli_distribution(0.5)(rng)) {
    DenseMilp::Sos s;
    s.type = std::uniform_int_distribution<int>(1, 2)(rng);
    for (int j = 0; j < d.n; ++j) s.cols.push_back(j);
    std::vector<double> w{1.0, 2.0, 3.0, 4.0};
    std::shuffle(w.begin(), w.end(), rng);
    s.weights.assign(w.begin(), w.begin() + d.n);
    d.sos.push_back(s);
  }
  return d;
}

core::Model toModel(const DenseMilp& d) {
  core::Model m;
  for (int j = 0; j < d.n; ++j)
    m.addColumn("x" + std::to_string(j), d.lo[j], d.up[j], d.cost[j],
                d.integer[j] ? core::VarType::Integer : core::VarType::Continuous);
  std::vector<int> all(d.n);
  for (int j = 0; j < d.n; ++j) all[j] = j;
  for (std::size_t i = 0; i < d.rows.size(); ++i)
    m.addRow("r" + std::to_string(i), d.rows[i].lo, d.rows[i].up, all, d.rows[i].a);
  for (std::size_t i = 0; i < d.indicators.size(); ++i) {
    const auto& q = d.indicators[i];
    m.addIndicator("i" + std::to_string(i), q.z, q.v, q.lo, q.up, all, q.a);
  }
  for (std::size_t i = 0; i < d.sos.size(); ++i)
    m.addSos(d.sos[i].type == 1 ? core::SosType::One : core::SosType::Two, "s" + std::to_string(i),
             d.sos[i].cols, d.sos[i].weights);
  return m;
}

/// Feasibility by direct evaluation; every number is a multiple of 1/2, so exact comparisons.
bool feasibleByHand(const DenseMilp& d, const std::vector<double>& x) {
  auto dot = [&](const std::vector<double>& a) {
    double s = 0.0;
    for (int j = 0; j < d.n; ++j) s += a[j] * x[j];
    return s;
  };
  for (int j = 0; j < d.n; ++j) {
    if (x[j] < d.lo[j] || x[j] > d.up[j]) return false;
    if (d.integer[j] && x[j] != std::floor(x[j])) return false;
  }
  for (const auto& r : d.rows)
    if (dot(r.a) < r.lo || dot(r.a) > r.up) return false;
  for (const auto& q : d.indicators)
    if (x[q.z] == q.v && (dot(q.a) < q.lo || dot(q.a) > q.up)) return false;
  for (const auto& s : d.sos) {
    // Nonzero members listed by rank of weight.
    std::vector<int> ranks;
    for (std::size_t p = 0; p < s.cols.size(); ++p)
      if (x[s.cols[p]] != 0.0) {
        int rank = 0;
        for (double w : s.weights) rank += w < s.weights[p] ? 1 : 0;
        ranks.push_back(rank);
      }
    if (ranks.size() > static_cast<std::size_t>(s.type)) return false;
    if (ranks.size() == 2 && std::abs(ranks[0] - ranks[1]) != 1) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("point check: agrees with a hand evaluation on random MILPs with indicators",
          "[point_check]") {
  std::mt19937 rng(20240611);
  int accepted = 0, rejected = 0, indicator_decided = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const DenseMilp d = randomMilp(rng);
    const core::Model model = toModel(d);
    // Every point of the half-integer grid over the box widened by 1/2 on each side.
    std::vector<double> x(d.n);
    std::function<void(int)> visit = [&](int j) {
      if (j < d.n) {
        for (double v = d.lo[j] - 0.5; v <= d.up[j] + 0.5; v += 0.5) {
          x[j] = v;
          visit(j + 1);
        }
        return;
      }
      const bool expected = feasibleByHand(d, x);
      double c0x = 0.0;
      for (int k = 0; k < d.n; ++k) c0x += d.cost[k] * x[k];
      const milp::PointCheckReport r = milp::checkPoint(model, x, c0x);
      INFO("trial " << trial << ": " << r.summary());
      REQUIRE(r.ok == expected);
      (expected ? accepted : rejected) += 1;
      // Points rejected by an indicator alone.
      if (!expected && r.failures.size() == 1 && r.failures[0].rfind("indicator", 0) == 0)
        ++indicator_decided;
    };
    visit(0);
  }
  CHECK(accepted > 100);
  CHECK(rejected > 1000);
  CHECK(indicator_decided > 50);
}
