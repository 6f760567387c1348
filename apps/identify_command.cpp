#include "apps/identify_command.hpp"

#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/cli_options.hpp"
#include "apps/exit_codes.hpp"
#include "apps/identify/follow_feed.hpp"
#include "apps/identify/identify_run.hpp"
#include "core/error.hpp"

namespace discern::apps {

CLI::App* IdentifyCommand::attach(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "identify", "Online intent identification (Alg. 4, sliding window) along every track of highD recordings");
  sub->add_option("--models", models_, "models of discern intent --save-models: a folder or one models_N<N>.json")
      ->required();
  sub->add_option("--data", data_, "highD recordings: folders or NN_tracks.csv files");
  addOutOption(*sub, out_, "output folder: NN_verdicts.csv, NN_vehicles.csv, summary.json, summary.md");
  sub->add_option("--regions", regions_, "N of the models to use when the folder has several (default: the smallest)");
  sub->add_option("--window", window_, "sliding window W in model steps (default: the training window length)")
      ->check(CLI::PositiveNumber);
  addThreadsOption(*sub, threads_, "tracks (--follow: vehicles of a frame) identified in parallel");
  addTimeLimitOption(*sub, milp_time_limit_, "seconds per invalidation MILP (a limit gives 'unknown', never an invalidation)");
  sub->add_flag("--follow", follow_, "read a highD tracks CSV from standard input in frame order, print verdict changes");
  sub->add_option("--frame-rate", frame_rate_, "--follow: frames per second of the feed")->capture_default_str();
  addLogOptions(*sub, log_);
  sub->footer(exitCodeHelp(
      {{kExitSolved, "every track identified, no lane change identified wrongly"},
       {kExitFailure, "a lane change identified wrongly (its true model dropped for its dynamics inside its domain)"},
       {kExitBadInput, "bad input: a missing or malformed models file or recording, a bad command line"}}));
  return sub;
}

int IdentifyCommand::run() {
  applyLogSettings(log_);
  const std::vector<identify::IntentModelSet> sets = identify::loadIntentModelSets(models_);
  const identify::IntentModelSet* set = &sets.front();
  if (regions_ > 0) {
    set = nullptr;
    for (const identify::IntentModelSet& s : sets)
      if (s.regions == regions_) set = &s;
    if (!set) throw core::InputError(models_, 0, {}, "no models with N = " + std::to_string(regions_));
  }
  if (follow_) {
    if (!data_.empty() || !out_.empty()) throw core::InputError("identify: --follow reads standard input; drop --data and --out");
    return runFollow(*set);
  }
  if (data_.empty() || out_.empty()) throw core::InputError("identify: --data and --out are required (or --follow)");
  return runBatch(*set);
}

namespace {

identify::IdentifyOptions identifyOptions(int window, double milp_time_limit) {
  identify::IdentifyOptions o;
  o.window = window;
  o.horizon.time_limit = milp_time_limit;
  return o;
}

}  // namespace

int IdentifyCommand::runBatch(const identify::IntentModelSet& set) {
  const identify::MpiRanks mpi;  // MPI when launched by mpirun (track_queue.hpp)
  identify::IdentifyRunOptions o;
  o.mpi = &mpi;
  o.data = data_;
  o.threads = threads_;
  o.identify = identifyOptions(window_, milp_time_limit_);
  if (progressEnabled() && mpi.rank() == 0)
    o.progress = [](const std::string& line) { std::fprintf(stderr, "[identify] %s\n", line.c_str()); };
  const identify::IdentifyResult r = identify::identifyHighd(set, o);
  if (mpi.rank() != 0) return kExitSolved;  // rank 0 writes the outputs
  const identify::IdentifySummary s = identify::summarize(r);
  std::printf("%s", identify::writeIdentifyOutputs(out_, r, s).c_str());
  if (s.wrong() > 0) {
    std::fprintf(stderr, "discern: error: %ld event(s) identified wrongly (see %s/*_vehicles.csv)\n", s.wrong(),
                 out_.c_str());
    return kExitFailure;
  }
  return kExitSolved;
}

int IdentifyCommand::runFollow(const identify::IntentModelSet& set) {
  identify::FollowOptions o;
  o.identify = identifyOptions(window_, milp_time_limit_);
  o.frame_rate = frame_rate_;
  o.threads = threads_;
  const identify::FollowResult r = identify::followFeed(set, o, std::cin, "<stdin>", [](const std::string& row) {
    std::printf("%s\n", row.c_str());
    std::fflush(stdout);
  });
  std::printf("%s", identify::followSummaryText(r).c_str());
  return kExitSolved;
}

}  // namespace discern::apps
