#include "apps/intent_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/abstraction_size.hpp"
#include "apps/exit_codes.hpp"
#include "apps/gnuplot.hpp"
#include "apps/identify/model_set.hpp"
#include "apps/intent/intent_report.hpp"
#include "apps/json_output.hpp"
#include "apps/progress_lines.hpp"
#include "core/error.hpp"

namespace discern::apps {
namespace {

namespace dd = discern::discrimination;

std::vector<int> parseStates(const std::string& text) {
  std::vector<int> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t pos = text.find(',', start);
    const std::string name = text.substr(start, pos == std::string::npos ? std::string::npos : pos - start);
    const auto it = std::find(intent::kStateNames.begin(), intent::kStateNames.end(), name);
    if (it == intent::kStateNames.end())
      throw core::InputError({}, 0, "--split-states", "expected p_x, v_x, p_y, v_y (comma-separated), got '" + name + "'");
    out.push_back(static_cast<int>(it - intent::kStateNames.begin()));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return out;
}

/// The exit code of the MILPs of a run: 3 if some answer is unknown after a limit, 4 if after
/// numerical trouble (4 wins), 0 if every answer is proven.
int milpExitCode(const intent::IntentRun& run) {
  int rc = kExitSolved;
  auto scan = [&rc](const std::vector<dd::SolveRecord>& records) {
    for (const dd::SolveRecord& r : records) {
      if (r.answer != dd::Feasibility::Unknown) continue;
      if (r.status == core::Status::NumericalTrouble) rc = kExitNumerical;
      else if (rc == kExitSolved) rc = kExitLimit;
    }
  };
  for (const intent::PairTable& p : run.pairs) {
    for (const dd::PairResult& d : p.detect) scan(d.tries);
    for (const dd::TransitResult& t : p.transit) scan(t.tries);
  }
  for (const intent::OnlineTrace& tr : run.online)
    for (const dd::OnlineResult& r : tr.result)
      for (const std::vector<dd::SolveRecord>& records : r.records) scan(records);
  return rc;
}

/// The --json object (docs/cli.md, "discern intent").
nlohmann::json summaryJson(const intent::IntentRun& run, const intent::ReportSummary& sum,
                           const std::string& figures_skipped, int rc) {
  const intent::IntentOptions& o = run.options;
  nlohmann::json table1 = nlohmann::json::array(), table2 = nlohmann::json::array();
  for (const intent::PairTable& p : run.pairs)
    for (std::size_t n = 0; n < o.regions.size(); ++n) {
      const dd::PairResult& d = p.detect[n];
      const dd::TransitResult& t = p.transit[n];
      table1.push_back({{"pair", fmt::format("{}&{}", intent::intentModel(static_cast<intent::Intent>(p.a)),
                                             intent::intentModel(static_cast<intent::Intent>(p.b)))},
                        {"regions", o.regions[n]}, {"detected", d.detected},
                        {"T", d.detected ? nlohmann::json(d.T) : nlohmann::json(nullptr)},
                        {"minimal", d.minimal}, {"vacuous", dd::vacuousDetection(d, t)}, {"transit_steps", t.T},
                        {"transit_bounded", t.bounded}, {"transit_exact", t.exact},
                        {"cpu_seconds", d.seconds}});
    }
  for (const intent::OnlineTrace& tr : run.online)
    for (std::size_t n = 0; n < o.regions.size(); ++n) {
      const int at = tr.identified_at[n];
      const int own = static_cast<int>(tr.intent);
      table2.push_back({{"model", intent::intentModel(tr.intent)}, {"regions", o.regions[n]},
                        {"t_max", at >= 0 ? nlohmann::json(at) : nlohmann::json(nullptr)},
                        {"own_model_consistent", tr.result[n].t_max[own] < 0},
                        {"cpu_seconds", tr.seconds[n]}});
    }
  return {{"out", o.out},
          {"data", run.data_source},
          {"tracks", run.tracks},
          {"windows", run.windows.size()},
          {"dt", run.dt},
          {"regions", o.regions},
          {"table1", table1},
          {"table2", table2},
          {"identification",
           {{"correct", sum.correct}, {"ambiguous", sum.ambiguous}, {"outside", sum.outside}, {"wrong", sum.wrong}}},
          {"failures", sum.failures},
          {"warnings", sum.warnings},
          {"figures", run.figures},
          {"figures_skipped", figures_skipped.empty() ? nlohmann::json(nullptr) : nlohmann::json(figures_skipped)},
          {"exit_code", rc}};
}

}  // namespace

void IntentCommand::addDataOptions(CLI::App& sub) {
  intent::IntentOptions& o = options_;
  const CLI::Validator positive = numberAtLeast(0.0, true), non_negative = numberAtLeast(0.0);
  sub.add_option("--data", o.data,
                 "highD recordings: folders or NN_tracks.csv files (default: generate the built-in synthetic highway)");
  sub.add_option("--regions", o.regions, "numbers of regions N, comma-separated")
      ->delimiter(',')
      ->transform(integerAtLeast(1))
      ->capture_default_str();
  addOutOption(sub, o.out, "report folder")->capture_default_str();
  sub.add_option("--seed", o.seed, "seed of the built-in data, the lane-keeping windows and the split")->capture_default_str();
  vehicles_option_ = sub.add_option("--vehicles", o.highway.vehicles, "vehicles of the built-in data (50 per intent)")
                         ->transform(integerAtLeast(1))
                         ->capture_default_str();
  sub.add_option("--split-states", split_states_, "states split into N pieces (p_x, v_x, p_y, v_y)")->capture_default_str();
  sub.add_option("--dt", o.windows.dt, "step of the windows in seconds (a multiple of the frame period)")
      ->check(positive)
      ->capture_default_str();
  sub.add_option("--before", o.windows.before, "seconds from a window's start to the lane-marking crossing")
      ->check(non_negative)
      ->capture_default_str();
  sub.add_option("--length", o.windows.length, "window length in seconds")->check(positive)->capture_default_str();
  sub.add_option("--pos-noise", o.noise.pos, "position noise bound of the data (m); also V")
      ->check(non_negative)
      ->capture_default_str();
  sub.add_option("--vel-noise", o.noise.vel, "velocity noise bound of the data (m/s); also V")
      ->check(non_negative)
      ->capture_default_str();
  sub.add_option("--py-relation", o.noise.py_relation, "half-width (m) of p_y about a Lipschitz function of (p_x, v_x, v_y)")
      ->check(non_negative)
      ->capture_default_str();
  sub.add_option("--a-relation", o.noise.a_relation, "half-width (m/s^2) of the accelerations about Lipschitz functions of the state")
      ->check(non_negative)
      ->capture_default_str();
  sub.add_option("--test-fraction", o.split.test_fraction, "held-out fraction of the vehicles of each intent")
      ->check(numberAtLeast(0.0, true, 1.0))
      ->capture_default_str();
  sub.add_option("--max-train", o.split.max_train, "training windows per intent (0 = all)")
      ->transform(integerAtLeast(0))
      ->capture_default_str();
  sub.add_option("--max-test", o.split.max_test, "test windows per intent (0 = all)")
      ->transform(integerAtLeast(0))
      ->capture_default_str();
}

void IntentCommand::addModelOptions(CLI::App& sub) {
  intent::IntentOptions& o = options_;
  const CLI::Validator positive = numberAtLeast(0.0, true), non_negative = numberAtLeast(0.0);
  sub.add_option("--norm", norm_, "norm of Prop. 1 / eq. (3): inf, 1, 2")->check(CLI::IsMember({"inf", "1", "2"}))->capture_default_str();
  sub.add_option("--delta-q", o.abstraction.delta_q, "Alg. 1 merge radius (scaled inputs)")->check(non_negative)->capture_default_str();
  sub.add_option("--resolution", o.abstraction.resolution, "Alg. 2 grid resolution (scaled inputs)")
      ->check(positive)
      ->capture_default_str();
  max_grid_points_ = kDefaultMaxGridPoints;
  sub.add_option("--max-grid-points", max_grid_points_,
                 "refuse a --resolution whose grids (Alg. 2) may exceed this many points per abstraction")
      ->transform(integerAtLeast(1, std::numeric_limits<std::int64_t>::max()))
      ->capture_default_str();
  sub.add_option("--margin", o.abstraction.margin, "region margin around the data (scaled inputs)")
      ->check(non_negative)
      ->capture_default_str();
  sub.add_option("--lipschitz-factor", o.abstraction.lipschitz_factor, "L = factor x estimate (3)")
      ->check(positive)
      ->capture_default_str();
  sub.add_option("--w-pos", o.w_pos, "process noise bound on positions (m); negative: 1/2 a_max dt^2 (automatic)")
      ->check(numberAtLeast(-std::numeric_limits<double>::max()))
      ->capture_default_str();
  sub.add_option("--w-vel", o.w_vel, "process noise bound on velocities (m/s)")->check(non_negative)->capture_default_str();
  addTMaxOption(sub, o.t_max);
  addFormulationOption(sub, formulation_);
  sub.add_option("--online-window", window_, "invalidation windows: all (data so far) or sliding")
      ->check(CLI::IsMember({"all", "sliding"}))
      ->capture_default_str();
  addTimeLimitOption(sub, o.milp_time_limit,
                     "seconds per MILP, for each of the searches' MILPs (a limit gives 'unknown', never a "
                     "proof, and exit 3; default: none)");
  sub.add_option("--export-mps", o.export_mps_dir,
                 "write the detection MILPs at T and T - 1 of every pair and N as MPS, with answers.csv, into this folder");
  addThreadsOption(sub, o.threads, "worker threads");
}

void IntentCommand::addAbstractionOptions(CLI::App& sub) {
  intent::IntentOptions& o = options_;
  sub.add_option("--shift", shift_, "step 5 of Alg. 2: certified (proven shifts, default) or prop2 (sigma of Prop. 2)")
      ->check(CLI::IsMember({"certified", "prop2"}))
      ->capture_default_str();
  CLI::Option* fixed = sub.add_flag("--pieces", fixed_pieces_,
                                    "the fixed partition: N pieces along --split-states with --margin (the default)");
  sub.add_flag("--refine", refine_, "refine the N pieces adaptively up to --max-regions per function (slower: see docs/intent.md)")
      ->excludes(fixed);
  sub.add_option("--max-regions", o.abstraction.max_regions, "refinement: the budget of regions per function, starting from N pieces")
      ->transform(integerAtLeast(1))
      ->capture_default_str();
  sub.add_option("--band-ratio", o.abstraction.band_ratio,
                 "refinement target: a region's band at most R x its f_D band at its samples")
      ->check(numberAtLeast(0.0, true))
      ->capture_default_str();
  sub.add_flag("--local-lipschitz", o.abstraction.local_lipschitz,
               "each region's own Lipschitz constant: eq. (3) over the samples within one grid cell of it");
  sub.add_option("--data-margin", o.abstraction.data_margin,
                 "refinement: margin of the regions' outer faces (scaled; default delta_q + input noise)")
      ->check(numberAtLeast(0.0));
  sub.add_option("--tradeoff", o.tradeoff,
                 "region budgets of the trade-off study, e.g. 1,2,4,8,16,32,64: per budget the band ratio, the "
                 "abstraction's time, T per pair and the detection CPU time (tradeoff.csv, Fig. 3)")
      ->delimiter(',')
      ->transform(integerAtLeast(1));
  sub.add_flag("--no-paper-comparison", no_paper_,
               "skip the paper's variant (--shift prop2 --pieces) shown beside the abstraction and Table I");
}

CLI::App* IntentCommand::attach(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "intent", "Driver intent identification (the paper's case study): Tables I and II, Fig. 1 and 2, report folder");
  addDataOptions(*sub);
  addModelOptions(*sub);
  addAbstractionOptions(*sub);
  sub->add_option("--save-models", save_models_,
                  "write the learned models with their parameters, DIR/models_N<N>.json per N (input of discern identify)");
  sub->add_flag("--no-figures", no_figures_, "skip the gnuplot figures");
  sub->add_flag("--json", json_, "print one JSON object instead of the tables (docs/cli.md)");
  addLogOptions(*sub, log_, true);
  sub->footer(exitCodeHelp(
      {{kExitSolved, "every answer proven and no held-out trajectory identified wrongly (the "
                     "figures are skipped with a warning when gnuplot is missing)"},
       {kExitFailure, "a held-out trajectory was identified wrongly (its own model invalidated), "
                      "gnuplot failed, or a file could not be written"},
       {kExitBadInput, "bad input: malformed or missing highD files, a bad command line, or a "
                       "grid above --max-grid-points"},
       {kExitLimit, "some MILP stopped at its --time-limit (its answer is unknown)"},
       {kExitNumerical, "some MILP or Lemma 1 LP stopped with numerical trouble"}}));
  return sub;
}

