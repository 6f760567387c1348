// discern_confirm_exported: confirms every exported horizon MILP (`discern detect --export-mps`,
// `discern intent --export-mps`, apps/exported_answers.hpp) with solvers outside discern.
//
//   discern_confirm_exported DIR [--highs PATH] [--no-cbc] [--time-limit S]
//
// For each line of DIR/answers.csv (file, pair, tag, T, formulation, discern's answer): HiGHS
// (`highs --model_file F --solution_file S`; it rejects an SOS section, so SOS-1 files are
// skipped for it: export the big-M form) and CBC (`cbc F -sec S -solve -solu S`) solve the file.
// A feasible claim is checked on the model read from the file (milp/point_check.hpp; the peers
// print 8 to 12 digits, so the check allows 1e-5 relative). A disagreement with discern is
// settled by the points: a claim of feasibility whose point checks is the truth; discern's own
// point comes from solving the file with discern's MILP solver (the options of the detection
// searches). Prints one row per file, the pairs whose T is confirmed infeasible and T - 1
// feasible by HiGHS, and every disagreement with its settlement. Exit 0 when no answer of
// discern is refuted, 1 otherwise.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "benchmarks/miplib/mip_peers.hpp"
#include "benchmarks/netlib/process_runner.hpp"
#include "core/csv_table.hpp"
#include "core/mps.hpp"
#include "discrimination/horizon_milp.hpp"
#include "milp/branch_and_bound.hpp"
#include "milp/point_check.hpp"

namespace fs = std::filesystem;
namespace dd = discern::discrimination;
using discern::bench::runProgram;

namespace {

struct Settings {
  std::string dir;
  std::string highs = "../shared/peers/highs/bin/highs";
  bool cbc = true;
  double time_limit = 600.0;
};

/// One solver's claim about one file: "feasible", "infeasible", "unknown", "skipped", with the
/// point of a feasible claim and whether it checks on the model.
struct Claim {
  std::string answer = "unknown";
  std::vector<double> x;
  bool point_ok = false;
  double seconds = 0.0;
};

struct Row {
  std::string file, pair, tag, formulation, discern;
  int T = 0;
  Claim own, highs, cbc;
  std::string truth;  ///< settled answer ("" when nobody disagrees)
};

/// Column values by name from "NAME VALUE" lines (HiGHS) or "IDX NAME VALUE ..." lines (CBC);
/// a column not listed gets `absent` (CBC lists only the nonzero columns; HiGHS lists every one).
std::vector<double> pointFrom(const discern::core::Model& model, const std::map<std::string, double>& values,
                              double absent) {
  std::vector<double> x(static_cast<std::size_t>(model.numColumns()), absent);
  for (int j = 0; j < model.numColumns(); ++j) {
    const auto it = values.find(model.columnNames()[static_cast<std::size_t>(j)]);
    if (it != values.end()) x[static_cast<std::size_t>(j)] = it->second;
  }
  return x;
}

void checkClaim(const discern::core::Model& model, Claim& c) {
  if (c.answer != "feasible" || c.x.empty()) return;
  discern::milp::PointCheckTolerances tol;
  tol.feasibility = tol.integrality = 1e-5;  // the peers' printed digits
  c.point_ok = discern::milp::checkPoint(model, c.x, std::nan(""), std::nan(""), tol).ok;
}

Claim runHighs(const Settings& s, const discern::core::Model& model, const std::string& file) {
  Claim c;
  if (!model.sosSets().empty()) {
    c.answer = "skipped";
    return c;
  }
  const fs::path work = fs::temp_directory_path() / fmt::format("discern_confirm_{}", ::getpid());
  fs::create_directories(work);
  const std::string sol = (work / "highs.sol").string();
  fs::remove(sol);
  // HiGHS writes Highs.log into its working folder: run it inside the scratch folder.
  const discern::bench::ProcessResult p = runProgram(
      {"sh", "-c", fmt::format("cd '{}' && '{}' --model_file '{}' --solution_file '{}' --time_limit {}",
                               work.string(), fs::absolute(s.highs).string(), fs::absolute(file).string(), sol,
                               s.time_limit)},
      s.time_limit + 30);
  c.seconds = p.seconds;
  std::ifstream in(sol);
  std::map<std::string, double> values;
  bool columns = false, primal_read = false;  // the first "# Columns" section holds the primal values
  for (std::string line, prev; std::getline(in, line); prev = line) {
    if (prev == "Model status") c.answer = line == "Optimal" ? "feasible" : line == "Infeasible" ? "infeasible" : "unknown";
    if (line.rfind("# Columns", 0) == 0 && !primal_read) columns = primal_read = true;
    else if (line.rfind("#", 0) == 0) columns = false;
    else if (columns) {
      std::istringstream fields(line);
      std::string name;
      double v;
      if (fields >> name >> v) values[name] = v;
    }
  }
  if (c.answer == "feasible") c.x = pointFrom(model, values, std::nan(""));
  return c;
}

Claim runCbc(const Settings& s, const discern::core::Model& model, const std::string& file) {
  Claim c;
  const std::string sol = (fs::temp_directory_path() / fmt::format("discern_confirm_{}_cbc.sol", ::getpid())).string();
  fs::remove(sol);
  const discern::bench::ProcessResult p =
      runProgram({"cbc", file, "-sec", fmt::format("{}", s.time_limit), "-solve", "-solu", sol}, s.time_limit + 30);
  c.seconds = p.seconds;
  const discern::bench::MipRun r = discern::bench::parseCbcOutput(p.output);
  c.answer = r.status == "optimal" ? "feasible" : r.status == "infeasible" ? "infeasible" : "unknown";
  // CBC's preprocessing can stop before the search ("Pre-processing says infeasible or
  // unbounded"); with a zero objective that is a claim of infeasibility.
  if (c.answer == "unknown" && p.output.find("Pre-processing says infeasible") != std::string::npos)
    c.answer = "infeasible";
  if (c.answer != "feasible") return c;
  std::ifstream in(sol);
  std::map<std::string, double> values;
  std::string line;
  std::getline(in, line);  // "Optimal - objective value 0"
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string idx, name;
    double v;
    if (fields >> idx) {
      if (idx == "**") fields >> idx;  // CBC marks values outside their bounds with **
      if (fields >> name >> v) values[name] = v;
    }
  }
  c.x = pointFrom(model, values, 0.0);
  return c;
}

