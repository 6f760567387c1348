#pragma once
/// \file iteration_callback.hpp
/// discern.IterationInfo and the lp::Options::on_iteration that calls a Python callable with
/// it: the teaching hook behind solve(..., on_iteration=f) and LpSolver. The callable runs on
/// the solve's worker thread under the GIL (interruptible_call.hpp). It may return False to stop
/// the solve (status "interrupted", no exception); an exception it raises stops the solve too
/// and is raised from solve() once the solve has ended.
///
/// \code
///   const py::object fn = options.on_iteration;          // held by the caller for the solve
///   if (!fn.is_none()) lp_options.on_iteration = iterationCallback(fn, call, model);
/// \endcode
#include <functional>

#include <pybind11/pybind11.h>

#include "core/model.hpp"
#include "lp/lp_options.hpp"
#include "python/interruptible_call.hpp"

namespace discern::python {

namespace py = pybind11;

/// The hook; `fn` and `call` must outlive the solve (the hook holds pointers to them, since a
/// py::object may not be copied without the GIL and lp::Options is copied inside the solver).
/// The objective it reports is turned into the model's sense (a maximisation's sign restored).
std::function<void(const lp::IterationInfo&)> iterationCallback(const py::object& fn, InterruptibleCall& call,
                                                                const core::Model& model);

/// Registers IterationInfo (method, iteration, entering, leaving, step, objective,
/// primal_infeasibility; read-only).
void bindIterationInfo(py::module_& m);

}  // namespace discern::python
