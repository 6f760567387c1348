#include "milp/branch_and_bound.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

#include "milp/branching.hpp"
#include "milp/coefficient_tightening.hpp"
#include "milp/cover_cuts.hpp"
#include "milp/cut_pool.hpp"
#include "milp/cut_rows.hpp"
#include "milp/gomory_cuts.hpp"
#include "milp/mir_cuts.hpp"
#include "milp/domain_propagation.hpp"
#include "milp/feasibility_pump.hpp"
#include "milp/final_lp_polish.hpp"
#include "milp/heuristics.hpp"
#include "milp/incumbent_check.hpp"
#include "milp/indicator_reformulation.hpp"
#include "milp/node_lp.hpp"
#include "milp/node_queue.hpp"
#include "milp/pseudocosts.hpp"
#include "milp/probing.hpp"
#include "milp/round_and_resolve.hpp"
#include "milp/sos_branching.hpp"
#include "milp/sos_clique_cuts.hpp"

namespace discern::milp {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = core::kInf;
constexpr int kSosBranch = -2;  ///< Node::branch_col of an SOS child

lp::Options nodeLpOptions(const Options& o) {
  lp::Options l = o.lp;
  if (o.interrupt) l.interrupt = o.interrupt;
  return l;
}

/// The objective's granularity: if every column with a nonzero cost is integer and, for the
/// smallest s <= max_denominator, every s c_j is an integer, every objective value lies in
/// c0 + (g / s) Z with g = gcd_j(s c_j); returns g / s (0 if there is no such s).
double objectiveStep(const core::Model& model, const std::vector<char>& is_int,
                     int max_denominator) {
  std::vector<double> costs;
  for (int j = 0; j < model.numColumns(); ++j) {
    const double c = model.cost()[j];
    if (c == 0.0) continue;
    if (!is_int[j]) return 0.0;
    costs.push_back(std::abs(c));
  }
  if (costs.empty()) return 0.0;
  for (int s = 1; s <= max_denominator; ++s) {
    long long g = 0;
    bool ok = true;
    for (double c : costs) {
      const double v = c * s;
      if (std::abs(v - std::round(v)) > 1e-9 * std::max(1.0, v) || v > 1e15) { ok = false; break; }
      g = std::gcd(g, std::llround(v));
    }
    if (ok && g > 0) return static_cast<double>(g) / s;
  }
  return 0.0;
}

/// The search itself; one object per solve. Everything internal is in minimisation form
/// (objective values times sigma = +1 for min, -1 for max).
class BranchAndBound {
 public:
  BranchAndBound(const core::Model& model, const Options& options)
      : model_(model),
        opt_(options),
        sigma_(model.sense() == core::ObjectiveSense::Maximize ? -1.0 : 1.0),
        n_(model.numColumns()),
        is_int_(n_, 0),
        sos_(buildSosViews(model)),
        work_(options.coefficient_tightening ? tightenCoefficients(model, tightened_) : model),
        root_lo_(model.colLower()),
        root_up_(model.colUpper()),
        prop_(work_, options),
        pc_(n_),
        rounding_(work_),
        covers_(work_),
        cliques_(work_, options.sos_clique_max_set),
        prober_(prop_, is_int_, options.min_continuous_tightening),
        lp_(work_, nodeLpOptions(options)),
        mark_(n_, 0),
        dmin_(n_, 0.0) {
    for (int j = 0; j < n_; ++j) is_int_[j] = model.types()[j] == core::VarType::Integer;
    obj_step_ = objectiveStep(model, is_int_, opt_.max_objective_denominator);
    user_cutoff_ = std::isnan(opt_.objective_cutoff) ? kInf : sigma_ * opt_.objective_cutoff;
    tol_.feasibility = opt_.feasibility_tol;
    tol_.integrality = opt_.integrality_tol;
    tol_.sos_zero = opt_.sos_zero_tol;
  }

