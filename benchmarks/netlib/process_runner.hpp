#pragma once
/// \file process_runner.hpp
/// Runs a child process (a peer solver, or a forked in-process solve) with a wall-clock limit,
/// collecting what it writes to stdout and stderr. A child that overruns is killed (its whole
/// process group), so one problem can never stop the benchmark run.
#include <functional>
#include <string>
#include <vector>

namespace discern::bench {

struct ProcessResult {
  bool started = false;    ///< false if fork/exec failed (then `output` says why)
  bool timed_out = false;  ///< killed after the wall-clock limit
  int exit_code = -1;      ///< exit status when it exited normally, else -1
  int signal = 0;          ///< the signal that ended it, if any
  std::string output;      ///< stdout and stderr, interleaved
  double seconds = 0.0;    ///< wall-clock time of the whole process
};

/// Runs argv[0] (searched in PATH) with the given arguments.
ProcessResult runProgram(const std::vector<std::string>& argv, double timeout_seconds);

/// Forks and runs `body` in the child; what the child writes to stdout (fd 1) is returned.
/// The child exits with 0 after `body` returns, with 70 if it throws.
ProcessResult runForked(const std::function<void()>& body, double timeout_seconds);

/// True if `command -v NAME` finds the program.
bool programExists(const std::string& name);

}  // namespace discern::bench