/// Checks that need several options: the size of the abstractions (abstraction_size.hpp; the
/// inputs span [0, 1] after scaling, the partitioned box 1 + 2 margin), output paths.
void IntentCommand::checkOptions(const intent::IntentOptions& o) const {
  const int regions = *std::max_element(o.regions.begin(), o.regions.end());
  for (const std::vector<int>& inputs : {intent::kFxInputs, intent::kFcInputs}) {
    const std::vector<double> widths(inputs.size(), 1.0 + 2.0 * o.abstraction.margin);
    const std::vector<int> pieces = intent::piecesFor(inputs, o.abstraction.split_states, regions);
    checkGridPoints(gridPointsBound(widths, pieces, o.abstraction.resolution), max_grid_points_,
                    fmt::format("--resolution {:g} with --regions {} on {} inputs", o.abstraction.resolution,
                                regions, inputs.size()),
                    static_cast<int>(inputs.size()));
  }
  prepareOutputFolder(o.out, "--out");
  for (const char* name : {"report.md", "table1.csv", "table2.csv", "identification.csv", "parameters.json"})
    checkOutputPath((std::filesystem::path(o.out) / name).string(), o.data);
  if (!o.export_mps_dir.empty()) prepareOutputFolder(o.export_mps_dir, "--export-mps");
  if (!o.data.empty()) warnIfGiven(vehicles_option_, "intent", "--vehicles has no effect with --data (it sizes the built-in data)");
}

