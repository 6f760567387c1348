#pragma once
/// \file solve_command.hpp
/// `discern solve FILE`: reads an MPS file (.mps or .mps.gz), solves the LP, prints the result.
///
/// \code
///   CLI::App app{"discern"};
///   discern::apps::SolveCommand solve;
///   CLI::App* sub = solve.attach(app);
///   app.parse(argc, argv);
///   if (sub->parsed()) return solve.run();
/// \endcode
#include <string>

namespace CLI {
class App;
}

namespace discern::apps {

struct SolveSettings {
  std::string file;
  double time_limit = -1.0;  ///< seconds; negative: none
  bool verify = false;
  bool json = false;
  std::string solution_path;
  std::string log_level = "warning";
  bool no_presolve = false;
  bool no_scale = false;
};

class SolveCommand {
 public:
  /// Adds the `solve` subcommand and its options to `app`; returns the subcommand.
  CLI::App* attach(CLI::App& app);
  /// Runs the command with the parsed settings; returns the process exit code (exit_codes.hpp).
  /// Never throws: every error is reported on stderr (and in the JSON object with --json).
  int run() const;

  const SolveSettings& settings() const { return settings_; }

 private:
  SolveSettings settings_;
};

}  // namespace discern::apps