/// discern's own solve of the file (the claim whose point settles a feasible answer).
Claim runOwn(const discern::core::Model& model) {
  Claim c;
  dd::HorizonOptions h;
  const discern::milp::Result r = discern::milp::solve(model, dd::horizonSolveOptions(h));
  c.answer = r.status == discern::core::Status::Infeasible ? "infeasible" : r.has_solution ? "feasible" : "unknown";
  if (r.has_solution) c.x = r.x;
  c.point_ok = r.has_solution && discern::milp::checkPoint(model, r.x).ok;
  return c;
}

/// The settled answer: a checked point proves feasibility; otherwise every refuted feasible
/// claim falls, and infeasible stands if somebody claims it.
std::string settle(const Row& r) {
  for (const Claim* c : {&r.own, &r.highs, &r.cbc})
    if (c->answer == "feasible" && c->point_ok) return "feasible";
  for (const Claim* c : {&r.own, &r.highs, &r.cbc})
    if (c->answer == "infeasible") return "infeasible";
  return "unknown";
}

bool disagree(const Row& r) {
  for (const Claim* c : {&r.highs, &r.cbc})
    if ((c->answer == "feasible" || c->answer == "infeasible") && c->answer != r.discern) return true;
  return false;
}

std::vector<Row> readAnswers(const std::string& dir) {
  discern::core::CsvReader csv((fs::path(dir) / "answers.csv").string());
  const int c_file = csv.column("file"), c_pair = csv.column("pair"), c_tag = csv.column("tag"), c_T = csv.column("T");
  const int c_form = csv.column("formulation"), c_answer = csv.column("answer");
  std::vector<Row> rows;
  while (csv.next()) {
    Row r;
    r.file = csv.text(c_file);
    r.pair = csv.text(c_pair);
    r.tag = csv.text(c_tag);
    r.T = static_cast<int>(csv.integer(c_T));
    r.formulation = csv.text(c_form);
    r.discern = csv.text(c_answer);
    rows.push_back(std::move(r));
  }
  return rows;
}

