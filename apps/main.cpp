// discern: the command-line program. Each subcommand is a class in its own file (solve_command.cpp;
// detect, abstract and intent come later) that adds its options to the app and runs when chosen.
#include <cstdio>
#include <exception>
#include <new>
#include <string>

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
  CLI::App* solve_app = solve.attach(app);
  AbstractCommand abstract;
  CLI::App* abstract_app = abstract.attach(app);
  DetectCommand detect;
  CLI::App* detect_app = detect.attach(app);
  InvalidateCommand invalidate;
  CLI::App* invalidate_app = invalidate.attach(app);
  IntentCommand intent;
  CLI::App* intent_app = intent.attach(app);
  GenerateCommand generate;
  CLI::App* generate_app = generate.attach(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);  // prints help / version / the usage error
    return rc == 0 ? kExitSolved : kExitBadInput;
  }
  if (solve_app->parsed()) return solve.run();
  if (abstract_app->parsed()) return abstract.run();
  if (detect_app->parsed()) return detect.run();
  if (invalidate_app->parsed()) return invalidate.run();
  if (intent_app->parsed()) return intent.run();
  if (generate_app->parsed()) return generate.run();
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
