#include "milp/node_processor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace discern::milp {

namespace {
constexpr int kMaxStrongResolves = 5;  ///< re-solves of one node after strong branching's deductions
}  // namespace

void NodeProcessor::run(std::optional<Node>& next) {
  ++s_.res_.nodes;
  s_.res_.max_depth = std::max(s_.res_.max_depth, node_.depth);
  if (!propagate()) return;
  for (int pass = 0;; ++pass) {
    if (solveAndPrune(pass) == Step::Done) return;
    const Step probed = probe(pass);
    if (probed == Step::Done) return;
    if (probed == Step::Resolve) continue;
    collectCandidates(r_.x, s_.is_int_, s_.lo_, s_.up_, s_.opt_.integrality_tol, s_.cands_);
    s_.sos_cands_ = s_.sos_.empty()
                        ? std::vector<SosBranch>{}
                        : sosCandidates(s_.sos_, r_.x, s_.opt_.sos_zero_tol,
                                        std::max(1, s_.opt_.sos_strong_candidates));
    sos_branch_ = s_.sos_cands_.empty() ? SosBranch{} : s_.sos_cands_.front();
    if (s_.cands_.empty() && sos_branch_.set < 0) {
      leaf();
      return;
    }
    const Step round = rootRound();
    if (round == Step::Done) return;
    if (round == Step::Resolve) continue;
    if (heuristics() == Step::Done) return;
    const Step chosen = chooseBranching();
    if (chosen == Step::Done) return;
    if (chosen == Step::Resolve) continue;
    break;
  }
  branch(next);
}

NodeProcessor::Step NodeProcessor::stopHere() {
  s_.stop_ = true;
  s_.unfinished_bound_ = std::min(s_.unfinished_bound_, node_.bound);
  return Step::Done;
}

bool NodeProcessor::propagate() {
  BranchAndBound& s = s_;
  s.lo_ = s.root_lo_;
  s.up_ = s.root_up_;
  const bool sos_child = node_.branch_col == BranchAndBound::kSosBranch;
  if (!applyPath(node_.path.get(), s.lo_, s.up_)) {
    ++(sos_child ? s.res_.pruned_sos : s.res_.pruned_propagation);
    return false;
  }
  s.changed_.clear();
  if (s.opt_.propagation) {
    const auto t0 = BranchAndBound::Clock::now();
    s.seeds_.clear();
    if (node_.path)
      for (const BoundChange& c : node_.path->changes) s.seeds_.push_back(c.col);
    const auto outcome = s.prop_.propagate(s.lo_, s.up_, s.seeds_, !node_.path, s.changed_);
    s.res_.time_in_propagation +=
        std::chrono::duration<double>(BranchAndBound::Clock::now() - t0).count();
    if (node_.branch_col >= 0)
      s.pc_.addInferences(node_.branch_col, node_.branch_up, static_cast<int>(s.changed_.size()));
    if (outcome == DomainPropagator::Outcome::Infeasible) {
      ++s.res_.pruned_propagation;
      s.scorePropagationConflict();
      return false;
    }
    if (outcome == DomainPropagator::Outcome::InfeasibleSos) { ++s.res_.pruned_sos; return false; }
  }
  s.lp_.syncBounds(s.lo_, s.up_);
  if (node_.basis && (!node_.path || s.lp_basis_node_.get() != node_.path->parent.get()))
    s.lp_.setBasis(*node_.basis);
  s.lp_basis_node_.reset();
  return true;
}

