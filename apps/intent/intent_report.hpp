#pragma once
/// \file intent_report.hpp
/// The report folder of `discern intent`: report.md (Tables I and II laid out like the paper's,
/// with the paper's numbers beside ours, the identification counts, the abstraction summary,
/// every parameter, the stage times), table1.csv, table2.csv, identification.csv,
/// parameters.json, and the figures (intent_figures.hpp). Every file goes through a temporary
/// file and a rename.
#include <string>
#include <vector>

#include "apps/intent/intent_pipeline.hpp"

namespace discern::apps::intent {

/// The paper's Table I and II (for the comparison columns).
struct PaperTables {
  static constexpr int kRegions[3] = {2, 3, 4};
  static constexpr int kT[3][3] = {{167, 165, 171}, {212, 223, 206}, {172, 179, 167}};  ///< I&II, II&III, I&III
  static constexpr double kTCpu[3][3] = {{94.55, 409.69, 1330.2}, {114.80, 587.20, 1513}, {101.54, 403.86, 1363.5}};
  static constexpr int kTmax[3][3] = {{128, 113, 114}, {158, 169, 157}, {98, 98, 98}};  ///< models I, II, III
  static constexpr double kTmaxCpu[3][3] = {{42.05, 132.63, 535.38}, {94.11, 198.27, 551.56}, {40.03, 127.153, 483.45}};
};

struct ReportSummary {
  std::string text;   ///< Tables I and II and the identification counts, as printed
  bool sound = true;  ///< no held-out trajectory identified wrongly
  int correct = 0, ambiguous = 0, outside = 0, wrong = 0;  ///< over all N
  std::vector<std::string> failures;  ///< per wrong one: the trajectory, N and step
  std::vector<std::string> warnings;  ///< a model whose own held-out steps are < 95 % inside its domain
};

/// Text of the tables (also used by the benchmark).
std::string tableOneText(const IntentRun& run);
std::string tableTwoText(const IntentRun& run);
std::string identificationText(const IntentRun& run, ReportSummary* counts = nullptr);
/// The coverage table; `warnings` (optional) receives a line per model below the threshold.
std::string coverageText(const IntentRun& run, std::vector<std::string>* warnings = nullptr);

/// Writes the report folder `run.options.out`; draws the figures when run.options.figures (a
/// missing gnuplot is reported in the summary and in report.md, the rest is written anyway).
ReportSummary writeIntentReport(IntentRun& run);

}  // namespace discern::apps::intent
