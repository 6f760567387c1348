#include "apps/solve_command.hpp"

#include <atomic>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <cstdint>
#include <map>
#include <new>
#include <numeric>
#include <vector>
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
#include "milp/solver.hpp"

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

// ---- SIGINT during a solve -------------------------------------------------------------------
// The handler only stores to a lock-free atomic (the one thing a signal handler may do safely);
// lp::Options::interrupt / milp::Options::interrupt point at it, so the solver stops at its next
// check with Status::Interrupted and the best result so far (exit 3, like a limit). Output files
// are written after the solve, through a temporary file renamed when complete.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void onSigint(int) { g_interrupted.store(true, std::memory_order_relaxed); }

/// Installs the SIGINT handler for the duration of a solve and restores the previous one. The
/// handler is reset to the default after the first signal (SA_RESETHAND): a second Ctrl-C ends
/// the program at once, still without a partial output file (only the temporary one may stay).
class SigintGuard {
 public:
  SigintGuard() {
    g_interrupted.store(false);
    struct sigaction action {};
    action.sa_handler = onSigint;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    installed_ = sigaction(SIGINT, &action, &previous_) == 0;
  }
  ~SigintGuard() {
    if (installed_) sigaction(SIGINT, &previous_, nullptr);
  }
  SigintGuard(const SigintGuard&) = delete;
  SigintGuard& operator=(const SigintGuard&) = delete;

 private:
  struct sigaction previous_ {};
  bool installed_ = false;
};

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

/// The ASCII lower case of s (CLI11 matched the choices ignoring case).
std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// "primal" (any case; CLI11 has checked it is dual or primal) or the dual simplex.
lp::Algorithm lpAlgorithm(const std::string& choice) {
  const std::string name = lowercase(choice);
  return name == "primal" ? lp::Algorithm::Primal : lp::Algorithm::Dual;
}

lp::BasisUpdate lpBasisUpdate(const std::string& choice) {
  const std::string name = lowercase(choice);
  return name == "product-form" ? lp::BasisUpdate::ProductForm : lp::BasisUpdate::ForrestTomlin;
}

