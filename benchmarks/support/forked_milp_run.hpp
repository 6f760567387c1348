#pragma once
/// \file forked_milp_run.hpp
/// discern's MILP engine on one file in a forked child (benchmarks/netlib/process_runner.hpp),
/// timed like the peers of mip_peers.hpp: the wall-clock time of the whole child, reading
/// included. A crash or an overrun (killed after the time limit + grace seconds) loses only
/// this run. The child prints its last line "status objective nodes"; the parent reads it into
/// a bench::MipRun.
///
/// \code
///   milp::Options o;
///   o.time_limit = 60;
///   const bench::MipRun r = bench::runMilpForked("p0033.mps.gz", o, 30.0);
///   fmt::print("{} {} nodes, {:.2f} s\n", r.status, r.nodes, r.seconds);
/// \endcode
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "benchmarks/miplib/mip_peers.hpp"
#include "benchmarks/netlib/process_runner.hpp"
#include "core/mps.hpp"
#include "milp/branch_and_bound.hpp"

namespace discern::bench {

inline MipRun runMilpForked(const std::string& file, const milp::Options& options, double grace) {
  const ProcessResult p = runForked(
      [&]() {
        const core::Model m = core::readMps(file);
        const milp::Result r = milp::solve(m, options);
        std::printf("\n%s %.17g %lld\n", std::string(core::toString(r.status)).c_str(),
                    r.has_solution ? r.objective : NAN, static_cast<long long>(r.nodes));
        std::fflush(stdout);
      },
      options.time_limit + grace);
  MipRun run;
  run.seconds = p.seconds;
  if (p.timed_out) {
    run.status = "killed";
    return run;
  }
  // The result is the last line; progress lines may come before it.
  std::string last;
  std::istringstream lines(p.output);
  for (std::string line; std::getline(lines, line);)
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  std::istringstream in(last);
  std::string status, objective;
  long long nodes = -1;
  if (!(in >> status >> objective >> nodes) || p.exit_code != 0) {
    run.status = "failed";
    return run;
  }
  run.status = status;
  run.nodes = nodes;
  char* end = nullptr;
  const double v = std::strtod(objective.c_str(), &end);
  if (end != objective.c_str() && std::isfinite(v)) run.objective = v;
  return run;
}

}  // namespace discern::bench
