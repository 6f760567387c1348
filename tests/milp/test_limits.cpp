/// Limits and interrupts of the LP and MILP solvers: the time limit is met within 10 % or 0.5 s
/// (whichever is larger), the node and iteration limits are met, and an interrupt flag (what the
/// SIGINT handler of `discern solve` sets) stops the solve with Status::Interrupted and the best
/// result so far. Every point a stopped MILP reports is checked against the original model by
/// the independent point check (milp/point_check.hpp).
///
/// The elapsed-time checks specify what a time limit means, with a generous margin; the solves
/// are chosen to run far longer than the limits without them.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include "core/model.hpp"
#include "core/mps.hpp"
#include "core/stopwatch.hpp"
#include "lp/solver.hpp"
#include "milp/branch_and_bound.hpp"
#include "tests/support/milp_checks.hpp"
#include "tests/support/test_data.hpp"

namespace {

using discern::core::Status;
namespace test = discern::test;

/// The wall-clock seconds that run() takes.
template <class Run>
double secondsOf(Run&& run) {
  const discern::core::Stopwatch watch;
  run();
  return watch.seconds();
}

/// The time allowed past a limit: 10 % of the limit or 0.5 s.
double allowance(double limit) { return std::max(0.1 * limit, 0.5); }

/// Sets `flag` after `delay` seconds, on its own thread (joined by the destructor).
class DelayedInterrupt {
 public:
  DelayedInterrupt(std::atomic<bool>& flag, double delay)
      : thread_([&flag, delay] {
          std::this_thread::sleep_for(std::chrono::duration<double>(delay));
          flag.store(true);
        }) {}
  ~DelayedInterrupt() { thread_.join(); }

 private:
  std::thread thread_;
};

/// solve() under a time limit of `limit` seconds (set in its options): it ends with TimeLimit
/// within the allowance.
template <class Solve>
auto solveToTimeLimit(double limit, Solve&& solve) {
  decltype(solve()) r;
  const double t = secondsOf([&] { r = solve(); });
  INFO("stopped after " << t << " s");
  CHECK(r.status == Status::TimeLimit);
  CHECK(t <= limit + allowance(limit));
  return r;
}

/// solve() with `flag` (its options' interrupt flag) set after `delay` seconds: it ends with
/// Interrupted within the allowance.
template <class Solve>
auto solveInterruptedAfter(double delay, std::atomic<bool>& flag, Solve&& solve) {
  decltype(solve()) r;
  const double t = secondsOf([&] {
    const DelayedInterrupt later(flag, delay);
    r = solve();
  });
  INFO("stopped after " << t << " s");
  CHECK(r.status == Status::Interrupted);
  CHECK(t <= delay + allowance(delay));
  return r;
}

}  // namespace

TEST_CASE("LP: the iteration limit stops the simplex at the limit", "[netlib-data]") {
  const auto model = discern::core::readMps(test::netlibFile("sc205"));
  const auto full = discern::lp::solve(model);
  REQUIRE(full.status == Status::Optimal);
  for (const std::int64_t limit : {std::int64_t{1}, std::int64_t{10}, full.iterations / 2}) {
    discern::lp::Options o;
    o.iteration_limit = limit;
    o.presolve = false;  // presolve alone must not solve it
    const auto r = discern::lp::solve(model, o);
    INFO("limit " << limit << ", iterations " << r.iterations << " of " << full.iterations);
    CHECK(r.status == Status::IterationLimit);
    CHECK(r.iterations <= limit);
  }
}

TEST_CASE("LP: the time limit and the interrupt flag stop a long solve", "[netlib-data]") {
  // dfl001: about 20 s to solve in a Release build.
  const auto model = discern::core::readMps(test::netlibFile("dfl001"));
  discern::lp::Options o;
  const auto solve = [&] { return discern::lp::solve(model, o); };
  SECTION("time limit") {
    o.time_limit = 0.5;
    solveToTimeLimit(o.time_limit, solve);
  }
  SECTION("interrupt before the start") {
    std::atomic<bool> flag{true};
    o.interrupt = &flag;
    const auto r = solve();
    CHECK(r.status == Status::Interrupted);
    CHECK(r.iterations <= 64);  // the flag is looked at every 32 iterations
  }
  SECTION("interrupt during the solve") {
    std::atomic<bool> flag{false};
    o.interrupt = &flag;
    solveInterruptedAfter(0.3, flag, solve);
  }
  SECTION("interrupt raised at a known iteration") {
    // The flag is set from the iteration hook, so the stop does not depend on the machine's
    // speed: the solve ends within the 32 iterations between two looks at the flag.
    constexpr std::int64_t kAt = 200;
    std::atomic<bool> flag{false};
    o.interrupt = &flag;
    o.on_iteration = [&](const discern::lp::IterationInfo& info) {
      if (info.iteration >= kAt) flag.store(true);
    };
    const auto r = solve();
    CHECK(r.status == Status::Interrupted);
    CHECK(r.iterations >= kAt);
    CHECK(r.iterations <= kAt + 64);
  }
}

TEST_CASE("MILP: the node limit is met and the incumbent at the limit is feasible",
          "[miplib3-data]") {
  const auto model = discern::core::readMps(test::miplibFile("p0201"));
  for (const std::int64_t limit : {1, 5, 25}) {
    discern::milp::Options o;
    o.node_limit = limit;
    const auto r = discern::milp::solve(model, o);
    INFO("node limit " << limit << ": " << r.nodes << " nodes, status "
                       << discern::core::toString(r.status));
    CHECK(r.status == Status::NodeLimit);
    CHECK(r.nodes <= limit);
    if (r.has_solution) test::requireVerified(model, r);
  }
}

TEST_CASE("MILP: the time limit and the interrupt flag stop a hard search", "[miplib3-data]") {
  // markshare1: small, an incumbent within a second, and no proof of optimality for hours.
  const auto model = discern::core::readMps(test::miplibFile("markshare1"));
  discern::milp::Options o;
  const auto solve = [&] { return discern::milp::solve(model, o); };
  SECTION("time limit") {
    o.time_limit = 1.5;
    const auto r = solveToTimeLimit(o.time_limit, solve);
    if (r.has_solution) test::requireVerified(model, r);
  }
  SECTION("interrupt during the search keeps the incumbent") {
    std::atomic<bool> flag{false};
    o.interrupt = &flag;
    const auto r = solveInterruptedAfter(1.0, flag, solve);
    if (r.has_solution) test::requireVerified(model, r);
  }
  SECTION("interrupt before the start") {
    std::atomic<bool> flag{true};
    o.interrupt = &flag;
    const auto r = solve();
    CHECK(r.status == Status::Interrupted);
    CHECK(r.nodes <= 1);
  }
}
