#pragma once
/// \file solve_options.hpp
/// The keyword options of discern.solve and discern.LpSolver: the options of `discern solve`
/// (docs/cli.md) under their Python names, into lp::Options and milp::Options.
///
///   presolve=True, scale=True            --no-presolve, --no-scale
///   superbasic_start=True                --no-superbasic-start (also "auto", "off", "always")
///   algorithm="dual" | "primal"          --algorithm
///   pricing="steepest-edge" | "devex" | "dantzig"            --pricing
///   basis_update="forrest-tomlin" | "product-form"           --basis-update
///   feasibility=False, node_limit=None, gap=None             MILP: --feasibility, --node-limit, --gap
///   log_level="warning"                  --log-level (quiet, error, warning, info, debug or 0-4)
///   iteration_limit=None, perturb_costs=True                 lp::Options (no command-line flag)
///   on_iteration=None                    a callable receiving an IterationInfo (lp::Options::on_iteration)
///
/// An unknown keyword raises TypeError naming it; a bad value raises discern.InputError naming
/// the option. Words are matched ignoring case, as on the command line.
///
/// \code
///   SolveOptions o = parseSolveOptions(kwargs, "solve");
///   o.lp.time_limit = timeLimitOf(time_limit);
/// \endcode
#include <string>

#include <pybind11/pybind11.h>

#include "core/log.hpp"
#include "lp/lp_options.hpp"
#include "milp/milp_options.hpp"

namespace discern::python {

namespace py = pybind11;

struct SolveOptions {
  lp::Options lp;      ///< of an LP solve
  milp::Options milp;  ///< of a MILP solve (its lp member: the node LPs)
  core::LogLevel log_level = core::LogLevel::Warning;
  py::object on_iteration = py::none();  ///< a callable, or None
};

/// The options of `kwargs`; `function` names the caller in the TypeError of an unknown keyword.
SolveOptions parseSolveOptions(const py::kwargs& kwargs, const std::string& function);

/// None: no limit (+infinity); otherwise seconds >= 0 (inf allowed). Raises InputError
/// naming `field` for a negative or NaN value, as the command line does.
double timeLimitOf(const py::handle& seconds, const std::string& field = "time_limit");

/// Sets the global log level for its lifetime (core/log.hpp), then restores the previous one.
class LogLevelScope {
 public:
  explicit LogLevelScope(core::LogLevel level) : previous_(core::logLevel()) { core::setLogLevel(level); }
  ~LogLevelScope() { core::setLogLevel(previous_); }
  LogLevelScope(const LogLevelScope&) = delete;
  LogLevelScope& operator=(const LogLevelScope&) = delete;

 private:
  core::LogLevel previous_;
};

}  // namespace discern::python
