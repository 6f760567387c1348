#pragma once
/// \file solver.hpp
/// `milp::Solver`: the public entry to the MILP engine, LP-based branch-and-bound (Land & Doig
/// 1960; the design of Achterberg 2007, "Constraint Integer Programming", Ch. 2-7) over the
/// warm-started dual simplex of lp/. The search itself is milp/branch_and_bound.hpp.
///
/// \code
///   discern::core::Model m = discern::core::readMps("p0033.mps.gz");
///   discern::milp::Options opt;            // reliability branching, propagation, heuristics
///   opt.time_limit = 60;
///   discern::milp::Result r = discern::milp::solve(m, opt);
///   if (r.status == discern::core::Status::Optimal) { /* r.x verified, r.objective, r.nodes */ }
/// \endcode
///
/// Every answer is checkable: a point is accepted only after `checkIncumbent` against the
/// original model; Infeasible is returned only when the whole tree was explored and no node
/// was left undecided (an LP that failed numerically withdraws the claim: NumericalTrouble).
/// A model with indicator constraints is solved in its reformulation
/// (milp/indicator_reformulation.hpp) and its point checked once more on the original.
#include "core/model.hpp"
#include "milp/milp_options.hpp"
#include "milp/milp_result.hpp"

namespace discern::milp {

class Solver {
 public:
  explicit Solver(Options options = {}) : options_(options) {}
  Options& options() { return options_; }
  Result solve(const core::Model& model);

 private:
  Options options_;
};

/// One-shot convenience.
Result solve(const core::Model& model, const Options& options = {});

}  // namespace discern::milp
