// The budget choice of the trade-off study (intent_tradeoff.hpp, pickBudget) on synthetic rows,
// against the rule written out by brute force: among the budgets whose T of every pair is
// within max(best + 1, floor(1.05 best)) of the best T over all budgets (an undetected pair
// counting as t_max + 1), the one with the least detection CPU time; when no budget is within
// that of every pair, the one with the least worst ratio T / best T. The CSV has one line per
// row with the T of each pair (-1 when not detected).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "apps/intent/intent_tradeoff.hpp"

using namespace discern::apps::intent;
namespace dd = discern::discrimination;

namespace {

TradeoffRow row(int budget, std::array<int, 3> T, double seconds, int t_max = 150) {
  TradeoffRow r;
  r.budget = budget;
  r.detect_seconds = seconds;
  for (int p = 0; p < 3; ++p) {
    r.detect[p].detected = T[p] > 0;
    r.detect[p].T = T[p];
    r.detect[p].t_max = t_max;
    r.detect[p].minimal = true;
  }
  return r;
}

int bruteForcePick(const std::vector<TradeoffRow>& rows) {
  auto T = [](const dd::PairResult& d) { return d.detected ? d.T : d.t_max + 1; };
  int chosen = -1;
  double cheapest = 0.0;
  for (const TradeoffRow& r : rows) {
    bool ok = true;
    for (int p = 0; p < 3; ++p) {
      int best = 1 << 30;
      for (const TradeoffRow& s : rows) best = std::min(best, T(s.detect[p]));
      const int allowed = std::max(best + 1, static_cast<int>(std::floor(1.05 * best)));
      ok = ok && T(r.detect[p]) <= allowed;
    }
    if (ok && (chosen < 0 || r.detect_seconds < cheapest)) {
      chosen = r.budget;
      cheapest = r.detect_seconds;
    }
  }
  if (chosen >= 0) return chosen;
  // None on the plateau of all pairs: the least worst ratio T / best T (the first such row).
  double least = 1e300;
  for (const TradeoffRow& r : rows) {
    double e = 0.0;
    for (int p = 0; p < 3; ++p) {
      int best = 1 << 30;
      for (const TradeoffRow& s : rows) best = std::min(best, T(s.detect[p]));
      e = std::max(e, static_cast<double>(T(r.detect[p])) / std::max(best, 1));
    }
    if (e < least) {
      least = e;
      chosen = r.budget;
    }
  }
  return chosen;
}

}  // namespace

TEST_CASE("trade-off: the picked budget is the cheapest on the plateau of T", "[intent][tradeoff]") {
  // A hand case: budget 8 reaches the plateau (T within one step of the best), 32 is best but
  // slower, 1 is cheap but far from the plateau.
  const std::vector<TradeoffRow> rows = {row(1, {60, 55, 70}, 0.1), row(8, {31, 30, 32}, 0.5),
                                         row(32, {30, 30, 31}, 2.0), row(64, {30, 29, 31}, 4.0)};
  const TradeoffPick pick = pickBudget(rows);
  CHECK(pick.budget == 8);
  CHECK(pick.reason.find("30 / 29 / 31") != std::string::npos);

  // Random rows, undetected pairs included: the rule by brute force agrees.
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> t(-5, 80);
  std::uniform_real_distribution<double> sec(0.0, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<TradeoffRow> rs;
    const int m = 1 + trial % 7;
    for (int k = 0; k < m; ++k)
      rs.push_back(row(1 << k, {std::max(t(rng), -1), std::max(t(rng), -1), std::max(t(rng), -1)}, sec(rng), 80));
    INFO("trial " << trial);
    CHECK(pickBudget(rs).budget == bruteForcePick(rs));
  }
}

TEST_CASE("trade-off: tradeoff.csv has a line per budget with T per pair", "[intent][tradeoff]") {
  const std::vector<TradeoffRow> rows = {row(1, {40, -1, 41}, 0.25), row(4, {30, 31, 32}, 1.5)};
  const std::string csv = tradeoffCsv(rows);
  std::istringstream in(csv);
  std::string header, l1, l2, extra;
  std::getline(in, header);
  std::getline(in, l1);
  std::getline(in, l2);
  CHECK(!std::getline(in, extra));
  CHECK(header.find("budget,regions,") == 0);
  CHECK(l1.find("1,") == 0);
  CHECK(l1.find(",40,-1,41,0.2500") != std::string::npos);
  CHECK(l2.find(",30,31,32,1.5000") != std::string::npos);
}
