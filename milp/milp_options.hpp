#pragma once
/// \file milp_options.hpp
/// Every tolerance, limit and switch of the MILP engine, in one plain struct.
#include <atomic>
#include <cstdint>
#include <limits>

#include "lp/lp_options.hpp"

namespace discern::milp {

/// Tolerances of the mixed-integer rounding step (mir_cuts.hpp) and of c-MIR's aggregation.
struct MirOptions {
  double min_fraction = 0.01;     ///< f = beta - floor(beta) must lie in [this, 1 - this]
  double min_efficacy = 1e-4;     ///< distance of x* to the cut
  double max_dynamism = 1e4;      ///< max |pi_j| / min |pi_j| of the final cut
  double zero_coefficient = 1e-9; ///< |pi_j| <= this * max |pi| is removed over the bounds
  double rhs_safety = 1e-9;       ///< upper += this * max(1, |upper|)
  double max_density = 0.05;      ///< at most this fraction of the columns (plus 20) in a cut
  double max_bound = 1e9;         ///< bounds beyond this count as infinite for substitution
  int max_aggregations = 5;       ///< c-MIR: rows added to eliminate continuous columns
  int max_starts = 400;           ///< c-MIR: starting rows per round
};

enum class BranchingRule {
  MostFractional,  ///< the variable whose fractional part is closest to 1/2 (baseline)
  Pseudocost,      ///< pseudocost product score, no strong branching
  Reliability,     ///< pseudocosts, strong branching while they are unreliable (default)
};

struct Options {
  // ---- tolerances -----------------------------------------------------------------------
  double integrality_tol = 1e-6;  ///< |x - round(x)| <= this counts as integral
  double feasibility_tol = 1e-6;  ///< incumbent check: violation / (1 + |bound|) allowed
  double sos_zero_tol = 1e-9;     ///< |x_j| <= this counts as zero for SOS membership
  double abs_gap = 1e-6;          ///< stop when incumbent - bound <= abs_gap
  double rel_gap = 1e-6;          ///< ... or when (incumbent - bound) <= rel_gap * max(1, |incumbent|)
  double improvement_tol = 1e-9;  ///< a new incumbent must improve by this times max(1, |inc|)
  /// With an objective in steps of size t (integer costs on integer columns, possibly after
  /// scaling, see max_objective_denominator) a node is pruned once bound > incumbent - t + this margin
  /// (plus 1e-9 |incumbent|): the LP bound's rounding error must stay below it.
  double integral_objective_margin = 1e-6;
  /// The objective step is sought among denominators s = 1..this (s c_j integral for all j).
  int max_objective_denominator = 100;
  double reduced_cost_tol = 1e-9;   ///< |d_j| below this is not used for reduced-cost tightening
  double max_derived_bound = 1e12;  ///< propagated bounds beyond this magnitude are dropped
  /// A continuous bound is tightened only if it moves by this fraction of max(1, range).
  double min_continuous_tightening = 1e-3;

  // ---- limits ---------------------------------------------------------------------------
  double time_limit = std::numeric_limits<double>::infinity();  ///< seconds
  std::int64_t node_limit = std::numeric_limits<std::int64_t>::max();
  /// Only solutions strictly better than this are sought (model's sense; +inf for min / -inf
  /// for max means none). "Infeasible" then means "no solution better than the cutoff".
  double objective_cutoff = std::numeric_limits<double>::quiet_NaN();
  /// When set and true, the search stops at the next node with Status::Interrupted and the best
  /// incumbent so far (a SIGINT handler sets it); also handed to every node LP.
  const std::atomic<bool>* interrupt = nullptr;

  // ---- modes ----------------------------------------------------------------------------
  bool feasibility_mode = false;  ///< stop at the first verified feasible point (Status::Feasible)

  // ---- indicator constraints (indicator_reformulation.hpp) -------------------------------
  bool indicator_big_m = false;  ///< big-M rows where finite bounds give M (else SOS-1 + slack)
  double max_big_m = 1e6;        ///< a larger M keeps the SOS-1 form

  // ---- branching ------------------------------------------------------------------------
  BranchingRule branching = BranchingRule::Reliability;
  bool sos_first = true;             ///< branch on a violated SOS before a fractional integer
  int reliability = 4;               ///< pseudocost reliable after this many observations per side
  int strong_branch_candidates = 12; ///< at most this many strong-branching LPs pairs per node
  int strong_branch_lookahead = 4;   ///< stop strong branching when the best has not changed
  std::int64_t strong_branch_iterations = 60;  ///< simplex iteration limit per strong-branch LP
  int strong_branch_max_depth = 1000000;       ///< no strong branching below this depth
  int sos_strong_candidates = 2;  ///< violated sets probed by strong branching (0: off)

