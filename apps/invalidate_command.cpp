#include "apps/invalidate_command.hpp"

#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli_options.hpp"
#include "apps/exit_codes.hpp"
#include "apps/inclusion_model_json.hpp"
#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "discrimination/invalidation.hpp"

namespace discern::apps {

namespace dd = discern::discrimination;

namespace {

/// The trajectory CSV: header names, then one row of numbers per step (NaN: not measured).
struct TrajectoryCsv {
  std::vector<std::string> header;
  long header_line = 0;
  std::vector<std::vector<double>> rows;
};

TrajectoryCsv readTrajectoryCsv(const std::string& path) {
  core::CsvOptions options;
  options.skip_comments = false;
  core::CsvReader table(path, options);
  TrajectoryCsv csv;
  csv.header = table.header();
  csv.header_line = table.headerLine();
  while (table.next()) {
    std::vector<double> row(csv.header.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t k = 0; k < row.size(); ++k)
      if (!table.empty(static_cast<int>(k))) row[k] = table.number(static_cast<int>(k));  // empty: not measured
    csv.rows.push_back(std::move(row));
  }
  if (csv.rows.empty()) throw core::InputError(path, 0, {}, "no data rows");
  return csv;
}

/// The outputs of model m in its own order (N x p), by column name.
dd::Matrix outputsFor(const dd::InclusionModel& m, const TrajectoryCsv& csv, const std::string& path) {
  dd::Matrix y(static_cast<long>(csv.rows.size()), m.outputDim());
  for (int k = 0; k < m.outputDim(); ++k) {
    std::size_t col = csv.header.size();
    for (std::size_t c = 0; c < csv.header.size(); ++c)
      if (csv.header[c] == m.output_names[k]) col = c;
    if (col == csv.header.size())
      throw core::InputError(path, csv.header_line, m.output_names[k],
                             "missing column (output of model " + m.name + ")");
    for (std::size_t t = 0; t < csv.rows.size(); ++t) y(static_cast<long>(t), k) = csv.rows[t][col];
  }
  return y;
}

}  // namespace

CLI::App* InvalidateCommand::attach(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "invalidate", "Algorithm 4 online: which models an output trajectory invalidates (Theorem 2)");
  InvalidateSettings& s = settings_;
  sub->add_option("MODELS", s.models, "model set (JSON, docs/inclusion-model-json.md)")->required();
  sub->add_option("TRAJ", s.trajectory, "CSV of outputs y_t (header = output names)")->required();
  auto* window = sub->add_option("--window", s.window, "sliding window length T (default 10)")
                     ->check(CLI::PositiveNumber);
  sub->add_flag("--all-data", s.all_data, "use all data so far instead of a sliding window")
      ->excludes(window);
  sub->add_option("--formulation", s.formulation, "sos1, bigm, hull or auto (default)")
      ->check(CLI::IsMember({"sos1", "bigm", "hull", "auto"}));
  sub->add_option("--threads", s.threads, "models checked in parallel (0 = one per core)")
      ->check(CLI::NonNegativeNumber);
  addTimeLimitOption(*sub, s.time_limit, "seconds per MILP (a hit keeps the model consistent; default: none)");
  sub->add_flag("--json", s.json, "print one JSON object");
  sub->add_flag("--quiet", s.quiet, "no progress on stderr");
  sub->footer(std::string(kExitCodeHelp));
  return sub;
}

int InvalidateCommand::run() const {
  const InvalidateSettings& s = settings_;
  const std::vector<dd::InclusionModel> models = loadInclusionModelsJson(s.models);
  const TrajectoryCsv csv = readTrajectoryCsv(s.trajectory);
  dd::OnlineOptions opt;
  opt.horizon.formulation = dd::parseFormulation(s.formulation);
  opt.horizon.time_limit = s.time_limit;
  opt.window = s.all_data ? dd::Window::AllData : dd::Window::Sliding;
  opt.T = s.window;
  opt.threads = s.threads;
  // Each model reads its own output columns, so the models are run one at a time.
  std::vector<dd::OnlineResult> results;
  for (const dd::InclusionModel& m : models) {
    if (!s.quiet)
      opt.progress = [&m](const std::string& line) {
        std::fprintf(stderr, "%s %s\n", m.name.c_str(), line.c_str());
      };
    results.push_back(dd::runOnline({m}, outputsFor(m, csv, s.trajectory), opt));
  }
  int rc = kExitSolved;
  for (const dd::OnlineResult& r : results)
    for (const dd::SolveRecord& rec : r.records[0])
      if (rec.answer == dd::Feasibility::Unknown)
        rc = rec.status == core::Status::NumericalTrouble ? kExitNumerical
                                                           : (rc == kExitSolved ? kExitLimit : rc);
  const std::size_t N = csv.rows.size();
  if (s.json) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t l = 0; l < models.size(); ++l) {
      double seconds = 0.0;
      for (const dd::SolveRecord& rec : results[l].records[0]) seconds += rec.build_seconds + rec.solve_seconds;
      const dd::OnlineResult& r = results[l];
      nlohmann::json verdicts = nlohmann::json::array(), domain = nlohmann::json::array();
      for (std::size_t t = 0; t < N; ++t) {
        verdicts.push_back(dd::shortName(r.verdicts[0][t]));
        domain.push_back(dd::toString(r.domain[0][t]));
      }
      list.push_back({{"name", models[l].name}, {"flags", r.flags[0]},
                      {"t_max", r.t_max[0] < 0 ? nlohmann::json() : nlohmann::json(r.t_max[0])},
                      {"reason", r.t_max[0] < 0 ? nlohmann::json() : nlohmann::json(dd::shortName(r.reason[0]))},
                      {"verdicts", verdicts}, {"domain", domain},
                      {"solves", r.records[0].size()}, {"seconds", seconds}});
    }
    nlohmann::json out{{"models_file", s.models}, {"trajectory", s.trajectory}, {"steps", N},
                       {"window", s.all_data ? nlohmann::json("all") : nlohmann::json(s.window)},
                       {"models", list}, {"exit_code", rc}};
    std::printf("%s\n", out.dump(2).c_str());
    return rc;
  }
  // Per step and model: the flag (1 consistent, 0 invalidated) with the reason of a 0, and
  // where the step stands against the model's domain.
  fmt::print("{:>6}", "t");
  for (const dd::InclusionModel& m : models) fmt::print(" {:>14} {:>8}", m.name, "domain");
  fmt::print("\n");
  for (std::size_t t = 0; t < N; ++t) {
    fmt::print("{:>6}", t);
    for (std::size_t l = 0; l < models.size(); ++l) {
      const int flag = results[l].flags[0][t];
      const std::string cell = flag ? "1" : fmt::format("0 {}", dd::shortName(results[l].verdicts[0][t]));
      fmt::print(" {:>14} {:>8}", cell, dd::toString(results[l].domain[0][t]));
    }
    fmt::print("\n");
  }
  for (std::size_t l = 0; l < models.size(); ++l) {
    if (results[l].t_max[0] < 0) fmt::print("{}: never invalidated\n", models[l].name);
    else
      fmt::print("{}: invalidated at t_max = {}: {}\n", models[l].name, results[l].t_max[0],
                 dd::toString(results[l].reason[0]));
  }
  return rc;
}

}  // namespace discern::apps
