// A small runner (not a test): solves MIPLIB 3 instances with milp::solve and prints one row
// per instance: status, objective, relative error to OPTIMA.txt, nodes, seconds.
// Usage: milp_runner DIR TIME_LIMIT name...   (MILP_VERBOSE=1 for progress lines,
// MILP_MOSTFRAC=1 for most-fractional branching). CMake target: discern_miplib_runner.
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/mps.hpp"
#include "milp/branch_and_bound.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s DIR TIME_LIMIT name...\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const double tl = std::stod(argv[2]);
  std::map<std::string, double> optima;
  std::ifstream in(dir + "/OPTIMA.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string name, st, opt;
    ss >> name >> st >> opt;
    try { optima[name] = std::stod(opt); } catch (...) {}
  }
  int solved = 0, total = 0;
  for (int k = 3; k < argc; ++k) {
    const std::string name = argv[k];
    discern::core::Model m = discern::core::readMps(dir + "/" + name + ".mps.gz");
    discern::milp::Options o;
    o.time_limit = tl;
    o.verbosity = std::getenv("MILP_VERBOSE") ? 1 : 0;
    if (std::getenv("MILP_MOSTFRAC")) o.branching = discern::milp::BranchingRule::MostFractional;
    const discern::milp::Result r = discern::milp::solve(m, o);
    const double ref = optima.count(name) ? optima[name] : NAN;
    const double err = std::abs(r.objective - ref) / std::max(1.0, std::abs(ref));
    const bool ok = r.status == discern::core::Status::Optimal && err <= 1e-6;
    solved += ok;
    ++total;
    std::printf("%-10s %-14s obj %-16.10g ref %-16.10g err %.1e nodes %8lld lpit %9lld sb %6lld depth %4d  lp %.1fs  %.2fs %s\n",
                name.c_str(), std::string(discern::core::toString(r.status)).c_str(), r.objective, ref,
                err, (long long)r.nodes, (long long)r.lp_iterations, (long long)r.strong_branch_lps,
                r.max_depth, r.time_in_lp, r.seconds, ok ? "OK" : "--");
    std::printf("           bound %.10g gap %.2e cuts %lld pruned: infeasible %lld bound %lld propagation %lld sos %lld\n",
                r.bound, r.gap, (long long)r.cuts_added, (long long)r.pruned_infeasible,
                (long long)r.pruned_bound, (long long)r.pruned_propagation, (long long)r.pruned_sos);
    std::fflush(stdout);
  }
  std::printf("solved %d / %d\n", solved, total);
  return 0;
}
