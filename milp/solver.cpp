#include "milp/solver.hpp"

#include <cstdio>

#include "milp/branch_and_bound.hpp"
#include "milp/incumbent_check.hpp"
#include "milp/indicator_reformulation.hpp"

namespace discern::milp {

// A model with indicator constraints is solved in its reformulation (SOS-1 pairs or big-M
// rows; the original columns first); the point is cut back to the original columns and checked
// once more against the original model, indicators included.
Result Solver::solve(const core::Model& model) {
  if (model.indicators().empty()) {
    BranchAndBound bb(model, options_);
    return bb.run();
  }
  const IndicatorReformulation ref =
      reformulateIndicators(model, options_.indicator_big_m, options_.max_big_m);
  BranchAndBound bb(ref.model, options_);
  Result r = bb.run();
  r.indicators_native = ref.native;
  r.indicators_big_m = ref.big_m;
  if (!r.has_solution) return r;
  r.x.resize(ref.original_columns);
  IncumbentTolerances tol;
  tol.feasibility = options_.feasibility_tol;
  tol.integrality = options_.integrality_tol;
  tol.sos_zero = options_.sos_zero_tol;
  const IncumbentCheck c = checkIncumbent(model, r.x, tol);
  r.max_row_violation = std::max(c.max_row_violation, c.max_indicator_violation);
  if (!c.ok) {
    // cannot happen for an exact reformulation; claim nothing rather than a wrong point
    if (options_.verbosity > 0)
      std::fprintf(stderr, "milp: point fails the original model: %s\n", c.message.c_str());
    r.status = core::Status::NumericalTrouble;
    r.has_solution = false;
    r.x.clear();
  }
  return r;
}

Result solve(const core::Model& model, const Options& options) {
  Solver s(options);
  return s.solve(model);
}

}  // namespace discern::milp