NodeProcessor::Step NodeProcessor::solveAndPrune(int pass) {
  BranchAndBound& s = s_;
  r_ = s.solveNodeLp();
  if (node_.depth == 0 && r_.status == core::Status::Optimal)
    s.root_basis_ = std::make_shared<const lp::Basis>(r_.basis);
  if (r_.status != core::Status::Optimal) return lpNotOptimal();
  // A fixed column takes its value exactly (a basic one may be off by the LP tolerance, and
  // an SOS member fixed to zero must read as zero, else the set stays "violated").
  for (int j = 0; j < s.n_; ++j)
    if (s.lo_[j] == s.up_[j]) r_.x[j] = s.lo_[j];
  z_ = s.sigma_ * r_.objective;
  if (pass == 0 && node_.branch_col >= 0 && node_.branch_delta > 0)
    s.pc_.update(node_.branch_col, node_.branch_up,
                 (z_ - node_.parent_objective) / node_.branch_delta);
  node_.bound = std::max(node_.bound, z_);
  if (z_ >= s.pruneThreshold()) {
    s.pruneByBound(z_);
    return Step::Done;
  }
  if (s.has_inc_ && s.opt_.reduced_cost_fixing) {
    for (int j = 0; j < s.n_; ++j) s.dmin_[j] = s.sigma_ * r_.reduced_cost[j];
    if (reducedCostTightening(r_.x, s.dmin_, z_, s.pruneThreshold(), s.is_int_,
                              s.opt_.integrality_tol, s.opt_.reduced_cost_tol, s.lo_, s.up_,
                              s.changed_) > 0)
      s.lp_.syncBounds(s.lo_, s.up_);
  }
  return Step::Continue;
}

NodeProcessor::Step NodeProcessor::lpNotOptimal() {
  BranchAndBound& s = s_;
  if (r_.status == core::Status::Infeasible) {
    ++s.res_.pruned_infeasible;
    s.learnConflict(r_.farkas_row);
    return Step::Done;
  }
  if (core::isLimit(r_.status)) {
    s.stop_ = true;
    s.stop_status_ = r_.status == core::Status::Interrupted ? core::Status::Interrupted
                                                             : core::Status::TimeLimit;
    s.queue_.push(std::move(node_));
    return Step::Done;
  }
  if (r_.status == core::Status::Unbounded && node_.depth == 0) {
    unboundedRoot();
    return Step::Done;
  }
  if (r_.status == core::Status::DualInfeasible && node_.depth == 0) {
    s.root_status_ = core::Status::DualInfeasible;
    s.stop_ = true;
    return Step::Done;
  }
  ++s.res_.undecided_nodes;
  if (s.opt_.verbosity > 0)
    std::fprintf(stderr, "milp: node LP undecided (%s) at depth %d\n",
                 std::string(core::toString(r_.status)).c_str(), node_.depth);
  return Step::Done;
}

void NodeProcessor::unboundedRoot() {
  BranchAndBound& s = s_;
  std::vector<char> in_sos(s.n_, 0);
  for (const SosSetView& set : s.sos_)
    for (int j : set.members) in_sos[j] = 1;
  bool ray_ok = !r_.primal_ray.empty();
  for (int j = 0; j < s.n_ && ray_ok; ++j)
    if ((s.is_int_[j] || in_sos[j]) && r_.primal_ray[j] != 0.0) ray_ok = false;
  s.root_status_ = ray_ok && s.tryCandidate(r_.x, false) ? core::Status::Unbounded
                                                          : core::Status::DualInfeasible;
  s.stop_ = true;
}

// Probing below the root: its fixings hold in this node's subtree only, so they stay in
// lo_, up_ (the children find them again by probing); no cuts.
NodeProcessor::Step NodeProcessor::probe(int pass) {
  BranchAndBound& s = s_;
  const Options& o = s.opt_;
  if (node_.depth == 0 || !o.probing || o.probing_node_columns <= 0 ||
      pass >= o.probing_node_rounds || !s.nodeProbingPays())
    return Step::Continue;
  const std::vector<int> cols = s.prober_.binariesToProbe(
      r_.x, s.lo_, s.up_, o.integrality_tol, o.probing_node_columns, s.probeIntegralAtNodes());
  const auto t0 = BranchAndBound::Clock::now();
  const std::int64_t work0 = s.prop_.work();
  const ProbingOutcome p = s.prober_.probe(s.lo_, s.up_, cols, nullptr, 0.0, nullptr);
  s.res_.time_in_node_probing +=
      std::chrono::duration<double>(BranchAndBound::Clock::now() - t0).count();
  s.res_.node_probing_work += s.prop_.work() - work0;
  s.res_.probing_fixed += p.fixed;
  ++s.res_.node_probings;
  if (p.infeasible || p.fixed + p.tightened > 0) ++s.res_.node_probing_gains;
  if (p.infeasible) {
    ++s.res_.node_probing_prunes;
    ++s.res_.pruned_propagation;
    return Step::Done;
  }
  if (p.fixed + p.tightened == 0) return Step::Continue;
  s.lp_.syncBounds(s.lo_, s.up_);
  return Step::Resolve;
}