  /// Weights of the conflict and inference histories, which decide between branching
  /// candidates of the same predicted gain (pseudocosts.hpp): conflicts first, as in hybrid
  /// branching (Achterberg & Berthold 2009: weights 0.01 and 0.0001 beside the pseudocosts).
  double branch_conflict_weight = 1.0;
  double branch_inference_weight = 1e-2;

  // ---- conflict analysis (conflict_analysis.hpp, conflict_pool.hpp) ----------------------
  bool conflict_analysis = true;  ///< dual proofs of infeasible node LPs become conflicts
  int conflict_pool_size = 5000;  ///< conflicts kept; the least recently used one gives way
  /// A multiplier (or aggregated coefficient) below this times the largest counts as zero.
  double conflict_multiplier_zero = 1e-9;
  /// The conflict's right-hand side is lowered by this times (1 + sum |terms|): the rounding
  /// error of the aggregation.
  double conflict_safety = 1e-9;
  /// The node must violate the reduced conflict by this times (1 + |rhs|), else it is dropped.
  double conflict_min_violation = 1e-6;
  /// A conflict keeps at most this fraction of the columns plus conflict_extra_columns: a
  /// denser one costs more to propagate than it prunes.
  double conflict_max_density = 0.2;
  int conflict_extra_columns = 20;
  bool keep_conflicts = false;  ///< copy every conflict learnt into Result::conflict_rows

  // ---- node selection -------------------------------------------------------------------
  /// While plunging, a child is kept only if its bound is at most
  ///   best_open_bound + plunge_quot * (incumbent - best_open_bound)
  /// (before the first incumbent, plunging is unrestricted).
  double plunge_quot = 0.5;

  // ---- propagation ----------------------------------------------------------------------
  bool propagation = true;
  int propagation_rounds = 8;       ///< passes over the dirty rows per node
  bool reduced_cost_fixing = true;  ///< tighten bounds of nonbasic integers by reduced costs

  // ---- presolve ------------------------------------------------------------------------
  bool coefficient_tightening = true;  ///< on binaries of one-sided rows (coefficient_tightening.hpp)

  // ---- cutting planes (root only) -------------------------------------------------------
  bool cover_cuts = true;           ///< extended knapsack cover cuts (cover_cuts.hpp)
  /// Probing on the binaries (fractional ones first) at the root (probing.hpp): fixings, bounds from the
  /// union of both sides, implied bound cuts.
  bool probing = true;
  int probing_max_columns = 1000;   ///< binaries probed per root round
  int probing_root_rounds = 2;      ///< root rounds continued only because probing tightened
  int probing_node_columns = 200;   ///< binaries probed per round below the root (0: none)
  int probing_node_rounds = 3;      ///< LP re-solves after probing fixings, per node
  bool probing_node_integral = true;  ///< below the root also the binaries integral in x ...
  double probing_node_min_prunes = 0.1;  ///< ... while this fraction of node probings prune
  int probing_node_trial = 100;     ///< node probings before its success rate is judged
  double probing_node_min_success = 0.05;  ///< fraction of node probings that must gain
  /// Most share of the search's work node probing may take. The work is counted, not timed,
  /// so a tree is the same on every run and machine: probing's is the coefficients its
  /// propagation reads (DomainPropagator::work), the LP's is its simplex iterations, each
  /// weighed as lp_iteration_work + lp_iteration_nonzero_work * nnz(A) coefficient reads.
  double probing_node_work_share = 0.2;
  /// A simplex iteration costs a fixed part (pricing, the ratio test, the update of a few
  /// vectors) and a part that grows with the LP's nonzeros (FTRAN, BTRAN, the pivot row); the
  /// two weights express both in propagation's unit, one coefficient read.
  double lp_iteration_work = 1000.0;
  double lp_iteration_nonzero_work = 0.25;
  bool gomory_cuts = true;          ///< Gomory mixed-integer cuts from the tableau (gomory_cuts.hpp)
  bool mir_cuts = true;             ///< c-MIR on aggregated rows (mir_cuts.hpp)
  bool sos_clique_cuts = true;      ///< SOS-1 conflict-graph clique cuts (sos_clique_cuts.hpp)
  int sos_clique_max_set = 64;      ///< SOS-1 sets up to this size give conflict-graph edges
  int cut_rounds = 20;              ///< separation rounds at the root
  int max_cuts_per_round = 200;
  int gomory_max_rows = 200;        ///< tableau rows tried per round
  /// All root cuts together at most this many plus cut_rows_factor times the model's rows.
  int max_root_cuts = 200;
  double cut_rows_factor = 1.0;
  double cut_min_violation = 1e-4;  ///< a cut must cut x* off by more than this
  double cut_max_parallelism = 0.98;  ///< cosine above which two cuts of one round are parallel
  /// A round must raise the root bound by this fraction of max(1, |z|) to go on (after the
  /// first cut_stall_rounds rounds, by this fraction over the last cut_stall_rounds rounds).
  double cut_min_progress = 1e-5;
  int cut_stall_rounds = 3;
  MirOptions mir;                   ///< the MIR procedure shared by GMI and c-MIR
  bool keep_root_cuts = false;      ///< copy every root cut added to the LP into Result::root_cuts

