#include "apps/intent/intent_tradeoff.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/stopwatch.hpp"

namespace discern::apps::intent {
namespace dd = discern::discrimination;
namespace {

const char* kPairs[3] = {"I&II", "II&III", "I&III"};

/// The functions of `source` without their piecewise-affine side.
IntentFunctions dataSide(const IntentFunctions& source) {
  IntentFunctions f = source;
  for (FunctionModel* g : f.all()) {
    g->pwa.clear();
    g->soundness.clear();
    g->band_mean.clear();
    g->band_max.clear();
    g->outside.clear();
    g->info.clear();
    g->seconds_pwa.clear();
  }
  return f;
}

/// One budget: the nine refined abstractions, their informativeness, the three searches.
TradeoffRow runBudget(const IntentRun& run, int budget) {
  const IntentOptions& o = run.options;
  AbstractionStageOptions a = o.abstraction;
  a.refine = true;
  a.max_regions = budget;
  TradeoffRow row;
  row.budget = budget;
  std::array<IntentFunctions, kIntents> f;
  const core::Stopwatch watch;
  for (int i = 0; i < kIntents; ++i) {
    f[i] = dataSide(run.functions[i]);
    addPwaJoint(f[i].a_x, f[i].a_y, 1, a);
    addPwa(f[i].p_y, 1, a);
    widenBands(f[i].p_y, o.noise.py_relation);
  }
  row.abstraction_seconds = watch.seconds();
  int count = 0;
  for (int i = 0; i < kIntents; ++i)
    for (const FunctionModel* g : f[i].all()) {
      const double r = g->info[0].at_points.ratio;
      row.regions += g->pwa[0].regions.size();
      row.ratio_mean += r;
      row.ratio_max = std::max(row.ratio_max, r);
      ++count;
    }
  row.ratio_mean /= count;
  for (int i : {0, 1}) {
    row.band_py += 0.5 * f[i].p_y.info[0].at_points.band.mean;
    row.band_ay += 0.5 * f[i].a_y.info[0].at_points.band.mean;
  }
  std::vector<dd::InclusionModel> models;
  for (int i = 0; i < kIntents; ++i) models.push_back(buildIntentModel(f[i], i, 0, run.dt, run.W[i], run.V[i]));
  const std::vector<dd::PairResult> res = dd::detectPairs(models, {{0, 1}, {1, 2}, {0, 2}}, detectOptions(o));
  for (std::size_t p = 0; p < 3; ++p) {
    row.detect[p] = res[p];
    row.detect_seconds += res[p].seconds;
  }
  return row;
}

std::string tText(const dd::PairResult& d) {
  return d.detected ? std::to_string(d.T) + (d.minimal ? "" : "*") : fmt::format("> {}", d.t_max);
}

}  // namespace

std::vector<TradeoffRow> runTradeoff(const IntentRun& run, const std::vector<int>& budgets,
                                     const std::function<void(const std::string&)>& progress) {
  std::vector<TradeoffRow> rows;
  for (int budget : budgets) {
    rows.push_back(runBudget(run, budget));
    const TradeoffRow& r = rows.back();
    if (progress)
      progress(fmt::format("budget {}: {} regions, band ratio {:.3g} (max {:.3g}), abstraction {:.2f} s, T {} / {} / {}, "
                           "detection {:.2f} s",
                           budget, r.regions, r.ratio_mean, r.ratio_max, r.abstraction_seconds, tText(r.detect[0]),
                           tText(r.detect[1]), tText(r.detect[2]), r.detect_seconds));
  }
  return rows;
}

TradeoffPick pickBudget(const std::vector<TradeoffRow>& rows) {
  TradeoffPick pick;
  if (rows.empty()) return pick;
  // T of a pair: an undetected pair counts as t_max + 1 (worse than any detected one).
  auto T = [](const dd::PairResult& d) { return d.detected ? d.T : d.t_max + 1; };
  std::array<int, 3> best{};
  best.fill(std::numeric_limits<int>::max());
  for (const TradeoffRow& r : rows)
    for (int p = 0; p < 3; ++p) best[p] = std::min(best[p], T(r.detect[p]));
  const TradeoffRow* chosen = nullptr;
  for (const TradeoffRow& r : rows) {
    bool plateau = true;
    for (int p = 0; p < 3; ++p)
      if (T(r.detect[p]) > std::max(best[p] + 1, static_cast<int>(std::floor(1.05 * best[p])))) plateau = false;
    if (plateau && (!chosen || r.detect_seconds < chosen->detect_seconds)) chosen = &r;
  }
  if (!chosen) {
    // No budget is on the plateau of every pair at once: the one whose worst T, relative to
    // that pair's best, is least.
    auto excess = [&](const TradeoffRow& r) {
      double e = 0.0;
      for (int p = 0; p < 3; ++p) e = std::max(e, static_cast<double>(T(r.detect[p])) / std::max(best[p], 1));
      return e;
    };
    for (const TradeoffRow& r : rows)
      if (!chosen || excess(r) < excess(*chosen)) chosen = &r;
    pick.budget = chosen->budget;
    pick.reason = fmt::format("no budget is within 5 % and one step of the best T of every pair ({} / {} / {}); the "
                              "one whose worst T is least above its pair's best ({:.3g} x)",
                              best[0], best[1], best[2], excess(*chosen));
    return pick;
  }
  pick.budget = chosen->budget;
  pick.reason = fmt::format(
      "the cheapest budget (detection {:.2f} s) whose T of every pair is within 5 % and one step of the best T over "
      "all budgets ({} / {} / {} for I&II / II&III / I&III): past that plateau a larger budget only costs time "
      "(band ratio there {:.3g})",
      chosen->detect_seconds, best[0], best[1], best[2], chosen->ratio_mean);
  return pick;
}

std::string tradeoffCsv(const std::vector<TradeoffRow>& rows) {
  std::string s = "budget,regions,band_ratio_mean,band_ratio_max,band_py_lane_change,band_ay_lane_change,"
                  "abstraction_seconds,T_I_II,T_II_III,T_I_III,detect_cpu_seconds\n";
  for (const TradeoffRow& r : rows) {
    s += fmt::format("{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.4f}", r.budget, r.regions, r.ratio_mean, r.ratio_max,
                     r.band_py, r.band_ay, r.abstraction_seconds);
    for (const dd::PairResult& d : r.detect) s += fmt::format(",{}", d.detected ? d.T : -1);
    s += fmt::format(",{:.4f}\n", r.detect_seconds);
  }
  return s;
}

std::string tradeoffText(const std::vector<TradeoffRow>& rows, const TradeoffPick& pick) {
  std::string s = "| budget | regions (9 functions) | band ratio mean / max | f^c band, lane changes (m) | a_y band, lane "
                  "changes (m/s^2) | abstraction (s) |";
  for (const char* p : kPairs) s += fmt::format(" T {} |", p);
  s += " detection CPU (s) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const TradeoffRow& r : rows) {
    s += fmt::format("| {} | {} | {:.3g} / {:.3g} | {:.3g} | {:.3g} | {:.2f} |", r.budget, r.regions, r.ratio_mean,
                     r.ratio_max, r.band_py, r.band_ay, r.abstraction_seconds);
    for (const dd::PairResult& d : r.detect) s += fmt::format(" {} |", tText(d));
    s += fmt::format(" {:.2f} |\n", r.detect_seconds);
  }
  if (!rows.empty()) s += fmt::format("\nPicked budget: {}, {}.\n", pick.budget, pick.reason);
  return s;
}

}  // namespace discern::apps::intent