void NodeProcessor::leaf() {
  BranchAndBound& s = s_;
  BranchAndBound::Candidate c = s.offer(r_.x, false);
  if (c == BranchAndBound::Candidate::Rejected) c = s.repairAndOffer(r_.x, r_.basis);
  if (c == BranchAndBound::Candidate::Accepted) ++s.res_.pruned_feasible;
  else if (c == BranchAndBound::Candidate::NotBetter) ++s.res_.pruned_bound;
  else ++s.res_.undecided_nodes;  // no verified point here: no proof is claimed
}

NodeProcessor::Step NodeProcessor::rootRound() {
  BranchAndBound& s = s_;
  const Options& o = s.opt_;
  if (node_.depth != 0) return Step::Continue;
  // Round-and-resolve on the root LP before any cut (and again after the cuts, in
  // heuristics()): the two LP points round differently, and either may give the first incumbent.
  if (cut_round_ == 0 && !s.has_inc_) {
    s.tryRoundAndResolve(r_);
    s.tryZeroStartRounding();
    if (o.feasibility_mode && s.has_inc_) return stopHere();
  }
  // Root cutting planes: rounds of cover, SOS-1 clique, Gomory and c-MIR cuts until none is
  // violated, the bound stalls or the cut budget is spent (also when only an SOS is violated:
  // the clique cuts need no fractional integer).
  const bool clique_cuts = o.sos_clique_cuts && s.cliques_.active();
  if (cut_round_ >= o.cut_rounds || (s.cands_.empty() && !(sos_branch_.set >= 0 && clique_cuts)))
    return Step::Continue;
  s.root_bounds_.push_back(z_);
  const double scale = o.cut_min_progress * std::max(1.0, std::abs(z_));
  const int k = static_cast<int>(s.root_bounds_.size()) - 1;
  const bool progress =
      k == 0 || (z_ > s.root_bounds_[k - 1] + scale &&
                 (k < o.cut_stall_rounds ||
                  z_ > s.root_bounds_[k - o.cut_stall_rounds] + o.cut_stall_rounds * scale));
  ++cut_round_;
  // Rounds the objective does not move are run on for what probing tightened, but only
  // o.probing_root_rounds of them: later ones tighten little and bloat the LP.
  const bool probing_round =
      !progress && s.probing_progress_ && s.probing_only_rounds_++ < o.probing_root_rounds;
  if ((progress || probing_round) && s.separateRootCuts(r_)) {
    if (s.root_infeasible_) {
      ++s.res_.pruned_propagation;
      return Step::Done;
    }
    return Step::Resolve;  // the root with the cuts (and the probing's bounds)
  }
  cut_round_ = o.cut_rounds;
  return Step::Continue;
}

NodeProcessor::Step NodeProcessor::heuristics() {
  BranchAndBound& s = s_;
  const Options& o = s.opt_;
  if (heuristics_done_) return Step::Continue;
  heuristics_done_ = true;
  if (o.rounding && sos_branch_.set < 0) {
    if (auto p = s.rounding_.round(r_.x, o.integrality_tol)) s.tryCandidate(*p, true);
  }
  if (node_.depth == 0 && cut_round_ > 0 && !s.has_inc_) s.tryRoundAndResolve(r_);
  if (o.diving && (node_.depth == 0 || s.res_.nodes % o.dive_frequency == 0)) s.tryDive(r_);
  if (node_.depth == 0) s.rememberRootForPump(r_);
  else if (s.pumpDue()) s.tryFeasibilityPump();
  if (o.feasibility_mode && s.has_inc_) return stopHere();
  if (z_ >= s.pruneThreshold()) {
    s.pruneByBound(z_);
    return Step::Done;
  }
  return Step::Continue;
}

