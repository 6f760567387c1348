// discern.solve: the LP or MILP of a model or a file, as `discern solve` solves it.
#include <memory>

#include "lp/solver.hpp"
#include "milp/branch_and_bound.hpp"
#include "python/bindings.hpp"
#include "python/interruptible_call.hpp"
#include "python/iteration_callback.hpp"
#include "python/model_binding.hpp"
#include "python/solve_options.hpp"
#include "python/solve_result.hpp"

namespace discern::python {

using namespace pybind11::literals;

namespace {

/// Branch and bound for a model with integer columns, SOS sets or indicators, the LP engine
/// otherwise (the rule of `discern solve`), with the GIL released and Ctrl-C honoured.
py::object solve(const py::handle& model_or_path, const py::handle& time_limit, bool verify,
                 const py::kwargs& kwargs) {
  const std::shared_ptr<const core::Model> model = modelArgument(model_or_path);
  SolveOptions o = parseSolveOptions(kwargs, "solve");
  const double limit = timeLimitOf(time_limit);
  InterruptibleCall call;
  const LogLevelScope level(o.log_level);
  SolveResult out;
  if (model->isMip()) {
    o.milp.time_limit = limit;
    o.milp.interrupt = &call.flag();
    if (!o.on_iteration.is_none()) o.milp.lp.on_iteration = iterationCallback(o.on_iteration, call, *model);
    auto work = [&] { return milp::solve(*model, o.milp); };
    const milp::Result r = call.run(work);
    out = resultOf(*model, r);
    if (verify) setVerification(out, verifyMilp(*model, r));
  } else {
    o.lp.time_limit = limit;
    o.lp.interrupt = &call.flag();
    if (!o.on_iteration.is_none()) o.lp.on_iteration = iterationCallback(o.on_iteration, call, *model);
    auto work = [&] { return lp::solve(*model, o.lp); };
    const lp::Result r = call.run(work);
    out = resultOf(*model, r);
    if (verify) setVerification(out, verifyLp(*model, r));
  }
  py::object result = py::cast(std::move(out));
  if (call.hasPendingError()) call.raisePending(result);
  return result;
}

}  // namespace

void bindSolve(py::module_& m) {
  bindSolveResult(m);
  bindIterationInfo(m);
  m.def("solve", &solve, "model"_a, "time_limit"_a = py::none(), "verify"_a = false, R"doc(
Solves a discern.Model or a model file (MPS, or CPLEX LP for .lp / .lp.gz): branch and bound
when it has integer columns, SOS sets or indicator constraints, the dual simplex otherwise.

time_limit: seconds (None: no limit). verify: check the answer independently (the certificate
checker for an LP, the point check on the original model for a MILP): result.verified,
result.verification. Options, as in `discern solve`: presolve, scale, superbasic_start,
algorithm ("dual", "primal"), pricing ("steepest-edge", "devex", "dantzig"), basis_update
("forrest-tomlin", "product-form"), feasibility, node_limit, gap, log_level; also
iteration_limit, perturb_costs and on_iteration (a callable receiving an IterationInfo after
every simplex iteration; returning False stops the solve). An unknown option raises TypeError.

The GIL is released while solving. Ctrl-C stops the solve with the best result so far and
raises KeyboardInterrupt, whose attribute result holds it (status "interrupted").)doc");
}

}  // namespace discern::python
