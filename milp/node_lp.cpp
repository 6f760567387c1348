#include "milp/node_lp.hpp"

#include <chrono>

namespace discern::milp {

NodeLp::NodeLp(const core::Model& model, const lp::Options& options)
    : solver_(options), lo_(model.colLower()), up_(model.colUpper()) {
  solver_.load(model);
}

void NodeLp::setBounds(int col, double lower, double upper) {
  if (lo_[col] == lower && up_[col] == upper) return;
  lo_[col] = lower;
  up_[col] = upper;
  solver_.setColumnBounds(col, lower, upper);
}

void NodeLp::syncBounds(const std::vector<double>& lo, const std::vector<double>& up) {
  for (std::size_t j = 0; j < lo.size(); ++j)
    if (lo[j] != lo_[j] || up[j] != up_[j]) setBounds(static_cast<int>(j), lo[j], up[j]);
}

lp::Result NodeLp::solve(double time_limit, std::int64_t iteration_limit) {
  solver_.options().time_limit = time_limit;
  solver_.options().iteration_limit = iteration_limit;
  const auto t0 = std::chrono::steady_clock::now();
  lp::Result r = solver_.solve();
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  iterations += r.iterations;
  ++solves;
  return r;
}

}  // namespace discern::milp
