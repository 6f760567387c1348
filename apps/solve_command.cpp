#include "apps/solve_command.hpp"

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/exit_codes.hpp"
#include "apps/solution_writer.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/model.hpp"
#include "core/mps.hpp"
#include "lp/solver.hpp"

#if __has_include("core/lp_format_reader.hpp")
#include "core/lp_format_reader.hpp"
#define DISCERN_HAVE_LP_READER 1
#else
#define DISCERN_HAVE_LP_READER 0
#endif

#if __has_include("lp/certificate_checker.hpp")
#include "lp/certificate_checker.hpp"
#define DISCERN_HAVE_CERTIFICATE_CHECKER 1
#else
#define DISCERN_HAVE_CERTIFICATE_CHECKER 0
#endif

namespace discern::apps {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

const std::map<std::string, core::LogLevel>& logLevels() {
  static const std::map<std::string, core::LogLevel> levels{
      {"quiet", core::LogLevel::Quiet}, {"error", core::LogLevel::Error},
      {"warning", core::LogLevel::Warning}, {"info", core::LogLevel::Info},
      {"debug", core::LogLevel::Debug}, {"0", core::LogLevel::Quiet},
      {"1", core::LogLevel::Error}, {"2", core::LogLevel::Warning},
      {"3", core::LogLevel::Info}, {"4", core::LogLevel::Debug}};
  return levels;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Fails early, with the file named, on a path that cannot be an MPS file to read.
void checkInputPath(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st))
    throw core::InputError(path, 0, {}, "cannot open file: No such file or directory");
  if (std::filesystem::is_directory(st))
    throw core::InputError(path, 0, {}, "cannot open file: is a directory");
}

bool isLpFormat(const std::string& path) { return endsWith(path, ".lp") || endsWith(path, ".lp.gz"); }

/// MPS (free or fixed, plain or gzip'd); CPLEX LP format for names ending in .lp / .lp.gz.
core::Model readModel(const std::string& path) {
  if (isLpFormat(path)) {
#if DISCERN_HAVE_LP_READER
    return core::readLp(path);
#else
    throw core::InputError(path, 0, {}, "LP format is not supported in this build; give an MPS file");
#endif
  }
  return core::readMps(path);
}

/// Result of the certificate check, when one was asked for.
struct Verification {
  bool ran = false;
  bool ok = false;
  std::string summary;
};

Verification verify(const core::Model& model, const lp::Result& result) {
  Verification v;
  if (!isProven(result.status)) {
    v.summary = fmt::format("skipped: status {} carries no certificate",
                            core::toString(result.status));
    return v;
  }
#if DISCERN_HAVE_CERTIFICATE_CHECKER
  const auto report = lp::checkResult(model, result);
  v.ran = true;
  v.ok = report.ok;
  v.summary = report.summary();
#else
  (void)model;
  v.ran = true;
  v.ok = false;
  v.summary = "certificate checker not built (lp/certificate_checker.hpp missing)";
#endif
  return v;
}

nlohmann::json finiteOrNull(double v) {
  if (std::isfinite(v)) return v;
  return nullptr;
}

void printError(const SolveSettings& s, const std::string& status, const std::string& message,
                int code) {
  std::fprintf(stderr, "discern solve: error: %s\n", message.c_str());
  if (s.json) {
    nlohmann::json j{{"file", s.file},     {"status", status}, {"error", message},
                     {"objective", nullptr}, {"iterations", 0},  {"seconds", 0.0},
                     {"verified", false},  {"exit_code", code}};
    std::printf("%s\n", j.dump().c_str());
  }
}

}  // namespace

CLI::App* SolveCommand::attach(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "solve", "Solve the LP in an MPS file (.mps, .mps.gz; also CPLEX LP: .lp, .lp.gz)");
  sub->add_option("FILE", settings_.file, "MPS file (free or fixed format; gzip'd files too)")
      ->required();
  sub->add_option("--time-limit", settings_.time_limit, "Time limit of the solve in seconds")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--verify", settings_.verify,
                "Check the result with the independent certificate checker; exit 1 if it fails");
  sub->add_flag("--json", settings_.json,
                "Print one JSON object (status, objective, iterations, seconds, verified, ...)");
  sub->add_option("--solution", settings_.solution_path,
                  "Write the column values to this file (atomically: no partial file on error)");
  sub->add_option("--log-level", settings_.log_level,
                  "quiet, error, warning, info or debug (or 0-4); logs go to stderr")
      ->check(CLI::IsMember(logLevels(), CLI::ignore_case))
      ->capture_default_str();
  sub->add_flag("--no-presolve", settings_.no_presolve, "Switch the presolve off");
  sub->add_flag("--no-scale", settings_.no_scale, "Switch the scaling off");
  sub->footer(std::string(kExitCodeHelp));
  return sub;
}