NodeProcessor::Step NodeProcessor::chooseBranching() {
  const Options& o = s_.opt_;
  if (sos_branch_.set >= 0 && (o.sos_first || s_.cands_.empty())) return strongBranchSos();
  if (o.branching == BranchingRule::MostFractional) {
    const int k = selectMostFractional(s_.cands_);
    decision_.col = s_.cands_[k].col;
    decision_.value = s_.cands_[k].value;
    return Step::Continue;
  }
  return strongBranchIntegers();
}

NodeProcessor::Step NodeProcessor::strongBranchSos() {
  BranchAndBound& s = s_;
  const Options& o = s.opt_;
  if (o.sos_strong_candidates <= 0 || sb_resolves_ >= kMaxStrongResolves ||
      node_.depth > o.strong_branch_max_depth)
    return Step::Continue;
  const SosStrongResult sr =
      milp::strongBranchSos(s.sos_cands_, s.lp_, r_.basis, z_, s.pruneThreshold(), s.sigma_,
                            o.strong_branch_iterations, s.timeLeft(), s.sb_stats_.lps);
  if (sr.node_infeasible) {
    ++s.res_.pruned_sos;
    return Step::Done;
  }
  if (sr.chosen >= 0) {
    sos_branch_ = s.sos_cands_[sr.chosen];
    sos_left_bound_ = sr.left_bound;
    sos_right_bound_ = sr.right_bound;
    return Step::Continue;
  }
  // a child is empty: its sibling's fixings hold here; re-solve the node
  std::vector<BoundChange> zeros;
  for (int j : sr.fix_zero) zeros.push_back({j, 0.0, 0.0});
  return tighten(zeros);
}

NodeProcessor::Step NodeProcessor::strongBranchIntegers() {
  BranchAndBound& s = s_;
  const Options& o = s.opt_;
  const bool strong = o.branching == BranchingRule::Reliability &&
                      sb_resolves_ < kMaxStrongResolves && node_.depth <= o.strong_branch_max_depth;
  decision_ = selectByPseudocosts(s.cands_, s.lp_, r_.basis, z_, s.pruneThreshold(), s.sigma_,
                                  s.pc_, o, strong, s.timeLeft(), s.sb_stats_);
  if (decision_.node_infeasible) {
    ++s.res_.pruned_infeasible;
    return Step::Done;
  }
  if (decision_.fixings.empty()) return Step::Continue;
  // strong branching proved a side empty: tighten and re-solve this node
  const std::vector<BoundChange> fixings = std::move(decision_.fixings);
  decision_ = BranchDecision{};
  return tighten(fixings);
}

NodeProcessor::Step NodeProcessor::tighten(const std::vector<BoundChange>& changes) {
  BranchAndBound& s = s_;
  ++sb_resolves_;
  for (const BoundChange& c : changes) {
    s.lo_[c.col] = std::max(s.lo_[c.col], c.lower);
    s.up_[c.col] = std::min(s.up_[c.col], c.upper);
    s.changed_.push_back(c.col);
  }
  if (s.opt_.propagation) {
    s.seeds_.clear();
    for (const BoundChange& c : changes) s.seeds_.push_back(c.col);
    const auto outcome = s.prop_.propagate(s.lo_, s.up_, s.seeds_, false, s.changed_);
    if (outcome == DomainPropagator::Outcome::Infeasible) { ++s.res_.pruned_propagation; return Step::Done; }
    if (outcome == DomainPropagator::Outcome::InfeasibleSos) { ++s.res_.pruned_sos; return Step::Done; }
  }
  s.lp_.syncBounds(s.lo_, s.up_);
  return Step::Resolve;
}

