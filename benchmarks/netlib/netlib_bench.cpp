// discern_netlib_bench: solves every *.mps / *.mps.gz of a directory (default: the shared Netlib
// set) and prints one row per problem, the solved count and the shifted geometric mean of the
// seconds; with --peers, CLP and GLPK (or the peers named: --peers highs, --peers clp,glpk,highs)
// run as programs on the same files in the same run, with the ratio of our time to theirs.
// --relax solves the LP relaxation of every file (core::Model::relaxation: a MIPLIB directory)
// against the lp_relaxation column of its OPTIMA.txt, at the precision the catalogue gives.
//
// A problem counts as solved when its relative error to OPTIMA.txt is <= 1e-6 (with --relax:
// within one unit of the reference's last decimal) and the independent certificate checker
// accepts the result. Seconds are the whole time of a problem, reading included (the
// certificate check is not timed). The shifted geometric mean
//     sgm = exp( mean_i log(t_i + s) ) - s,   s = 0.01 s
// is taken over all problems of the run (unsolved ones with the time they used), for every solver.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "benchmarks/netlib/peer_solvers.hpp"
#include "benchmarks/netlib/process_runner.hpp"
#include "benchmarks/netlib/reference_optima.hpp"
#include "benchmarks/support/shifted_geomean.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/model.hpp"
#include "core/mps.hpp"
#include "lp/solver.hpp"

#if __has_include("lp/certificate_checker.hpp")
#include "lp/certificate_checker.hpp"
#define DISCERN_HAVE_CERTIFICATE_CHECKER 1
#else
#define DISCERN_HAVE_CERTIFICATE_CHECKER 0
#endif

#ifndef DISCERN_CLI_PATH
#define DISCERN_CLI_PATH "discern"
#endif

#ifndef DISCERN_NETLIB_DIR
#define DISCERN_NETLIB_DIR "../shared/data/netlib"
#endif

#ifndef DISCERN_HIGHS_PATH
#define DISCERN_HIGHS_PATH "highs"
#endif

namespace fs = std::filesystem;
using namespace discern;

namespace {

constexpr double kSolvedTolerance = 1e-6;
constexpr double kShift = 0.01;

struct Problem {
  std::string name;  ///< file name without .mps / .mps.gz
  std::string path;
};

/// What one of our solves produced.
struct OurRun {
  int rows = 0, cols = 0, nonzeros = 0;
  std::string status = "not_run";
  bool has_objective = false;
  double objective = 0.0;
  double objective_constant = 0.0;
  long long iterations = 0;
  double seconds = 0.0;
  std::string verified = "-";  ///< "yes", "no", "n/a" (checker missing) or "-" (not checked)
  std::string message;         ///< error text, if any
};

std::string problemName(const fs::path& p) {
  std::string n = p.filename().string();
  for (const char* ext : {".mps.gz", ".MPS.gz", ".mps", ".MPS"}) {
    const std::string e = ext;
    if (n.size() > e.size() && n.compare(n.size() - e.size(), e.size(), e) == 0)
      return n.substr(0, n.size() - e.size());
  }
  return n;
}

bool isMpsFile(const fs::path& p) {
  const std::string n = p.filename().string();
  return problemName(p) != n;
}

std::vector<Problem> findProblems(const std::string& dir, const std::string& filter) {
  std::vector<Problem> problems;
  const std::regex re(filter.empty() ? std::string(".*") : filter);
  auto add = [&](const fs::path& p) {
    const std::string name = problemName(p);
    if (std::regex_search(name, re)) problems.push_back({name, p.string()});
  };
  if (fs::is_regular_file(dir)) {
    add(dir);
    return problems;
  }
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && isMpsFile(entry.path())) add(entry.path());
  std::sort(problems.begin(), problems.end(),
            [](const Problem& a, const Problem& b) { return a.name < b.name; });
  return problems;
}

