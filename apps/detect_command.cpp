#include "apps/detect_command.hpp"

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli_options.hpp"
#include "apps/exit_codes.hpp"
#include "apps/inclusion_model_json.hpp"
#include "apps/json_output.hpp"
#include "core/error.hpp"
#include "discrimination/detectability.hpp"

namespace discern::apps {

namespace dd = discern::discrimination;

namespace {

std::pair<int, int> parsePair(const std::string& text, int models) {
  const auto comma = text.find(',');
  int i = -1, j = -1;
  try {
    if (comma == std::string::npos) throw std::invalid_argument("no comma");
    std::size_t used = 0;
    i = std::stoi(text.substr(0, comma), &used);
    j = std::stoi(text.substr(comma + 1), &used);
  } catch (const std::exception&) {
    throw core::InputError({}, 0, "--pair", "expected I,J (0-based model indices), got '" + text + "'");
  }
  if (i < 0 || j < 0 || i >= models || j >= models || i == j)
    throw core::InputError({}, 0, "--pair",
                           fmt::format("indices {},{} out of range for {} models", i, j, models));
  return {i, j};
}

/// Worst exit code over every solve: limits 3, numerical trouble 4.
int exitCodeOf(const std::vector<dd::PairResult>& results) {
  int rc = kExitSolved;
  for (const dd::PairResult& p : results)
    for (const dd::SolveRecord& r : p.tries) {
      if (r.answer != dd::Feasibility::Unknown) continue;
      if (r.status == core::Status::NumericalTrouble) rc = kExitNumerical;
      else if (rc == kExitSolved) rc = kExitLimit;
    }
  return rc;
}

nlohmann::json recordJson(const dd::SolveRecord& r) {
  return nlohmann::json{{"T", r.T},
                        {"answer", dd::toString(r.answer)},
                        {"status", std::string(core::toString(r.status))},
                        {"by_propagation", r.by_propagation},
                        {"rows", r.rows},
                        {"columns", r.cols},
                        {"binaries", r.binaries},
                        {"binaries_fixed", r.binaries_fixed},
                        {"sos_sets", r.sos_sets},
                        {"nodes", r.nodes},
                        {"build_seconds", r.build_seconds},
                        {"solve_seconds", r.solve_seconds},
                        {"mps_file", r.mps_file}};
}

void printText(const std::vector<dd::PairResult>& results) {
  for (const dd::PairResult& p : results) {
    if (p.detected)
      fmt::print("pair {} / {}: T = {}{}\n", p.name_a, p.name_b, p.T,
                 p.minimal ? "" : " (an upper bound: some smaller T was unknown)");
    else
      fmt::print("pair {} / {}: not distinguishable up to T_max = {}\n", p.name_a, p.name_b, p.t_max);
    fmt::print("  {:>5} {:>10} {:>18} {:>8} {:>8} {:>8} {:>8} {:>9} {:>9} {:>9}\n", "T", "answer",
               "status", "rows", "cols", "bin", "fixed", "nodes", "build s", "solve s");
    for (const dd::SolveRecord& r : p.tries)
      fmt::print("  {:>5} {:>10} {:>18} {:>8} {:>8} {:>8} {:>8} {:>9} {:>9.3f} {:>9.3f}\n", r.T,
                 dd::toString(r.answer),
                 r.by_propagation ? std::string("propagation") : std::string(core::toString(r.status)),
                 r.rows, r.cols, r.binaries, r.binaries_fixed, r.nodes, r.build_seconds,
                 r.solve_seconds);
    fmt::print("  time {:.3f} s\n", p.seconds);
  }
}

}  // namespace

CLI::App* DetectCommand::attach(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "detect", "Smallest T for which model pairs are T-distinguishable (Theorem 1)");
  DetectSettings& s = settings_;
  sub->add_option("MODELS", s.models, "model set (JSON, docs/inclusion-model-json.md)")->required();
  sub->add_option("--pair", s.pair, "only the pair I,J (0-based indices)");
  addFormulationOption(*sub, s.formulation);
  addTMaxOption(*sub, s.t_max);
  sub->add_option("--search", s.search, "bisect (doubling + bisection, default) or linear")
      ->check(CLI::IsMember({"bisect", "linear"}))
      ->capture_default_str();
  threads_option_ = addThreadsOption(*sub, s.threads, "pairs solved in parallel");
  addTimeLimitOption(*sub, s.time_limit, "seconds per MILP (a hit makes the answer unknown; default: none)");
  sub->add_flag("--json", s.json, "print one JSON object");
  sub->add_option("--export-mps", s.export_mps, "write every MILP as MPS into DIR");
  addLogOptions(*sub, s.log);
  sub->footer(exitCodeHelp(
      {{kExitSolved, "every answer proven (T found, or no T up to --t-max)"},
       {kExitFailure, "an I/O or internal error"},
       {kExitBadInput, "bad input: a malformed or missing model file (the message names the file "
                       "and the field), or a bad command line"},
       {kExitLimit, "some MILP stopped at a limit (its answer is unknown)"},
       {kExitNumerical, "some MILP stopped with numerical trouble"}}));
  return sub;
}

int DetectCommand::run() const {
  const DetectSettings& s = settings_;
  applyLogSettings(s.log);
  if (!s.pair.empty())
    warnIfGiven(threads_option_, "detect", "--threads has no effect with --pair (one pair is one search)");
  const std::vector<dd::InclusionModel> models = loadInclusionModelsJson(s.models);
  if (!s.export_mps.empty()) prepareOutputFolder(s.export_mps, "--export-mps");
  dd::DetectOptions opt;
  opt.horizon.formulation = dd::parseFormulation(s.formulation);
  opt.horizon.time_limit = s.time_limit;
  opt.horizon.export_mps_dir = s.export_mps;
  opt.search = dd::parseSearch(s.search);
  opt.t_max = s.t_max;
  opt.threads = s.threads;
  if (progressEnabled())
    opt.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", core::printableText(line).c_str()); };
  std::vector<dd::PairResult> results;
  if (!s.pair.empty())
    results = dd::detectPairs(models, {parsePair(s.pair, static_cast<int>(models.size()))}, opt);
  else if (models.size() < 2)
    throw core::InputError(s.models, 0, "models", "needs at least two models");
  else
    results = dd::detectAllPairs(models, opt);
  const int rc = exitCodeOf(results);
  if (s.json) {
    nlohmann::json pairs = nlohmann::json::array();
    for (const dd::PairResult& p : results) {
      nlohmann::json tries = nlohmann::json::array();
      for (const dd::SolveRecord& r : p.tries) tries.push_back(recordJson(r));
      pairs.push_back({{"a", p.a}, {"b", p.b}, {"name_a", p.name_a}, {"name_b", p.name_b},
                       {"detected", p.detected}, {"T", p.detected ? nlohmann::json(p.T) : nlohmann::json()},
                       {"minimal", p.minimal}, {"t_max", p.t_max}, {"seconds", p.seconds},
                       {"tries", tries}});
    }
    nlohmann::json out{{"file", s.models}, {"formulation", s.formulation}, {"search", s.search},
                       {"pairs", pairs}, {"exit_code", rc}};
    std::printf("%s\n", dumpJson(out).c_str());
  } else {
    printText(results);
  }
  return rc;
}

}  // namespace discern::apps