void printSummary(const std::vector<Row>& rows, const Settings& s) {
  int highs_ok = 0, highs_run = 0, cbc_ok = 0, cbc_run = 0, refuted = 0;
  for (const Row& r : rows) {
    if (r.highs.answer == "feasible" || r.highs.answer == "infeasible") ++highs_run, highs_ok += r.highs.answer == r.discern;
    if (r.cbc.answer == "feasible" || r.cbc.answer == "infeasible") ++cbc_run, cbc_ok += r.cbc.answer == r.discern;
    if (!r.truth.empty() && r.truth != r.discern) ++refuted;
  }
  fmt::print("\nHiGHS agrees with discern on {} of {} decided files ({} files in all)\n", highs_ok, highs_run, rows.size());
  if (s.cbc) fmt::print("CBC agrees with discern on {} of {} decided files\n", cbc_ok, cbc_run);
  // Pairs: T infeasible and T - 1 feasible, both by HiGHS.
  std::map<std::string, std::map<int, std::string>> by_pair;
  for (const Row& r : rows) by_pair[r.pair + " " + r.tag + " " + r.formulation][r.T] = r.highs.answer;
  int confirmed = 0, pairs = 0;
  for (const auto& [key, answers] : by_pair) {
    if (answers.rbegin()->second == "skipped") continue;  // SOS-1 files: HiGHS reads no SOS section
    const int T = answers.rbegin()->first;
    const auto below = answers.find(T - 1);
    const bool ok = answers.rbegin()->second == "infeasible" && (T == 1 || (below != answers.end() && below->second == "feasible"));
    ++pairs;
    confirmed += ok ? 1 : 0;
    fmt::print("  {:<40} T = {:>3}: HiGHS {} at T, {} at T - 1{}\n", key, T, answers.rbegin()->second,
               below != answers.end() ? below->second : "-", ok ? "  (confirmed)" : "");
  }
  fmt::print("largest T of each pair confirmed infeasible with T - 1 feasible by HiGHS: {} of {}\n", confirmed, pairs);
  fmt::print("answers of discern refuted: {}\n", refuted);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Confirms exported horizon MILPs (answers.csv) with HiGHS and CBC"};
  Settings s;
  bool no_cbc = false;
  app.add_option("DIR", s.dir, "folder with answers.csv and the MPS files")->required()->check(CLI::ExistingDirectory);
  app.add_option("--highs", s.highs, "the HiGHS program")->capture_default_str();
  app.add_flag("--no-cbc", no_cbc, "skip CBC");
  app.add_option("--time-limit", s.time_limit, "seconds per solve and solver")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  s.cbc = !no_cbc && discern::bench::programExists("cbc");
  if (!fs::exists(s.highs)) {
    std::fprintf(stderr, "SKIP: HiGHS not found at %s\n", s.highs.c_str());
    return 0;
  }
  std::vector<Row> rows = readAnswers(s.dir);
  fmt::print("{:<44} {:>4} {:>11} {:>11} {:>8} {:>11} {:>8} {:>11}\n", "file", "T", "discern", "HiGHS", "s", "CBC", "s",
             "settled");
  for (Row& r : rows) {
    const std::string path = (fs::path(s.dir) / r.file).string();
    const discern::core::Model model = discern::core::readMps(path);
    r.highs = runHighs(s, model, path);
    checkClaim(model, r.highs);
    if (s.cbc) {
      r.cbc = runCbc(s, model, path);
      checkClaim(model, r.cbc);
    } else {
      r.cbc.answer = "skipped";
    }
    if (disagree(r)) {
      r.own = runOwn(model);
      r.truth = settle(r);
    }
    auto mark = [](const Claim& c) { return c.answer + (c.answer == "feasible" && !c.point_ok ? "!" : ""); };
    fmt::print("{:<44} {:>4} {:>11} {:>11} {:>8.2f} {:>11} {:>8.2f} {:>11}\n", r.file, r.T, r.discern, mark(r.highs),
               r.highs.seconds, mark(r.cbc), r.cbc.seconds, r.truth.empty() ? "-" : r.truth);
  }
  for (const Row& r : rows)
    if (!r.truth.empty())
      fmt::print("DISAGREEMENT {}: discern {}, HiGHS {}, CBC {}; settled by the checked point: {}\n", r.file, r.discern,
                 r.highs.answer, r.cbc.answer, r.truth);
  printSummary(rows, s);
  for (const Row& r : rows)
    if (!r.truth.empty() && r.truth != r.discern) return 1;
  return 0;
}