/// Reads and solves one problem (or its LP relaxation) in this process; never throws.
OurRun solveInProcess(const Problem& problem, double time_limit, bool relax) {
  OurRun run;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const core::Model model =
        relax ? core::readMps(problem.path).relaxation() : core::readMps(problem.path);
    run.rows = model.numRows();
    run.cols = model.numColumns();
    run.nonzeros = model.matrix().nonzeros();
    run.objective_constant = model.objectiveConstant();
    lp::Options options;
    options.time_limit = time_limit;
    const lp::Result result = lp::solve(model, options);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.status = std::string(core::toString(result.status));
    run.iterations = result.iterations;
    run.has_objective = result.status == core::Status::Optimal && std::isfinite(result.objective);
    run.objective = result.objective;
    if (result.status == core::Status::Optimal || result.status == core::Status::Infeasible ||
        result.status == core::Status::Unbounded) {
#if DISCERN_HAVE_CERTIFICATE_CHECKER
      const auto report = lp::checkResult(model, result);
      run.verified = report.ok ? "yes" : "no";
      if (!report.ok) run.message = report.summary();
#else
      run.verified = "n/a";
#endif
    }
  } catch (const core::InputError& e) {
    run.status = "input_error";
    run.message = e.what();
  } catch (const std::bad_alloc&) {
    run.status = "error";
    run.message = "out of memory";
  } catch (const std::exception& e) {
    run.status = "error";
    run.message = e.what();
  } catch (...) {
    run.status = "error";
    run.message = "unknown exception";
  }
  if (run.seconds == 0.0)
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  return s;
}

/// Runs solveInProcess in a forked child, so a crash or a hang of one problem only ends that
/// child. The child sends its OurRun back as one tab-separated line.
OurRun solveInSubprocess(const Problem& problem, double time_limit, bool relax) {
  const double kill_after = std::isfinite(time_limit) ? time_limit * 1.5 + 30.0 : -1.0;
  const bench::ProcessResult p = bench::runForked(
      [&] {
        core::setLogLevel(core::LogLevel::Quiet);
        const OurRun r = solveInProcess(problem, time_limit, relax);
        std::printf("\n@@RESULT\t%d\t%d\t%d\t%s\t%d\t%.17g\t%.17g\t%lld\t%.17g\t%s\t%s\n", r.rows,
                    r.cols, r.nonzeros, r.status.c_str(), r.has_objective ? 1 : 0, r.objective,
                    r.objective_constant, r.iterations, r.seconds, r.verified.c_str(),
                    oneLine(r.message).c_str());
      },
      kill_after);
  OurRun run;
  run.seconds = p.seconds;
  const auto at = p.output.rfind("@@RESULT\t");
  if (at != std::string::npos && !p.timed_out && p.signal == 0) {
    std::istringstream in(p.output.substr(at + 9));
    std::string field;
    std::vector<std::string> f;
    while (std::getline(in, field, '\t')) f.push_back(field);
    if (f.size() >= 10) {
      run.rows = std::stoi(f[0]);
      run.cols = std::stoi(f[1]);
      run.nonzeros = std::stoi(f[2]);
      run.status = f[3];
      run.has_objective = f[4] == "1";
      run.objective = std::stod(f[5]);
      run.objective_constant = std::stod(f[6]);
      run.iterations = std::stoll(f[7]);
      run.seconds = std::stod(f[8]);
      run.verified = f[9];
      if (f.size() > 10) {
        run.message = f[10];
        if (!run.message.empty() && run.message.back() == '\n') run.message.pop_back();
      }
      return run;
    }
  }
  if (p.timed_out) {
    run.status = "killed_timeout";
  } else if (p.signal != 0) {
    run.status = "crashed";
    run.message = fmt::format("signal {} ({})", p.signal, strsignal(p.signal));
  } else {
    run.status = "error";
    run.message = fmt::format("child exited with {} without a result", p.exit_code);
  }
  return run;
}

