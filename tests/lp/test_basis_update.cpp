// The two ways the basis LU follows the pivots (lp::BasisUpdate): Forrest-Tomlin, the default,
// and the product form. Whole LP solves with each must give the same verdicts and optima, and
// every answer must pass the certificate checker; on Netlib LPs of 1,000 to 2,400 pivots (many
// refactorizations, hundreds of updates each) they must reach the reference optima.
#include <catch2/catch.hpp>

#include <string>

#include "lp/solver.hpp"
#include "tests/support/lp_checks.hpp"

using namespace discern;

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
  for (const lp::Algorithm algorithm : {lp::Algorithm::Dual, lp::Algorithm::Primal}) {
    INFO((algorithm == lp::Algorithm::Dual ? "dual" : "primal"));
    test::checkAgreeOnRandomLps(17, 300, 5, withUpdate(lp::BasisUpdate::ForrestTomlin, algorithm),
                                withUpdate(lp::BasisUpdate::ProductForm, algorithm));
  }
}

TEST_CASE("basis updates: Netlib LPs with thousands of pivots reach the reference optima",
          "[lp][factorization][netlib][netlib-data]") {
  const auto name =
      GENERATE(as<std::string>{}, "bnl1", "degen2", "grow15", "maros", "stocfor2", "nesm");
  const auto update = GENERATE(lp::BasisUpdate::ForrestTomlin, lp::BasisUpdate::ProductForm);
  lp::Options options = withUpdate(update, lp::Algorithm::Dual);
  options.presolve = false;  // the pivots of the LP as it is, not of its reduced form
  INFO(name << (update == lp::BasisUpdate::ForrestTomlin ? " Forrest-Tomlin" : " product form"));
  const lp::Result r = test::checkNetlibSolve(name, options);
  CHECK(r.iterations > 500);  // several refactorizations, each followed by up to 100 updates
}
