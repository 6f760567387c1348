#pragma once
/// \file exit_codes.hpp
/// The exit codes of every `discern` subcommand (documented in `discern --help` and README.md).
#include <string_view>

#include "core/status.hpp"

namespace discern::apps {

enum ExitCode : int {
  kExitSolved = 0,     ///< solved to a proven status: optimal, infeasible, unbounded
  kExitFailure = 1,    ///< verification failed, or an internal error (I/O, out of memory, ...)
  kExitBadInput = 2,   ///< bad input: malformed or missing file, bad command line
  kExitLimit = 3,      ///< a limit was hit (time, iterations, nodes, interrupted)
  kExitNumerical = 4,  ///< numerical trouble
};

/// The text shown in `--help` footers and in README.md.
inline constexpr std::string_view kExitCodeHelp =
    "Exit codes:\n"
    "  0  solved to a proven status (optimal, infeasible, unbounded; feasible with\n"
    "     --feasibility)\n"
    "  1  --verify found a wrong certificate, or an internal error\n"
    "  2  bad input: malformed or missing file (the message names file, line, field),\n"
    "     or a bad command line\n"
    "  3  a limit was hit (time, iteration or node limit), or the solve was interrupted\n"
    "     (SIGINT: the best result so far is reported, status interrupted)\n"
    "  4  numerical trouble\n";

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
