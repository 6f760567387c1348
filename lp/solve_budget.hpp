#pragma once
/// \file solve_budget.hpp
/// How a simplex phase ends, and the clock, iteration count and interrupt flag that every phase
/// of one solve shares (presolve, factorizations, the push and the simplex phases check it).
///
/// \code
///   SolveBudget budget;
///   budget.time_limit = 10.0;
///   SimplexOutcome why;
///   if (budget.limitReached(why)) return why;   // every 32 iterations
///   if (budget.stopNow(why)) return why;        // at once (long steps outside the iterations)
/// \endcode
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <limits>

namespace discern::lp {

/// Cycling: the run came back to a basis it had visited several times (in floating point,
/// lp/basis_cycle_detector.hpp); the callers treat it as numerical trouble unless they have a
/// better answer to fall back on.
enum class SimplexOutcome { Optimal, Infeasible, Unbounded, IterationLimit, TimeLimit, Interrupted,
                            NumericalTrouble, Cycling };

/// The outcomes that stop a solve at a limit (not a verdict).
inline bool isLimit(SimplexOutcome o) {
  return o == SimplexOutcome::IterationLimit || o == SimplexOutcome::TimeLimit ||
         o == SimplexOutcome::Interrupted;
}

/// Thrown by a step that cannot stop half-way and return (a fresh factorization) when the budget
/// says stop; lp::Solver catches it and reports the limit.
class SolveStopped : public std::exception {
 public:
  explicit SolveStopped(SimplexOutcome why) : why_(why) {}
  SimplexOutcome why() const { return why_; }
  const char* what() const noexcept override { return "LP solve stopped at a limit"; }

 private:
  SimplexOutcome why_;
};

/// Clock and iteration budget shared by all phases of one solve.
struct SolveBudget {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double time_limit = std::numeric_limits<double>::infinity();  ///< seconds
  std::int64_t iteration_limit = std::numeric_limits<std::int64_t>::max();
  std::int64_t iterations = 0;
  const std::atomic<bool>* interrupt = nullptr;
  bool interrupted() const { return interrupt && interrupt->load(std::memory_order_relaxed); }
  /// The limit outcome due now, if any (checked every 32 iterations: the clock is not free).
  bool limitReached(SimplexOutcome& why) const {
    if ((iterations & 31) != 0) return false;
    return stopNow(why);
  }
  /// The same check on every call (for steps that are not iterations).
  bool stopNow(SimplexOutcome& why) const {
    if (interrupted()) { why = SimplexOutcome::Interrupted; return true; }
    if (elapsed() > time_limit) { why = SimplexOutcome::TimeLimit; return true; }
    return false;
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

}  // namespace discern::lp
