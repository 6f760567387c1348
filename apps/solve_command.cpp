#include "apps/solve_command.hpp"

#include <atomic>
#include <cctype>
#include <csignal>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <new>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli_options.hpp"
#include "apps/exit_codes.hpp"
#include "apps/json_output.hpp"
#include "apps/solution_writer.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/lp_format_reader.hpp"
#include "core/model.hpp"
#include "core/mps.hpp"
#include "core/stopwatch.hpp"
#include "lp/certificate_checker.hpp"
#include "lp/solver.hpp"
#include "milp/solver.hpp"
#include "milp/point_check.hpp"

namespace discern::apps {
namespace {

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

/// The ASCII lower case of s (CLI11 matched the choices ignoring case).
std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// MPS (free or fixed, plain or gzip'd); CPLEX LP format for names ending in .lp / .lp.gz.
core::Model readModel(const std::string& path) {
  if (endsWith(path, ".lp") || endsWith(path, ".lp.gz")) return core::readLp(path);
  return core::readMps(path);
}

/// The simplex settings of the command line (CLI11 has checked every choice), shared by the LP
/// path and a MILP's node LPs.
void applySimplexSettings(const SolveSettings& s, lp::Options& o) {
  o.presolve = !s.no_presolve;
  o.scale = !s.no_scale;
  if (s.no_superbasic_start) o.superbasic_start = lp::SuperbasicStart::Off;
  o.algorithm = lowercase(s.algorithm) == "primal" ? lp::Algorithm::Primal : lp::Algorithm::Dual;
  o.basis_update = lowercase(s.basis_update) == "product-form" ? lp::BasisUpdate::ProductForm
                                                                : lp::BasisUpdate::ForrestTomlin;
  const std::string pricing = lowercase(s.pricing);
  o.pricing = pricing == "devex"     ? lp::DualPricing::Devex
              : pricing == "dantzig" ? lp::DualPricing::Dantzig
                                     : lp::DualPricing::SteepestEdge;
}

lp::Options lpOptions(const SolveSettings& s) {
  lp::Options o;
  applySimplexSettings(s, o);
  o.time_limit = s.time_limit;
  o.interrupt = &g_interrupted;
  return o;
}

milp::Options milpOptions(const SolveSettings& s) {
  milp::Options o;
  applySimplexSettings(s, o.lp);
  o.time_limit = s.time_limit;
  if (s.node_limit >= 0) o.node_limit = s.node_limit;
  if (s.gap >= 0) o.rel_gap = s.gap;
  o.feasibility_mode = s.feasibility;
  if (s.no_superbasic_start) o.zero_start_rounding = false;
  // milp prints a progress line every few seconds (nodes, open nodes, incumbent, bound, time)
  // and each new incumbent on stderr (off with --quiet, --log-level quiet or error); info adds
  // the root's rounds, probing and heuristics, debug each branching.
  o.verbosity = core::logEnabled(core::LogLevel::Debug)  ? 3
                : core::logEnabled(core::LogLevel::Info) ? 2
                : progressEnabled()                      ? 1
                                                         : 0;
  o.interrupt = &g_interrupted;
  return o;
}

/// The outcome of the independent check (--verify), when one was asked for.
struct Verification {
  bool ran = false;  ///< false: skipped (nothing to check), the reason in summary
  bool ok = false;
  std::string summary;
};

/// An LP answer: its certificate (primal and dual feasibility and the gap, the Farkas ray, the
/// primal ray) checked by lp/certificate_checker.hpp.
Verification verifyLp(const core::Model& model, const lp::Result& r) {
  if (!isProven(r.status))
    return {false, false,
            fmt::format("skipped: status {} carries no certificate", core::toString(r.status))};
  const lp::CheckReport report = lp::checkResult(model, r);
  return {true, report.ok, report.summary()};
}

/// A MILP answer: the point against every constraint of the original model, by code that shares
/// nothing with the branch and bound (milp/point_check.hpp).
Verification verifyMilp(const core::Model& model, const milp::Result& r) {
  if (r.status == core::Status::Infeasible)
    // A tree search leaves no certificate to check: the claim rests on the explored tree.
    return {false, false,
            fmt::format("skipped: an infeasible MILP has no checkable certificate (whole tree "
                        "explored: {} nodes, {} undecided)",
                        r.nodes, r.undecided_nodes)};
  if (!r.has_solution)
    return {false, false,
            fmt::format("skipped: status {} has no point to check", core::toString(r.status))};
  const milp::PointCheckReport report = milp::checkPoint(model, r.x, r.objective, r.bound);
  return {true, report.ok, report.summary()};
}

/// What the report prints of a solve: one view over lp::Result and milp::Result.
struct SolveReport {
  const char* problem_type = "lp";
  core::Status status = core::Status::NotSolved;
  bool has_objective = false;  ///< a primal feasible point with its objective
  double objective = 0.0;
  bool has_point = false;      ///< a point to write with -o/--out
  std::span<const double> x;
  std::int64_t iterations = 0;
  const milp::Result* milp = nullptr;  ///< the tree's numbers, for a MILP
  double seconds = 0.0, read_seconds = 0.0, solve_seconds = 0.0;
  std::optional<Verification> verification;
  std::string solution_note;
  int exit_code = kExitFailure;
};

SolveReport reportOf(const lp::Result& r) {
  SolveReport rep;
  rep.status = r.status;
  // The objective of a primal feasible point; none for infeasible, unbounded or stopped runs.
  rep.has_objective = r.status == core::Status::Optimal || r.status == core::Status::Feasible;
  rep.objective = r.objective;
  // Only a primal feasible point is written (a dual simplex stopped at a limit has none).
  rep.has_point = rep.has_objective || r.status == core::Status::Unbounded;
  rep.x = r.x;
  rep.iterations = r.iterations;
  rep.exit_code = exitCodeFor(r.status);
  return rep;
}

SolveReport reportOf(const milp::Result& r, bool feasibility_mode) {
  SolveReport rep;
  rep.problem_type = "milp";
  rep.status = r.status;
  rep.has_objective = rep.has_point = r.has_solution;
  rep.objective = r.objective;
  rep.x = r.x;
  rep.iterations = r.lp_iterations;
  rep.milp = &r;
  // Proven answers are optimal, infeasible, unbounded and (in feasibility mode) feasible.
  rep.exit_code = r.status == core::Status::Feasible ? (feasibility_mode ? kExitSolved : kExitFailure)
                                                     : exitCodeFor(r.status);
  return rep;
}

nlohmann::json finiteOrNull(double v) {
  if (std::isfinite(v)) return v;
  return nullptr;
}

/// Writes -o/--out OUT when the run has a primal feasible point; returns the note printed about
/// it. A failed write leaves no partial file (temp + rename) and makes the run fail (exit 1).
std::string writeSolutionIfAny(const SolveSettings& s, const core::Model& model, SolveReport& rep) {
  if (s.solution_path.empty()) return {};
  if (!rep.has_point || rep.x.size() != static_cast<std::size_t>(model.numColumns())) {
    const std::string note = fmt::format("not written: status {} has no feasible point",
                                         core::toString(rep.status));
    warning("solve", "solution " + note);
    return note;
  }
  try {
    writeSolutionFile(s.solution_path, s.file, model, rep.status, rep.objective, rep.x);
    return fmt::format("written to {}", s.solution_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "discern solve: error: solution %s\n", core::printableText(e.what()).c_str());
    rep.exit_code = kExitFailure;
    return fmt::format("FAILED: {}", e.what());
  }
}

void printJson(const SolveSettings& s, const core::Model& model, const SolveReport& rep) {
  nlohmann::json j;
  j["file"] = s.file;
  j["name"] = model.name();
  j["problem_type"] = rep.problem_type;
  j["rows"] = model.numRows();
  j["columns"] = model.numColumns();
  j["nonzeros"] = model.matrix().nonzeros();
  j["objective_constant"] = model.objectiveConstant();
  j["status"] = std::string(core::toString(rep.status));
  j["objective"] = rep.has_objective ? finiteOrNull(rep.objective) : nlohmann::json(nullptr);
  j["iterations"] = rep.iterations;
  if (const milp::Result* r = rep.milp) {
    j["integers"] = model.numIntegers();
    j["sos_sets"] = model.sosSets().size();
    j["indicators"] = model.indicators().size();
    j["bound"] = finiteOrNull(r->bound);
    j["gap"] = r->has_solution ? finiteOrNull(r->gap) : nlohmann::json(nullptr);
    j["nodes"] = r->nodes;
    j["open_nodes"] = r->open_nodes;
    j["max_depth"] = r->max_depth;
    j["solutions_found"] = r->solutions_found;
    j["cuts_added"] = r->cuts_added;
    j["pruned"] = {{"infeasible", r->pruned_infeasible}, {"bound", r->pruned_bound},
                   {"propagation", r->pruned_propagation}, {"sos", r->pruned_sos},
                   {"feasible", r->pruned_feasible}};
    j["undecided_nodes"] = r->undecided_nodes;
  }
  j["seconds"] = rep.seconds;
  j["read_seconds"] = rep.read_seconds;
  j["solve_seconds"] = rep.solve_seconds;
  j["verified"] = rep.verification && rep.verification->ok;
  j["verification"] =
      rep.verification ? nlohmann::json(rep.verification->summary) : nlohmann::json(nullptr);
  if (!s.solution_path.empty()) j["solution"] = rep.solution_note;
  j["exit_code"] = rep.exit_code;
  std::printf("%s\n", dumpJson(j).c_str());
}

void printText(const SolveSettings& s, const core::Model& model, const SolveReport& rep) {
  const milp::Result* r = rep.milp;
  const std::string name = model.name().empty() ? "(unnamed)" : model.name();
  std::string out = fmt::format("file        {}\n", s.file);
  if (r)
    out += fmt::format("problem     {}: {} rows, {} columns ({} integer), {} SOS sets, {} nonzeros\n",
                       name, model.numRows(), model.numColumns(), model.numIntegers(),
                       model.sosSets().size(), model.matrix().nonzeros());
  else
    out += fmt::format("problem     {}: {} rows, {} columns, {} nonzeros\n", name,
                       model.numRows(), model.numColumns(), model.matrix().nonzeros());
  out += fmt::format("status      {}\n", core::toString(rep.status));
  out += rep.has_objective ? fmt::format("objective   {:.15g}\n", rep.objective) : "objective   -\n";
  if (r) {
    out += std::isfinite(r->bound) ? fmt::format("bound       {:.15g}\n", r->bound) : "bound       -\n";
    out += r->has_solution && std::isfinite(r->gap) ? fmt::format("gap         {:.3g}\n", r->gap)
                                                    : "gap         -\n";
    out += fmt::format("nodes       {} ({} open, max depth {})\n", r->nodes, r->open_nodes,
                       r->max_depth);
  }
  out += fmt::format("iterations  {}\n", rep.iterations);
  out += fmt::format("time        {:.3f} s (read {:.3f} s, solve {:.3f} s)\n", rep.seconds,
                     rep.read_seconds, rep.solve_seconds);
  if (rep.verification)
    out += fmt::format("verified    {} ({})\n", rep.verification->ok ? "yes" : "NO",
                       rep.verification->summary);
  if (!s.solution_path.empty()) out += fmt::format("solution    {}\n", rep.solution_note);
  std::fputs(out.c_str(), stdout);
}

/// Solves the model (branch and bound when it has integer columns, SOS sets or indicators; the
/// LP path otherwise), checks the answer with --verify, writes --solution, prints the report.
int solveAndReport(const SolveSettings& s, const core::Model& model, const core::Stopwatch& whole,
                   double read_seconds) {
  const core::Stopwatch solve_watch;
  lp::Result lp_result;
  milp::Result milp_result;
  {
    const SigintGuard guard;
    if (model.isMip()) {
      milp_result = milp::solve(model, milpOptions(s));
    } else {
      lp_result = lp::solve(model, lpOptions(s));
    }
  }
  const double solve_seconds = solve_watch.seconds();
  SolveReport rep = model.isMip() ? reportOf(milp_result, s.feasibility) : reportOf(lp_result);
  rep.solve_seconds = solve_seconds;
  rep.seconds = whole.seconds();
  rep.read_seconds = read_seconds;
  if (s.verify) {
    rep.verification = model.isMip() ? verifyMilp(model, milp_result) : verifyLp(model, lp_result);
    // A point or certificate that fails the check is a wrong answer whatever the status.
    if (rep.verification->ran && !rep.verification->ok) rep.exit_code = kExitFailure;
  }
  rep.solution_note = writeSolutionIfAny(s, model, rep);
  if (s.json)
    printJson(s, model, rep);
  else
    printText(s, model, rep);
  std::fflush(stdout);
  if (rep.verification && rep.verification->ran && !rep.verification->ok)
    std::fprintf(stderr, "discern solve: verification failed: %s\n",
                 core::printableText(rep.verification->summary).c_str());
  return rep.exit_code;
}

void printError(const SolveSettings& s, const std::string& status, const std::string& message,
                int code) {
  std::fprintf(stderr, "discern solve: error: %s\n", core::printableText(message).c_str());
  if (s.json) {
    nlohmann::json j{{"file", s.file},     {"status", status}, {"error", message},
                     {"objective", nullptr}, {"iterations", 0},  {"seconds", 0.0},
                     {"verified", false},  {"exit_code", code}};
    std::printf("%s\n", dumpJson(j, -1).c_str());
  }
}

}  // namespace

CLI::App* SolveCommand::attach(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "solve",
      "Solve the LP or MILP in an MPS file (.mps, .mps.gz; also CPLEX LP: .lp, .lp.gz); integer "
      "columns, SOS sets or indicator constraints in the file select branch-and-bound");
  SolveSettings& s = settings_;
  sub->add_option("FILE", s.file, "MPS file (free or fixed format; gzip'd files too)")
      ->required();
  addTimeLimitOption(*sub, s.time_limit, "Time limit of the solve in seconds (default: none)");
  sub->add_flag("--verify", s.verify,
                "Check the result with the independent certificate checker (MILP: the point "
                "against the original model: bounds, rows, integrality, every SOS and indicator "
                "constraint, objective); exit 1 if it fails");
  sub->add_flag("--json", s.json,
                "Print one JSON object (status, objective, iterations, seconds, verified, ...; "
                "MILP adds nodes, gap, bound)");
  addOutOption(*sub, s.solution_path,
               "Write the column values to this file (atomically: no partial file on error)");
  addLogOptions(*sub, s.log);
  sub->add_flag("--relax", s.relax,
                "Solve the LP relaxation: integrality, SOS sets and indicator constraints dropped "
                "(core::Model::relaxation); --verify checks its LP certificate");
  milp_options_.push_back(sub->add_flag(
      "--feasibility", s.feasibility,
      "MILP: stop at the first verified feasible point (status feasible, exit 0); "
      "infeasible only after the whole tree is explored"));
  milp_options_.push_back(
      sub->add_option("--node-limit", s.node_limit,
                      "MILP: stop after N branch-and-bound nodes (status node_limit, exit 3)")
          ->transform(integerAtLeast(0, std::numeric_limits<std::int64_t>::max())));
  milp_options_.push_back(
      sub->add_option("--gap", s.gap,
                      "MILP: stop when (incumbent - bound) <= G * max(1, |incumbent|) (default 1e-6)")
          ->check(numberAtLeast(0.0)));
  sub->add_flag("--no-presolve", s.no_presolve, "Switch the presolve off");
  sub->add_flag("--no-scale", s.no_scale, "Switch the scaling off");
  sub->add_flag("--no-superbasic-start", s.no_superbasic_start,
                "Cold starts of the dual simplex: the columns without cost start at a bound, "
                "never at 0 inside their bounds (lp/superbasic_push.hpp); for a MILP also "
                "no zero-start rounding at the root");
  sub->add_option("--algorithm", s.algorithm,
                  "Simplex method of the cold-start LP (for a MILP: its root LP): dual, or primal "
                  "(primal phase 1 on the sum of infeasibilities, then primal phase 2)")
      ->check(CLI::IsMember({"dual", "primal"}, CLI::ignore_case))
      ->capture_default_str();
  sub->add_option("--basis-update", s.basis_update,
                  "How the basis LU follows the pivots between refactorizations: forrest-tomlin "
                  "(U changed in place plus a row eta) or product-form (an eta column per pivot)")
      ->check(CLI::IsMember({"forrest-tomlin", "product-form"}, CLI::ignore_case))
      ->capture_default_str();
  sub->add_option("--pricing", s.pricing,
                  "Dual simplex pricing (CHUZR) of the LP and of a MILP's node LPs: steepest-edge "
                  "(exact weights, one more FTRAN per iteration), devex (approximate weights) or "
                  "dantzig")
      ->check(CLI::IsMember({"steepest-edge", "devex", "dantzig"}, CLI::ignore_case))
      ->capture_default_str();
  sub->footer(exitCodeHelp(
      {{kExitSolved, "solved to a proven status: optimal, infeasible, unbounded (a MILP with "
                     "--feasibility: also feasible)"},
       {kExitFailure, "--verify found a wrong answer, the solver gave no proven status, or the "
                      "solution file could not be written"},
       {kExitBadInput, "bad input: a malformed or missing file (the message names file, line, "
                       "field), or a bad command line"},
       {kExitLimit, "a time, iteration or node limit was hit, or the solve was interrupted "
                    "(SIGINT: the best result so far is reported, status interrupted)"},
       {kExitNumerical, "numerical trouble"}}));
  return sub;
}

/// Warnings for the MILP options on a model without integer columns, SOS sets or indicators.
void SolveCommand::warnUnusedOptions(const core::Model& model) const {
  if (model.isMip()) return;
  for (const CLI::Option* o : milp_options_)
    warnIfGiven(o, "solve", o->get_name() + " has no effect: " + settings_.file +
                                " is an LP (no integer columns, SOS sets or indicator constraints)");
}

int SolveCommand::run() const {
  const SolveSettings& s = settings_;
  try {
    applyLogSettings(s.log);
    const core::Stopwatch whole;
    checkInputPath(s.file);
    checkOutputPath(s.solution_path, {s.file});
    const core::Model model = s.relax ? readModel(s.file).relaxation() : readModel(s.file);
    warnUnusedOptions(model);
    return solveAndReport(s, model, whole, whole.seconds());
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
