#pragma once
/// \file identify_command.hpp
/// `discern identify --models DIR|FILE --data DIR... --out DIR [--threads N] [--window W]`: the
/// online intent identification (Algorithm 4 with the sliding window of Theorem 2) along every
/// track of highD recordings, with the models saved by `discern intent --save-models`
/// (apps/identify/identify_run.hpp has the output files). `--follow` reads a highD tracks CSV
/// from standard input in frame order and prints the verdict changes as they happen
/// (apps/identify/follow_feed.hpp). Exit 0, 1 if a lane change is identified wrongly (a true
/// model dropped for its dynamics inside its domain), 2 on bad input.
#include <limits>
#include <string>
#include <vector>

#include "apps/cli_options.hpp"

#include "apps/identify/track_identifier.hpp"

namespace CLI {
class App;
}

namespace discern::apps {

class IdentifyCommand {
 public:
  CLI::App* attach(CLI::App& app);
  int run();

 private:
  int runBatch(const identify::IntentModelSet& set);
  int runFollow(const identify::IntentModelSet& set);

  std::string models_;
  std::vector<std::string> data_;
  std::string out_;
  int threads_ = 0;
  int window_ = 0;
  int regions_ = 0;
  double milp_time_limit_ = std::numeric_limits<double>::infinity();
  double frame_rate_ = 25.0;
  bool follow_ = false;
  LogSettings log_;
};

}  // namespace discern::apps
