#pragma once
/// \file bindings.hpp
/// The parts of the `discern._discern` extension module, one function per part; module.cpp
/// calls them in order (errors first: every later part raises discern.InputError).
///
/// \code
///   PYBIND11_MODULE(_discern, m) {
///     discern::python::bindErrors(m);
///     discern::python::bindModel(m);
///     ...
///   }
/// \endcode
#include <pybind11/pybind11.h>

namespace discern::python {

namespace py = pybind11;

void bindErrors(py::module_& m);          ///< InputError (errors.cpp)
void bindModel(py::module_& m);           ///< Model, read_model (model_binding.cpp)
void bindSolve(py::module_& m);           ///< solve, SolveResult (solve_binding.cpp)
void bindLpSolver(py::module_& m);        ///< LpSolver: warm starts, basis, B^-1 rows (lp_solver_binding.cpp)
void bindAbstraction(py::module_& m);     ///< abstract, Abstraction, load_abstraction (abstraction_binding.cpp)
void bindInclusionModel(py::module_& m);  ///< InclusionModel and its JSON (inclusion_model_binding.cpp)
void bindDiscrimination(py::module_& m);  ///< detect, detect_all, invalidate (discrimination_binding.cpp)
void bindIntent(py::module_& m);          ///< the intent pipeline (intent_binding.cpp)

}  // namespace discern::python