lp::DualPricing lpPricing(const std::string& choice) {
  const std::string name = lowercase(choice);
  if (name == "devex") return lp::DualPricing::Devex;
  if (name == "dantzig") return lp::DualPricing::Dantzig;
  return lp::DualPricing::SteepestEdge;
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

/// The exit code of a MILP solve (before verification): proven answers are optimal, feasible
/// (in feasibility mode), infeasible and unbounded; limits 3; numerical trouble 4; else 1.
int milpExitCodeFor(core::Status s, bool feasibility_mode) {
  if (s == core::Status::Feasible) return feasibility_mode ? kExitSolved : kExitFailure;
  return exitCodeFor(s);
}

/// An independent check of a MILP answer against the original model (it shares no code with
/// milp/): the reported point within every column bound and row (A x recomputed here), integer
/// columns integral, every SOS-1 / SOS-2 set satisfied, the reported objective equal to c^T x +
/// c0, and the reported bound on the right side of the objective.
Verification verifyMilp(const core::Model& model, const milp::Result& r) {
  Verification v;
  if (r.status == core::Status::Infeasible) {
    // A tree search leaves no certificate to check: the claim rests on the explored tree.
    v.summary = fmt::format(
        "skipped: an infeasible MILP has no checkable certificate (whole tree explored: {} nodes, "
        "{} undecided)",
        r.nodes, r.undecided_nodes);
    return v;
  }
  if (!r.has_solution) {
    v.summary = fmt::format("skipped: status {} has no point to check", core::toString(r.status));
    return v;
  }
  v.ran = true;
  const int n = model.numColumns();
  const int m = model.numRows();
  if (r.x.size() != static_cast<std::size_t>(n)) {
    v.summary = fmt::format("the point has {} values for {} columns", r.x.size(), n);
    return v;
  }
  constexpr double kFeasTol = 1e-6;  // violation / (1 + |bound|)
  constexpr double kIntTol = 1e-6;
  constexpr double kSosZero = 1e-9;
  constexpr double kObjTol = 1e-6;  // relative to max(1, |objective|)
  const auto& names = model.columnNames();
  std::vector<std::string> failures;
  double worst_bound = 0.0, worst_row = 0.0, worst_int = 0.0;

  for (int j = 0; j < n; ++j) {
    const double x = r.x[j];
    if (!std::isfinite(x)) {
      failures.push_back(fmt::format("column {} is not finite", names[j]));
      continue;
    }
    const double lo = model.colLower()[j], up = model.colUpper()[j];
    double viol = 0.0;
    if (x < lo) viol = (lo - x) / (1.0 + std::abs(lo));
    if (x > up) viol = std::max(viol, (x - up) / (1.0 + std::abs(up)));
    worst_bound = std::max(worst_bound, viol);
    if (viol > kFeasTol)
      failures.push_back(fmt::format("column {} = {:.12g} outside [{:.12g}, {:.12g}]", names[j], x,
                                     lo, up));
    if (model.types()[j] == core::VarType::Integer) {
      const double f = std::abs(x - std::round(x));
      worst_int = std::max(worst_int, f);
      if (f > kIntTol)
        failures.push_back(fmt::format("integer column {} = {:.12g} is fractional", names[j], x));
    }
  }

  const core::SparseMatrix& a = model.matrix();
  std::vector<double> act(static_cast<std::size_t>(m), 0.0);
  for (int j = 0; j < n; ++j)
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) act[a.index[k]] += a.value[k] * r.x[j];
  for (int i = 0; i < m; ++i) {
    const double lo = model.rowLower()[i], up = model.rowUpper()[i];
    double viol = 0.0;
    if (act[i] < lo) viol = (lo - act[i]) / (1.0 + std::abs(lo));
    if (act[i] > up) viol = std::max(viol, (act[i] - up) / (1.0 + std::abs(up)));
    worst_row = std::max(worst_row, viol);
    if (viol > kFeasTol)
      failures.push_back(fmt::format("row {}: activity {:.12g} outside [{:.12g}, {:.12g}]",
                                     model.rowNames()[i], act[i], lo, up));
  }

  for (const core::SosSet& set : model.sosSets()) {
    std::vector<std::size_t> order(set.columns.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t p, std::size_t q) { return set.weights[p] < set.weights[q]; });
    std::vector<std::size_t> nonzero;  // positions in weight order
    for (std::size_t p = 0; p < order.size(); ++p)
      if (std::abs(r.x[set.columns[order[p]]]) > kSosZero) nonzero.push_back(p);
    const bool ok = set.type == core::SosType::One
                        ? nonzero.size() <= 1
                        : nonzero.size() <= 1 || (nonzero.size() == 2 && nonzero[1] == nonzero[0] + 1);
    if (!ok)
      failures.push_back(fmt::format("SOS-{} set {}: {} nonzero members{}",
                                     set.type == core::SosType::One ? 1 : 2, set.name,
                                     nonzero.size(),
                                     set.type == core::SosType::Two && nonzero.size() == 2
                                         ? " (not adjacent)"
                                         : ""));
  }

  double obj = model.objectiveConstant();
  for (int j = 0; j < n; ++j) obj += model.cost()[j] * r.x[j];
  const double scale = std::max(1.0, std::abs(obj));
  if (!(std::abs(obj - r.objective) <= kObjTol * scale))
    failures.push_back(
        fmt::format("reported objective {:.12g}, but c^T x + c0 = {:.12g}", r.objective, obj));
  if (std::isfinite(r.bound)) {
    const double better = model.sense() == core::ObjectiveSense::Minimize ? r.bound - obj
                                                                          : obj - r.bound;
    if (better > kObjTol * scale)
      failures.push_back(fmt::format(
          "bound {:.12g} is on the wrong side of the objective {:.12g} (not a valid dual bound)",
          r.bound, obj));
  }

  v.ok = failures.empty();
  if (v.ok) {
    v.summary = fmt::format(
        "point checked on the original model: max bound violation {:.2e}, row {:.2e}, "
        "integrality {:.2e}, {} SOS sets hold, objective {:.12g}",
        worst_bound, worst_row, worst_int, model.sosSets().size(), obj);
  } else {
    v.summary = failures.front();
    if (failures.size() > 1) v.summary += fmt::format(" (and {} more)", failures.size() - 1);
  }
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

/// `discern solve` on a model with integer columns or SOS sets: branch-and-bound (milp/).
/// Wall-clock seconds of a run: whole, reading, solving.
struct RunTimes {
  double whole, read, solve;
};