  // ---- heuristics -----------------------------------------------------------------------
  bool rounding = true;       ///< simple (lock-based) rounding at every node
  /// Round-and-resolve (round_and_resolve.hpp) at the root until there is an incumbent.
  bool round_and_resolve = true;
  /// Budget of its one-at-a-time roundings in propagation work (DomainPropagator::work,
  /// coefficients read), so that it ends the same on every run; the budget lets it round a
  /// few thousand columns of a large model with many propagation passes each.
  double round_and_resolve_work = 3e8;
  /// Its LP may take this many times the root LP's iterations so far (at least dive_iterations):
  /// with every integer fixed it is a re-solve about as hard as the root's.
  double round_and_resolve_iteration_factor = 1.0;
  /// Round-and-resolve once more at the root, from a second LP point: the root LP (the model's
  /// rows, no cuts) solved cold with its columns without cost that may be 0 starting at 0
  /// (lp::SuperbasicStart::Always; lp/superbasic_push.hpp), so that its vertex lies near 0 in
  /// those columns, as the noise and state columns of the detection MILPs of discrimination/.
  /// Runs when the root has no incumbent yet (the first round-and-resolve, if on, found no
  /// point) and the model has such columns, whatever lp.superbasic_start says for the tree's
  /// own LPs (`discern solve --no-superbasic-start` switches both off). Skipped when a cost
  /// asks for a bound the column lacks (min c x with c_j > 0 and no lower bound, say): the
  /// slack basis is then not dual feasible, and the start is one of a dual feasible slack basis.
  bool zero_start_rounding = true;
  /// Feasibility pump (feasibility_pump.hpp) from the root's LP point, once, when the tree
  /// below the root has taken pump_delay times the root's LP iterations without an incumbent.
  bool feasibility_pump = true;
  double pump_delay = 1.0;
  int pump_max_passes = 30;
  /// Simplex iterations of the pump: this many times the root's LP iterations (at least
  /// dive_iterations). Each pass re-solves an LP about as large as the root's, so the factor is
  /// the number of passes the pump may take at the root's cost: large zero-objective
  /// feasibility MILPs need several passes before a rounding has a continuous completion.
  double pump_iteration_factor = 10.0;
  /// Propagation work (coefficients read) of one pump rounding; past it, the remaining
  /// columns take their nearest values unpropagated. A rounding propagates every column it
  /// fixes, which on models with long rows costs a row's length per fix.
  double pump_rounding_work = 1e8;
  /// Re-solve the final incumbent's continuous part exactly (final_lp_polish.hpp).
  bool final_lp_polish = true;
  bool diving = true;         ///< fractional diving at the root and every dive_frequency nodes
  int dive_frequency = 20;
  int dive_max_depth = 100;   ///< bound changes per dive
  std::int64_t dive_iterations = 2000;  ///< simplex iterations per dive
  /// All dives together may take dive_iteration_quota times the other LP iterations of the
  /// solve, plus dive_iteration_offset (the LP iteration quota of SCIP's diving heuristics,
  /// maxlpiterquot 0.05 and maxlpiterofs 1000; Achterberg 2007, Sec. 9.2): a dive is skipped
  /// once they have, and takes at most what is left.
  double dive_iteration_quota = 0.05;
  std::int64_t dive_iteration_offset = 1000;

  // ---- LP engine ------------------------------------------------------------------------
  lp::Options lp;

  // ---- output ---------------------------------------------------------------------------
  /// What the search writes to stderr: 0 nothing; 1 a progress line every progress_interval
  /// seconds, one per new incumbent and the warnings (an undecided node LP); 2 also the root's
  /// rounds, probing and heuristics; 3 also each branching and each pump pass.
  int verbosity = 0;
  double progress_interval = 5.0;  ///< seconds between progress lines
};

/// The options of the node LPs: the user's LP options with the search's interrupt flag, and
/// refactorization on the update count and the eta growth alone (lp::Options::refactor_on_work:
/// a node's warm start recomputes x_B and y in full, which the work clock would count as the
/// cost of the updates).
inline lp::Options nodeLpOptions(const Options& o) {
  lp::Options l = o.lp;
  if (o.interrupt) l.interrupt = o.interrupt;
  l.refactor_on_work = false;
  return l;
}

}  // namespace discern::milp