/// Runs the `discern solve FILE --verify --json` program (with --relax for a relaxation): the
/// whole process is timed, exactly as the peers are (start-up, reading, solving, and here also
/// the certificate check).
OurRun solveAsProgram(const Problem& problem, double time_limit, const std::string& exe,
                      bool relax) {
  const double kill_after = time_limit * 1.5 + 30.0;
  std::vector<std::string> argv = {exe,      "solve",   problem.path, "--verify",     "--json",
                                   "--log-level", "quiet", "--time-limit", fmt::format("{}", time_limit)};
  if (relax) argv.push_back("--relax");
  const bench::ProcessResult p = bench::runProgram(argv, kill_after);
  OurRun run;
  run.seconds = p.seconds;
  if (!p.started) {
    run.status = "not_started";
    run.message = fmt::format("cannot run {}", exe);
    return run;
  }
  if (p.timed_out) {
    run.status = "killed_timeout";
    return run;
  }
  if (p.signal != 0) {
    run.status = "crashed";
    run.message = fmt::format("signal {} ({})", p.signal, strsignal(p.signal));
    return run;
  }
  // stdout and stderr are interleaved: the JSON object is the last {...} block.
  const auto open = p.output.find("{\n");
  const auto close = p.output.rfind('}');
  try {
    if (open == std::string::npos || close == std::string::npos || close < open)
      throw std::runtime_error("no JSON object");
    const auto j = nlohmann::json::parse(p.output.substr(open, close - open + 1));
    run.status = j.value("status", std::string("error"));
    run.rows = j.value("rows", 0);
    run.cols = j.value("columns", 0);
    run.nonzeros = j.value("nonzeros", 0);
    run.objective_constant = j.value("objective_constant", 0.0);
    run.iterations = j.value("iterations", 0LL);
    run.has_objective = run.status == "optimal" && j.contains("objective") &&
                        j["objective"].is_number();
    if (run.has_objective) run.objective = j["objective"].get<double>();
    if (run.status == "optimal" || run.status == "infeasible" || run.status == "unbounded") {
      run.verified = j.value("verified", false) ? "yes" : "no";
      if (run.verified == "no" && j.contains("verification") && j["verification"].is_string())
        run.message = j["verification"].get<std::string>();
    }
    if (j.contains("error") && j["error"].is_string()) run.message = j["error"].get<std::string>();
  } catch (const std::exception& e) {
    run.status = "error";
    run.message = fmt::format("exit code {}, unreadable output ({})", p.exit_code, e.what());
  }
  return run;
}

std::string formatError(const std::optional<double>& err) {
  return err ? fmt::format("{:.1e}", *err) : std::string("-");
}

struct PeerColumn {
  std::unique_ptr<bench::PeerSolver> solver;
  std::vector<double> seconds;
  int solved = 0;
};

/// The command line.
struct Settings {
  std::string dir = DISCERN_NETLIB_DIR;
  std::string optima_path;
  std::vector<std::string> peers;  ///< the peer programs to run (clp, glpk, highs)
  std::string highs = DISCERN_HIGHS_PATH;
  bool subprocess = false, as_program = false, relax = false;
  std::string discern_exe = DISCERN_CLI_PATH;
  double time_limit = 300.0;
  std::string filter;
};

/// Parses argv into `s`; returns the exit code when the program should stop (help, bad input).
std::optional<int> parseSettings(int argc, char** argv, Settings& s) {
  CLI::App app{"discern_netlib_bench: solve every *.mps / *.mps.gz of a directory and compare "
               "with OPTIMA.txt (and with CLP, GLPK and HiGHS)"};
  app.add_option("DIR", s.dir, "Problem directory (or one file)")->capture_default_str();
  std::string peer_list;
  CLI::Option* peers =
      app.add_option("--peers", peer_list,
                     "Also run peer solvers on the same files: without a value CLP and GLPK, or "
                     "a comma-separated list of clp, glpk, highs (each when installed)")
          ->expected(0, 1);
  app.add_option("--highs", s.highs, "The HiGHS program for --peers highs")->capture_default_str();
  app.add_option("--time-limit", s.time_limit, "Time limit per problem and solver, seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--filter", s.filter, "Only problems whose name matches this regex (search)");
  app.add_option("--optima", s.optima_path, "Reference optima file (default: DIR/OPTIMA.txt)");
  app.add_flag("--relax", s.relax,
               "Solve the LP relaxation of each file (integrality, SOS sets and indicators "
               "dropped) against the lp_relaxation column of a MIPLIB 3 OPTIMA.txt");
  app.add_flag("--subprocess", s.subprocess,
               "Solve each problem in a forked child (a crash only loses that problem)");
  app.add_flag("--process", s.as_program,
               "Run our solves as the `discern solve --verify --json` program, timing the whole "
               "process like the peers'");
  app.add_option("--discern", s.discern_exe, "The discern program for --process")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (peers->count() > 0 && peer_list.empty()) peer_list = "clp,glpk";
  std::istringstream names(peer_list);
  for (std::string name; std::getline(names, name, ',');) {
    if (name != "clp" && name != "glpk" && name != "highs") {
      std::fprintf(stderr, "discern_netlib_bench: --peers: unknown peer '%s' (clp, glpk, highs)\n",
                   name.c_str());
      return 2;
    }
    s.peers.push_back(name);
  }
  if (!fs::exists(s.dir)) {
    std::fprintf(stderr, "discern_netlib_bench: %s: no such directory\n", s.dir.c_str());
    return 2;
  }
  if (s.optima_path.empty())
    s.optima_path =
        ((fs::is_directory(s.dir) ? fs::path(s.dir) : fs::path(s.dir).parent_path()) / "OPTIMA.txt")
            .string();
  return std::nullopt;
}

