#include "python/solve_result.hpp"

#include <cmath>

#include <fmt/format.h>

#include "apps/exit_codes.hpp"
#include "core/status.hpp"
#include "lp/certificate_checker.hpp"
#include "milp/point_check.hpp"
#include "python/numpy_arrays.hpp"

namespace discern::python {

namespace {

py::object arrayOrNone(const std::vector<double>& v) {
  if (v.empty()) return py::none();
  return toArray(v);
}

py::object finiteOrNone(double v) {
  if (std::isfinite(v)) return py::float_(v);
  return py::none();
}

}  // namespace

const char* basisWord(lp::BasisStatus s) {
  switch (s) {
    case lp::BasisStatus::Basic: return "basic";
    case lp::BasisStatus::AtLower: return "at_lower";
    case lp::BasisStatus::AtUpper: return "at_upper";
    case lp::BasisStatus::Free: return "free";
  }
  return "free";
}

py::dict basisDict(const lp::Basis& basis) {
  py::list columns, rows;
  for (lp::BasisStatus s : basis.columns) columns.append(basisWord(s));
  for (lp::BasisStatus s : basis.rows) rows.append(basisWord(s));
  py::dict d;
  d["columns"] = columns;
  d["rows"] = rows;
  return d;
}

SolveResult resultOf(const core::Model& /*model*/, const lp::Result& r) {
  SolveResult out;
  out.status = std::string(core::toString(r.status));
  out.problem_type = "lp";
  // The objective of a primal feasible point only (as `discern solve` reports it).
  if (r.status == core::Status::Optimal || r.status == core::Status::Feasible) out.objective = py::float_(r.objective);
  out.x = arrayOrNone(r.x);
  out.row_activity = arrayOrNone(r.row_activity);
  out.duals = arrayOrNone(r.row_dual);
  out.reduced_costs = arrayOrNone(r.reduced_cost);
  if (!r.basis.empty()) out.basis = basisDict(r.basis);
  out.farkas_row = arrayOrNone(r.farkas_row);
  out.primal_ray = arrayOrNone(r.primal_ray);
  out.iterations = r.iterations;
  out.seconds = r.seconds;
  return out;
}

SolveResult resultOf(const core::Model& model, const milp::Result& r) {
  SolveResult out;
  out.status = std::string(core::toString(r.status));
  out.problem_type = "milp";
  if (r.has_solution && r.x.size() == static_cast<std::size_t>(model.numColumns())) {
    out.objective = py::float_(r.objective);
    out.x = toArray(r.x);
    std::vector<double> activity(static_cast<std::size_t>(model.numRows()), 0.0);
    model.matrix().multiplyAdd(r.x, activity);
    out.row_activity = toArray(activity);
    out.gap = finiteOrNone(r.gap);
  }
  out.bound = finiteOrNone(r.bound);
  out.nodes = py::int_(r.nodes);
  out.iterations = r.lp_iterations;
  out.seconds = r.seconds;
  return out;
}

Verification verifyLp(const core::Model& model, const lp::Result& r) {
  if (!apps::isProven(r.status))
    return {false, false, fmt::format("skipped: status {} carries no certificate", core::toString(r.status))};
  const lp::CheckReport report = lp::checkResult(model, r);
  return {true, report.ok, report.summary()};
}

Verification verifyMilp(const core::Model& model, const milp::Result& r) {
  if (r.status == core::Status::Infeasible)
    // A tree search leaves no certificate to check: the claim rests on the explored tree.
    return {false, false,
            fmt::format("skipped: an infeasible MILP has no checkable certificate (whole tree explored: {} "
                        "nodes, {} undecided)",
                        r.nodes, r.undecided_nodes)};
  if (!r.has_solution)
    return {false, false, fmt::format("skipped: status {} has no point to check", core::toString(r.status))};
  const milp::PointCheckReport report = milp::checkPoint(model, r.x, r.objective, r.bound);
  return {true, report.ok, report.summary()};
}

void setVerification(SolveResult& result, const Verification& v) {
  result.verified = py::bool_(v.ran && v.ok);
  result.verification = py::str(v.summary);
}

void bindSolveResult(py::module_& m) {
  py::class_<SolveResult>(m, "SolveResult", R"doc(
The result of discern.solve or LpSolver.solve. status is "optimal", "feasible", "infeasible",
"unbounded", "time_limit", "node_limit", "iteration_limit", "interrupted", "numerical_trouble",
...; objective is None without a feasible point. For an LP: x, row_activity, duals (y),
reduced_costs (d = c - A^T y), basis, and farkas_row / primal_ray certificates; for a MILP: x
(the verified incumbent), row_activity, bound, gap, nodes. With verify=True, verified and
verification hold the independent check.)doc")
      .def_readonly("status", &SolveResult::status)
      .def_readonly("problem_type", &SolveResult::problem_type)
      .def_readonly("objective", &SolveResult::objective)
      .def_readonly("x", &SolveResult::x)
      .def_readonly("row_activity", &SolveResult::row_activity)
      .def_readonly("duals", &SolveResult::duals)
      .def_readonly("reduced_costs", &SolveResult::reduced_costs)
      .def_readonly("basis", &SolveResult::basis)
      .def_readonly("farkas_row", &SolveResult::farkas_row)
      .def_readonly("primal_ray", &SolveResult::primal_ray)
      .def_readonly("iterations", &SolveResult::iterations)
      .def_readonly("seconds", &SolveResult::seconds)
      .def_readonly("bound", &SolveResult::bound)
      .def_readonly("gap", &SolveResult::gap)
      .def_readonly("nodes", &SolveResult::nodes)
      .def_readonly("verified", &SolveResult::verified)
      .def_readonly("verification", &SolveResult::verification)
      .def("__repr__", [](const SolveResult& r) {
        std::string s = "<discern.SolveResult " + r.problem_type + " " + r.status;
        if (!r.objective.is_none()) s += " objective=" + fmt::format("{:.15g}", r.objective.cast<double>());
        s += " iterations=" + std::to_string(r.iterations);
        if (!r.nodes.is_none()) s += " nodes=" + std::to_string(r.nodes.cast<std::int64_t>());
        if (!r.verified.is_none()) s += std::string(" verified=") + (r.verified.cast<bool>() ? "True" : "False");
        return s + ">";
      });
}

}  // namespace discern::python
