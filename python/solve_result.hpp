#pragma once
/// \file solve_result.hpp
/// discern.SolveResult: what discern.solve and LpSolver.solve return, one view over lp::Result
/// and milp::Result with numpy arrays, and the independent check of `verify=True`
/// (lp/certificate_checker.hpp for an LP, milp/point_check.hpp for a MILP), as `discern solve
/// --verify` runs it.
///
/// \code
///   lp::Result r = lp::solve(model, options);
///   SolveResult out = resultOf(model, r);
///   if (verify) setVerification(out, verifyLp(model, r));
/// \endcode
#include <cstdint>
#include <string>

#include <pybind11/pybind11.h>

#include "core/model.hpp"
#include "lp/lp_result.hpp"
#include "milp/milp_result.hpp"

namespace discern::python {

namespace py = pybind11;

struct SolveResult {
  std::string status;        ///< core::toString(Status): "optimal", "infeasible", ...
  std::string problem_type;  ///< "lp" or "milp"
  py::object objective = py::none();  ///< c^T x + c0 of a feasible point (optimal or feasible), else None
  py::object x = py::none();             ///< column values (MILP: the verified incumbent)
  py::object row_activity = py::none();  ///< A x
  py::object duals = py::none();         ///< LP: row duals y (c = A^T y + d, lp_result.hpp)
  py::object reduced_costs = py::none(); ///< LP: d = c - A^T y
  py::object basis = py::none();         ///< LP: {"columns": [...], "rows": [...]} of status words
  py::object farkas_row = py::none();    ///< LP, infeasible: the Farkas certificate
  py::object primal_ray = py::none();    ///< LP, unbounded: the ray
  std::int64_t iterations = 0;           ///< simplex iterations (MILP: of the whole tree)
  double seconds = 0.0;
  py::object bound = py::none();  ///< MILP: the dual bound
  py::object gap = py::none();    ///< MILP: |objective - bound| / max(1, |objective|)
  py::object nodes = py::none();  ///< MILP: branch-and-bound nodes
  py::object verified = py::none();      ///< with verify=True: the check ran and passed
  py::object verification = py::none();  ///< with verify=True: the checker's summary
};

/// The outcome of the independent check.
struct Verification {
  bool ran = false;  ///< false: nothing to check (the reason in summary)
  bool ok = false;
  std::string summary;
};

SolveResult resultOf(const core::Model& model, const lp::Result& r);
SolveResult resultOf(const core::Model& model, const milp::Result& r);
Verification verifyLp(const core::Model& model, const lp::Result& r);
Verification verifyMilp(const core::Model& model, const milp::Result& r);
void setVerification(SolveResult& result, const Verification& v);

/// "basic", "at_lower", "at_upper", "free".
const char* basisWord(lp::BasisStatus s);
/// {"columns": [...], "rows": [...]} of basisWord.
py::dict basisDict(const lp::Basis& basis);

/// Registers SolveResult (its fields read-only, a repr).
void bindSolveResult(py::module_& m);

}  // namespace discern::python
