// The two ways the basis LU follows the pivots (lp::BasisUpdate): Forrest-Tomlin, the default,
// and the product form. Whole LP solves with each must give the same verdicts and optima, and
// every answer must pass the certificate checker; on Netlib LPs of 1,000 to 2,400 pivots (many
// refactorizations, hundreds of updates each) they must reach the reference optima.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "core/mps.hpp"
#include "lp/certificate_checker.hpp"
#include "lp/solver.hpp"
#include "netlib_optima.hpp"
#include "random_lp.hpp"

using namespace discern;
using core::Status;

namespace {

lp::Options withUpdate(lp::BasisUpdate update, lp::Algorithm algorithm) {
  lp::Options opt;
  opt.basis_update = update;
  opt.algorithm = algorithm;
  return opt;
}

}  // namespace

TEST_CASE("basis updates: random LPs give the same answers with either update",
          "[lp][factorization][random]") {
  std::mt19937 rng(17);
  test::OutcomeTally tally;
  for (int trial = 0; trial < 300; ++trial) {
    const core::Model m = test::randomLp(rng, trial, trial % 5 == 0);
    for (const lp::Algorithm algorithm : {lp::Algorithm::Dual, lp::Algorithm::Primal}) {
      const lp::Result ft = lp::solve(m, withUpdate(lp::BasisUpdate::ForrestTomlin, algorithm));
      const lp::Result pf = lp::solve(m, withUpdate(lp::BasisUpdate::ProductForm, algorithm));
      const lp::CheckReport rep_ft = lp::checkResult(m, ft), rep_pf = lp::checkResult(m, pf);
      INFO("trial " << trial << (algorithm == lp::Algorithm::Dual ? " dual" : " primal") << ": "
                    << rep_ft.summary() << " / " << rep_pf.summary());
      REQUIRE(rep_ft.ok);
      REQUIRE(rep_pf.ok);
      REQUIRE(ft.status == pf.status);
      if (ft.status == Status::Optimal)
        CHECK(ft.objective == Approx(pf.objective).epsilon(1e-9).margin(1e-9));
      if (algorithm == lp::Algorithm::Dual) tally.count(ft.status);
    }
  }
  CHECK(tally.optimal > 30);
  CHECK(tally.infeasible > 10);
  CHECK(tally.unbounded > 10);
}

TEST_CASE("basis updates: Netlib LPs with thousands of pivots reach the reference optima",
          "[lp][factorization][netlib]") {
  const auto optima = test::netlibOptima();
  const auto name =
      GENERATE(as<std::string>{}, "bnl1", "degen2", "grow15", "maros", "stocfor2", "nesm");
  const auto update = GENERATE(lp::BasisUpdate::ForrestTomlin, lp::BasisUpdate::ProductForm);
  const core::Model model = core::readMps(test::kNetlibDir + name + ".mps.gz");
  lp::Options options = withUpdate(update, lp::Algorithm::Dual);
  options.presolve = false;  // the pivots of the LP as it is, not of its reduced form
  const lp::Result r = lp::solve(model, options);
  INFO(name << (update == lp::BasisUpdate::ForrestTomlin ? " Forrest-Tomlin" : " product form"));
  REQUIRE(r.status == Status::Optimal);
  CHECK(r.iterations > 500);  // several refactorizations, each followed by up to 100 updates
  const double ref = optima.at(name);
  CHECK(std::abs(r.objective - ref) / std::max(1.0, std::abs(ref)) <= 1e-6);
  const lp::CheckReport rep = lp::checkResult(model, r);
  INFO(rep.summary());
  CHECK(rep.ok);
}
