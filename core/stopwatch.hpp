#pragma once
/// \file stopwatch.hpp
/// `Stopwatch`: wall-clock seconds since a start (std::chrono::steady_clock, which never jumps),
/// for the stage timings the solvers and the commands report.
///
/// \code
///   core::Stopwatch watch;              // starts now
///   solve();
///   const double s = watch.seconds();   // seconds since the start
///   watch.restart();                    // the next stage
/// \endcode
#include <chrono>

namespace discern::core {

class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;

  Stopwatch() : start_(Clock::now()) {}
  /// Seconds since construction or the last restart().
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  void restart() { start_ = Clock::now(); }

 private:
  Clock::time_point start_;
};

}  // namespace discern::core
