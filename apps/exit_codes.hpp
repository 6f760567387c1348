#pragma once
/// \file exit_codes.hpp
/// The exit codes of the `discern` subcommands (docs/cli.md, "Exit codes"). Every subcommand
/// uses the same numbers; each one's `--help` lists the codes it can return, with what they
/// mean for it (exitCodeHelp), and `discern --help` lists them all.
///
/// \code
///   sub->footer(exitCodeHelp({{kExitSolved, "every answer proven"},
///                             {kExitBadInput, "bad input or command line"}}));
/// \endcode
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

#include "core/status.hpp"

namespace discern::apps {

enum ExitCode : int {
  kExitSolved = 0,     ///< solved to a proven status: optimal, infeasible, unbounded
  kExitFailure = 1,    ///< a check failed (verification, soundness), an I/O or internal error
  kExitBadInput = 2,   ///< bad input: malformed or missing file, bad command line
  kExitLimit = 3,      ///< a limit was hit (time, iterations, nodes, interrupted)
  kExitNumerical = 4,  ///< numerical trouble
};

/// The "Exit codes:" footer of a subcommand's help: one line per code, wrapped at 76 columns.
inline std::string exitCodeHelp(std::initializer_list<std::pair<ExitCode, std::string_view>> codes) {
  std::string text = "Exit codes:\n";
  for (const auto& [code, meaning] : codes) {
    std::string line = "  " + std::to_string(static_cast<int>(code)) + "  ";
    std::size_t start = 0;
    while (start < meaning.size()) {
      std::size_t end = meaning.size();
      if (end - start > 71) {  // break at the last blank that keeps the line within 76 columns
        end = meaning.rfind(' ', start + 71);
        if (end == std::string_view::npos || end <= start) end = start + 71;
      }
      line += std::string(meaning.substr(start, end - start)) + "\n";
      start = end;
      while (start < meaning.size() && meaning[start] == ' ') ++start;
      if (start < meaning.size()) line += "     ";
    }
    text += line;
  }
  return text;
}

/// The summary of `discern --help`: every code, for all subcommands.
inline std::string allExitCodesHelp() {
  return exitCodeHelp(
      {{kExitSolved, "done: a proven answer (solve: optimal, infeasible, unbounded; feasible with "
                     "--feasibility), every answer of detect / invalidate / intent proven"},
       {kExitFailure, "a check failed (solve --verify, the soundness of an abstraction, a wrong "
                      "identification in intent), or an I/O or internal error"},
       {kExitBadInput, "bad input: a malformed or missing file (the message names file, line, "
                       "field), or a bad command line"},
       {kExitLimit, "a limit was hit (time, iteration or node limit; in detect, invalidate, "
                    "intent: some MILP), or the run was interrupted (SIGINT)"},
       {kExitNumerical, "numerical trouble"}});
}

/// True for the statuses that count as a proven answer of an LP solve.
constexpr bool isProven(core::Status s) {
  return s == core::Status::Optimal || s == core::Status::Infeasible ||
         s == core::Status::Unbounded;
}

/// Exit code for the status of a finished solve (before verification).
constexpr int exitCodeFor(core::Status s) {
  if (isProven(s)) return kExitSolved;
  if (core::isLimit(s)) return kExitLimit;
  if (s == core::Status::NumericalTrouble) return kExitNumerical;
  return kExitFailure;  // not_solved, dual_infeasible, ...: no proven answer
}

}  // namespace discern::apps
