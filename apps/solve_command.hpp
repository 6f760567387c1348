#pragma once
/// \file solve_command.hpp
/// `discern solve FILE`: reads an MPS file (.mps or .mps.gz) or a CPLEX LP file, solves the LP
/// (or, with integer columns, SOS sets or indicator constraints, the MILP by branch-and-bound),
/// prints the result; `--verify` checks it independently (lp/certificate_checker.hpp for an LP,
/// milp/point_check.hpp for a MILP).
///
/// \code
///   CLI::App app{"discern"};
///   discern::apps::SolveCommand solve;
///   CLI::App* sub = solve.attach(app);
///   app.parse(argc, argv);
///   if (sub->parsed()) return solve.run();
/// \endcode
#include <cstdint>
#include <string>
#include <vector>

#include "apps/cli_options.hpp"
#include "core/model.hpp"

namespace CLI {
class App;
class Option;
}

namespace discern::apps {

struct SolveSettings {
  std::string file;
  double time_limit = core::kInf;  ///< seconds; +infinity: none
  bool verify = false;
  bool json = false;
  std::string solution_path;  ///< -o/--out
  LogSettings log;
  bool no_presolve = false;
  bool no_scale = false;
  bool no_superbasic_start = false;  ///< lp::Options::superbasic_start off
  std::string algorithm = "dual";  ///< of cold-start LPs: dual or primal (lp::Algorithm)
  /// How the LU follows basis changes: forrest-tomlin or product-form (lp::BasisUpdate).
  std::string basis_update = "forrest-tomlin";
  /// Dual pricing (CHUZR): steepest-edge, devex or dantzig (lp::DualPricing).
  std::string pricing = "steepest-edge";
  // ---- MILP only ----
  bool feasibility = false;     ///< stop at the first verified feasible point
  bool relax = false;           ///< solve the LP relaxation (core::Model::relaxation)
  std::int64_t node_limit = -1; ///< negative: none
  double gap = -1.0;            ///< relative gap; negative: milp's default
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
  void warnUnusedOptions(const core::Model& model) const;
  SolveSettings settings_;
  std::vector<const CLI::Option*> milp_options_;  ///< --feasibility, --node-limit, --gap
};

}  // namespace discern::apps
