#include "python/solve_options.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <vector>

#include "core/error.hpp"
#include "core/model.hpp"

namespace discern::python {

namespace {

std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool boolOf(const py::handle& v, const std::string& field) {
  try {
    return v.cast<bool>();
  } catch (const py::cast_error&) {
    throw core::InputError({}, 0, field, "expected True or False, got " + std::string(py::repr(v)));
  }
}

/// One of `choices` (ignoring case): returns its index.
int choiceOf(const py::handle& v, const std::string& field, std::initializer_list<const char*> choices) {
  const std::string given = lowercase(py::str(v).cast<std::string>());
  int k = 0;
  std::string list;
  for (const char* c : choices) {
    if (given == c) return k;
    list += std::string(k ? ", " : "") + c;
    ++k;
  }
  throw core::InputError({}, 0, field, "expected one of " + list + ", got '" + given + "'");
}

std::int64_t countOf(const py::handle& v, const std::string& field) {
  if (v.is_none()) return std::numeric_limits<std::int64_t>::max();
  try {
    const auto n = v.cast<std::int64_t>();
    if (n >= 0) return n;
  } catch (const py::cast_error&) {
  }
  throw core::InputError({}, 0, field, "expected a nonnegative integer or None, got " + std::string(py::repr(v)));
}

double gapOf(const py::handle& v) {
  double g = std::numeric_limits<double>::quiet_NaN();
  try {
    g = v.cast<double>();
  } catch (const py::cast_error&) {
  }
  if (!(g >= 0)) throw core::InputError({}, 0, "gap", "expected a relative gap >= 0 or None, got " + std::string(py::repr(v)));
  return g;
}

core::LogLevel logLevelOf(const py::handle& v) {
  static const std::map<std::string, core::LogLevel> levels{
      {"quiet", core::LogLevel::Quiet}, {"error", core::LogLevel::Error}, {"warning", core::LogLevel::Warning},
      {"info", core::LogLevel::Info},   {"debug", core::LogLevel::Debug}, {"0", core::LogLevel::Quiet},
      {"1", core::LogLevel::Error},     {"2", core::LogLevel::Warning},   {"3", core::LogLevel::Info},
      {"4", core::LogLevel::Debug}};
  const auto it = levels.find(lowercase(py::str(v).cast<std::string>()));
  if (it == levels.end())
    throw core::InputError({}, 0, "log_level",
                           "expected quiet, error, warning, info, debug or 0-4, got " + std::string(py::repr(v)));
  return it->second;
}

/// The simplex settings shared by an LP and a MILP's node LPs (as `discern solve` applies them).
using SimplexSetter = std::function<void(lp::Options&)>;

}  // namespace

double timeLimitOf(const py::handle& seconds, const std::string& field) {
  if (seconds.is_none()) return core::kInf;
  double s = std::numeric_limits<double>::quiet_NaN();
  try {
    s = seconds.cast<double>();
  } catch (const py::cast_error&) {
  }
  if (std::isnan(s) || s < 0)
    throw core::InputError({}, 0, field, "expected seconds >= 0 or None (no limit), got " + std::string(py::repr(seconds)));
  return s;
}

SolveOptions parseSolveOptions(const py::kwargs& kwargs, const std::string& function) {
  SolveOptions o;
  std::vector<SimplexSetter> simplex;  // applied to o.lp and o.milp.lp at the end
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first).cast<std::string>();
    const py::handle v = item.second;
    if (key == "presolve") {
      const bool on = boolOf(v, key);
      simplex.push_back([on](lp::Options& l) { l.presolve = on; });
    } else if (key == "scale") {
      const bool on = boolOf(v, key);
      simplex.push_back([on](lp::Options& l) { l.scale = on; });
    } else if (key == "superbasic_start") {
      const int k = py::isinstance<py::bool_>(v) ? (boolOf(v, key) ? 0 : 1) : choiceOf(v, key, {"auto", "off", "always"});
      const auto start = k == 0 ? lp::SuperbasicStart::Auto : k == 1 ? lp::SuperbasicStart::Off : lp::SuperbasicStart::Always;
      simplex.push_back([start](lp::Options& l) { l.superbasic_start = start; });
      if (start == lp::SuperbasicStart::Off) o.milp.zero_start_rounding = false;  // as --no-superbasic-start
    } else if (key == "algorithm") {
      const auto a = choiceOf(v, key, {"dual", "primal"}) == 0 ? lp::Algorithm::Dual : lp::Algorithm::Primal;
      simplex.push_back([a](lp::Options& l) { l.algorithm = a; });
    } else if (key == "pricing") {
      const int k = choiceOf(v, key, {"steepest-edge", "devex", "dantzig"});
      const auto p = k == 0 ? lp::DualPricing::SteepestEdge : k == 1 ? lp::DualPricing::Devex : lp::DualPricing::Dantzig;
      simplex.push_back([p](lp::Options& l) { l.pricing = p; });
    } else if (key == "basis_update") {
      const auto u = choiceOf(v, key, {"forrest-tomlin", "product-form"}) == 0 ? lp::BasisUpdate::ForrestTomlin
                                                                                : lp::BasisUpdate::ProductForm;
      simplex.push_back([u](lp::Options& l) { l.basis_update = u; });
    } else if (key == "perturb_costs") {
      const bool on = boolOf(v, key);
      simplex.push_back([on](lp::Options& l) { l.perturb_costs = on; });
    } else if (key == "iteration_limit") {
      o.lp.iteration_limit = countOf(v, key);
    } else if (key == "feasibility") {
      o.milp.feasibility_mode = boolOf(v, key);
    } else if (key == "node_limit") {
      o.milp.node_limit = countOf(v, key);
    } else if (key == "gap") {
      if (!v.is_none()) o.milp.rel_gap = gapOf(v);
    } else if (key == "log_level") {
      o.log_level = logLevelOf(v);
    } else if (key == "on_iteration") {
      if (!v.is_none() && !PyCallable_Check(v.ptr())) throw core::InputError({}, 0, key, "expected a callable or None");
      o.on_iteration = py::reinterpret_borrow<py::object>(v);
    } else {
      throw py::type_error(function + "() got an unexpected keyword argument '" + key + "'");
    }
  }
  for (const SimplexSetter& set : simplex) {
    set(o.lp);
    set(o.milp.lp);
  }
  // The MILP's progress lines (every few seconds, and each new incumbent) on stderr, as in
  // `discern solve`: off at log levels below warning.
  o.milp.verbosity = static_cast<int>(o.log_level) >= static_cast<int>(core::LogLevel::Warning) ? 1 : 0;
  return o;
}

}  // namespace discern::python