// The keys every --json report ends with (LP and MILP alike), then the report itself.
void printJsonReport(nlohmann::json& j, const SolveSettings& s, const RunTimes& t,
                     const std::optional<Verification>& verification,
                     const std::string& solution_note, int code) {
  j["seconds"] = t.whole;
  j["read_seconds"] = t.read;
  j["solve_seconds"] = t.solve;
  j["verified"] = verification && verification->ok;
  j["verification"] =
      verification ? nlohmann::json(verification->summary) : nlohmann::json(nullptr);
  if (!s.solution_path.empty()) j["solution"] = solution_note;
  j["exit_code"] = code;
  std::printf("%s\n", j.dump(2).c_str());
}

// Writes --solution OUT when the run has a primal feasible point; returns the note printed about
// it. A failed write leaves no partial file (temp + rename) and makes the run fail (exit 1).
std::string writeSolutionIfAny(const SolveSettings& s, const core::Model& model,
                               const lp::Result& result, bool has_point, int& code) {
  if (s.solution_path.empty()) return {};
  if (!has_point || result.x.size() != static_cast<std::size_t>(model.numColumns())) {
    const std::string note = fmt::format("not written: status {} has no feasible point",
                                         core::toString(result.status));
    std::fprintf(stderr, "discern solve: warning: solution %s\n", note.c_str());
    return note;
  }
  try {
    writeSolutionFile(s.solution_path, s.file, model, result);
    return fmt::format("written to {}", s.solution_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "discern solve: error: solution %s\n", e.what());
    code = kExitFailure;
    return fmt::format("FAILED: {}", e.what());
  }
}

