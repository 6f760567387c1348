#pragma once
/// \file branch_and_bound.hpp
/// The search behind `milp::Solver` (milp/solver.hpp): LP-based branch-and-bound (Land & Doig
/// 1960; Achterberg 2007, "Constraint Integer Programming", Ch. 2-7) over the warm-started dual
/// simplex of lp/. One object per solve; everything internal is in minimisation form
/// (objective values times sigma = +1 for min, -1 for max).
///
/// Per node (milp/node_processor.hpp, one function each):
///   1. propagate: the box of the node (root box intersected with the changes on its path),
///      domain propagation (rows, SOS);
///   2. solve and prune: the LP warm-started from the parent's basis (only bounds change),
///      pruning (infeasible / bound / propagation / SOS), reduced-cost tightening;
///   3. probing on the binaries below the root while it pays;
///   4. root rounds: cutting planes and root probing, re-solving the root after each round;
///   5. heuristics: simple rounding, periodic diving, the root's round-and-resolve and the
///      feasibility pump;
///   6. branch: a violated SOS by its weighted centre, else an integer column by reliability
///      branching; strong branching's deductions re-solve the node first.
/// Node selection: depth-first plunging into one child while its bound is good enough,
/// otherwise best bound among the open nodes (milp/node_queue.hpp).
///
/// Every answer is checkable: a point is accepted only after `checkIncumbent` against the
/// original model; Infeasible is returned only when the whole tree was explored and no node
/// was left undecided (an LP that failed numerically withdraws the claim: NumericalTrouble).
///
/// \code
///   discern::milp::BranchAndBound search(model, options);  // model without indicators
///   discern::milp::Result r = search.run();
/// \endcode
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/model.hpp"
#include "milp/branching.hpp"
#include "milp/conflict_analysis.hpp"
#include "milp/conflict_pool.hpp"
#include "milp/cover_cuts.hpp"
#include "milp/cut_pool.hpp"
#include "milp/cut_rows.hpp"
#include "milp/domain_propagation.hpp"
#include "milp/heuristics.hpp"
#include "milp/incumbent_check.hpp"
#include "milp/milp_options.hpp"
#include "milp/milp_result.hpp"
#include "milp/node_lp.hpp"
#include "milp/node_queue.hpp"
#include "milp/probing.hpp"
#include "milp/pseudocosts.hpp"
#include "milp/sos_branching.hpp"
#include "milp/sos_clique_cuts.hpp"

namespace discern::milp {

class BranchAndBound {
 public:
  /// The model must have no indicator constraints (milp::Solver reformulates them first).
  BranchAndBound(const core::Model& model, const Options& options);

  Result run();

 private:
  friend class NodeProcessor;
  using Clock = std::chrono::steady_clock;
  static constexpr int kSosBranch = -2;  ///< Node::branch_col of an SOS child

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double timeLeft() const { return std::max(0.0, opt_.time_limit - elapsed()); }
  /// Nodes with a lower bound >= this are pruned: the incumbent minus the gap allowance (minus
  /// one objective step for an integral objective, plus a rounding margin), and the user's cutoff.
  double pruneThreshold() const;
  /// Counts a node pruned by its bound; remembers the smallest pruned bound below the
  /// incumbent (the final dual bound), except where the integral objective proves that no
  /// value between the bound and the incumbent exists.
  void pruneByBound(double bound);

  // ---- incumbents (branch_and_bound.cpp) ------------------------------------------------
  enum class Candidate { Accepted, NotBetter, Rejected };
  /// A point becomes the incumbent only if, polished or as it is, it passes checkIncumbent on
  /// the original model and improves the incumbent and the cutoff.
  Candidate offer(const std::vector<double>& x, bool heuristic);
  bool tryCandidate(const std::vector<double>& x, bool heuristic) {
    return offer(x, heuristic) == Candidate::Accepted;
  }
  /// An LP-integral point that fails the check: the integers fixed at their rounded values,
  /// the continuous part re-solved and offered; LP bounds and basis restored afterwards.
  Candidate repairAndOffer(const std::vector<double>& x, const lp::Basis& basis);

  // ---- heuristics of the search (search_heuristics.cpp) ---------------------------------
  /// The incumbent's continuous part re-solved exactly (final_lp_polish.hpp); taken if the
  /// point passes the check.
  void polishIncumbent();
  /// roundAndResolve (round_and_resolve.hpp) from the node LP point r; restores the LP after.
  void tryRoundAndResolve(const lp::Result& r);
  /// roundAndResolve from the root LP solved with the start at 0 (Options::zero_start_rounding),
  /// on an LP of its own.
  void tryZeroStartRounding();
  /// Fractional diving from the node LP point r, within diveAllowance(); restores the LP after.
  void tryDive(const lp::Result& r);
  /// The feasibility pump (feasibility_pump.hpp) starts from the root: its LP point, bounds
  /// and iteration count are kept when the root's heuristics are done.
  void rememberRootForPump(const lp::Result& r);
  /// The pump runs once, when the tree has spent pump_delay times the root's LP iterations
  /// without an incumbent: proofs of infeasibility that close quickly do not pay for it.
  bool pumpDue() const;
  /// feasibilityPump from the root's point and bounds, on an LP of its own.
  void tryFeasibilityPump();
  /// Simplex iterations a root heuristic's LPs may take: factor times the root's LP iterations
  /// `root`, at least dive_iterations.
  std::int64_t rootHeuristicIterations(double factor, std::int64_t root) const;
  /// Simplex iterations the next dive may take: at most dive_iterations, and what the quota
  /// (Options::dive_iteration_quota) leaves of the solve's other LP iterations.
  std::int64_t diveAllowance() const;

