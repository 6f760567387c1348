#include "benchmarks/miplib/mip_peers.hpp"

#include <sstream>
#include <vector>

#include "benchmarks/netlib/process_runner.hpp"

namespace discern::bench {

namespace {

std::optional<double> numberAfter(const std::string& line, const std::string& key) {
  const auto p = line.find(key);
  if (p == std::string::npos) return std::nullopt;
  std::istringstream in(line.substr(p + key.size()));
  double v;
  if (in >> v) return v;
  return std::nullopt;
}

MipRun finish(MipRun run, const ProcessResult& p) {
  run.seconds = p.seconds;
  if (!p.started) run.status = "failed";
  else if (p.timed_out) run.status = "time_limit";
  return run;
}

}  // namespace

MipRun parseCbcOutput(const std::string& output) {
  MipRun r;
  r.status = "failed";
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Result - ", 0) == 0) {
      if (line.find("Optimal solution found") != std::string::npos) r.status = "optimal";
      else if (line.find("infeasible") != std::string::npos) r.status = "infeasible";
      else if (line.find("time limit") != std::string::npos) r.status = "time_limit";
      else if (line.find("unbounded") != std::string::npos) r.status = "unbounded";
      else r.status = "stopped";
    }
    // a model without integers or sets is solved as an LP (no "Result" line)
    if (line.rfind("Optimal objective ", 0) == 0 && r.status == "failed") {
      r.status = "optimal";
      r.objective = numberAfter(line, "Optimal objective ");
    }
    if (line.rfind("Problem is infeasible", 0) == 0 && r.status == "failed") r.status = "infeasible";
    if (line.rfind("Objective value:", 0) == 0) r.objective = numberAfter(line, "Objective value:");
    if (line.rfind("Enumerated nodes:", 0) == 0)
      if (auto v = numberAfter(line, "Enumerated nodes:")) r.nodes = static_cast<long long>(*v);
  }
  return r;
}

MipRun parseGlpkOutput(const std::string& output) {
  MipRun r;
  r.status = "failed";
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("+", 0) == 0) {
      if (auto v = numberAfter(line, "mip =")) r.objective = v;
      if (auto v = numberAfter(line, ">>>>>")) r.objective = v;
      const auto open = line.rfind('('), semi = line.rfind(';'), close = line.rfind(')');
      if (open != std::string::npos && semi > open && close > semi) {
        try {
          r.nodes = std::stoll(line.substr(open + 1, semi - open - 1)) +
                    std::stoll(line.substr(semi + 1, close - semi - 1));
        } catch (...) {
        }
      }
    }
    if (line.find("INTEGER OPTIMAL SOLUTION FOUND") != std::string::npos) r.status = "optimal";
    else if (line.find("TIME LIMIT EXCEEDED") != std::string::npos) r.status = "time_limit";
    else if (line.find("NO INTEGER FEASIBLE SOLUTION") != std::string::npos ||
             line.find("NO PRIMAL FEASIBLE SOLUTION") != std::string::npos)
      r.status = "infeasible";
  }
  return r;
}

MipRun runCbc(const std::string& file, double time_limit, bool maximize, double grace) {
  std::vector<std::string> argv{"cbc", file};
  if (maximize) argv.push_back("-maximize");
  argv.insert(argv.end(), {"-sec", std::to_string(time_limit), "-solve"});
  const ProcessResult p = runProgram(argv, time_limit + grace);
  return finish(parseCbcOutput(p.output), p);
}

MipRun runGlpk(const std::string& file, double time_limit, bool maximize, double grace) {
  std::vector<std::string> argv{"glpsol", "--mps", file};
  if (maximize) argv.push_back("--max");
  argv.insert(argv.end(), {"--tmlim", std::to_string(static_cast<int>(time_limit + 0.5))});
  ProcessResult p = runProgram(argv, time_limit + grace);
  if (p.output.find("MPS file processing error") != std::string::npos) {
    // not fixed MPS (tabs, long names): the free-MPS reader, and that run counts
    argv[1] = "--freemps";
    p = runProgram(argv, time_limit + grace);
  }
  return finish(parseGlpkOutput(p.output), p);
}

}  // namespace discern::bench
