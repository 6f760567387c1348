/// Limits and interrupts of the LP and MILP solvers (issue 3): the time limit is met within 10 %
/// or 0.5 s (whichever is larger), the node and iteration limits are met, and an interrupt flag
/// (what the SIGINT handler of `discern solve` sets) stops the solve with Status::Interrupted
/// and the best result so far. Every point a stopped MILP reports is checked here against the
/// original model (bounds, rows, integrality) by code of this file.
///
/// The elapsed-time checks are the specification of a time limit, with the generous
/// margin it allows; the solves are chosen to run far longer than the limits without them.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <thread>

#include "core/model.hpp"
#include "core/mps.hpp"
#include "lp/solver.hpp"
#include "milp/solver.hpp"

namespace {

using discern::core::Status;
using Clock = std::chrono::steady_clock;

std::string dataFile(const std::string& rel) { return std::string(DISCERN_DATA_DIR) + "/" + rel; }

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The allowance of the issue: 10 % of the limit or 0.5 s.
double allowance(double limit) { return std::max(0.1 * limit, 0.5); }

/// Largest violation of a point: column bounds, rows (A x recomputed), integrality.
double violation(const discern::core::Model& m, const std::vector<double>& x) {
  REQUIRE(x.size() == static_cast<std::size_t>(m.numColumns()));
  double worst = 0.0;
  std::vector<double> act(m.numRows(), 0.0);
  const auto& a = m.matrix();
  for (int j = 0; j < m.numColumns(); ++j) {
    worst = std::max({worst, m.colLower()[j] - x[j], x[j] - m.colUpper()[j]});
    if (m.types()[j] == discern::core::VarType::Integer)
      worst = std::max(worst, std::abs(x[j] - std::round(x[j])));
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) act[a.index[k]] += a.value[k] * x[j];
  }
  for (int i = 0; i < m.numRows(); ++i)
    worst = std::max({worst, (m.rowLower()[i] - act[i]) / (1.0 + std::abs(m.rowLower()[i])),
                      (act[i] - m.rowUpper()[i]) / (1.0 + std::abs(m.rowUpper()[i]))});
  return worst;
}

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

}  // namespace

TEST_CASE("LP: the iteration limit stops the simplex at the limit") {
  const std::string path = dataFile("netlib/sc205.mps.gz");
  if (!std::filesystem::exists(path)) {
    WARN("skipped: no " << path);
    return;
  }
  const auto model = discern::core::readMps(path);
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

TEST_CASE("LP: the time limit and the interrupt flag stop a long solve") {
  const std::string path = dataFile("netlib/dfl001.mps.gz");
  if (!std::filesystem::exists(path)) {
    WARN("skipped: no " << path);
    return;
  }
  const auto model = discern::core::readMps(path);  // about 20 s to solve in a Release build

  SECTION("time limit") {
    discern::lp::Options o;
    o.time_limit = 0.5;
    const auto t0 = Clock::now();
    const auto r = discern::lp::solve(model, o);
    const double t = secondsSince(t0);
    INFO("stopped after " << t << " s");
    CHECK(r.status == Status::TimeLimit);
    CHECK(t <= o.time_limit + allowance(o.time_limit));
  }
  SECTION("interrupt before the start") {
    std::atomic<bool> flag{true};
    discern::lp::Options o;
    o.interrupt = &flag;
    const auto r = discern::lp::solve(model, o);
    CHECK(r.status == Status::Interrupted);
    CHECK(r.iterations <= 64);  // the flag is looked at every 32 iterations
  }
  SECTION("interrupt during the solve") {
    std::atomic<bool> flag{false};
    discern::lp::Options o;
    o.interrupt = &flag;
    const auto t0 = Clock::now();
    discern::lp::Result r;
    {
      const DelayedInterrupt later(flag, 0.3);
      r = discern::lp::solve(model, o);
    }
    const double t = secondsSince(t0);
    INFO("stopped after " << t << " s, " << r.iterations << " iterations");
    CHECK(r.status == Status::Interrupted);
    CHECK(r.iterations > 0);
    CHECK(t <= 0.3 + allowance(0.3));
  }
}

TEST_CASE("MILP: the node limit is met and the incumbent at the limit is feasible") {
  const std::string path = dataFile("miplib3/p0201.mps.gz");
  if (!std::filesystem::exists(path)) {
    WARN("skipped: no " << path);
    return;
  }
  const auto model = discern::core::readMps(path);
  for (const std::int64_t limit : {1, 5, 25}) {
    discern::milp::Options o;
    o.node_limit = limit;
    const auto r = discern::milp::solve(model, o);
    INFO("node limit " << limit << ": " << r.nodes << " nodes, status "
                       << discern::core::toString(r.status));
    CHECK(r.status == Status::NodeLimit);
    CHECK(r.nodes <= limit);
    if (r.has_solution) CHECK(violation(model, r.x) <= 1e-6);
  }
}

TEST_CASE("MILP: the time limit and the interrupt flag stop a hard search") {
  // markshare1: small, an incumbent within a second, and no proof of optimality for hours.
  const std::string path = dataFile("miplib3/markshare1.mps.gz");
  if (!std::filesystem::exists(path)) {
    WARN("skipped: no " << path);
    return;
  }
  const auto model = discern::core::readMps(path);

  SECTION("time limit") {
    discern::milp::Options o;
    o.time_limit = 1.5;
    const auto t0 = Clock::now();
    const auto r = discern::milp::solve(model, o);
    const double t = secondsSince(t0);
    INFO("stopped after " << t << " s, " << r.nodes << " nodes");
    CHECK(r.status == Status::TimeLimit);
    CHECK(t <= o.time_limit + allowance(o.time_limit));
    if (r.has_solution) {
      CHECK(violation(model, r.x) <= 1e-6);
      CHECK(r.bound <= r.objective + 1e-9 * std::max(1.0, std::abs(r.objective)));
    }
  }
  SECTION("interrupt during the search keeps the incumbent") {
    std::atomic<bool> flag{false};
    discern::milp::Options o;
    o.interrupt = &flag;
    const auto t0 = Clock::now();
    discern::milp::Result r;
    {
      const DelayedInterrupt later(flag, 1.0);
      r = discern::milp::solve(model, o);
    }
    const double t = secondsSince(t0);
    INFO("stopped after " << t << " s, " << r.nodes << " nodes");
    CHECK(r.status == Status::Interrupted);
    CHECK(t <= 1.0 + allowance(1.0));
    if (r.has_solution) {
      CHECK(violation(model, r.x) <= 1e-6);
      double obj = model.objectiveConstant();
      for (int j = 0; j < model.numColumns(); ++j) obj += model.cost()[j] * r.x[j];
      CHECK(std::abs(obj - r.objective) <= 1e-6 * std::max(1.0, std::abs(obj)));
    }
  }
  SECTION("interrupt before the start") {
    std::atomic<bool> flag{true};
    discern::milp::Options o;
    o.interrupt = &flag;
    const auto r = discern::milp::solve(model, o);
    CHECK(r.status == Status::Interrupted);
    CHECK(r.nodes <= 1);
  }
}
