#include "milp/final_lp_polish.hpp"

#include <cmath>

#include "lp/solver.hpp"

namespace discern::milp {

std::optional<std::vector<double>> finalLpPolish(const core::Model& model,
                                                 const std::vector<double>& x,
                                                 double sos_zero_tol, double time_limit) {
  if (time_limit <= 0.0) return std::nullopt;
  core::Model fixed = model;
  bool continuous_left = false;
  for (int j = 0; j < model.numColumns(); ++j) {
    if (model.types()[j] == core::VarType::Integer) {
      const double v = std::round(x[j]);
      fixed.setColumnBounds(j, v, v);
    } else {
      continuous_left = true;
    }
  }
  if (!continuous_left) return std::nullopt;  // nothing to re-solve
  for (const core::SosSet& s : model.sosSets()) {
    for (const int j : s.columns) {
      if (std::abs(x[j]) <= sos_zero_tol && model.colLower()[j] <= 0.0 && model.colUpper()[j] >= 0.0)
        fixed.setColumnBounds(j, 0.0, 0.0);
    }
  }
  // The LP ignores integrality and SOS sets: both are settled by the bounds above.
  lp::Options options;
  options.time_limit = time_limit;
  const lp::Result r = lp::solve(fixed, options);
  if (r.status != core::Status::Optimal) return std::nullopt;
  return r.x;
}

}  // namespace discern::milp