std::shared_ptr<NodeData> NodeProcessor::processedPath() const {
  BranchAndBound& s = s_;
  auto processed = std::make_shared<NodeData>();
  processed->parent = node_.path;
  for (int j : s.changed_) {
    if (s.mark_[j]) continue;
    s.mark_[j] = 1;
    processed->changes.push_back({j, s.lo_[j], s.up_[j]});
  }
  for (const BoundChange& c : processed->changes) s.mark_[c.col] = 0;
  return processed;
}

void NodeProcessor::branch(std::optional<Node>& next) {
  BranchAndBound& s = s_;
  std::shared_ptr<const NodeData> processed = processedPath();
  auto basis = std::make_shared<const lp::Basis>(std::move(r_.basis));
  s.lp_basis_node_ = processed;
  Node down, up;
  for (Node* c : {&down, &up}) {
    c->basis = basis;
    c->bound = z_;
    c->depth = node_.depth + 1;
    c->parent_objective = z_;
  }
  if (sos_branch_.set >= 0 && (s.opt_.sos_first || s.cands_.empty())) {
    branchSos(next, processed, down, up);
    return;
  }
  const int j = decision_.col;
  const double v = decision_.value, f = v - std::floor(v);
  if (s.opt_.verbosity > 2)
    std::fprintf(stderr, "milp: node %lld depth %d z %.10g branch x%d = %.12g in [%g, %g]\n",
                 static_cast<long long>(s.res_.nodes), node_.depth, s.sigma_ * z_, j, v,
                 s.lo_[j], s.up_[j]);
  auto dpath = std::make_shared<NodeData>();
  auto upath = std::make_shared<NodeData>();
  dpath->parent = upath->parent = processed;
  dpath->changes.push_back({j, s.lo_[j], std::floor(v)});
  upath->changes.push_back({j, std::ceil(v), s.up_[j]});
  down.path = dpath;
  up.path = upath;
  down.branch_col = up.branch_col = j;
  down.branch_up = false;
  up.branch_up = true;
  down.branch_delta = f;
  up.branch_delta = 1.0 - f;
  down.bound = std::max(z_, decision_.down_bound);
  up.bound = std::max(z_, decision_.up_bound);
  if (f >= 0.5) s.offerChildren(std::move(up), true, std::move(down), true, next);
  else s.offerChildren(std::move(down), true, std::move(up), true, next);
}

void NodeProcessor::branchSos(std::optional<Node>& next, std::shared_ptr<const NodeData> processed,
                              Node& down, Node& up) {
  BranchAndBound& s = s_;
  if (s.opt_.verbosity > 2)
    std::fprintf(stderr, "milp: node %lld depth %d z %.10g SOS branch on set %d\n",
                 static_cast<long long>(s.res_.nodes), node_.depth, s.sigma_ * z_,
                 sos_branch_.set);
  auto left = std::make_shared<NodeData>();
  auto right = std::make_shared<NodeData>();
  left->parent = right->parent = processed;
  double left_mass = 0.0, right_mass = 0.0;
  for (int j : sos_branch_.left_zero) {
    left->changes.push_back({j, 0.0, 0.0});
    left_mass += std::abs(r_.x[j]);
  }
  for (int j : sos_branch_.right_zero) {
    right->changes.push_back({j, 0.0, 0.0});
    right_mass += std::abs(r_.x[j]);
  }
  down.path = left;
  up.path = right;
  down.bound = std::max(z_, sos_left_bound_);
  up.bound = std::max(z_, sos_right_bound_);
  down.branch_col = up.branch_col = BranchAndBound::kSosBranch;
  // plunge into the child that moves the LP solution less
  if (left_mass <= right_mass) s.offerChildren(std::move(down), true, std::move(up), true, next);
  else s.offerChildren(std::move(up), true, std::move(down), true, next);
}

}  // namespace discern::milp
