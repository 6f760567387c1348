// A subset of the Netlib LPs against the reference optima of ../shared/data/netlib/OPTIMA.txt
// (relative error <= 1e-6), every result passing the certificate checker. The subset is chosen
// to stay within seconds; benchmarks/netlib runs the whole set.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "core/mps.hpp"
#include "lp/certificate_checker.hpp"
#include "lp/solver.hpp"
#include "netlib_optima.hpp"

using namespace discern;

using test::kNetlibDir;
using test::netlibOptima;

TEST_CASE("Netlib subset solves to the reference optima", "[netlib]") {
  const auto optima = netlibOptima();
  REQUIRE(optima.size() >= 60);
  const auto name = GENERATE(as<std::string>{}, "afiro", "sc50a", "sc50b", "adlittle", "blend",
                             "share2b", "kb2", "sc105", "stocfor1", "recipe", "boeing1", "israel",
                             "grow7", "grow15", "e226", "bore3d", "forplan", "gfrd-pnc", "agg",
                             "beaconfd", "brandy", "capri", "scagr7", "lotfi", "tuff", "vtpbase",
                             "sierra", "standgub", "degen2", "finnis", "etamacro", "scfxm1",
                             "ship04s", "seba", "shell", "fit1d");
  const std::string path = kNetlibDir + name + ".mps.gz";
  const core::Model model = core::readMps(path);
  for (bool scale : {true, false}) {
    lp::Options opt;
    opt.scale = scale;
    const lp::Result r = lp::solve(model, opt);
    INFO(name << " scale=" << scale);
    REQUIRE(r.status == core::Status::Optimal);
    const double ref = optima.at(name);
    CHECK(std::abs(r.objective - ref) / std::max(1.0, std::abs(ref)) <= 1e-6);
    const lp::CheckReport rep = lp::checkResult(model, r);
    INFO(rep.summary());
    CHECK(rep.ok);
  }
}