int SolveCommand::run() const {
  const SolveSettings& s = settings_;
  try {
    std::string level = s.log_level;
    for (char& c : level) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    core::setLogLevel(logLevels().at(level));

    const auto t0 = Clock::now();
    checkInputPath(s.file);
    const core::Model model = readModel(s.file);
    const double read_seconds = secondsSince(t0);

    lp::Options options;
    if (s.time_limit >= 0) options.time_limit = s.time_limit;
    options.presolve = !s.no_presolve;
    options.scale = !s.no_scale;

    const auto t1 = Clock::now();
    const lp::Result result = lp::solve(model, options);
    const double solve_seconds = secondsSince(t1);
    const double seconds = secondsSince(t0);

    int code = exitCodeFor(result.status);
    std::optional<Verification> verification;
    if (s.verify) {
      verification = verify(model, result);
      if (code == kExitSolved && !verification->ok) code = kExitFailure;
    }

    std::string solution_note;
    if (!s.solution_path.empty()) {
      // Only a primal feasible point is written (a dual simplex stopped at a limit has none).
      if (result.x.size() == static_cast<std::size_t>(model.numColumns()) &&
          (result.status == core::Status::Optimal || result.status == core::Status::Feasible ||
           result.status == core::Status::Unbounded)) {
        try {
          writeSolutionFile(s.solution_path, s.file, model, result);
          solution_note = fmt::format("written to {}", s.solution_path);
        } catch (const std::exception& e) {
          // The result is still printed; the run fails (exit 1) and no partial file is left.
          solution_note = fmt::format("FAILED: {}", e.what());
          std::fprintf(stderr, "discern solve: error: solution %s\n", e.what());
          code = kExitFailure;
        }
      } else {
        solution_note = fmt::format("not written: status {} has no feasible point",
                                    core::toString(result.status));
        std::fprintf(stderr, "discern solve: warning: solution %s\n", solution_note.c_str());
      }
    }

    const bool verified = verification && verification->ok;
    // The objective of a primal feasible point; none for infeasible, unbounded or stopped runs.
    const bool has_objective =
        result.status == core::Status::Optimal || result.status == core::Status::Feasible;
    if (s.json) {
      nlohmann::json j;
      j["file"] = s.file;
      j["name"] = model.name();
      j["rows"] = model.numRows();
      j["columns"] = model.numColumns();
      j["nonzeros"] = model.matrix().nonzeros();
      j["objective_constant"] = model.objectiveConstant();
      j["status"] = std::string(core::toString(result.status));
      j["objective"] = has_objective ? finiteOrNull(result.objective) : nlohmann::json(nullptr);
      j["iterations"] = result.iterations;
      j["seconds"] = seconds;
      j["read_seconds"] = read_seconds;
      j["solve_seconds"] = solve_seconds;
      j["verified"] = verified;
      j["verification"] =
          verification ? nlohmann::json(verification->summary) : nlohmann::json(nullptr);
      if (!s.solution_path.empty()) j["solution"] = solution_note;
      j["exit_code"] = code;
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::string out;
      out += fmt::format("file        {}\n", s.file);
      out += fmt::format("problem     {}: {} rows, {} columns, {} nonzeros\n",
                         model.name().empty() ? "(unnamed)" : model.name(), model.numRows(),
                         model.numColumns(), model.matrix().nonzeros());
      out += fmt::format("status      {}\n", core::toString(result.status));
      if (has_objective)
        out += fmt::format("objective   {:.15g}\n", result.objective);
      else
        out += "objective   -\n";
      out += fmt::format("iterations  {}\n", result.iterations);
      out += fmt::format("time        {:.3f} s (read {:.3f} s, solve {:.3f} s)\n", seconds,
                         read_seconds, solve_seconds);
      if (verification)
        out += fmt::format("verified    {} ({})\n", verified ? "yes" : "NO", verification->summary);
      if (!s.solution_path.empty()) out += fmt::format("solution    {}\n", solution_note);
      std::fputs(out.c_str(), stdout);
    }
    std::fflush(stdout);
    if (s.verify && verification && verification->ran && !verification->ok)
      std::fprintf(stderr, "discern solve: verification failed: %s\n",
                   verification->summary.c_str());
    return code;
  } catch (const core::InputError& e) {
    printError(s, "input_error", e.what(), kExitBadInput);
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    printError(s, "error", "out of memory", kExitFailure);
    return kExitFailure;
  } catch (const std::exception& e) {
    printError(s, "error", e.what(), kExitFailure);
    return kExitFailure;
  } catch (...) {
    printError(s, "error", "unknown internal error", kExitFailure);
    return kExitFailure;
  }
}

}  // namespace discern::apps
