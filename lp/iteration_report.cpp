#include "lp/iteration_report.hpp"

namespace discern::lp {

void reportIteration(const Options& options, const SimplexState& state, std::int64_t iteration,
                     IterationInfo::Method method, int entering, int leaving, double step) {
  IterationInfo info;
  info.method = method;
  info.iteration = iteration;
  info.entering = entering;
  info.leaving = leaving;
  info.step = step;
  info.objective = state.objective(state.cost);
  state.maxPrimalInfeasibility(&info.primal_infeasibility);
  options.on_iteration(info);
}

}  // namespace discern::lp
