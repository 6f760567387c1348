#include "python/iteration_callback.hpp"

#include <fmt/format.h>

namespace discern::python {

namespace {

const char* methodWord(lp::IterationInfo::Method m) {
  switch (m) {
    case lp::IterationInfo::Method::DualPhase1: return "dual_phase1";
    case lp::IterationInfo::Method::DualPhase2: return "dual_phase2";
    case lp::IterationInfo::Method::PrimalPhase1: return "primal_phase1";
    case lp::IterationInfo::Method::PrimalPhase2: return "primal_phase2";
  }
  return "dual_phase2";
}

}  // namespace

std::function<void(const lp::IterationInfo&)> iterationCallback(const py::object& fn, InterruptibleCall& call,
                                                                const core::Model& model) {
  const py::object* callable = &fn;
  InterruptibleCall* owner = &call;
  const double sense = model.sense() == core::ObjectiveSense::Maximize ? -1.0 : 1.0;
  return [callable, owner, sense](const lp::IterationInfo& info) {
    if (owner->flag().load(std::memory_order_relaxed)) return;  // stopping: no more calls
    lp::IterationInfo copy = info;
    copy.objective *= sense;
    py::gil_scoped_acquire gil;
    try {
      const py::object answer = (*callable)(copy);
      if (py::isinstance<py::bool_>(answer) && !answer.cast<bool>()) owner->flag().store(true);
    } catch (py::error_already_set& e) {
      owner->keepError(std::move(e));
    }
  };
}

void bindIterationInfo(py::module_& m) {
  py::class_<lp::IterationInfo>(m, "IterationInfo", R"doc(
One simplex iteration, as on_iteration receives it. method: "dual_phase1", "dual_phase2",
"primal_phase1" or "primal_phase2". entering / leaving: variables of the LP the simplex works
on, j < n a column and n + i the logical of row i (with presolve=False the model's own; leaving
is -1 for a bound flip). step: the change of the entering variable. objective: c^T x + c0 of
the current basic solution with the working costs (with perturb_costs=True they differ from c
by a relative 5e-7 or so), in the model's sense. primal_infeasibility: the sum of the bound
violations of the basic variables (of the scaled LP unless scale=False).)doc")
      .def_property_readonly("method", [](const lp::IterationInfo& i) { return methodWord(i.method); })
      .def_readonly("iteration", &lp::IterationInfo::iteration)
      .def_readonly("entering", &lp::IterationInfo::entering)
      .def_readonly("leaving", &lp::IterationInfo::leaving)
      .def_readonly("step", &lp::IterationInfo::step)
      .def_readonly("objective", &lp::IterationInfo::objective)
      .def_readonly("primal_infeasibility", &lp::IterationInfo::primal_infeasibility)
      .def("__repr__", [](const lp::IterationInfo& i) {
        return fmt::format("<discern.IterationInfo {} {}: in {} out {} step {:.6g} objective {:.10g} pinf {:.3g}>",
                           i.iteration, methodWord(i.method), i.entering, i.leaving, i.step, i.objective,
                           i.primal_infeasibility);
      });
}

}  // namespace discern::python