int runMilp(const SolveSettings& s, const core::Model& model, Clock::time_point t0,
            double read_seconds) {
  milp::Options options;
  if (s.time_limit >= 0) options.time_limit = s.time_limit;
  if (s.node_limit >= 0) options.node_limit = s.node_limit;
  if (s.gap >= 0) options.rel_gap = s.gap;
  options.feasibility_mode = s.feasibility;
  options.lp.presolve = !s.no_presolve;
  options.lp.scale = !s.no_scale;
  if (s.no_superbasic_start) {
    options.lp.superbasic_start = lp::SuperbasicStart::Off;
    options.zero_start_rounding = false;
  }
  options.lp.algorithm = lpAlgorithm(s.algorithm);
  options.lp.basis_update = lpBasisUpdate(s.basis_update);
  options.lp.pricing = lpPricing(s.pricing);
  // milp prints a progress line every few seconds (nodes, open nodes, incumbent, bound, time)
  // and each new incumbent on stderr (off with --log-level quiet or error); info adds the
  // root's rounds, probing and heuristics, debug each branching.
  options.verbosity = core::logEnabled(core::LogLevel::Debug)     ? 3
                      : core::logEnabled(core::LogLevel::Info)    ? 2
                      : core::logEnabled(core::LogLevel::Warning) ? 1
                                                                  : 0;
  options.interrupt = &g_interrupted;

  const auto t1 = Clock::now();
  const milp::Result result = [&] {
    const SigintGuard guard;
    return milp::solve(model, options);
  }();
  const double solve_seconds = secondsSince(t1);
  const double seconds = secondsSince(t0);

  int code = milpExitCodeFor(result.status, s.feasibility);
  std::optional<Verification> verification;
  if (s.verify) {
    verification = verifyMilp(model, result);
    // A point that fails the check is a wrong answer whatever the status (a limit included).
    if (verification->ran && !verification->ok) code = kExitFailure;
  }

  std::string solution_note;
  {
    lp::Result as_lp;
    as_lp.status = result.status;
    as_lp.objective = result.objective;
    as_lp.x = result.x;
    solution_note = writeSolutionIfAny(s, model, as_lp, result.has_solution, code);
  }

  const bool verified = verification && verification->ok;
  if (s.json) {
    nlohmann::json j;
    j["file"] = s.file;
    j["name"] = model.name();
    j["problem_type"] = "milp";
    j["rows"] = model.numRows();
    j["columns"] = model.numColumns();
    j["integers"] = model.numIntegers();
    j["sos_sets"] = model.sosSets().size();
    j["indicators"] = model.indicators().size();
    j["nonzeros"] = model.matrix().nonzeros();
    j["objective_constant"] = model.objectiveConstant();
    j["status"] = std::string(core::toString(result.status));
    j["objective"] = result.has_solution ? finiteOrNull(result.objective) : nlohmann::json(nullptr);
    j["bound"] = finiteOrNull(result.bound);
    j["gap"] = result.has_solution ? finiteOrNull(result.gap) : nlohmann::json(nullptr);
    j["nodes"] = result.nodes;
    j["open_nodes"] = result.open_nodes;
    j["max_depth"] = result.max_depth;
    j["iterations"] = result.lp_iterations;
    j["solutions_found"] = result.solutions_found;
    j["cuts_added"] = result.cuts_added;
    j["pruned"] = {{"infeasible", result.pruned_infeasible}, {"bound", result.pruned_bound},
                   {"propagation", result.pruned_propagation}, {"sos", result.pruned_sos},
                   {"feasible", result.pruned_feasible}};
    j["undecided_nodes"] = result.undecided_nodes;
    printJsonReport(j, s, {seconds, read_seconds, solve_seconds}, verification, solution_note,
                    code);
  } else {
    std::string out;
    out += fmt::format("file        {}\n", s.file);
    out += fmt::format("problem     {}: {} rows, {} columns ({} integer), {} SOS sets, {} nonzeros\n",
                       model.name().empty() ? "(unnamed)" : model.name(), model.numRows(),
                       model.numColumns(), model.numIntegers(), model.sosSets().size(),
                       model.matrix().nonzeros());
    out += fmt::format("status      {}\n", core::toString(result.status));
    if (result.has_solution)
      out += fmt::format("objective   {:.15g}\n", result.objective);
    else
      out += "objective   -\n";
    if (std::isfinite(result.bound))
      out += fmt::format("bound       {:.15g}\n", result.bound);
    else
      out += "bound       -\n";
    if (result.has_solution && std::isfinite(result.gap))
      out += fmt::format("gap         {:.3g}\n", result.gap);
    else
      out += "gap         -\n";
    out += fmt::format("nodes       {} ({} open, max depth {})\n", result.nodes, result.open_nodes,
                       result.max_depth);
    out += fmt::format("iterations  {}\n", result.lp_iterations);
    out += fmt::format("time        {:.3f} s (read {:.3f} s, solve {:.3f} s)\n", seconds,
                       read_seconds, solve_seconds);
    if (verification)
      out += fmt::format("verified    {} ({})\n", verified ? "yes" : "NO", verification->summary);
    if (!s.solution_path.empty()) out += fmt::format("solution    {}\n", solution_note);
    std::fputs(out.c_str(), stdout);
  }
  std::fflush(stdout);
  if (verification && verification->ran && !verification->ok)
    std::fprintf(stderr, "discern solve: verification failed: %s\n",
                 verification->summary.c_str());
  return code;
}

}  // namespace

