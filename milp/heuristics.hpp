#pragma once
/// \file heuristics.hpp
/// Primal heuristics (Achterberg 2007, Ch. 9; Berthold 2006, "Primal heuristics for mixed
/// integer programs"). Each returns a candidate point only; the caller verifies it
/// (incumbent_check.hpp) before it can become the incumbent.
///  - Simple rounding: a fractional integer x_j with no down-locks (no row that can become
///    violated when x_j decreases: a_ij > 0 with finite rl_i, or a_ij < 0 with finite ru_i) is
///    rounded down, one with no up-locks up; the rounded point then stays feasible for every row.
///  - Fractional diving: repeatedly bound the least fractional integer column to its nearest
///    integer (or, once all are integral, fix all but the largest member of a violated SOS-1 /
///    the largest adjacent pair of an SOS-2 to zero), propagate, re-solve the LP warm; one
///    backtrack (the other rounding direction) when the LP becomes infeasible.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/model.hpp"
#include "milp/domain_propagation.hpp"
#include "milp/milp_options.hpp"
#include "milp/node_lp.hpp"
#include "milp/sos_branching.hpp"

namespace discern::milp {

class SimpleRounding {
 public:
  explicit SimpleRounding(const core::Model& model);
  /// The rounded point, or nothing if some fractional column is locked both ways.
  std::optional<std::vector<double>> round(const std::vector<double>& x, double integrality_tol) const;

 private:
  std::vector<int> down_locks_, up_locks_;
  std::vector<char> is_int_;
};

struct DiveContext {
  NodeLp& lp;
  DomainPropagator& propagator;
  const std::vector<char>& is_int;
  const std::vector<SosSetView>& sos;
  const Options& options;
  double sigma;   ///< +1 min, -1 max
  double cutoff;  ///< minimisation form: stop once the LP value reaches it
  double time_left;
};

/// Dives from the node LP solution x (bounds lo, up are copied), within iteration_limit
/// simplex iterations. Leaves the LP with changed bounds and basis: the caller restores both.
std::optional<std::vector<double>> fractionalDive(DiveContext& ctx, std::vector<double> lo,
                                                  std::vector<double> up,
                                                  std::vector<double> x,
                                                  std::int64_t iteration_limit);

}  // namespace discern::milp