std::vector<PeerColumn> makePeers(const Settings& s) {
  std::vector<PeerColumn> columns;
  for (const std::string& name : s.peers) {
    std::unique_ptr<bench::PeerSolver> solver;
    if (name == "clp") solver = std::make_unique<bench::ClpPeer>();
    else if (name == "glpk") solver = std::make_unique<bench::GlpkPeer>(s.relax);
    else solver = std::make_unique<bench::HighsPeer>(s.highs, s.relax);
    if (solver->available())
      columns.push_back({std::move(solver), {}, 0});
    else
      fmt::print("note: {} is not installed; skipped\n", name);
  }
  return columns;
}

/// Whether an objective matches the reference: within its own precision (relaxations), else
/// to kSolvedTolerance relative. `error` gets the relative error.
bool matches(double objective, double reference, const std::optional<bench::ReferenceOptimum>& ref,
             std::optional<double>& error) {
  error = bench::relativeError(objective, reference);
  if (ref && ref->tolerance)
    return std::abs(objective - reference) <= *ref->tolerance * (1.0 + 1e-9) + 1e-9 * std::abs(reference);
  return *error <= kSolvedTolerance;
}

/// Why a problem does not count as solved.
std::string whyNotSolved(const OurRun& run, const std::optional<double>& reference,
                         const std::optional<double>& error, bool matched) {
  if (!run.message.empty()) return run.message;
  if (!reference) return "no reference optimum";
  if (!run.has_objective) return "status " + run.status;
  if (!matched)
    return fmt::format("relative error {:.2e} (reference {:.12e})", error.value_or(NAN), *reference);
  return run.verified == "n/a" ? "not verified: certificate checker not built" : "verification failed";
}

/// Solves one problem (ours and the peers'), prints its row, counts it; returns whether ours
/// solved it.
bool runProblem(const Problem& problem, const Settings& s, const bench::ReferenceOptima& optima,
                std::vector<PeerColumn>& peers, std::vector<double>& our_seconds,
                std::vector<std::string>& notes) {
  const OurRun run = s.as_program   ? solveAsProgram(problem, s.time_limit, s.discern_exe, s.relax)
                     : s.subprocess ? solveInSubprocess(problem, s.time_limit, s.relax)
                                    : solveInProcess(problem, s.time_limit, s.relax);
  const auto ref = optima.find(problem.name);
  const std::optional<double> reference = optima.referenceFor(problem.name, run.objective_constant);
  std::optional<double> error;
  const bool matched = reference && run.has_objective && matches(run.objective, *reference, ref, error);
  const bool ok = matched && run.verified == "yes";
  our_seconds.push_back(run.seconds);
  std::string row = fmt::format(
      "{:<10} {:>6} {:>6} {:>7}  {:<16} {:>20} {:>8} {:>8} {:>9.3f} {:>4}", problem.name,
      run.rows, run.cols, run.nonzeros, run.status,
      run.has_objective ? fmt::format("{:.12e}", run.objective) : std::string("-"),
      formatError(error), run.iterations, run.seconds, run.verified);
  for (auto& pc : peers) {
    const bench::PeerRun pr = pc.solver->solve(problem.path, s.time_limit);
    pc.seconds.push_back(pr.seconds);
    std::optional<double> peer_error;
    const bool peer_ok = pr.status == "optimal" && reference && pr.objective &&
                         matches(*pr.objective, *reference, ref, peer_error);
    pc.solved += peer_ok;
    row += fmt::format(" | {:>9.3f} {:>8} {:>6.2f}", pr.seconds,
                       pr.status == "optimal" ? formatError(peer_error) : pr.status,
                       pr.seconds > 0 ? run.seconds / pr.seconds : NAN);
  }
  fmt::print("{}\n", row);
  std::fflush(stdout);
  if (!ok) notes.push_back(problem.name + ": " + whyNotSolved(run, reference, error, matched));
  // Cross-check of the objective constant against the CLP column (which includes it).
  if (ref && ref->exact && ref->clp && run.objective_constant != 0.0 &&
      bench::relativeError(*ref->exact + run.objective_constant, *ref->clp) > 1e-6)
    notes.push_back(fmt::format(
        "{}: objective constant {} read from the file disagrees with OPTIMA.txt's CLP value",
        problem.name, run.objective_constant));
  return ok;
}

