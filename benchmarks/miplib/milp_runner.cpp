// discern_miplib_runner: discern's MILP engine, CBC and GLPK on the same MIPLIB files, one row
// per instance and solver (status, objective, relative error to OPTIMA.txt, nodes, seconds),
// then a summary: instances solved to the reference optimum (relative error <= 1e-6) and the
// shifted geometric mean of the times (shift 1 s; an unsolved instance counts the time limit),
// with the ratios discern / peer. Every solver runs as its own process (discern in a forked
// child) with a wall-clock guard, so a crash or an overrun never stops the run.
//
// Usage: discern_miplib_runner DIR TIME_LIMIT [name...] [--solvers discern,cbc,glpk]
// (no names: every instance of DIR/OPTIMA.txt with a file). MILP_VERBOSE=1 shows discern's
// progress; MILP_NO_GOMORY / MILP_NO_MIR / MILP_NO_CUTS switch cut families off.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "benchmarks/miplib/mip_peers.hpp"
#include "benchmarks/netlib/process_runner.hpp"
#include "benchmarks/support/forked_milp_run.hpp"
#include "benchmarks/support/shifted_geomean.hpp"
#include "core/mps.hpp"
#include "milp/branch_and_bound.hpp"
#include "tests/support/reference_optima.hpp"

using namespace discern;

namespace {

constexpr double kGrace = 30.0;       ///< seconds past the limit before a process is killed
constexpr double kOptimumTol = 1e-6;  ///< relative error that counts as the reference optimum
constexpr double kShift = 1.0;        ///< shifted geometric mean shift (seconds)

/// discern's options of the run: the time limit, and the switches of the environment.
milp::Options discernOptions(double time_limit) {
  milp::Options o;
  o.time_limit = time_limit;
  o.verbosity = std::getenv("MILP_VERBOSE") ? 1 : 0;
  if (std::getenv("MILP_NO_GOMORY")) o.gomory_cuts = false;
  if (std::getenv("MILP_NO_MIR")) o.mir_cuts = false;
  if (std::getenv("MILP_NO_CUTS")) o.gomory_cuts = o.mir_cuts = o.cover_cuts = false;
  return o;
}

struct Tally {
  int solved = 0;
  bench::ShiftedGeometricMean seconds{kShift};  ///< an unsolved instance counts the time limit
  void add(bool ok, double t, double time_limit) {
    solved += ok;
    seconds.add(ok ? std::min(t, time_limit) : time_limit);
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"discern vs CBC vs GLPK on MIPLIB files"};
  std::string dir;
  double tl = 60;
  std::vector<std::string> names;
  std::string solvers = "discern,cbc,glpk";
  app.add_option("dir", dir, "folder with NAME.mps.gz and OPTIMA.txt")->required();
  app.add_option("time_limit", tl, "seconds per instance and solver")->required();
  app.add_option("names", names, "instances (default: all of OPTIMA.txt with a file)");
  app.add_option("--solvers", solvers, "comma-separated subset of discern,cbc,glpk");
  CLI11_PARSE(app, argc, argv);

  const test::OptimaTable optima = test::readMiplibOptima(dir + "/OPTIMA.txt");
  if (names.empty())
    for (const auto& [name, v] : optima)
      if (std::ifstream(dir + "/" + name + ".mps.gz")) names.push_back(name);
  std::vector<std::string> which;
  for (const char* s : {"discern", "cbc", "glpk"}) {
    if (solvers.find(s) == std::string::npos) continue;
    if (std::string(s) != "discern" && !bench::programExists(s == std::string("cbc") ? "cbc" : "glpsol")) {
      fmt::print("# {} not installed: skipped\n", s);
      continue;
    }
    which.push_back(s);
  }
  std::map<std::string, Tally> tally;
  fmt::print("# time limit {} s per instance and solver; err = |obj - ref| / max(1, |ref|)\n", tl);
  fmt::print("{:<10} {:<8} {:<14} {:>18} {:>9} {:>10} {:>8}\n", "instance", "solver", "status",
             "objective", "err", "nodes", "seconds");
  for (const std::string& name : names) {
    const std::string file = dir + "/" + name + ".mps.gz";
    bool maximize = false;
    try {
      maximize = core::readMps(file).sense() == core::ObjectiveSense::Maximize;
    } catch (const std::exception& e) {
      fmt::print("{:<10} unreadable: {}\n", name, e.what());
      continue;
    }
    const double ref = optima.count(name) ? optima.at(name).value : NAN;
    for (const std::string& s : which) {
      const bench::MipRun r = s == "discern"
                                  ? bench::runMilpForked(file, discernOptions(tl), kGrace)
                              : s == "cbc"   ? bench::runCbc(file, tl, maximize, kGrace)
                                             : bench::runGlpk(file, tl, maximize, kGrace);
      const double err =
          r.objective && std::isfinite(ref) ? test::relativeError(*r.objective, ref) : NAN;
      const bool ok = r.status == "optimal" && err <= kOptimumTol;
      tally[s].add(ok, r.seconds, tl);
      fmt::print("{:<10} {:<8} {:<14} {:>18} {:>9} {:>10} {:>8.2f} {}\n", name, s, r.status,
                 r.objective ? fmt::format("{:.10g}", *r.objective) : "-",
                 std::isnan(err) ? "-" : fmt::format("{:.1e}", err), r.nodes, r.seconds,
                 ok ? "OK" : "--");
      std::fflush(stdout);
    }
  }
  fmt::print("\n# summary over {} instances (solved = optimal with err <= {:g}; shifted geometric "
             "mean of seconds, shift {:g} s, unsolved = time limit)\n",
             names.size(), kOptimumTol, kShift);
  for (const std::string& s : which)
    fmt::print("{:<8} solved {:>3} / {:<3}  sgm {:8.2f} s{}\n", s, tally[s].solved,
               tally[s].seconds.count(), tally[s].seconds.value(),
               s == "discern" || !tally.count("discern") ? std::string()
                              : fmt::format("   discern/{} = {:.2f}", s,
                                            (tally["discern"].seconds.value() + kShift) /
                                                (tally[s].seconds.value() + kShift)));
  return 0;
}
