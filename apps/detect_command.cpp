#include "apps/detect_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli_options.hpp"
#include "apps/exit_codes.hpp"
#include "apps/exported_answers.hpp"
#include "apps/inclusion_model_json.hpp"
#include "apps/json_output.hpp"
#include "apps/text_file.hpp"
#include "core/error.hpp"
#include "discrimination/detectability.hpp"
#include "discrimination/witness_analysis.hpp"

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

/// The domain transit time of each model of the pairs (each model once) and of each pair.
struct PairDomain {
  dd::TransitResult a, b, pair;
  bool vacuous = false;  ///< dd::vacuousDetection
};

std::vector<PairDomain> pairDomains(const std::vector<dd::InclusionModel>& models,
                                    const std::vector<dd::PairResult>& results, dd::DetectOptions opt) {
  opt.horizon.export_mps_dir.clear();
  opt.progress = nullptr;
  opt.search = dd::Search::Bisect;  // monotone in T (docs/paper-reading.md, Theorem 1); --search is for T
  std::vector<std::optional<dd::TransitResult>> transit(models.size());
  std::vector<PairDomain> out;
  for (const dd::PairResult& p : results) {
    for (int k : {p.a, p.b})
      if (!transit[k]) transit[k] = dd::domainTransitTime(models[k], opt);
    PairDomain d{*transit[p.a], *transit[p.b], {}, false};
    d.pair = dd::shorterTransit(d.a, d.b);
    d.vacuous = dd::vacuousDetection(p, d.pair);
    out.push_back(d);
  }
  return out;
}

std::string transitText(const dd::TransitResult& t) {
  if (!t.bounded) return fmt::format(">= {}", t.T);
  return t.exact ? std::to_string(t.T) : fmt::format("<= {}", t.T);
}