void printSummary(int solved, std::size_t problems, const std::vector<double>& our_seconds,
                  const std::vector<PeerColumn>& peers, const std::vector<std::string>& notes,
                  bool relax) {
  const double our_sgm = bench::shiftedGeometricMean(our_seconds, kShift);
  double total = 0.0;
  for (double t : our_seconds) total += t;
  const std::string criterion = relax ? std::string("within the reference's precision")
                                      : fmt::format("rel.err <= {:.0e}", kSolvedTolerance);
  fmt::print("\nsolved ({} and verified): {} / {}\n", criterion, solved, problems);
  fmt::print("shifted geometric mean of seconds (shift {} s): discern {:.4f}  (total {:.2f} s)\n",
             kShift, our_sgm, total);
  for (const auto& pc : peers) {
    const double sgm = bench::shiftedGeometricMean(pc.seconds, kShift);
    double peer_total = 0.0;
    for (double t : pc.seconds) peer_total += t;
    fmt::print("  {:<5} sgm {:.4f}  (total {:.2f} s, {} / {} optimal {});  ratio discern/{} = "
               "{:.2f} (sgm), {:.2f} (total)\n",
               pc.solver->name(), sgm, peer_total, pc.solved, problems, criterion,
               pc.solver->name(), sgm > 0 ? our_sgm / sgm : NAN,
               peer_total > 0 ? total / peer_total : NAN);
  }
  if (!notes.empty()) {
    fmt::print("\nnot solved / notes:\n");
    for (const auto& n : notes) fmt::print("  {}\n", n);
  }
}

void printHeader(const Settings& s, std::size_t problems, const bench::ReferenceOptima& optima,
                 const std::vector<PeerColumn>& peers) {
  fmt::print("discern {} benchmark: {} problems from {}\n", s.relax ? "LP relaxation" : "Netlib",
             problems, s.dir);
  fmt::print("reference: {}{}\n", s.optima_path, optima.empty() ? " (not found: no references)" : "");
  fmt::print("our solves: {}\n",
             s.as_program ? fmt::format("program {} (whole process timed)", s.discern_exe)
             : s.subprocess ? std::string("forked child per problem (read + solve timed)")
                            : std::string("in this process (read + solve timed)"));
  fmt::print("time limit {} s per problem; solved = {} and verified{}\n\n", s.time_limit,
             s.relax ? std::string("within one unit of the reference's last decimal")
                     : fmt::format("rel.err <= {:.0e}", kSolvedTolerance),
             DISCERN_HAVE_CERTIFICATE_CHECKER ? "" : " (certificate checker not built!)");
  std::string header = fmt::format("{:<10} {:>6} {:>6} {:>7}  {:<16} {:>20} {:>8} {:>8} {:>9} {:>4}",
                                   "name", "rows", "cols", "nnz", "status", "objective",
                                   "rel.err", "iters", "seconds", "ver");
  for (const auto& pc : peers)
    header += fmt::format(" | {:>9} {:>8} {:>6}", pc.solver->name() + " s", "rel.err", "ratio");
  fmt::print("{}\n{}\n", header, std::string(header.size(), '-'));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Settings s;
    if (const std::optional<int> exit_code = parseSettings(argc, argv, s)) return *exit_code;
    core::setLogLevel(core::LogLevel::Quiet);
    const bench::ReferenceOptima optima = s.relax ? bench::ReferenceOptima::readRelaxations(s.optima_path)
                                                  : bench::ReferenceOptima::read(s.optima_path);
    const std::vector<Problem> problems = findProblems(s.dir, s.filter);
    if (problems.empty()) {
      std::fprintf(stderr, "discern_netlib_bench: no *.mps / *.mps.gz in %s%s\n", s.dir.c_str(),
                   s.filter.empty() ? "" : " matching the filter");
      return 2;
    }
    std::vector<PeerColumn> peers = makePeers(s);
    printHeader(s, problems.size(), optima, peers);
    int solved = 0;
    std::vector<double> our_seconds;
    std::vector<std::string> notes;
    for (const Problem& problem : problems)
      solved += runProblem(problem, s, optima, peers, our_seconds, notes);
    printSummary(solved, problems.size(), our_seconds, peers, notes, s.relax);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "discern_netlib_bench: error: %s\n", e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "discern_netlib_bench: unknown error\n");
    return 1;
  }
}
