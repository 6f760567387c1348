#pragma once
/// \file feasibility_pump.hpp
/// The feasibility pump (Fischetti, Glover & Lodi 2005, "The feasibility pump", Math. Prog.
/// 104; the objective term of Achterberg & Berthold 2007, "Improving the feasibility pump",
/// Discrete Optim. 4; the rounding by propagation of Fischetti & Salvagnin 2009, "Feasibility
/// pump 2.0", Math. Prog. Comp. 1). It alternates between two points:
///   - x~, a rounding of the LP point x*: the free integer columns one at a time, most nearly
///     integral first, each to its nearest integer within the domain that propagating the
///     earlier roundings left (the other side if the nearest empties a domain; unpropagated if
///     both do); for each SOS set, the members outside the heaviest support of x* to zero;
///   - x*, the LP point closest to x~ in the L1 distance over the columns x~ puts on a bound:
///       Delta(x, x~) = sum_{x~_j = l_j} (x_j - l_j) + sum_{x~_j = u_j} (u_j - x_j),
///     a linear objective over the model's rows, mixed with the true objective by the weight
///     alpha = 0.9^k in pass k (the true objective scaled to the distance's norm).
/// A candidate point (the caller verifies it) comes from either side:
///   - x* integral with every SOS holding, or
///   - x~ with a continuous completion: the LP with the integers fixed at x~ (and the SOS
///     members outside the kept supports at 0) is solved after every new rounding. Big-M rows
///     let the LP keep binaries a little off 0 or 1 at no cost, so a pass often ends near a
///     rounding that is feasible as it is.
/// Cycles: a rounding equal to the last one (the LP came no closer) flips the TT most distant
/// columns, TT random in [T/2, 3T/2] with T = 20; one equal to an earlier one is perturbed at
/// random: column j moves if |x*_j - x~_j| + max(rho, 0) > 1/2, rho uniform in [-0.3, 0.7].
/// Integer columns strictly between their bounds in x~ contribute no distance term (that would
/// need an auxiliary column each, Bertacco, Fischetti & Lodi 2007); their rounding still counts
/// for the cycle tests.
///
/// The pump has an LP of its own (the model's rows, without the tree's cuts), so the search's
/// LP keeps its basis and costs. Its first solve is cold (presolve, dual simplex): the distance
/// objective is far from the root LP's, so the root's optimal basis is no better a start
/// than the slack basis for it. Later passes change only the costs and go on warm in the primal.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/model.hpp"
#include "lp/lp_options.hpp"
#include "milp/domain_propagation.hpp"
#include "milp/milp_options.hpp"
#include "milp/sos_branching.hpp"

namespace discern::milp {

struct PumpContext {
  const core::Model& model;  ///< rows, bounds and true costs (model sense)
  const std::vector<char>& is_int;
  const std::vector<SosSetView>& sos;
  const Options& options;    ///< tolerances, pump_max_passes, verbosity
  const lp::Options& lp;     ///< of the pump's own LP
  DomainPropagator* propagator;  ///< rounds with propagation (Fischetti & Salvagnin 2009); may be null
  double sigma;              ///< +1 min, -1 max
  double time_left;
};

/// Statistics of one pump run.
struct PumpStats {
  int passes = 0;             ///< LP solves
  int flips = 0;              ///< 1-cycles broken by flipping
  int restarts = 0;           ///< longer cycles broken by perturbation
  int fixed_solves = 0;       ///< LPs with the integers fixed at x~
  std::int64_t iterations = 0;
};

/// Runs the pump from the LP point x (the root LP's) within the bounds [lo, up], with at most
/// `iteration_budget` simplex iterations. Returns the LP point at which every integer column
/// is integral and every SOS holds, or nothing (budget, pass limit, time, or an LP that does
/// not end optimal).
std::optional<std::vector<double>> feasibilityPump(const PumpContext& ctx,
                                                   const std::vector<double>& lo,
                                                   const std::vector<double>& up,
                                                   std::vector<double> x,
                                                   std::int64_t iteration_budget,
                                                   PumpStats* stats = nullptr);

}  // namespace discern::milp
