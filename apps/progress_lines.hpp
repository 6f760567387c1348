#pragma once
/// \file progress_lines.hpp
/// Progress of long work on stderr, shown at the default log level and silenced by --quiet
/// (cli_options.hpp, progressEnabled):
///   - ThrottledProgress passes lines on at most once per period (the others are dropped,
///     except those marked as forced), for work that reports often (every MILP of a search);
///   - Heartbeat prints a status line every period from a thread of its own while the caller
///     works, for a stage with no report of its own (one long Alg. 2 run); the caller may
///     update the status text.
/// Both prefix the line with the elapsed time: "[abstract 12.0 s] building the regions".
///
/// \code
///   Heartbeat beat("abstract", "Alg. 3: 16 regions");   // a line every 5 s until destroyed
///   ThrottledProgress lines("intent", 5.0);
///   lines("transit N=2 pair I&II: T=64 feasible");       // printed if 5 s since the last one
/// \endcode
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "core/stopwatch.hpp"

namespace discern::apps {

class ThrottledProgress {
 public:
  /// `period` seconds between lines; enabled when progress lines are shown at all.
  ThrottledProgress(std::string prefix, double period);
  /// Prints "[prefix T s] text" if `force` or `period` seconds passed since the last line.
  /// Thread-safe.
  void operator()(const std::string& text, bool force = false);

 private:
  std::string prefix_;
  double period_;
  bool enabled_;
  double last_ = -1e300;
  std::mutex mutex_;
  core::Stopwatch watch_;
};

class Heartbeat {
 public:
  Heartbeat(std::string prefix, std::string status, double period = 5.0);
  ~Heartbeat();
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;
  /// The text of the next lines.
  void set(std::string status);

 private:
  void run();
  std::string prefix_, status_;
  double period_;
  bool stop_ = false;
  std::mutex mutex_;
  std::condition_variable wake_;
  core::Stopwatch watch_;
  std::thread thread_;
};

}  // namespace discern::apps