int IntentCommand::run() {
  applyLogSettings(log_);
  intent::IntentOptions o = options_;
  o.abstraction.split_states = parseStates(split_states_);
  o.abstraction.norm = abstraction::parseNorm(norm_);
  o.formulation = discrimination::parseFormulation(formulation_);
  o.online_window = window_ == "sliding" ? discrimination::Window::Sliding : discrimination::Window::AllData;
  o.abstraction.threads = o.threads;
  o.abstraction.shift = shift_ == "prop2" ? abstraction::ShiftRule::Proposition2 : abstraction::ShiftRule::Certified;
  o.abstraction.refine = refine_;
  o.compare_paper = !no_paper_;
  o.figures = !no_figures_;
  o.progress_seconds = log_.progress_seconds;
  checkOptions(o);
  if (progressEnabled()) o.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", core::printableText(line).c_str()); };
  intent::IntentRun run = intent::runIntentPipeline(o);
  const intent::ReportSummary s = intent::writeIntentReport(run);
  int rc = milpExitCode(run);
  std::string skipped;
  for (const std::string& f : s.failures)
    std::fprintf(stderr, "discern intent: error: %s\n", core::printableText(f).c_str());
  if (!save_models_.empty())
    for (const std::string& f : identify::saveIntentModelSets(save_models_, run))
      if (!json_) std::printf("models   %s\n", f.c_str());
  if (!run.figure_error.empty()) {
    if (gnuplotAvailable()) {
      std::fprintf(stderr, "discern intent: error: %s\n", core::printableText(run.figure_error).c_str());
      rc = kExitFailure;  // gnuplot ran and failed; the tables are written
    } else {
      skipped = run.figure_error;
      warning("intent", "figures skipped: " + skipped);
    }
  }
  if (!s.sound) rc = kExitFailure;
  if (rc == kExitLimit)
    warning("intent", "some MILP stopped at --time-limit, so its answer is unknown (Table I: T* not proven "
                      "minimal, transit \"<= T\" an upper bound)");
  if (json_) std::printf("%s\n", dumpJson(summaryJson(run, s, skipped, rc)).c_str());
  else std::printf("%s", s.text.c_str());
  return rc;
}

}  // namespace discern::apps
