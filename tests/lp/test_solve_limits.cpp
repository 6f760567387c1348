// The limits of lp::Options hold in every phase: a time limit already past stops presolve (or,
// without presolve, the first factorization), an interrupt flag stops the solve, and an
// iteration limit stops the dual, the primal clean-up and the push after a superbasic start,
// whose pivots count as iterations: for every limit k below the iterations N of the unlimited
// solve the answer is IterationLimit after at most k iterations, from N on it is the optimum.
#include <catch2/catch.hpp>

#include <atomic>
#include <random>

#include "core/mps.hpp"
#include "lp/solver.hpp"
#include "tests/support/random_lp.hpp"
#include "tests/support/test_data.hpp"

using namespace discern;
using core::Status;

TEST_CASE("a time limit already past stops presolve and the first factorization",
          "[lp][limits][netlib-data]") {
  const core::Model model = core::readMps(test::netlibFile("sc205"));
  for (const bool presolve : {true, false}) {
    INFO("presolve " << presolve);
    lp::Options options;
    options.presolve = presolve;
    options.time_limit = 0.0;
    const lp::Result r = lp::solve(model, options);
    CHECK(r.status == Status::TimeLimit);
    CHECK(r.iterations == 0);
    CHECK(static_cast<int>(r.x.size()) == model.numColumns());
  }
}

TEST_CASE("an interrupt flag set before the solve stops it", "[lp][limits][netlib-data]") {
  const core::Model model = core::readMps(test::netlibFile("sc205"));
  std::atomic<bool> flag{true};
  for (const bool presolve : {true, false}) {
    lp::Options options;
    options.presolve = presolve;
    options.interrupt = &flag;
    const lp::Result r = lp::solve(model, options);
    CHECK(r.status == Status::Interrupted);
  }
}

TEST_CASE("every iteration limit below the solve's iterations stops it, the push included",
          "[lp][limits][superbasic]") {
  std::mt19937 rng(41);
  for (const bool zero_cost : {true, false}) {
    INFO((zero_cost ? "zero costs" : "with costs"));
    lp::Options options;
    options.superbasic_start = lp::SuperbasicStart::Always;
    options.presolve = false;  // the staircase as it is: its start at 0 has columns to push
    core::Model model;
    lp::Result full;
    for (int attempt = 0; attempt < 50 && full.status != Status::Optimal; ++attempt) {
      model = test::twoChainStaircase(rng, 40, zero_cost);  // the first feasible one
      full = lp::solve(model, options);
    }
    REQUIRE(full.status == Status::Optimal);
    REQUIRE(full.iterations > 10);
    for (std::int64_t k = 0; k <= full.iterations + 2; ++k) {
      INFO("iteration limit " << k << " of " << full.iterations);
      options.iteration_limit = k;
      const lp::Result r = lp::solve(model, options);
      CHECK(r.iterations <= std::max(k, full.iterations));
      if (k < full.iterations) {
        CHECK(r.status == Status::IterationLimit);
        CHECK(r.iterations <= k);
      } else {
        CHECK(r.status == Status::Optimal);
        CHECK(r.objective == Approx(full.objective).margin(1e-9));
      }
    }
  }
}
