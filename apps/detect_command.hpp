#pragma once
/// \file detect_command.hpp
/// `discern detect MODELS.json [--pair I,J] [--formulation sos1|bigm|hull|auto] [--t-max N]
///  [--search bisect|linear] [--threads K] [--time-limit S] [--json] [--export-mps DIR]
///  [--no-transit] [--log-level L | --quiet]
///  [--explain [--witness-dir DIR]]`:
/// the smallest T of Theorem 1 for each pair of models (discrimination/detectability.hpp), with
/// the table of every T tried, and beside T the domain transit time of each model
/// (detectability.hpp): a T above the shorter one is marked vacuous ("domain exhausted"), since
/// then one model has no behaviour of length T at all. With --explain: the witness of T - 1, its
/// tight constraint families and what sets T (discrimination/witness_analysis.hpp), the witness
/// as CSV. Progress (pair, T, answer, nodes, time) goes to stderr.
/// Exit code: 0 if every answer is proven, 3 if some MILP stopped at a limit (answer unknown),
/// 4 on numerical trouble, 2 on bad input.
#include <string>

#include "apps/cli_options.hpp"
#include "core/model.hpp"

namespace CLI {
class App;
class Option;
}

namespace discern::apps {

struct DetectSettings {
  std::string models;
  std::string pair;  ///< "I,J" (0-based) or "" for all pairs
  std::string formulation = kDefaultFormulation;
  int t_max = kDefaultTMax;
  std::string search = "bisect";
  int threads = 0;
  double time_limit = core::kInf;  ///< seconds per MILP; +infinity: none
  bool json = false;
  std::string export_mps;
  bool no_transit = false;  ///< skip the domain transit times (T then not checked for vacuity)
  LogSettings log;  ///< --log-level, --quiet
  bool explain = false;            ///< --explain: what sets T (discrimination/witness_analysis.hpp)
  std::string witness_dir = ".";   ///< where --explain writes witness_A_B.csv
};

class DetectCommand {
 public:
  CLI::App* attach(CLI::App& app);
  int run() const;

 private:
  DetectSettings settings_;
  const CLI::Option* threads_option_ = nullptr;
};

}  // namespace discern::apps
