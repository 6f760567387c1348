#include "apps/intent_command.hpp"

#include <algorithm>
#include <cstdio>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/cli_options.hpp"
#include "apps/exit_codes.hpp"
#include "apps/intent/intent_report.hpp"
#include "core/error.hpp"

namespace discern::apps {
namespace {

std::vector<int> parseStates(const std::string& text) {
  std::vector<int> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t pos = text.find(',', start);
    const std::string name = text.substr(start, pos == std::string::npos ? std::string::npos : pos - start);
    const auto it = std::find(intent::kStateNames.begin(), intent::kStateNames.end(), name);
    if (it == intent::kStateNames.end()) throw core::InputError("intent: --split-states takes p_x, v_x, p_y, v_y (comma-separated), got '" + name + "'");
    out.push_back(static_cast<int>(it - intent::kStateNames.begin()));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return out;
}

}  // namespace

CLI::App* IntentCommand::attach(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "intent", "Driver intent identification (the paper's case study): Tables I and II, Fig. 1 and 2, report folder");
  intent::IntentOptions& o = options_;
  sub->add_option("--data", o.data,
                  "highD recordings: folders or NN_tracks.csv files (default: generate the built-in synthetic highway)");
  sub->add_option("--regions", o.regions, "numbers of regions N, comma-separated")->delimiter(',')->capture_default_str();
  sub->add_option("--out", o.out, "report folder")->capture_default_str();
  sub->add_option("--seed", o.seed, "seed of the built-in data, the lane-keeping windows and the split")->capture_default_str();
  sub->add_option("--vehicles", vehicles_, "vehicles of the built-in data (default 150: 50 per intent)");
  sub->add_option("--split-states", split_states_, "states split into N pieces (p_x, v_x, p_y, v_y)")->capture_default_str();
  sub->add_option("--dt", o.windows.dt, "step of the windows in seconds (a multiple of the frame period)")->capture_default_str();
  sub->add_option("--before", o.windows.before, "seconds from a window's start to the lane-marking crossing")->capture_default_str();
  sub->add_option("--length", o.windows.length, "window length in seconds")->capture_default_str();
  sub->add_option("--pos-noise", o.noise.pos, "position noise bound of the data (m); also V")->capture_default_str();
  sub->add_option("--vel-noise", o.noise.vel, "velocity noise bound of the data (m/s); also V")->capture_default_str();
  sub->add_option("--py-relation", o.noise.py_relation, "half-width (m) of p_y about a Lipschitz function of (p_x, v_x, v_y)")->capture_default_str();
  sub->add_option("--a-relation", o.noise.a_relation, "half-width (m/s^2) of the accelerations about Lipschitz functions of the state")->capture_default_str();
  sub->add_option("--test-fraction", o.split.test_fraction, "held-out fraction of the vehicles of each intent")->capture_default_str();
  sub->add_option("--max-train", o.split.max_train, "training windows per intent (0 = all)")->capture_default_str();
  sub->add_option("--max-test", o.split.max_test, "test windows per intent (0 = all)")->capture_default_str();
  sub->add_option("--norm", norm_, "norm of Prop. 1 / eq. (3): inf, 1, 2")->check(CLI::IsMember({"inf", "1", "2"}))->capture_default_str();
  sub->add_option("--delta-q", o.abstraction.delta_q, "Alg. 1 merge radius (scaled inputs)")->capture_default_str();
  sub->add_option("--resolution", o.abstraction.resolution, "Alg. 2 grid resolution (scaled inputs)")->capture_default_str();
  sub->add_option("--margin", o.abstraction.margin, "region margin around the data (scaled inputs)")->capture_default_str();
  sub->add_option("--lipschitz-factor", o.abstraction.lipschitz_factor, "L = factor x estimate (3)")->capture_default_str();
  sub->add_option("--shift", shift_, "step 5 of Alg. 2: certified (proven shifts, default) or prop2 (sigma of Prop. 2)")
      ->check(CLI::IsMember({"certified", "prop2"}))
      ->capture_default_str();
  sub->add_flag("--pieces", fixed_pieces_,
                "the fixed partition: N pieces along --split-states with --margin (no refinement)");
  sub->add_option("--max-regions", o.abstraction.max_regions,
                  "refinement: the budget of regions per function, starting from N pieces")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--band-ratio", o.abstraction.band_ratio,
                  "refinement target: a region's band at most R x its f_D band at its samples")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_flag("--local-lipschitz", o.abstraction.local_lipschitz,
                "each region's own Lipschitz constant: eq. (3) over the samples within one grid cell of it");
  sub->add_option("--data-margin", o.abstraction.data_margin,
                  "refinement: margin of the regions' outer faces (scaled; default delta_q + input noise)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--tradeoff", o.tradeoff,
                  "region budgets of the trade-off study, e.g. 1,2,4,8,16,32,64: per budget the band ratio, the "
                  "abstraction's time, T per pair and the detection CPU time (tradeoff.csv, Fig. 3)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  sub->add_flag("--no-paper-comparison", no_paper_,
                "skip the paper's variant (--shift prop2 --pieces) shown beside the abstraction and Table I");
  sub->add_option("--w-pos", o.w_pos, "process noise bound on positions (m); negative: 1/2 a_max dt^2 (automatic)")->capture_default_str();
  sub->add_option("--w-vel", o.w_vel, "process noise bound on velocities (m/s)")->capture_default_str();
  sub->add_option("--t-max", o.t_max, "largest T of the detection searches")->capture_default_str();
  sub->add_option("--formulation", formulation_, "SOS-1 (paper) or big-M mode selection")->check(CLI::IsMember({"sos1", "bigm"}))->capture_default_str();
  sub->add_option("--online-window", window_, "invalidation windows: all (data so far) or sliding")->check(CLI::IsMember({"all", "sliding"}))->capture_default_str();
  addTimeLimitOption(*sub, o.milp_time_limit, "seconds per MILP (a limit gives 'unknown', never a proof)",
                     "--milp-time-limit")
      ->capture_default_str();
  sub->add_option("--export-mps", o.export_mps_dir,
                  "write the detection MILPs at T and T - 1 of every pair and N as MPS, with answers.csv, into this folder");
  sub->add_option("--threads", o.threads, "worker threads")->capture_default_str();
  sub->add_flag("--no-figures", no_figures_, "skip the gnuplot figures");
  sub->add_flag("--quiet", quiet_, "no progress lines");
  sub->footer(std::string(kExitCodeHelp));
  return sub;
}

