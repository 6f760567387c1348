#include "benchmarks/miplib/mip_peers.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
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

MipRun parseHighsOutput(const std::string& output) {
  MipRun r;
  r.status = "failed";
  std::istringstream in(output);
  bool report = false;  // inside the MIP "Solving report"
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Solving report", 0) == 0) report = true;
    const auto first = line.find_first_not_of(' ');
    const std::string body = first == std::string::npos ? std::string() : line.substr(first);
    std::string status;
    if (report && body.rfind("Status ", 0) == 0) status = body.substr(7);
    if (body.rfind("Model status", 0) == 0 && r.status == "failed") {
      const auto colon = body.find(':');
      if (colon != std::string::npos) status = body.substr(colon + 1);
    }
    if (!status.empty()) {
      status.erase(0, status.find_first_not_of(' '));
      if (status.rfind("Optimal", 0) == 0) r.status = "optimal";
      else if (status.rfind("Infeasible", 0) == 0) r.status = "infeasible";
      else if (status.rfind("Time limit", 0) == 0) r.status = "time_limit";
      else if (status.find("nbounded") != std::string::npos) r.status = "unbounded";
      else r.status = "stopped";
    }
    if (report && body.rfind("Primal bound", 0) == 0) {
      try {
        r.objective = std::stod(body.substr(12));
      } catch (...) {  // "inf": no point
      }
    }
    if (!report && body.rfind("Objective value", 0) == 0) {
      const auto colon = body.find(':');
      if (colon != std::string::npos) r.objective = numberAfter(body, ":");
    }
    if (report && body.rfind("Nodes ", 0) == 0)
      if (auto v = numberAfter(body, "Nodes")) r.nodes = static_cast<long long>(*v);
  }
  return r;
}

MipRun runHighs(const std::string& highs, const std::string& file, double time_limit,
                double grace) {
  // A directory of its own for Highs.log and the options file.
  std::string dir_template =
      (std::filesystem::temp_directory_path() / "discern_highs_XXXXXX").string();
  if (mkdtemp(dir_template.data()) == nullptr) {
    MipRun r;
    r.status = "failed";
    return r;
  }
  const std::filesystem::path dir = dir_template;
  std::ofstream(dir / "options.txt") << "mip_rel_gap = 1e-6\n";
  const std::string path = std::filesystem::absolute(file).string();
  const std::string command = "cd '" + dir.string() + "' && exec '" + highs + "' --model_file '" +
                              path + "' --time_limit " + std::to_string(time_limit) +
                              " --options_file options.txt";
  const ProcessResult p = runProgram({"sh", "-c", command}, time_limit + grace);
  std::error_code ignored;
  std::filesystem::remove_all(dir, ignored);
  return finish(parseHighsOutput(p.output), p);
}

}  // namespace discern::bench
