#pragma once
/// \file intent_command.hpp
/// `discern intent [--data DIR|FILE...] [--regions 2,3,4] [--out DIR] [--seed S] ...`: the driver
/// intent identification pipeline (apps/intent/intent_pipeline.hpp) with its report folder
/// (apps/intent/intent_report.hpp): report.md, table1.csv, table2.csv, identification.csv,
/// parameters.json, fig1.{png,svg}, fig2.{png,svg}. Progress on stderr stage by stage.
#include "apps/intent/intent_pipeline.hpp"

namespace CLI {
class App;
}

namespace discern::apps {

class IntentCommand {
 public:
  CLI::App* attach(CLI::App& app);
  int run();

 private:
  intent::IntentOptions options_;
  std::string split_states_ = "p_x";
  std::string formulation_ = "sos1";
  std::string window_ = "all";
  std::string norm_ = "inf";
  std::string shift_ = "certified";
  bool fixed_pieces_ = false, no_paper_ = false;
  bool quiet_ = false, no_figures_ = false;
  int vehicles_ = 0;
};

}  // namespace discern::apps
