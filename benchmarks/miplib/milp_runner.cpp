// discern_miplib_runner: discern's MILP engine, CBC and GLPK on the same MIPLIB files, one row
// per instance and solver (status, objective, relative error to OPTIMA.txt, nodes, seconds),
// then a summary: instances solved to the reference optimum (relative error <= 1e-6) and the
// shifted geometric mean of the times (shift 1 s; an unsolved instance counts the time limit),
// with the ratios discern / peer. Every solver runs as its own process (discern in a forked
// child) with a wall-clock guard, so a crash or an overrun never stops the run.
//
// Usage: discern_miplib_runner DIR TIME_LIMIT [name...] [--solvers discern,cbc,glpk,highs]
//        [--peers highs,...] [--highs PATH]
// (no names: every instance of DIR/OPTIMA.txt with a file). --peers adds peers to the
// solvers; each peer row shows the ratio of discern's time to the peer's on that instance.
// HiGHS (--highs, default the shared peer build) stops at the relative gap 1e-6 as discern does.
// MILP_VERBOSE=1 shows discern's progress; MILP_NO_GOMORY / MILP_NO_MIR / MILP_NO_CUTS switch
// cut families off.
//
// discern_miplib_runner DIR TIME_LIMIT --limit-check [name...] runs `discern solve FILE
// --time-limit TIME_LIMIT` (--discern PATH) as a process on each instance (default nw04 air04
// dano3mip fast0507 mod011 seymour) and prints its wall-clock time, reading included, against
// the promise TIME_LIMIT + max(1 s, 10 %).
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
#include "milp/solver.hpp"
#include "tests/support/reference_optima.hpp"

using namespace discern;