nlohmann::json transitJson(const dd::TransitResult& t) {
  return nlohmann::json{{"steps", t.T}, {"bounded", t.bounded}, {"exact", t.exact}, {"seconds", t.seconds}};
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

void printText(const std::vector<dd::PairResult>& results, const std::vector<PairDomain>& domains) {
  for (std::size_t k = 0; k < results.size(); ++k) {
    const dd::PairResult& p = results[k];
    if (p.detected)
      fmt::print("pair {} / {}: T = {}{}{}\n", p.name_a, p.name_b, p.T,
                 p.minimal ? "" : " (an upper bound: some smaller T was unknown)",
                 !domains.empty() && domains[k].vacuous ? " (vacuous: domain exhausted)" : "");
    else
      fmt::print("pair {} / {}: not distinguishable up to T_max = {}\n", p.name_a, p.name_b, p.t_max);
    if (!domains.empty()) {
      const PairDomain& d = domains[k];
      fmt::print("  domain transit time (longest behaviour inside the domain): {} {} steps, {} {} steps{}\n",
                 p.name_a, transitText(d.a), p.name_b, transitText(d.b),
                 d.vacuous ? fmt::format("; T = {} exceeds {}: one model has no behaviour of length T at all", p.T,
                                         d.pair.T)
                           : "");
    }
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

/// --explain: the witness of T - 1 of every detected pair, its tight families, the CSV file.
struct Explanation {
  dd::WitnessAnalysis witness;
  std::string file;  ///< "" when there is no witness
};

std::vector<Explanation> explainPairs(const std::vector<dd::InclusionModel>& models,
                                      const std::vector<dd::PairResult>& results, const DetectSettings& s,
                                      const dd::HorizonOptions& horizon) {
  std::vector<Explanation> out(results.size());
  for (std::size_t p = 0; p < results.size(); ++p) {
    const dd::PairResult& r = results[p];
    if (!r.detected) continue;
    const dd::InclusionModel &a = models[r.a], &b = models[r.b];
    out[p].witness = dd::explainDetection(a, b, r.T, horizon);
    if (!out[p].witness.found) continue;
    out[p].file = (std::filesystem::path(s.witness_dir) / fmt::format("witness_{}_{}.csv", r.a, r.b)).string();
    std::filesystem::create_directories(s.witness_dir);
    writeTextFile(out[p].file, dd::witnessCsv(out[p].witness, a, b));
  }
  return out;
}

std::string familyCounts(const dd::WitnessAnalysis& w) {
  std::string s;
  for (int f = 0; f < dd::kFamilies; ++f)
    s += fmt::format("{}{} {}", f ? ", " : "", dd::toString(static_cast<dd::Family>(f)), w.count[f]);
  return s;
}

void printExplanations(const std::vector<dd::PairResult>& results, const std::vector<Explanation>& ex) {
  for (std::size_t p = 0; p < results.size(); ++p) {
    if (!results[p].detected) continue;
    const dd::WitnessAnalysis& w = ex[p].witness;
    if (!w.found) {
      fmt::print("explain {} / {}: no witness of T - 1 = {} ({})\n", results[p].name_a, results[p].name_b,
                 results[p].T - 1, results[p].T <= 1 ? "T = 1" : dd::toString(w.record.answer));
      continue;
    }
    fmt::print("explain {} / {}: T = {} set by {}; tight rows at the witness of T - 1 = {}: {}; witness {}\n",
               results[p].name_a, results[p].name_b, results[p].T, w.set_by, w.horizon, familyCounts(w), ex[p].file);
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
  sub->add_flag("--no-transit", s.no_transit,
                "skip the domain transit times (the check that T is not vacuous)");
  sub->add_flag("--explain", s.explain,
                "what sets T: the witness of T - 1 (a common behaviour), its tight constraint families "
                "(dynamics, constraint function, domain, noise), written as CSV");
  sub->add_option("--witness-dir", s.witness_dir, "with --explain: the folder of witness_A_B.csv")->capture_default_str();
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
  const std::vector<PairDomain> domains = s.no_transit ? std::vector<PairDomain>{} : pairDomains(models, results, opt);
  if (!s.export_mps.empty()) {
    std::vector<ExportedAnswer> rows;
    for (const dd::PairResult& p : results)
      for (const dd::SolveRecord& r : p.tries)
        rows.push_back({r, p.name_a + "/" + p.name_b, dd::detectionTag(models[p.a], models[p.b], opt.horizon)});
    writeExportedAnswers(s.export_mps, rows);
  }
  const std::vector<Explanation> ex =
      s.explain ? explainPairs(models, results, s, opt.horizon) : std::vector<Explanation>(results.size());
  if (s.json) {
    nlohmann::json pairs = nlohmann::json::array();
    for (std::size_t k = 0; k < results.size(); ++k) {
      const dd::PairResult& p = results[k];
      nlohmann::json tries = nlohmann::json::array();
      for (const dd::SolveRecord& r : p.tries) tries.push_back(recordJson(r));
      nlohmann::json pair{{"a", p.a}, {"b", p.b}, {"name_a", p.name_a}, {"name_b", p.name_b},
                          {"detected", p.detected}, {"T", p.detected ? nlohmann::json(p.T) : nlohmann::json()},
                          {"minimal", p.minimal}, {"t_max", p.t_max}, {"seconds", p.seconds},
                          {"tries", tries}};
      if (!domains.empty()) {
        pair["transit"] = {{"pair", transitJson(domains[k].pair)},
                           {"a", transitJson(domains[k].a)},
                           {"b", transitJson(domains[k].b)}};
        pair["vacuous"] = domains[k].vacuous;
      }
      if (s.explain) {
        const dd::WitnessAnalysis& w = ex[k].witness;
        nlohmann::json counts;
        for (int f = 0; f < dd::kFamilies; ++f) counts[dd::toString(static_cast<dd::Family>(f))] = w.count[f];
        pair["explain"] = {{"witness_found", w.found}, {"horizon", w.horizon},
                           {"set_by", w.found ? nlohmann::json(w.set_by) : nlohmann::json()},
                           {"tight", counts}, {"witness_file", ex[k].file}};
      }
      pairs.push_back(pair);
    }
    nlohmann::json out{{"file", s.models}, {"formulation", s.formulation}, {"search", s.search},
                       {"pairs", pairs}, {"exit_code", rc}};
    std::printf("%s\n", dumpJson(out).c_str());
  } else {
    printText(results, domains);
    if (s.explain) printExplanations(results, ex);
  }
  return rc;
}

}  // namespace discern::apps
