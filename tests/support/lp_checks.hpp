#pragma once
/// \file lp_checks.hpp
/// Test-only: the checks of an LP answer, by code independent of the solver: the certificate
/// checker (lp/certificate_checker.hpp) on every result, the reference optimum of OPTIMA.txt
/// for a Netlib LP, and the agreement of two option sets on the random LPs of random_lp.hpp.
///
/// \code
///   TEST_CASE("...", "[netlib-data]") {
///     lp::Options options;
///     options.algorithm = lp::Algorithm::Primal;
///     test::checkNetlibSolve("afiro", options);   // optimal, at the reference, certified
///   }
/// \endcode
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <string>

#include "core/model.hpp"
#include "core/mps.hpp"
#include "lp/certificate_checker.hpp"
#include "lp/solver.hpp"
#include "tests/support/random_lp.hpp"
#include "tests/support/test_data.hpp"

namespace discern::test {

/// The certificate checker accepts the result (its summary is reported otherwise).
inline void checkCertified(const core::Model& model, const lp::Result& result) {
  const lp::CheckReport report = lp::checkResult(model, result);
  INFO(report.summary());
  CHECK(report.ok);
}

/// Netlib LP `name` solved with `options`: optimal, within 1e-6 (relative to max(1, |ref|)) of
/// the reference optimum, and certified. Returns the result for further checks.
inline lp::Result checkNetlibSolve(const std::string& name, const lp::Options& options) {
  const core::Model model = core::readMps(netlibFile(name));
  const lp::Result result = lp::solve(model, options);
  INFO(name << ": " << core::toString(result.status) << ", " << result.iterations
            << " iterations");
  REQUIRE(result.status == core::Status::Optimal);
  const double ref = netlibOptima().at(name).of(model.objectiveConstant());
  INFO("objective " << result.objective << ", reference " << ref);
  CHECK(relativeError(result.objective, ref) <= 1e-6);
  checkCertified(model, result);
  return result;
}

/// `trials` random LPs (randomLp of the stream `seed`; every `zero_cost_every`-th one a
/// feasibility LP) solved with `a` and with `b`: both answers certified, the same status and,
/// when optimal, the same objective; and each of the three outcomes occurred (more than 30
/// optimal, 10 infeasible, 10 unbounded), so that no verdict goes untested.
inline void checkAgreeOnRandomLps(std::uint32_t seed, int trials, int zero_cost_every,
                                          const lp::Options& a, const lp::Options& b) {
  std::mt19937 rng(seed);
  OutcomeTally tally;
  for (int trial = 0; trial < trials; ++trial) {
    const core::Model m = randomLp(rng, trial, trial % zero_cost_every == 0);
    const lp::Result ra = lp::solve(m, a), rb = lp::solve(m, b);
    const lp::CheckReport rep_a = lp::checkResult(m, ra), rep_b = lp::checkResult(m, rb);
    INFO("trial " << trial << ": " << rep_a.summary() << " / " << rep_b.summary());
    REQUIRE(rep_a.ok);
    REQUIRE(rep_b.ok);
    REQUIRE(ra.status == rb.status);
    if (ra.status == core::Status::Optimal)
      CHECK(ra.objective == Approx(rb.objective).epsilon(1e-9).margin(1e-9));
    tally.count(ra.status);
  }
  CHECK(tally.optimal > 30);
  CHECK(tally.infeasible > 10);
  CHECK(tally.unbounded > 10);
}

}  // namespace discern::test