namespace {

constexpr double kGrace = 30.0;       ///< seconds past the limit before a process is killed
constexpr double kOptimumTol = 1e-6;  ///< relative error that counts as the reference optimum
constexpr double kShift = 1.0;        ///< shifted geometric mean shift (seconds)
#ifndef DISCERN_HIGHS_PATH
#define DISCERN_HIGHS_PATH "highs"
#endif
#ifndef DISCERN_CLI_PATH
#define DISCERN_CLI_PATH "discern"
#endif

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

struct Settings {
  std::string dir;
  double time_limit = 60;
  std::vector<std::string> names;
  std::string solvers = "discern,cbc,glpk";
  std::string peers;
  std::string highs = DISCERN_HIGHS_PATH;
  std::string discern = DISCERN_CLI_PATH;
  bool limit_check = false;
};

/// The solvers to run: discern first, then the peers found on this machine.
std::vector<std::string> chosenSolvers(const Settings& s) {
  const std::string list = s.solvers + "," + s.peers;
  std::vector<std::string> which;
  for (const std::string name : {"discern", "cbc", "glpk", "highs"}) {
    if (list.find(name) == std::string::npos) continue;
    const bool found = name == "discern" || (name == "highs" ? std::ifstream(s.highs).good() ||
                                                                   bench::programExists(s.highs)
                                             : bench::programExists(name == "cbc" ? "cbc" : "glpsol"));
    if (!found) {
      fmt::print("# {} not installed: skipped\n", name);
      continue;
    }
    which.push_back(name);
  }
  return which;
}

bench::MipRun runSolver(const Settings& s, const std::string& solver, const std::string& file,
                        bool maximize) {
  if (solver == "discern") return bench::runMilpForked(file, discernOptions(s.time_limit), kGrace);
  if (solver == "cbc") return bench::runCbc(file, s.time_limit, maximize, kGrace);
  if (solver == "glpk") return bench::runGlpk(file, s.time_limit, maximize, kGrace);
  return bench::runHighs(s.highs, file, s.time_limit, kGrace);
}

/// One row per instance and solver, then the summary.
void compare(const Settings& s, const test::OptimaTable& optima) {
  const std::vector<std::string> which = chosenSolvers(s);
  std::map<std::string, Tally> tally;
  fmt::print("# time limit {} s per instance and solver; err = |obj - ref| / max(1, |ref|); "
             "ratio = discern's seconds / the peer's\n", s.time_limit);
  fmt::print("{:<10} {:<8} {:<14} {:>18} {:>9} {:>10} {:>8} {:>3} {:>7}\n", "instance", "solver",
             "status", "objective", "err", "nodes", "seconds", "", "ratio");
  for (const std::string& name : s.names) {
    const std::string file = s.dir + "/" + name + ".mps.gz";
    bool maximize = false;
    try {
      maximize = core::readMps(file).sense() == core::ObjectiveSense::Maximize;
    } catch (const std::exception& e) {
      fmt::print("{:<10} unreadable: {}\n", name, e.what());
      continue;
    }
    const double ref = optima.count(name) ? optima.at(name).value : NAN;
    double discern_seconds = NAN;
    for (const std::string& solver : which) {
      const bench::MipRun r = runSolver(s, solver, file, maximize);
      const double err = r.objective && std::isfinite(ref) ? test::relativeError(*r.objective, ref) : NAN;
      const bool ok = r.status == "optimal" && err <= kOptimumTol;
      tally[solver].add(ok, r.seconds, s.time_limit);
      if (solver == "discern") discern_seconds = r.seconds;
      const std::string ratio = solver == "discern" || std::isnan(discern_seconds) || r.seconds <= 0
                                    ? "-"
                                    : fmt::format("{:.2f}", discern_seconds / r.seconds);
      fmt::print("{:<10} {:<8} {:<14} {:>18} {:>9} {:>10} {:>8.2f} {:>3} {:>7}\n", name, solver,
                 r.status, r.objective ? fmt::format("{:.10g}", *r.objective) : "-",
                 std::isnan(err) ? "-" : fmt::format("{:.1e}", err), r.nodes, r.seconds,
                 ok ? "OK" : "--", ratio);
      std::fflush(stdout);
    }
  }
  fmt::print("\n# summary over {} instances (solved = optimal with err <= {:g}; shifted geometric "
             "mean of seconds, shift {:g} s, unsolved = time limit)\n",
             s.names.size(), kOptimumTol, kShift);
  for (const std::string& solver : which)
    fmt::print("{:<8} solved {:>3} / {:<3}  sgm {:8.2f} s{}\n", solver, tally[solver].solved,
               tally[solver].seconds.count(), tally[solver].seconds.value(),
               solver == "discern" || !tally.count("discern")
                   ? std::string()
                   : fmt::format("   discern/{} = {:.2f}", solver,
                                 (tally["discern"].seconds.value() + kShift) /
                                     (tally[solver].seconds.value() + kShift)));
}

/// `discern solve FILE --time-limit S` as a process per instance: its wall-clock time against
/// the promise S + max(1 s, 10 % of S).
int limitCheck(const Settings& s) {
  const double promise = s.time_limit + std::max(1.0, 0.1 * s.time_limit);
  fmt::print("# discern solve FILE --time-limit {} ({}), whole process; promise: within {:.1f} s\n",
             s.time_limit, s.discern, promise);
  fmt::print("{:<10} {:>10} {:>8} {:>6}  {}\n", "instance", "seconds", "exit", "kept", "status");
  int broken = 0;
  for (const std::string& name : s.names) {
    const std::string file = s.dir + "/" + name + ".mps.gz";
    const bench::ProcessResult p =
        bench::runProgram({s.discern, "solve", file, "--time-limit", fmt::format("{}", s.time_limit),
                           "--json", "--log-level", "quiet"},
                          s.time_limit + kGrace);
    const bool kept = p.started && !p.timed_out && p.seconds <= promise;
    broken += !kept;
    // the value of "status" in the JSON line
    std::string status = "-";
    const auto at = p.output.find("\"status\"");
    if (at != std::string::npos) {
      const auto open = p.output.find('"', p.output.find(':', at));
      const auto close = p.output.find('"', open + 1);
      if (open != std::string::npos && close != std::string::npos)
        status = p.output.substr(open + 1, close - open - 1);
    }
    fmt::print("{:<10} {:>10.2f} {:>8} {:>6}  {}\n", name, p.seconds, p.exit_code,
               kept ? "yes" : "NO", status);
    std::fflush(stdout);
  }
  fmt::print("# {} of {} runs kept the promise\n", s.names.size() - broken, s.names.size());
  return broken == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"discern vs CBC, GLPK and HiGHS on MIPLIB files"};
  Settings s;
  app.add_option("dir", s.dir, "folder with NAME.mps.gz and OPTIMA.txt")->required();
  app.add_option("time_limit", s.time_limit, "seconds per instance and solver")->required();
  app.add_option("names", s.names, "instances (default: all of OPTIMA.txt with a file)");
  app.add_option("--solvers", s.solvers, "comma-separated subset of discern,cbc,glpk,highs");
  app.add_option("--peers", s.peers, "peers to add to the solvers (cbc,glpk,highs)");
  app.add_option("--highs", s.highs, "the HiGHS program");
  app.add_option("--discern", s.discern, "the discern program (--limit-check)");
  app.add_flag("--limit-check", s.limit_check,
               "time `discern solve --time-limit` as a process against its promise");
  CLI11_PARSE(app, argc, argv);

  const test::OptimaTable optima = test::readMiplibOptima(s.dir + "/OPTIMA.txt");
  if (s.limit_check) {
    if (s.names.empty()) s.names = {"nw04", "air04", "dano3mip", "fast0507", "mod011", "seymour"};
    return limitCheck(s);
  }
  if (s.names.empty())
    for (const auto& [name, v] : optima)
      if (std::ifstream(s.dir + "/" + name + ".mps.gz")) s.names.push_back(name);
  compare(s, optima);
  return 0;
}
