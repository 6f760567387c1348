// A subset of the Netlib LPs against the reference optima of ../shared/data/netlib/OPTIMA.txt
// (relative error <= 1e-6), every result passing the certificate checker. The subset is chosen
// to stay within seconds; benchmarks/netlib runs the whole set.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/mps.hpp"
#include "lp/certificate_checker.hpp"
#include "lp/solver.hpp"

using namespace discern;

namespace {

const std::string kNetlib = std::string(DISCERN_DATA_DIR) + "/netlib/";

/// name -> optimum including the objective constant (the exact column; OPTIMA.txt's exact values
/// ignore the constant of e226, which the clp column includes).
std::map<std::string, double> readOptima() {
  std::ifstream in(kNetlib + "OPTIMA.txt");
  std::map<std::string, double> optima;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string name, exact, clp;
    ss >> name >> exact >> clp;
    optima[name] = exact == "NA" ? std::stod(clp) : std::stod(exact);
  }
  optima["e226"] += 7.113;  // the RHS on the objective row: constant -(-7.113)
  return optima;
}

}  // namespace

TEST_CASE("Netlib subset solves to the reference optima", "[netlib]") {
  const auto optima = readOptima();
  REQUIRE(optima.size() >= 60);
  const auto name = GENERATE(as<std::string>{}, "afiro", "sc50a", "sc50b", "adlittle", "blend",
                             "share2b", "kb2", "sc105", "stocfor1", "recipe", "boeing1", "israel",
                             "grow7", "grow15", "e226", "bore3d", "forplan", "gfrd-pnc", "agg",
                             "beaconfd", "brandy", "capri", "scagr7", "lotfi", "tuff", "vtpbase",
                             "sierra", "standgub", "degen2", "finnis", "etamacro", "scfxm1",
                             "ship04s", "seba", "shell", "fit1d");
  const std::string path = kNetlib + name + ".mps.gz";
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
