// discern: the command-line program. Each subcommand is a class in its own file
// (solve_command.cpp, abstract_command.cpp, ...) that adds its options to the app and runs when
// chosen.
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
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
#include "apps/identify_command.hpp"
#include "apps/intent_command.hpp"
#include "apps/invalidate_command.hpp"
#include "apps/json_output.hpp"
#include "apps/solve_command.hpp"
#include "core/error.hpp"

#ifndef DISCERN_VERSION
#define DISCERN_VERSION "unknown"
#endif

namespace {

void printError(const std::string& text) {
  std::fprintf(stderr, "discern: error: %s\n", discern::core::printableText(text).c_str());
}

/// The exception in flight, on stderr (and, with --json, as the JSON object on stdout, so that
/// stdout holds one JSON object whatever happened); returns the exit code (exit_codes.hpp).
int reportException(bool json) {
  using namespace discern::apps;
  std::string status = "error", message;
  int code = kExitFailure;
  try {
    throw;
  } catch (const discern::core::InputError& e) {
    status = "input_error", message = e.what(), code = kExitBadInput;
  } catch (const discern::core::NumericalError& e) {
    status = "numerical_trouble", message = std::string("numerical trouble: ") + e.what(), code = kExitNumerical;
  } catch (const std::bad_alloc&) {
    message = "out of memory";
  } catch (const std::filesystem::filesystem_error& e) {
    message = e.what();  // names the path: an I/O error
  } catch (const std::exception& e) {
    message = std::string("internal error: ") + e.what();
  } catch (...) {
    message = "internal error (unknown exception)";
  }
  if (code == kExitFailure && message.rfind("internal error", 0) == 0)
    std::fprintf(stderr, "discern: %s\n", discern::core::printableText(message).c_str());
  else
    printError(message);
  if (json)
    std::printf("%s\n", dumpJson({{"status", status}, {"error", message}, {"exit_code", code}}).c_str());
  return code;
}

/// The subcommand named first on the command line, or the reason there is none. The program's
/// own options are flags (--help, --version), so the first word that is not an option is the
/// subcommand.
std::string unknownSubcommand(const CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') continue;
    for (const CLI::App* sub : app.get_subcommands({}))
      if (sub->check_name(word)) return {};
    std::string known;
    for (const CLI::App* sub : app.get_subcommands({})) known += (known.empty() ? "" : ", ") + sub->get_name();
    return "unknown subcommand '" + word + "' (the subcommands: " + known + "; try --help)";
  }
  return {};
}

int runMain(int argc, char** argv) {
  using namespace discern::apps;
  CLI::App app{"discern: computation-aware data-driven model discrimination, with its own LP/MILP "
               "solver",
               "discern"};
  app.set_version_flag("--version", DISCERN_VERSION);
  app.require_subcommand(1);
  app.footer(allExitCodesHelp());

  SolveCommand solve;
  AbstractCommand abstract;
  DetectCommand detect;
  InvalidateCommand invalidate;
  IntentCommand intent;
  GenerateCommand generate;
  IdentifyCommand identify;
  // Each subcommand with the function that runs it, in the order of `discern --help`.
  const std::vector<std::pair<CLI::App*, std::function<int()>>> commands = {
      {solve.attach(app), [&] { return solve.run(); }},
      {abstract.attach(app), [&] { return abstract.run(); }},
      {detect.attach(app), [&] { return detect.run(); }},
      {invalidate.attach(app), [&] { return invalidate.run(); }},
      {intent.attach(app), [&] { return intent.run(); }},
      {generate.attach(app), [&] { return generate.run(); }},
      {identify.attach(app), [&] { return identify.run(); }},
  };

  if (const std::string unknown = unknownSubcommand(app, argc, argv); !unknown.empty()) {
    printError(unknown);
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app.exit(e) == 0 ? kExitSolved : kExitBadInput;
  } catch (const CLI::ParseError& e) {
    // The usage error, with the bytes of the arguments that are not printable escaped.
    printError(e.what());
    std::fprintf(stderr, "Run with --help for more information.\n");
    return kExitBadInput;
  }
  for (const auto& [sub, run] : commands) {
    if (!sub->parsed()) continue;
    try {
      return run();
    } catch (...) {
      const CLI::App* chosen = sub;  // `abstract eval` is a subcommand of `abstract`
      for (const CLI::App* inner : sub->get_subcommands()) chosen = inner;
      const CLI::Option* json = chosen->get_option_no_throw("--json");
      return reportException(json != nullptr && json->count() > 0);
    }
  }
  printError("no subcommand given (try --help)");
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  // Every exception stops here: discern reports it and exits with a documented code, never crashes.
  try {
    return runMain(argc, argv);
  } catch (...) {
    return reportException(false);
  }
}
