#pragma once
/// \file intent_command.hpp
/// `discern intent [--data DIR|FILE...] [--regions 2,3,4] [-o DIR] [--seed S] ...`: the driver
/// intent identification pipeline (apps/intent/intent_pipeline.hpp) with its report folder
/// (apps/intent/intent_report.hpp): report.md, table1.csv, table2.csv, identification.csv,
/// parameters.json, fig1.{png,svg}, fig2.{png,svg}. Progress on stderr stage by stage; the
/// tables on stdout, or one JSON object with --json (docs/cli.md).
#include <cstdint>
#include <string>

#include "apps/cli_options.hpp"
#include "apps/intent/intent_pipeline.hpp"

namespace CLI {
class App;
class Option;
}

namespace discern::apps {

class IntentCommand {
 public:
  CLI::App* attach(CLI::App& app);
  int run();

 private:
  void addDataOptions(CLI::App& sub);
  void addModelOptions(CLI::App& sub);
  void addAbstractionOptions(CLI::App& sub);  ///< --shift, --pieces, refinement, --tradeoff
  void checkOptions(const intent::IntentOptions& o) const;
  intent::IntentOptions options_;
  std::string split_states_ = "p_x";
  std::string formulation_ = kDefaultFormulation;
  std::string window_ = "all";
  std::string norm_ = "inf";
  bool no_figures_ = false, json_ = false;
  std::int64_t max_grid_points_ = 0;
  LogSettings log_;
  const CLI::Option* vehicles_option_ = nullptr;
  std::string save_models_;  ///< --save-models DIR: the learned models per N (apps/identify/model_set.hpp)
  std::string shift_ = "certified";
  bool fixed_pieces_ = false, refine_ = false, no_paper_ = false;
};

}  // namespace discern::apps