CLI::App* SolveCommand::attach(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "solve",
      "Solve the LP or MILP in an MPS file (.mps, .mps.gz; also CPLEX LP: .lp, .lp.gz); integer "
      "columns or SOS sets in the file select branch-and-bound");
  sub->add_option("FILE", settings_.file, "MPS file (free or fixed format; gzip'd files too)")
      ->required();
  sub->add_option("--time-limit", settings_.time_limit, "Time limit of the solve in seconds")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--verify", settings_.verify,
                "Check the result with the independent certificate checker (MILP: the point "
                "against the original model: bounds, rows, integrality, every SOS, objective); "
                "exit 1 if it fails");
  sub->add_flag("--json", settings_.json,
                "Print one JSON object (status, objective, iterations, seconds, verified, ...; "
                "MILP adds nodes, gap, bound)");
  sub->add_flag("--feasibility", settings_.feasibility,
                "MILP: stop at the first verified feasible point (status feasible, exit 0); "
                "infeasible only after the whole tree is explored");
  sub->add_option("--node-limit", settings_.node_limit,
                  "MILP: stop after N branch-and-bound nodes (status node_limit, exit 3)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--gap", settings_.gap,
                  "MILP: stop when (incumbent - bound) <= G * max(1, |incumbent|) (default 1e-6)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--solution", settings_.solution_path,
                  "Write the column values to this file (atomically: no partial file on error)");
  sub->add_option("--log-level", settings_.log_level,
                  "quiet, error, warning, info or debug (or 0-4); logs go to stderr")
      ->check(CLI::IsMember(logLevels(), CLI::ignore_case))
      ->capture_default_str();
  sub->add_flag("--no-presolve", settings_.no_presolve, "Switch the presolve off");
  sub->add_flag("--no-scale", settings_.no_scale, "Switch the scaling off");
  sub->add_flag("--no-superbasic-start", settings_.no_superbasic_start,
                "Cold starts of the dual simplex: the columns without cost start at a bound, "
                "never at 0 inside their bounds (lp/superbasic_push.hpp); for a MILP also "
                "no zero-start rounding at the root");
  sub->add_option("--algorithm", settings_.algorithm,
                  "Simplex method of the cold-start LP (for a MILP: its root LP): dual, or primal "
                  "(primal phase 1 on the sum of infeasibilities, then primal phase 2)")
      ->check(CLI::IsMember({"dual", "primal"}, CLI::ignore_case))
      ->capture_default_str();
  sub->add_option("--basis-update", settings_.basis_update,
                  "How the basis LU follows the pivots between refactorizations: forrest-tomlin "
                  "(U changed in place plus a row eta) or product-form (an eta column per pivot)")
      ->check(CLI::IsMember({"forrest-tomlin", "product-form"}, CLI::ignore_case))
      ->capture_default_str();
  sub->add_option("--pricing", settings_.pricing,
                  "Dual simplex pricing (CHUZR) of the LP and of a MILP's node LPs: steepest-edge "
                  "(exact weights, one more FTRAN per iteration), devex (approximate weights) or "
                  "dantzig")
      ->check(CLI::IsMember({"steepest-edge", "devex", "dantzig"}, CLI::ignore_case))
      ->capture_default_str();
  sub->footer(std::string(kExitCodeHelp));
  return sub;
}

int SolveCommand::run() const {
  const SolveSettings& s = settings_;
  try {
    core::setLogLevel(logLevels().at(lowercase(s.log_level)));

    const auto t0 = Clock::now();
    checkInputPath(s.file);
    const core::Model model = readModel(s.file);
    const double read_seconds = secondsSince(t0);

    // Integer columns or SOS sets: branch-and-bound; otherwise the LP path.
    if (model.isMip()) return runMilp(s, model, t0, read_seconds);

    lp::Options options;
    if (s.time_limit >= 0) options.time_limit = s.time_limit;
    options.presolve = !s.no_presolve;
    options.scale = !s.no_scale;
    if (s.no_superbasic_start) options.superbasic_start = lp::SuperbasicStart::Off;
    options.algorithm = lpAlgorithm(s.algorithm);
    options.basis_update = lpBasisUpdate(s.basis_update);
    options.pricing = lpPricing(s.pricing);
    options.interrupt = &g_interrupted;

    const auto t1 = Clock::now();
    const lp::Result result = [&] {
      const SigintGuard guard;
      return lp::solve(model, options);
    }();
    const double solve_seconds = secondsSince(t1);
    const double seconds = secondsSince(t0);

    int code = exitCodeFor(result.status);
    std::optional<Verification> verification;
    if (s.verify) {
      verification = verify(model, result);
      if (code == kExitSolved && !verification->ok) code = kExitFailure;
    }

    std::string solution_note;
    // Only a primal feasible point is written (a dual simplex stopped at a limit has none).
    solution_note = writeSolutionIfAny(
        s, model, result,
        result.status == core::Status::Optimal || result.status == core::Status::Feasible ||
            result.status == core::Status::Unbounded,
        code);

    const bool verified = verification && verification->ok;
    // The objective of a primal feasible point; none for infeasible, unbounded or stopped runs.
    const bool has_objective =
        result.status == core::Status::Optimal || result.status == core::Status::Feasible;
    if (s.json) {
      nlohmann::json j;
      j["file"] = s.file;
      j["name"] = model.name();
      j["problem_type"] = "lp";
      j["rows"] = model.numRows();
      j["columns"] = model.numColumns();
      j["nonzeros"] = model.matrix().nonzeros();
      j["objective_constant"] = model.objectiveConstant();
      j["status"] = std::string(core::toString(result.status));
      j["objective"] = has_objective ? finiteOrNull(result.objective) : nlohmann::json(nullptr);
      j["iterations"] = result.iterations;
      printJsonReport(j, s, {seconds, read_seconds, solve_seconds}, verification, solution_note,
                      code);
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