int IntentCommand::run() {
  intent::IntentOptions o = options_;
  o.abstraction.split_states = parseStates(split_states_);
  o.abstraction.norm = abstraction::parseNorm(norm_);
  o.formulation = discrimination::parseFormulation(formulation_);
  o.online_window = window_ == "sliding" ? discrimination::Window::Sliding : discrimination::Window::AllData;
  o.abstraction.threads = o.threads;
  o.abstraction.shift = shift_ == "prop2" ? abstraction::ShiftRule::Proposition2 : abstraction::ShiftRule::Certified;
  o.abstraction.refine = !fixed_pieces_;
  o.compare_paper = !no_paper_;
  o.figures = !no_figures_;
  if (vehicles_ > 0) o.highway.vehicles = vehicles_;
  if (!quiet_) o.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  intent::IntentRun run = intent::runIntentPipeline(o);
  const intent::ReportSummary s = intent::writeIntentReport(run);
  std::printf("%s", s.text.c_str());
  for (const std::string& f : s.failures) std::fprintf(stderr, "discern: error: %s\n", f.c_str());
  if (!run.figure_error.empty()) {
    std::fprintf(stderr, "discern: error: %s\n", run.figure_error.c_str());
    return kExitFailure;  // the tables are written; the figures are missing
  }
  return s.sound ? kExitSolved : kExitFailure;
}

}  // namespace discern::apps