  Result run();

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double timeLeft() const { return std::max(0.0, opt_.time_limit - elapsed()); }
  /// Nodes with a lower bound >= this are pruned: the incumbent minus the gap allowance (minus
  /// one for an integral objective, plus a rounding margin), and the user's cutoff.
  double pruneThreshold() const {
    double t = user_cutoff_;
    if (has_inc_) {
      const double scale = std::max(1.0, std::abs(inc_));
      double g = inc_ - std::max(opt_.abs_gap, opt_.rel_gap * scale);
      if (obj_step_ > 0.0)
        g = std::min(g, inc_ - obj_step_ + opt_.integral_objective_margin + 1e-9 * std::abs(inc_));
      t = std::min(t, g);
    }
    return t;
  }
  /// Counts a node pruned by its bound; remembers the smallest pruned bound below the
  /// incumbent (the final dual bound), except where the integral objective proves that no
  /// value between the bound and the incumbent exists.
  void pruneByBound(double bound) {
    ++res_.pruned_bound;
    if (!has_inc_ || bound >= inc_) return;
    if (obj_step_ > 0.0 &&
        bound > inc_ - obj_step_ + opt_.integral_objective_margin + 1e-9 * std::abs(inc_))
      return;
    gap_pruned_min_ = std::min(gap_pruned_min_, bound);
  }
  enum class Candidate { Accepted, NotBetter, Rejected };
  Candidate offer(const std::vector<double>& x, bool heuristic);
  /// The incumbent's continuous part re-solved exactly (final_lp_polish.hpp); taken if the
  /// point passes the check.
  void polishIncumbent();
  /// roundAndResolve (round_and_resolve.hpp) from the node LP point r; restores the LP after.
  void tryRoundAndResolve(const lp::Result& r);
  /// roundAndResolve from the root LP solved with the start at 0 (Options::zero_start_rounding),
  /// on an LP of its own.
  void tryZeroStartRounding();
  /// The feasibility pump (feasibility_pump.hpp) starts from the root: its LP point, bounds
  /// and iteration count are kept when the root's heuristics are done.
  void rememberRootForPump(const lp::Result& r) {
    pump_x_ = r.x;
    pump_lo_ = lo_;
    pump_up_ = up_;
    root_iterations_ = lp_.iterations;
  }
  /// The pump runs once, when the tree has spent pump_delay times the root's LP iterations
  /// without an incumbent: proofs of infeasibility that close quickly do not pay for it.
  bool pumpDue() const {
    return opt_.feasibility_pump && !pump_done_ && !has_inc_ && !pump_x_.empty() &&
           static_cast<double>(lp_.iterations - root_iterations_) >=
               opt_.pump_delay * static_cast<double>(root_iterations_);
  }
  /// feasibilityPump from the root's point and bounds, on an LP of its own.
  void tryFeasibilityPump();
  /// Simplex iterations a root heuristic's LPs may take: factor times the root's LP iterations
  /// `root`, at least dive_iterations.
  std::int64_t rootHeuristicIterations(double factor, std::int64_t root) const {
    return std::max<std::int64_t>(opt_.dive_iterations,
                                  static_cast<std::int64_t>(factor * static_cast<double>(root)));
  }
  /// Simplex iterations the next dive may take: at most dive_iterations, and what the quota
  /// (Options::dive_iteration_quota) leaves of the solve's other LP iterations.
  std::int64_t diveAllowance() const {
    const double others = static_cast<double>(lp_.iterations - dive_lp_iterations_);
    const auto quota = static_cast<std::int64_t>(opt_.dive_iteration_quota * others) +
                       opt_.dive_iteration_offset - dive_lp_iterations_;
    return std::min(opt_.dive_iterations, quota);
  }
  bool tryCandidate(const std::vector<double>& x, bool heuristic) {
    return offer(x, heuristic) == Candidate::Accepted;
  }
  Candidate repairAndOffer(const std::vector<double>& x, const lp::Basis& basis);
  void processNode(Node node, std::optional<Node>& next);
  void branchChildren(const Node& node, std::shared_ptr<const NodeData> processed,
                      std::shared_ptr<const lp::Basis> basis, double z, Node& a, Node& b,
                      bool& have_a, bool& have_b);
  void offerChildren(Node preferred, bool have_pref, Node other, bool have_other,
                     std::optional<Node>& next);
  void progress(bool force);
  /// The node LP; after numerical trouble it is solved again from the root's final basis,
  /// then from the slack basis.
  lp::Result solveNodeLp();
  /// One root separation round at the LP solution r; true if cuts were added to the LP.
  bool separateRootCuts(const lp::Result& r);
  bool probeRoot(const lp::Result& r);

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
  int probing_only_rounds_ = 0;  ///< root rounds run on for probing's sake alone
  /// Probing below the root stays on while it pays: while its work is at most
  /// opt_.probing_node_work_share of the work so far (its own plus the LP's, counted as in
  /// milp_options.hpp, never timed) and, after opt_.probing_node_trial rounds, at least
  /// opt_.probing_node_min_success of them gained something.
  bool nodeProbingPays() const {
    const double lp_work = lpIterationWork() * static_cast<double>(lp_.iterations + pump_iterations_);
    const double probing_work = static_cast<double>(res_.node_probing_work);
    return opt_.probing_node_work_share > 0.0 &&
           probing_work <= opt_.probing_node_work_share * (lp_work + probing_work) &&
           (res_.node_probings < opt_.probing_node_trial ||
            res_.node_probing_gains >=
                opt_.probing_node_min_success * static_cast<double>(res_.node_probings));
  }
  /// One simplex iteration in coefficient reads of propagation (milp_options.hpp).
  double lpIterationWork() const {
    return opt_.lp_iteration_work +
           opt_.lp_iteration_nonzero_work * static_cast<double>(work_.matrix().nonzeros());
  }
  /// Below the root the binaries integral in the LP point are probed too while probing prunes
  /// nodes: after the trial, in at least opt_.probing_node_min_prunes of its rounds (where it
  /// only fixes, the LP point rarely moves and the extra probes cost time for nothing).
  bool probeIntegralAtNodes() const {
    return opt_.probing_node_integral &&
           (res_.node_probings < opt_.probing_node_trial ||
            res_.node_probing_prunes >=
                opt_.probing_node_min_prunes * static_cast<double>(res_.node_probings));
  }
  std::vector<Cut> cuts_;
  std::optional<CutRows> cut_rows_;  ///< the root LP's rows (model rows, then cuts)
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
  double user_cutoff_ = kInf;
  bool has_inc_ = false;
  double inc_ = kInf;
  std::vector<double> inc_x_;
  double gap_pruned_min_ = kInf;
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

// A point from the LP or a heuristic becomes the incumbent only if, polished (integers
// rounded, tiny SOS members zeroed) or as it is, it passes checkIncumbent on the original
// model and improves the incumbent (and the cutoff).
BranchAndBound::Candidate BranchAndBound::offer(const std::vector<double>& x, bool heuristic) {
  std::vector<double> p = polishPoint(model_, x, opt_.sos_zero_tol);
  IncumbentCheck c = checkIncumbent(model_, p, tol_);
  if (!c.ok) {
    c = checkIncumbent(model_, x, tol_);
    if (!c.ok) {
      ++res_.solutions_rejected;
      if (opt_.verbosity > 0) std::fprintf(stderr, "milp: candidate rejected: %s\n", c.message.c_str());
      return Candidate::Rejected;
    }
    p = x;
  }
  const double obj = sigma_ * model_.objectiveValue(p);
  if (obj >= user_cutoff_) return Candidate::NotBetter;
  if (has_inc_ && obj >= inc_ - opt_.improvement_tol * std::max(1.0, std::abs(inc_)))
    return Candidate::NotBetter;
  has_inc_ = true;
  inc_ = obj;
  inc_x_ = std::move(p);
  res_.max_bound_violation = c.max_bound_violation;
  res_.max_row_violation = c.max_row_violation;
  res_.max_integrality_violation = c.max_integrality_violation;
  ++res_.solutions_found;
  if (heuristic) ++res_.heuristic_solutions;
  if (opt_.verbosity > 0)
    std::fprintf(stderr, "milp: incumbent %.10g at node %lld (%s) %.2fs\n", sigma_ * inc_,
                 static_cast<long long>(res_.nodes), heuristic ? "heuristic" : "lp", elapsed());
  return Candidate::Accepted;
}

void BranchAndBound::tryRoundAndResolve(const lp::Result& r) {
  if (!opt_.round_and_resolve) return;
  DiveContext ctx{lp_, prop_, is_int_, sos_, opt_, sigma_, pruneThreshold(), timeLeft()};
  const std::int64_t limit =
      rootHeuristicIterations(opt_.round_and_resolve_iteration_factor, lp_.iterations);
  if (auto p = roundAndResolve(ctx, lo_, up_, r.x, limit)) tryCandidate(*p, true);
  lp_.syncBounds(lo_, up_);
  lp_.setBasis(r.basis);
}

void BranchAndBound::tryZeroStartRounding() {
  if (!opt_.zero_start_rounding || has_inc_) return;
  const std::vector<double>& cost = work_.cost();
  bool any = false;  // a column the start puts at 0
  for (int j = 0; j < work_.numColumns(); ++j) {
    any = any || (cost[j] == 0.0 && lp::boundsHoldZeroInside(lo_[j], up_[j]));
    // The start is one of a dual feasible slack basis (d = sigma c there): a cost that asks
    // for a missing bound sends the LP to dual phase 1, and the start would not be taken.
    const double d = sigma_ * cost[j];
    if ((d > 0.0 && std::isinf(lo_[j])) || (d < 0.0 && std::isinf(up_[j]))) return;
  }
  if (!any) return;
  // An LP of its own (the model's rows at the node's bounds), so that the tree's LP keeps its
  // basis, factors and edge weights: the rounding's re-solve runs there too.
  lp::Options options = nodeLpOptions(opt_);
  options.superbasic_start = lp::SuperbasicStart::Always;
  options.algorithm = lp::Algorithm::Dual;  // the start is one of the dual simplex
  NodeLp lp(work_, options);
  lp.syncBounds(lo_, up_);
  const std::int64_t limit =
      rootHeuristicIterations(opt_.round_and_resolve_iteration_factor, lp_.iterations);
  const lp::Result point = lp.solve(timeLeft(), limit);
  if (point.status == core::Status::Optimal) {
    DiveContext ctx{lp, prop_, is_int_, sos_, opt_, sigma_, pruneThreshold(), timeLeft()};
    if (auto p = roundAndResolve(ctx, lo_, up_, point.x, limit)) tryCandidate(*p, true);
  }
  pump_iterations_ += lp.iterations;  // counted with the pump's: LPs of their own
}

void BranchAndBound::tryFeasibilityPump() {
  pump_done_ = true;
  const lp::Options lp_options = nodeLpOptions(opt_);
  const PumpContext ctx{work_, is_int_, sos_, opt_, lp_options, &prop_, sigma_, timeLeft()};
  const std::int64_t budget = rootHeuristicIterations(opt_.pump_iteration_factor, root_iterations_);
  PumpStats stats;
  const auto t0 = Clock::now();
  if (auto p = feasibilityPump(ctx, pump_lo_, pump_up_, pump_x_, budget, &stats))
    tryCandidate(*p, true);
  pump_iterations_ += stats.iterations;
  pump_seconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
}

void BranchAndBound::polishIncumbent() {
  // Only the continuous columns' costs can move: without any, there is nothing to polish.
  bool continuous_cost = false;
  for (int j = 0; j < n_; ++j) continuous_cost |= !is_int_[j] && model_.cost()[j] != 0.0;
  if (!continuous_cost || timeLeft() <= 0.0) return;
  const auto p = finalLpPolish(model_, inc_x_, opt_.sos_zero_tol, timeLeft());
  if (!p) return;
  const IncumbentCheck c = checkIncumbent(model_, *p, tol_);
  if (!c.ok) return;
  inc_x_ = *p;
  inc_ = sigma_ * model_.objectiveValue(inc_x_);
  res_.max_bound_violation = c.max_bound_violation;
  res_.max_row_violation = c.max_row_violation;
  res_.max_integrality_violation = c.max_integrality_violation;
}

// An LP-integral point that fails the check (rounding of the LP tolerances): fix the integer
// columns to their rounded values, re-solve for the continuous ones and offer that point. The
// LP bounds and basis are restored afterwards.
BranchAndBound::Candidate BranchAndBound::repairAndOffer(const std::vector<double>& x,
                                                         const lp::Basis& basis) {
  for (int j = 0; j < n_; ++j)
    if (is_int_[j]) {
      const double v = std::clamp(std::round(x[j]), lo_[j], up_[j]);
      lp_.setBounds(j, v, v);
    }
  const lp::Result r = lp_.solve(timeLeft(), std::numeric_limits<std::int64_t>::max());
  Candidate c = Candidate::Rejected;
  if (r.status == core::Status::Optimal) c = offer(r.x, false);
  lp_.syncBounds(lo_, up_);
  lp_.setBasis(basis);
  return c;
}

void BranchAndBound::offerChildren(Node pref, bool have_pref, Node other, bool have_other,
                                   std::optional<Node>& next) {
  const double t = pruneThreshold();
  if (have_pref && pref.bound >= t) { pruneByBound(pref.bound); have_pref = false; }
  if (have_other && other.bound >= t) { pruneByBound(other.bound); have_other = false; }
  if (!have_pref && have_other) {
    std::swap(pref, other);
    have_pref = true;
    have_other = false;
  }
  if (!have_pref) return;
  // Plunge into the preferred child unless its bound is far from the best open bound.
  bool plunge = true;
  if (has_inc_) {
    const double best = std::min(queue_.bestBound(), pref.bound);
    plunge = pref.bound <= best + opt_.plunge_quot * (inc_ - best);
  }
  if (have_other) queue_.push(std::move(other));
  if (plunge) next = std::move(pref);
  else queue_.push(std::move(pref));
}

void BranchAndBound::processNode(Node node, std::optional<Node>& next) {
  ++res_.nodes;
  res_.max_depth = std::max(res_.max_depth, node.depth);
  lo_ = root_lo_;
  up_ = root_up_;
  const bool sos_child = node.branch_col == kSosBranch;
  if (!applyPath(node.path.get(), lo_, up_)) {
    ++(sos_child ? res_.pruned_sos : res_.pruned_propagation);
    return;
  }
  changed_.clear();
  if (opt_.propagation) {
    const auto t0 = Clock::now();
    seeds_.clear();
    if (node.path)
      for (const BoundChange& c : node.path->changes) seeds_.push_back(c.col);
    const auto outcome = prop_.propagate(lo_, up_, seeds_, !node.path, changed_);
    res_.time_in_propagation += std::chrono::duration<double>(Clock::now() - t0).count();
    if (outcome == DomainPropagator::Outcome::Infeasible) { ++res_.pruned_propagation; return; }
    if (outcome == DomainPropagator::Outcome::InfeasibleSos) { ++res_.pruned_sos; return; }
  }
  lp_.syncBounds(lo_, up_);
  if (node.basis && (!node.path || lp_basis_node_.get() != node.path->parent.get()))
    lp_.setBasis(*node.basis);
  lp_basis_node_.reset();

  lp::Result r;
  double z = 0.0;
  SosBranch sos_branch;
  BranchDecision decision;
  int cut_round = 0;
  bool heuristics_done = false;
  int sb_resolves = 0;
  double sos_left_bound = -kInf, sos_right_bound = -kInf;
  for (int pass = 0;; ++pass) {
    r = solveNodeLp();
    if (node.depth == 0 && r.status == core::Status::Optimal)
      root_basis_ = std::make_shared<const lp::Basis>(r.basis);
    if (r.status == core::Status::Infeasible) { ++res_.pruned_infeasible; return; }
    if (core::isLimit(r.status)) {
      stop_ = true;
      stop_status_ = r.status == core::Status::Interrupted ? core::Status::Interrupted
                                                            : core::Status::TimeLimit;
      queue_.push(std::move(node));
      return;
    }
    if (r.status == core::Status::Unbounded && node.depth == 0) {
      // The relaxation is unbounded: the MILP is unbounded if r.x is a feasible point and the
      // ray moves only continuous non-SOS columns; otherwise nothing is proven.
      std::vector<char> in_sos(n_, 0);
      for (const SosSetView& s : sos_) for (int j : s.members) in_sos[j] = 1;
      bool ray_ok = !r.primal_ray.empty();
      for (int j = 0; j < n_ && ray_ok; ++j)
        if ((is_int_[j] || in_sos[j]) && r.primal_ray[j] != 0.0) ray_ok = false;
      root_status_ = ray_ok && tryCandidate(r.x, false) ? core::Status::Unbounded
                                                        : core::Status::DualInfeasible;
      stop_ = true;
      return;
    }
    if (r.status == core::Status::DualInfeasible && node.depth == 0) {
      root_status_ = core::Status::DualInfeasible;
      stop_ = true;
      return;
    }
    if (r.status != core::Status::Optimal) {
      ++res_.undecided_nodes;
      if (opt_.verbosity > 0)
        std::fprintf(stderr, "milp: node LP undecided (%s) at depth %d\n",
                     std::string(core::toString(r.status)).c_str(), node.depth);
      return;
    }
    // A fixed column takes its value exactly (a basic one may be off by the LP tolerance, and
    // an SOS member fixed to zero must read as zero, else the set stays "violated").
    for (int j = 0; j < n_; ++j)
      if (lo_[j] == up_[j]) r.x[j] = lo_[j];
    z = sigma_ * r.objective;
    if (pass == 0 && node.branch_col >= 0 && node.branch_delta > 0)
      pc_.update(node.branch_col, node.branch_up, (z - node.parent_objective) / node.branch_delta);
    node.bound = std::max(node.bound, z);
    if (z >= pruneThreshold()) { pruneByBound(z); return; }
    if (has_inc_ && opt_.reduced_cost_fixing) {
      for (int j = 0; j < n_; ++j) dmin_[j] = sigma_ * r.reduced_cost[j];
      if (reducedCostTightening(r.x, dmin_, z, pruneThreshold(), is_int_, opt_.integrality_tol,
                                opt_.reduced_cost_tol,
                                lo_, up_, changed_) > 0)
        lp_.syncBounds(lo_, up_);
    }
    // Probing below the root: its fixings hold in this node's subtree only, so they stay in
    // lo_, up_ (the children find them again by probing); no cuts.
    if (node.depth > 0 && opt_.probing && opt_.probing_node_columns > 0 &&
        pass < opt_.probing_node_rounds && nodeProbingPays()) {
      const std::vector<int> cols = prober_.binariesToProbe(
          r.x, lo_, up_, opt_.integrality_tol, opt_.probing_node_columns, probeIntegralAtNodes());
      const auto t0 = Clock::now();
      const std::int64_t work0 = prop_.work();
      const ProbingOutcome o = prober_.probe(lo_, up_, cols, nullptr, 0.0, nullptr);
      res_.time_in_node_probing += std::chrono::duration<double>(Clock::now() - t0).count();
      res_.node_probing_work += prop_.work() - work0;
      res_.probing_fixed += o.fixed;
      ++res_.node_probings;
      if (o.infeasible || o.fixed + o.tightened > 0) ++res_.node_probing_gains;
      if (o.infeasible) {
        ++res_.node_probing_prunes;
        ++res_.pruned_propagation;
        return;
      }
      if (o.fixed + o.tightened > 0) {
        lp_.syncBounds(lo_, up_);
        continue;
      }
    }
    collectCandidates(r.x, is_int_, lo_, up_, opt_.integrality_tol, cands_);
    sos_cands_ = sos_.empty() ? std::vector<SosBranch>{}
                              : sosCandidates(sos_, r.x, opt_.sos_zero_tol,
                                              std::max(1, opt_.sos_strong_candidates));
    sos_branch = sos_cands_.empty() ? SosBranch{} : sos_cands_.front();
    if (cands_.empty() && sos_branch.set < 0) {
      // integral and every SOS holds: the LP optimum is this node's best point
      Candidate c = offer(r.x, false);
      if (c == Candidate::Rejected) c = repairAndOffer(r.x, r.basis);
      if (c == Candidate::Accepted) ++res_.pruned_feasible;
      else if (c == Candidate::NotBetter) ++res_.pruned_bound;
      else ++res_.undecided_nodes;  // no verified point here: no proof is claimed
      return;
    }
    // Round-and-resolve on the root LP before any cut (and again after the cuts, below): the
    // two LP points round differently, and either may give the first incumbent.
    if (node.depth == 0 && cut_round == 0 && !has_inc_) {
      tryRoundAndResolve(r);
      tryZeroStartRounding();
      if (opt_.feasibility_mode && has_inc_) {
        stop_ = true;
        return;
      }
    }
    // Root cutting planes: rounds of cover, SOS-1 clique, Gomory and c-MIR cuts until none is
    // violated, the bound stalls or the cut budget is spent (also when only an SOS is violated:
    // the clique cuts need no fractional integer).
    const bool clique_cuts = opt_.sos_clique_cuts && cliques_.active();
    if (node.depth == 0 && cut_round < opt_.cut_rounds &&
        (!cands_.empty() || (sos_branch.set >= 0 && clique_cuts))) {
      root_bounds_.push_back(z);
      const double scale = opt_.cut_min_progress * std::max(1.0, std::abs(z));
      const int k = static_cast<int>(root_bounds_.size()) - 1;
      const bool progress = k == 0 || (z > root_bounds_[k - 1] + scale &&
                                       (k < opt_.cut_stall_rounds ||
                                        z > root_bounds_[k - opt_.cut_stall_rounds] +
                                                opt_.cut_stall_rounds * scale));
      ++cut_round;
      // Rounds the objective does not move are run on for what probing tightened, but only
      // opt_.probing_root_rounds of them: later ones tighten little and bloat the LP.
      const bool probing_round = !progress && probing_progress_ &&
                                 probing_only_rounds_++ < opt_.probing_root_rounds;
      if ((progress || probing_round) && separateRootCuts(r)) {
        if (root_infeasible_) { ++res_.pruned_propagation; return; }
        continue;  // re-solve the root with the cuts (and the probing's bounds)
      }
      cut_round = opt_.cut_rounds;
    }
    if (!heuristics_done) {
      heuristics_done = true;
      if (opt_.rounding && sos_branch.set < 0) {
        if (auto p = rounding_.round(r.x, opt_.integrality_tol)) tryCandidate(*p, true);
      }
      if (node.depth == 0 && cut_round > 0 && !has_inc_) tryRoundAndResolve(r);
      const std::int64_t dive_limit = diveAllowance();
      if (opt_.diving && (node.depth == 0 || res_.nodes % opt_.dive_frequency == 0) &&
          dive_limit > 0) {
        DiveContext ctx{lp_, prop_, is_int_, sos_, opt_, sigma_, pruneThreshold(), timeLeft()};
        const std::int64_t before = lp_.iterations;
        if (auto p = fractionalDive(ctx, lo_, up_, r.x, dive_limit)) tryCandidate(*p, true);
        dive_lp_iterations_ += lp_.iterations - before;
        lp_.syncBounds(lo_, up_);
        lp_.setBasis(r.basis);
      }
      if (node.depth == 0) rememberRootForPump(r);
      else if (pumpDue()) tryFeasibilityPump();
      if (opt_.feasibility_mode && has_inc_) {
        stop_ = true;
        return;
      }
      if (z >= pruneThreshold()) { pruneByBound(z); return; }
    }
    if (sos_branch.set >= 0 && (opt_.sos_first || cands_.empty())) {
      if (opt_.sos_strong_candidates <= 0 || sb_resolves >= 5 ||
          node.depth > opt_.strong_branch_max_depth)
        break;
      const SosStrongResult sr =
          strongBranchSos(sos_cands_, lp_, r.basis, z, pruneThreshold(), sigma_,
                          opt_.strong_branch_iterations, timeLeft(), sb_stats_.lps);
      if (sr.node_infeasible) { ++res_.pruned_sos; return; }
      if (sr.chosen >= 0) {
        sos_branch = sos_cands_[sr.chosen];
        sos_left_bound = sr.left_bound;
        sos_right_bound = sr.right_bound;
        break;
      }
      // a child is empty: its sibling's fixings hold here; re-solve the node
      ++sb_resolves;
      for (int j : sr.fix_zero) {
        lo_[j] = std::max(lo_[j], 0.0);
        up_[j] = std::min(up_[j], 0.0);
        changed_.push_back(j);
      }
      if (opt_.propagation) {
        seeds_.assign(sr.fix_zero.begin(), sr.fix_zero.end());
        const auto outcome = prop_.propagate(lo_, up_, seeds_, false, changed_);
        if (outcome == DomainPropagator::Outcome::Infeasible) { ++res_.pruned_propagation; return; }
        if (outcome == DomainPropagator::Outcome::InfeasibleSos) { ++res_.pruned_sos; return; }
      }
      lp_.syncBounds(lo_, up_);
      continue;
    }
    if (opt_.branching == BranchingRule::MostFractional) {
      const int k = selectMostFractional(cands_);
      decision.col = cands_[k].col;
      decision.value = cands_[k].value;
      break;
    }
    const bool strong = opt_.branching == BranchingRule::Reliability && sb_resolves < 5 &&
                        node.depth <= opt_.strong_branch_max_depth;
    decision = selectByPseudocosts(cands_, lp_, r.basis, z, pruneThreshold(), sigma_, pc_, opt_,
                                   strong, timeLeft(), sb_stats_);
    if (decision.node_infeasible) { ++res_.pruned_infeasible; return; }
    if (decision.fixings.empty()) break;
    // strong branching proved a side empty: tighten and re-solve this node
    ++sb_resolves;
    for (const BoundChange& c : decision.fixings) {
      lo_[c.col] = std::max(lo_[c.col], c.lower);
      up_[c.col] = std::min(up_[c.col], c.upper);
      changed_.push_back(c.col);
    }
    if (opt_.propagation) {
      seeds_.clear();
      for (const BoundChange& c : decision.fixings) seeds_.push_back(c.col);
      const auto outcome = prop_.propagate(lo_, up_, seeds_, false, changed_);
      if (outcome == DomainPropagator::Outcome::Infeasible) { ++res_.pruned_propagation; return; }
      if (outcome == DomainPropagator::Outcome::InfeasibleSos) { ++res_.pruned_sos; return; }
    }
    lp_.syncBounds(lo_, up_);
    decision = BranchDecision{};
  }

  // The processed node: its own changes plus everything propagated or fixed here.
  auto processed = std::make_shared<NodeData>();
  processed->parent = node.path;
  for (int j : changed_) {
    if (mark_[j]) continue;
    mark_[j] = 1;
    processed->changes.push_back({j, lo_[j], up_[j]});
  }
  for (const BoundChange& c : processed->changes) mark_[c.col] = 0;
  auto basis = std::make_shared<const lp::Basis>(std::move(r.basis));
  lp_basis_node_ = processed;

  Node down, up;
  for (Node* c : {&down, &up}) {
    c->basis = basis;
    c->bound = z;
    c->depth = node.depth + 1;
    c->parent_objective = z;
  }
  if (sos_branch.set >= 0 && (opt_.sos_first || cands_.empty())) {
    if (opt_.verbosity > 1)
      std::fprintf(stderr, "milp: node %lld depth %d z %.10g SOS branch on set %d\n",
                   static_cast<long long>(res_.nodes), node.depth, sigma_ * z, sos_branch.set);
    auto left = std::make_shared<NodeData>();
    auto right = std::make_shared<NodeData>();
    left->parent = right->parent = processed;
    double left_mass = 0.0, right_mass = 0.0;
    for (int j : sos_branch.left_zero) { left->changes.push_back({j, 0.0, 0.0}); left_mass += std::abs(r.x[j]); }
    for (int j : sos_branch.right_zero) { right->changes.push_back({j, 0.0, 0.0}); right_mass += std::abs(r.x[j]); }
    down.path = left;
    up.path = right;
    down.bound = std::max(z, sos_left_bound);
    up.bound = std::max(z, sos_right_bound);
    down.branch_col = up.branch_col = kSosBranch;
    // plunge into the child that moves the LP solution less
    if (left_mass <= right_mass) offerChildren(std::move(down), true, std::move(up), true, next);
    else offerChildren(std::move(up), true, std::move(down), true, next);
    return;
  }
  const int j = decision.col;
  const double v = decision.value, f = v - std::floor(v);
  if (opt_.verbosity > 1)
    std::fprintf(stderr, "milp: node %lld depth %d z %.10g branch x%d = %.12g in [%g, %g]\n",
                 static_cast<long long>(res_.nodes), node.depth, sigma_ * z, j, v, lo_[j], up_[j]);
  auto dpath = std::make_shared<NodeData>();
  auto upath = std::make_shared<NodeData>();
  dpath->parent = upath->parent = processed;
  dpath->changes.push_back({j, lo_[j], std::floor(v)});
  upath->changes.push_back({j, std::ceil(v), up_[j]});
  down.path = dpath;
  up.path = upath;
  down.branch_col = up.branch_col = j;
  down.branch_up = false;
  up.branch_up = true;
  down.branch_delta = f;
  up.branch_delta = 1.0 - f;
  down.bound = std::max(z, decision.down_bound);
  up.bound = std::max(z, decision.up_bound);
  if (f >= 0.5) offerChildren(std::move(up), true, std::move(down), true, next);
  else offerChildren(std::move(down), true, std::move(up), true, next);
}

lp::Result BranchAndBound::solveNodeLp() {
  constexpr std::int64_t kNoLimit = std::numeric_limits<std::int64_t>::max();
  lp::Result r = lp_.solve(timeLeft(), kNoLimit);
  for (int attempt = 0; r.status == core::Status::NumericalTrouble && attempt < 3; ++attempt) {
    ++res_.lp_restarts;
    if (attempt == 0 && root_basis_) {
      lp_.setBasis(*root_basis_);
    } else if (attempt == 2 && cut_rows_ && res_.cuts_added > 0) {
      // Last resort: the LP without the cuts (a relaxation, so its bound stays valid).
      const int first = work_.numRows();
      for (int i = first; i < cut_rows_->size(); ++i) lp_.setRowBounds(i, -kInf, kInf);
      r = lp_.solve(timeLeft(), kNoLimit);
      for (int i = first; i < cut_rows_->size(); ++i)
        lp_.setRowBounds(i, cut_rows_->lower(i), cut_rows_->upper(i));
      break;
    } else {
      lp::Basis slack;
      slack.rows.assign(static_cast<std::size_t>(work_.numRows() + res_.cuts_added), lp::BasisStatus::Basic);
      if (slack.rows.empty()) break;
      for (int j = 0; j < n_; ++j)
        slack.columns.push_back(std::isfinite(lo_[j])   ? lp::BasisStatus::AtLower
                                : std::isfinite(up_[j]) ? lp::BasisStatus::AtUpper
                                                        : lp::BasisStatus::Free);
      lp_.setBasis(slack);
    }
    r = lp_.solve(timeLeft(), kNoLimit);
  }
  return r;
}

// Probing at the root: its fixings and tightenings hold globally, so they go into the root
// bounds every node starts from; its implied bound cuts join the pool. True if the root is
// empty (root_infeasible_) or its bounds moved, so the LP is re-solved before other cuts.
bool BranchAndBound::probeRoot(const lp::Result& r) {
  const std::vector<int> cols = prober_.binariesToProbe(r.x, lo_, up_, opt_.integrality_tol,
                                                        opt_.probing_max_columns, false);
  if (cols.empty()) return false;
  const ProbingOutcome o = prober_.probe(lo_, up_, cols, &r.x, opt_.cut_min_violation, &cuts_);
  ++res_.probing_rounds;
  res_.probing_fixed += o.fixed;
  if (opt_.verbosity > 0)
    std::fprintf(stderr, "milp: probing: %d binaries, %d fixed, %d bounds, %d cuts%s\n", o.probed,
                 o.fixed, o.tightened, o.cuts, o.infeasible ? ", root infeasible" : "");
  if (o.infeasible) {
    root_infeasible_ = true;
    return true;
  }
  if (o.fixed + o.tightened == 0) return false;
  probing_progress_ = true;
  root_lo_ = lo_;
  root_up_ = up_;
  lp_.syncBounds(lo_, up_);
  return true;
}

bool BranchAndBound::separateRootCuts(const lp::Result& r) {
  if (!cut_rows_) cut_rows_.emplace(work_);
  const std::int64_t budget = opt_.max_root_cuts +
      static_cast<std::int64_t>(opt_.cut_rows_factor * work_.numRows()) - res_.cuts_added;
  if (budget <= 0) return false;
  cuts_.clear();
  probing_progress_ = false;
  const bool bounds_moved = opt_.probing && probeRoot(r);
  if (root_infeasible_) return true;
  if (opt_.cover_cuts)
    covers_.separate(r.x, lo_, up_, opt_.cut_min_violation, opt_.max_cuts_per_round, cuts_);
  if (opt_.sos_clique_cuts && cliques_.active())
    cliques_.separate(r.x, lo_, up_, opt_.cut_min_violation, opt_.max_cuts_per_round, cuts_);
  const MirPoint point{r.x, lo_, up_};
  if (opt_.gomory_cuts)
    separateGomory(*cut_rows_, r.basis, point, opt_.integrality_tol, opt_.gomory_max_rows,
                   opt_.mir, cuts_);
  if (opt_.mir_cuts) separateCmir(*cut_rows_, point, opt_.integrality_tol, opt_.mir, cuts_);
  for (Cut& c : cuts_) pool_.add(std::move(c));
  const int take = static_cast<int>(std::min<std::int64_t>(opt_.max_cuts_per_round, budget));
  const std::vector<Cut> chosen =
      pool_.select(r.x, take, opt_.mir.min_efficacy, opt_.cut_max_parallelism);
  if (chosen.empty()) return bounds_moved;
  std::vector<lp::Solver::NewRow> rows;
  rows.reserve(chosen.size());
  for (const Cut& c : chosen) {
    rows.push_back({-kInf, c.upper, c.cols, c.values});
    cut_rows_->addCut(c);
    if (opt_.keep_root_cuts) res_.root_cuts.push_back(c);
  }
  lp_.addRows(rows);
  res_.cuts_added += static_cast<std::int64_t>(chosen.size());
  if (opt_.verbosity > 0)
    std::fprintf(stderr, "milp: root round %zu: z %.10g, %zu cuts (pool %zu)\n",
                 root_bounds_.size(), sigma_ * root_bounds_.back(), chosen.size(), pool_.size());
  return true;
}

void BranchAndBound::progress(bool force) {
  if (opt_.verbosity <= 0) return;
  const double t = elapsed();
  if (!force && t - last_log_ < 5.0) return;
  last_log_ = t;
  // The same gap as the result's: |incumbent - bound| / max(1, |incumbent|).
  const double bound = std::min({queue_.bestBound(), gap_pruned_min_, has_inc_ ? inc_ : kInf});
  const double gap = has_inc_ && std::isfinite(bound)
                         ? std::abs(inc_ - bound) / std::max(1.0, std::abs(inc_))
                         : std::numeric_limits<double>::infinity();
  std::fprintf(stderr,
               "milp: %8lld nodes %7zu open  incumbent %.10g  bound %.10g  gap %.2e  %.1fs\n",
               static_cast<long long>(res_.nodes), queue_.size(),
               has_inc_ ? sigma_ * inc_ : std::nan(""), sigma_ * bound, gap, t);
}

Result BranchAndBound::run() {
  start_ = Clock::now();
  // Integer columns get integral bounds.
  for (int j = 0; j < n_; ++j) {
    if (!is_int_[j]) continue;
    root_lo_[j] = std::ceil(root_lo_[j] - opt_.integrality_tol);
    root_up_[j] = std::floor(root_up_[j] + opt_.integrality_tol);
  }
  bool empty = false;
  for (int j = 0; j < n_; ++j) empty = empty || root_lo_[j] > root_up_[j];
  std::optional<Node> current;
  if (!empty) current = Node{};
  else ++res_.pruned_propagation;

  while (!stop_) {
    if (!current) {
      if (queue_.empty()) break;
      current = queue_.pop();
    }
    if (current->bound >= pruneThreshold()) {
      pruneByBound(current->bound);
      current.reset();
      continue;
    }
    const bool interrupted = opt_.interrupt && opt_.interrupt->load(std::memory_order_relaxed);
    if (interrupted || res_.nodes >= opt_.node_limit || elapsed() >= opt_.time_limit) {
      stop_ = true;
      stop_status_ = interrupted                         ? core::Status::Interrupted
                     : res_.nodes >= opt_.node_limit ? core::Status::NodeLimit
                                                     : core::Status::TimeLimit;
      queue_.push(std::move(*current));
      current.reset();
      break;
    }
    Node node = std::move(*current);
    current.reset();
    processNode(std::move(node), current);
    if (opt_.feasibility_mode && has_inc_) stop_ = true;
    if (current && stop_) queue_.push(std::move(*current)), current.reset();
    progress(false);
  }
  progress(true);

  res_.seconds = elapsed();
  res_.lp_iterations = lp_.iterations + pump_iterations_;
  res_.dive_lp_iterations = dive_lp_iterations_;
  res_.time_in_lp = lp_.seconds + pump_seconds_;
  res_.strong_branch_lps = sb_stats_.lps;
  res_.coefficients_tightened = tightened_;
  res_.open_nodes = static_cast<std::int64_t>(queue_.size());
  double bound;  // minimisation form
  if (root_status_) {
    res_.status = *root_status_;
    bound = -kInf;
  } else if (stop_ && stop_status_ != core::Status::NotSolved) {
    res_.status = stop_status_;
    bound = std::min({queue_.bestBound(), gap_pruned_min_, inc_});
  } else if (opt_.feasibility_mode && has_inc_) {
    res_.status = core::Status::Feasible;
    bound = std::min({queue_.bestBound(), gap_pruned_min_, inc_});
  } else if (res_.undecided_nodes > 0) {
    res_.status = core::Status::NumericalTrouble;
    bound = -kInf;
  } else {
    res_.status = has_inc_ ? core::Status::Optimal : core::Status::Infeasible;
    bound = std::min(gap_pruned_min_, inc_);
  }
  if (has_inc_ && opt_.final_lp_polish) polishIncumbent();
  res_.has_solution = has_inc_;
  if (has_inc_) {
    res_.x = inc_x_;
    res_.objective = model_.objectiveValue(res_.x);
    res_.gap = std::isfinite(bound) ? std::abs(inc_ - bound) / std::max(1.0, std::abs(inc_)) : kInf;
  }
  res_.bound = sigma_ * bound;
  return res_;
}

}  // namespace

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
    if (options_.verbosity > 0) std::fprintf(stderr, "milp: point fails the original model: %s\n", c.message.c_str());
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
