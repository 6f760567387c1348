// A subset of the Netlib LPs against the reference optima of netlib/OPTIMA.txt (relative error
// <= 1e-6), every result passing the certificate checker, with and without scaling. The subset
// is chosen to stay within seconds; benchmarks/netlib runs the whole set.
#include <catch2/catch.hpp>

#include <string>

#include "lp/solver.hpp"
#include "tests/support/lp_checks.hpp"
#include "tests/support/test_data.hpp"

using namespace discern;

TEST_CASE("Netlib subset solves to the reference optima", "[netlib][netlib-data]") {
  REQUIRE(test::netlibOptima().size() >= 60);
  const auto name = GENERATE(as<std::string>{}, "afiro", "sc50a", "sc50b", "adlittle", "blend",
                             "share2b", "kb2", "sc105", "stocfor1", "recipe", "boeing1", "israel",
                             "grow7", "grow15", "e226", "bore3d", "forplan", "gfrd-pnc", "agg",
                             "beaconfd", "brandy", "capri", "scagr7", "lotfi", "tuff", "vtpbase",
                             "sierra", "standgub", "degen2", "finnis", "etamacro", "scfxm1",
                             "ship04s", "seba", "shell", "fit1d");
  for (bool scale : {true, false}) {
    lp::Options opt;
    opt.scale = scale;
    INFO("scale=" << scale);
    test::checkNetlibSolve(name, opt);
  }
}
