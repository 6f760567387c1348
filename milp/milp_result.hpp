#pragma once
/// \file milp_result.hpp
/// What a MILP solve returns: status, the verified incumbent, the bound, tree statistics.
#include <cstdint>
#include <limits>
#include <vector>

#include "core/status.hpp"
#include "milp/cut.hpp"

namespace discern::milp {

struct Result {
  /// Optimal (gap closed), Feasible (feasibility mode: a verified point), Infeasible (whole tree
  /// explored, no point), Unbounded (verified point plus an unbounded LP ray on continuous
  /// columns), DualInfeasible (LP relaxation unbounded, MILP infeasible or unbounded),
  /// NodeLimit / TimeLimit (x holds the incumbent if `has_solution`), NumericalTrouble (some node
  /// could not be decided, so no proof is claimed).
  core::Status status = core::Status::NotSolved;
  bool has_solution = false;
  double objective = std::numeric_limits<double>::quiet_NaN();  ///< of x, model's sense
  double bound = std::numeric_limits<double>::quiet_NaN();      ///< dual bound, model's sense
  double gap = std::numeric_limits<double>::infinity();  ///< |objective - bound| / max(1, |objective|)
  std::vector<double> x;  ///< verified incumbent (every bound, row, integrality, SOS, indicator)

  // ---- verification of x against the original model ------------------------------------
  double max_bound_violation = 0.0;     ///< relative: violation / (1 + |bound|)
  double max_row_violation = 0.0;       ///< relative: violation / (1 + |row bound|)
  double max_integrality_violation = 0.0;

  // ---- statistics -----------------------------------------------------------------------
  std::int64_t nodes = 0;          ///< nodes whose LP was solved (or pruned before it)
  std::int64_t open_nodes = 0;     ///< left in the queue at the end
  std::int64_t lp_iterations = 0;  ///< all simplex iterations (nodes, strong branching, dives)
  std::int64_t dive_lp_iterations = 0;  ///< of those, the fractional dives' (Options::dive_iteration_quota)
  std::int64_t strong_branch_lps = 0;
  std::vector<Cut> root_cuts;      ///< with Options::keep_root_cuts: the cuts added at the root
  std::int64_t cuts_added = 0;     ///< root cuts (cover, Gomory, c-MIR) added to the LP
  std::int64_t probing_rounds = 0; ///< root probing rounds (probing.hpp)
  std::int64_t probing_fixed = 0;  ///< binaries fixed by probing, root and nodes
  std::int64_t node_probings = 0;  ///< probing rounds below the root
  std::int64_t node_probing_gains = 0;  ///< of those, the ones that fixed, tightened or pruned
  std::int64_t node_probing_prunes = 0; ///< of those, the ones that proved the node empty
  int indicators_native = 0;       ///< indicator constraints as SOS-1 pairs with a slack
  int indicators_big_m = 0;        ///< indicator constraints as big-M rows
  int coefficients_tightened = 0;  ///< by the coefficient tightening presolve
  int max_depth = 0;
  double seconds = 0.0;
  double time_in_lp = 0.0;
  double time_in_propagation = 0.0;
  double time_in_node_probing = 0.0;  ///< seconds of probing below the root
  std::int64_t node_probing_work = 0;  ///< its work: coefficients read by its propagation
  std::int64_t conflicts = 0;            ///< conflicts learnt from infeasible node LPs
  /// With Options::keep_conflicts: each conflict learnt, as a cut  values . x[cols] <= upper.
  std::vector<Cut> conflict_rows;
  std::int64_t pruned_infeasible = 0;   ///< node LP infeasible
  std::int64_t pruned_bound = 0;        ///< node bound not better than the incumbent / cutoff
  std::int64_t pruned_propagation = 0;  ///< domain propagation proved the node empty
  std::int64_t pruned_sos = 0;          ///< SOS fixing proved the node empty
  std::int64_t pruned_feasible = 0;     ///< node LP solution was itself a new or worse solution
  std::int64_t solutions_found = 0;     ///< accepted incumbents (improving)
  std::int64_t solutions_rejected = 0;  ///< candidate points that failed the check
  std::int64_t lp_restarts = 0;        ///< node LPs solved again after numerical trouble
  std::int64_t undecided_nodes = 0;     ///< LP failed (numerical); any proof claim is then withdrawn
  std::int64_t heuristic_solutions = 0; ///< incumbents found by rounding or diving
};

}  // namespace discern::milp
