#include "benchmarks/netlib/peer_solvers.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <system_error>

#include "benchmarks/netlib/process_runner.hpp"

namespace discern::bench {
namespace {

/// Extra wall-clock allowance beyond the solver's own limit before the process is killed.
double killAfter(double time_limit) { return time_limit * 1.2 + 10.0; }

std::string limitArg(double time_limit) {
  return std::to_string(static_cast<long long>(std::ceil(std::max(1.0, time_limit))));
}

std::optional<double> toDouble(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str()) return std::nullopt;
  return v;
}

PeerRun fromProcess(const ProcessResult& p) {
  PeerRun run;
  run.seconds = p.seconds;
  if (!p.started) {
    run.status = "not_started";
  } else if (p.timed_out) {
    run.status = "time_limit";
  } else if (p.signal != 0) {
    run.status = "crashed";
  } else {
    run.status = "failed";
  }
  return run;
}

}  // namespace

bool ClpPeer::available() const { return programExists("clp"); }

PeerRun ClpPeer::solve(const std::string& file, double time_limit) const {
  const ProcessResult p =
      runProgram({"clp", file, "-sec", limitArg(time_limit), "-dualsimplex"}, killAfter(time_limit));
  PeerRun run = fromProcess(p);
  if (!p.started || p.timed_out || p.signal != 0) return run;

  static const std::regex optimal(R"(Optimal objective\s+([-+0-9.eE]+))");
  static const std::regex infeasible(R"(Primal infeasible|Problem is infeasible)");
  static const std::regex unbounded(R"(Dual infeasible|Problem is unbounded)");
  static const std::regex stopped(R"(Stopped on time|Stopped on iterations)");
  std::smatch m;
  if (std::regex_search(p.output, m, optimal)) {
    run.status = "optimal";
    run.objective = toDouble(m[1].str());
  } else if (std::regex_search(p.output, stopped)) {
    run.status = "time_limit";
  } else if (std::regex_search(p.output, infeasible)) {
    run.status = "infeasible";
  } else if (std::regex_search(p.output, unbounded)) {
    run.status = "unbounded";
  }
  return run;
}

bool GlpkPeer::available() const { return programExists("glpsol"); }

PeerRun GlpkPeer::solve(const std::string& file, double time_limit) const {
  auto attempt = [&](const char* format_flag) {
    std::vector<std::string> argv = {"glpsol", format_flag, file, "--simplex", "--tmlim",
                                     limitArg(time_limit)};
    if (relaxation_) argv.push_back("--nomip");
    return runProgram(argv, killAfter(time_limit));
  };
  ProcessResult p = attempt("--mps");
  if (p.started && !p.timed_out && p.output.find("MPS file processing error") != std::string::npos)
    p = attempt("--freemps");
  PeerRun run = fromProcess(p);
  if (!p.started || p.timed_out || p.signal != 0) return run;

  if (p.output.find("OPTIMAL LP SOLUTION FOUND") != std::string::npos) {
    run.status = "optimal";
  } else if (p.output.find("NO PRIMAL FEASIBLE SOLUTION") != std::string::npos) {
    run.status = "infeasible";
  } else if (p.output.find("UNBOUNDED") != std::string::npos ||
             p.output.find("NO DUAL FEASIBLE SOLUTION") != std::string::npos) {
    run.status = "unbounded";
  } else if (p.output.find("TIME LIMIT EXCEEDED") != std::string::npos) {
    run.status = "time_limit";
  }
  if (run.status == "optimal") {
    static const std::regex obj(R"(obj\s*=\s*([-+0-9.eE]+))");
    for (auto it = std::sregex_iterator(p.output.begin(), p.output.end(), obj);
         it != std::sregex_iterator(); ++it)
      run.objective = toDouble((*it)[1].str());
  }
  return run;
}

HighsPeer::HighsPeer(std::string program, bool relaxation) : program_(std::move(program)) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("discern_bench_highs_" + std::to_string(::getpid()));
  std::error_code ec;
  fs::create_directories(dir, ec);
  directory_ = dir.string();
  options_file_ = (dir / "options.txt").string();
  std::ofstream out(options_file_);
  out << "log_file = " << (dir / "HiGHS.log").string() << "\n";
  if (relaxation) out << "solve_relaxation = true\n";
}

HighsPeer::~HighsPeer() {
  std::error_code ec;
  std::filesystem::remove_all(directory_, ec);
}

bool HighsPeer::available() const {
  if (program_.find('/') != std::string::npos) return ::access(program_.c_str(), X_OK) == 0;
  return programExists(program_);
}

PeerRun HighsPeer::solve(const std::string& file, double time_limit) const {
  const ProcessResult p =
      runProgram({program_, "--model_file", file, "--solver", "simplex", "--time_limit",
                  limitArg(time_limit), "--options_file", options_file_},
                 killAfter(time_limit));
  PeerRun run = fromProcess(p);
  if (!p.started || p.timed_out || p.signal != 0) return run;
  static const std::regex status(R"(Model status\s*:\s*([^\n]+))");
  static const std::regex objective(R"(Objective value\s*:\s*([-+0-9.eE]+))");
  std::smatch m;
  if (!std::regex_search(p.output, m, status)) return run;
  const std::string text = m[1].str();
  if (text.rfind("Optimal", 0) == 0) run.status = "optimal";
  else if (text.rfind("Infeasible", 0) == 0) run.status = "infeasible";
  else if (text.rfind("Unbounded", 0) == 0) run.status = "unbounded";
  else if (text.find("ime limit") != std::string::npos) run.status = "time_limit";
  else if (text.find("nfeasible or unbounded") != std::string::npos) run.status = "infeasible_or_unbounded";
  if (run.status == "optimal" && std::regex_search(p.output, m, objective))
    run.objective = toDouble(m[1].str());
  return run;
}

}  // namespace discern::bench
