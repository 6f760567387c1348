// discern: the command-line program. Each subcommand is a class in its own file
// (solve_command.cpp, abstract_command.cpp, ...) that adds its options to the app and runs when
// chosen.
#include <cstdio>
#include <exception>
#include <functional>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/abstract_command.hpp"
#include "apps/detect_command.hpp"
#include "apps/exit_codes.hpp"
#include "apps/generate_command.hpp"
#include "apps/intent_command.hpp"
#include "apps/invalidate_command.hpp"
#include "apps/solve_command.hpp"
#include "core/error.hpp"

#ifndef DISCERN_VERSION
#define DISCERN_VERSION "unknown"
#endif

namespace {

int runMain(int argc, char** argv) {
  using namespace discern::apps;
  CLI::App app{"discern: computation-aware data-driven model discrimination, with its own LP/MILP "
               "solver",
               "discern"};
  app.set_version_flag("--version", DISCERN_VERSION);
  app.require_subcommand(1);
  app.footer(std::string(kExitCodeHelp));

  SolveCommand solve;
  AbstractCommand abstract;
  DetectCommand detect;
  InvalidateCommand invalidate;
  IntentCommand intent;
  GenerateCommand generate;
  // Each subcommand with the function that runs it, in the order of `discern --help`.
  const std::vector<std::pair<CLI::App*, std::function<int()>>> commands = {
      {solve.attach(app), [&] { return solve.run(); }},
      {abstract.attach(app), [&] { return abstract.run(); }},
      {detect.attach(app), [&] { return detect.run(); }},
      {invalidate.attach(app), [&] { return invalidate.run(); }},
      {intent.attach(app), [&] { return intent.run(); }},
      {generate.attach(app), [&] { return generate.run(); }},
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);  // prints help / version / the usage error
    return rc == 0 ? kExitSolved : kExitBadInput;
  }
  for (const auto& [sub, run] : commands)
    if (sub->parsed()) return run();
  std::fprintf(stderr, "discern: no subcommand given (try --help)\n");
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  // Every exception stops here: discern reports it and exits with a documented code, never crashes.
  try {
    return runMain(argc, argv);
  } catch (const discern::core::InputError& e) {
    std::fprintf(stderr, "discern: error: %s\n", e.what());
    return discern::apps::kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "discern: error: out of memory\n");
    return discern::apps::kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "discern: internal error: %s\n", e.what());
    return discern::apps::kExitFailure;
  } catch (...) {
    std::fprintf(stderr, "discern: internal error (unknown exception)\n");
    return discern::apps::kExitFailure;
  }
}