  // ---- the root (root_separation.cpp) ---------------------------------------------------
  /// One root separation round at the LP solution r; true if cuts were added to the LP or
  /// root probing moved the bounds (root_infeasible_ set if it emptied the root).
  bool separateRootCuts(const lp::Result& r);
  /// Probing at the root: its fixings and tightenings hold globally.
  bool probeRoot(const lp::Result& r);

  // ---- conflicts (branch_and_bound.cpp) --------------------------------------------------
  /// The node LP at [lo_, up_] was infeasible with the Farkas multipliers `farkas`: its dual
  /// proof joins the conflict pool, and its columns' conflict scores grow.
  void learnConflict(const std::vector<double>& farkas);
  /// Propagation emptied the node at [lo_, up_]: the columns of the row (or conflict) it found
  /// empty whose bounds the node tightened get conflict scores.
  void scorePropagationConflict();

  // ---- node probing's budget ------------------------------------------------------------
  /// Probing below the root stays on while it pays: while its work is at most
  /// opt_.probing_node_work_share of the work so far (its own plus the LP's, counted as in
  /// milp_options.hpp, never timed) and, after opt_.probing_node_trial rounds, at least
  /// opt_.probing_node_min_success of them gained something.
  bool nodeProbingPays() const;
  /// One simplex iteration in coefficient reads of propagation (milp_options.hpp).
  double lpIterationWork() const;
  /// Below the root the binaries integral in the LP point are probed too while probing prunes
  /// nodes: after the trial, in at least opt_.probing_node_min_prunes of its rounds (where it
  /// only fixes, the LP point rarely moves and the extra probes cost time for nothing).
  bool probeIntegralAtNodes() const;

  // ---- the tree -------------------------------------------------------------------------
  void offerChildren(Node preferred, bool have_pref, Node other, bool have_other,
                     std::optional<Node>& next);
  /// A progress line (Options::verbosity, progress_interval); `current` is the node the search
  /// plunges into next, in no queue.
  void progress(bool force, const std::optional<Node>& current);
  /// The node LP; after numerical trouble it is solved again from the root's final basis,
  /// then from the slack basis, then without the cuts.
  lp::Result solveNodeLp();
  /// The status, bound and statistics of the finished search.
  void finish();

  const core::Model& model_;
  const Options& opt_;
  double sigma_;
  int n_;
  std::vector<char> is_int_;
  std::vector<SosSetView> sos_;
  int tightened_ = 0;
  /// The model the LP, propagation, cuts and rounding work on: the original with tightened
  /// coefficients (same integer points). Incumbents are checked against model_ itself.
  core::Model work_;
  std::vector<double> root_lo_, root_up_, lo_, up_;
  DomainPropagator prop_;
  Pseudocosts pc_;
  SimpleRounding rounding_;
  CoverSeparator covers_;
  SosCliqueSeparator cliques_;
  Prober prober_;
  bool root_infeasible_ = false;  ///< probing at the root emptied it
  bool probing_progress_ = false; ///< the last root probing fixed or tightened a column
  int probing_only_rounds_ = 0;   ///< root rounds run on for probing's sake alone
  ConflictPool conflicts_;
  ConflictAnalysis conflict_analysis_;
  std::vector<Cut> cuts_;
  std::optional<CutRows> cut_rows_;  ///< the LP's rows (model rows, then the root's cuts)
  CutPool pool_;
  std::vector<double> root_bounds_;  ///< root LP value after each cut round (min form)
  std::shared_ptr<const lp::Basis> root_basis_;  ///< last optimal basis of the root LP
  NodeLp lp_;
  NodeQueue queue_;
  IncumbentTolerances tol_;
  Result res_;
  Clock::time_point start_ = Clock::now();
  double last_log_ = 0.0;
  /// Every solution's objective lies in c0 + obj_step_ * Z (0: no such step is known).
  double obj_step_ = 0.0;
  double user_cutoff_ = core::kInf;
  bool has_inc_ = false;
  double inc_ = core::kInf;
  std::vector<double> inc_x_;
  double gap_pruned_min_ = core::kInf;
  /// The smallest bound of the nodes the search stopped in before they were done (feasibility
  /// mode: the node whose heuristic found the point): with the open nodes', the final bound.
  double unfinished_bound_ = core::kInf;
  /// simplex iterations of the LPs of their own: the feasibility pump's and the zero start's
  std::int64_t pump_iterations_ = 0;
  double pump_seconds_ = 0.0;
  bool pump_done_ = false;
  std::int64_t root_iterations_ = 0;
  std::int64_t dive_lp_iterations_ = 0;  ///< simplex iterations of all dives so far
  std::vector<double> pump_x_, pump_lo_, pump_up_;
  std::vector<int> changed_, seeds_;
  std::vector<char> mark_;
  std::vector<double> dmin_;
  std::vector<BranchCandidate> cands_;
  std::vector<SosBranch> sos_cands_;
  std::shared_ptr<const NodeData> lp_basis_node_;  ///< node whose optimal basis the LP holds
  StrongBranchStats sb_stats_;
  bool stop_ = false;
  core::Status stop_status_ = core::Status::NotSolved;
  std::optional<core::Status> root_status_;  ///< decided at the root (unbounded relaxation)
};

}  // namespace discern::milp
