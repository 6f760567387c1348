#include "milp/branch_and_bound.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <span>

#include "milp/coefficient_tightening.hpp"
#include "milp/node_processor.hpp"

namespace discern::milp {

namespace {

constexpr double kInf = core::kInf;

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

}  // namespace

BranchAndBound::BranchAndBound(const core::Model& model, const Options& options)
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
      pc_(n_, options.branch_conflict_weight, options.branch_inference_weight),
      rounding_(work_),
      covers_(work_),
      cliques_(work_, options.sos_clique_max_set),
      prober_(prop_, is_int_, options.min_continuous_tightening),
      conflicts_(n_, options.conflict_analysis ? options.conflict_pool_size : 0),
      conflict_analysis_(n_, options),
      cut_rows_(std::in_place, work_),
      lp_(work_, nodeLpOptions(options)),
      mark_(n_, 0),
      dmin_(n_, 0.0) {
  for (int j = 0; j < n_; ++j) is_int_[j] = model.types()[j] == core::VarType::Integer;
  obj_step_ = objectiveStep(model, is_int_, opt_.max_objective_denominator);
  user_cutoff_ = std::isnan(opt_.objective_cutoff) ? kInf : sigma_ * opt_.objective_cutoff;
  tol_.feasibility = opt_.feasibility_tol;
  tol_.integrality = opt_.integrality_tol;
  tol_.sos_zero = opt_.sos_zero_tol;
  if (opt_.conflict_analysis) prop_.attachConflicts(&conflicts_);
}

void BranchAndBound::learnConflict(const std::vector<double>& farkas) {
  if (!opt_.conflict_analysis || farkas.empty()) return;
  auto c = conflict_analysis_.dualProof(*cut_rows_, farkas, lo_, up_, root_lo_, root_up_);
  if (!c) return;
  ++res_.conflicts;
  // A positive coefficient's term is bounded by the upper bound the node lowered.
  for (std::size_t k = 0; k < c->cols.size(); ++k) pc_.addConflict(c->cols[k], c->values[k] < 0);
  if (opt_.keep_conflicts) {
    Cut row{c->cols, c->values, -c->lower};  // a x >= lower as -a x <= -lower
    for (double& v : row.values) v = -v;
    res_.conflict_rows.push_back(std::move(row));
  }
  conflicts_.add(std::move(c->cols), std::move(c->values), c->lower);
}

void BranchAndBound::scorePropagationConflict() {
  std::span<const int> cols;
  std::span<const double> values;
  double sign = 1.0;  // +1: a row of the form a x >= l (conflicts); the model's rows: by side
  if (prop_.failedConflict() >= 0) {
    cols = conflicts_.cols(prop_.failedConflict());
    values = conflicts_.values(prop_.failedConflict());
  } else if (prop_.failedRow() >= 0) {
    cols = cut_rows_->cols(prop_.failedRow());
    values = cut_rows_->values(prop_.failedRow());
    // The side the node violated: the minimal activity above the upper bound, or else the
    // maximal activity below the lower bound.
    double minact = 0.0;
    for (std::size_t k = 0; k < cols.size(); ++k)
      minact += values[k] * (values[k] > 0 ? lo_[cols[k]] : up_[cols[k]]);
    if (minact > cut_rows_->upper(prop_.failedRow())) sign = -1.0;
  } else {
    return;
  }
  for (std::size_t k = 0; k < cols.size(); ++k) {
    const int j = cols[k];
    const double a = sign * values[k];  // the row as a x >= l: a > 0 needs x_j large
    if (a > 0 ? up_[j] < root_up_[j] : lo_[j] > root_lo_[j]) pc_.addConflict(j, a < 0);
  }
}

double BranchAndBound::pruneThreshold() const {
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

void BranchAndBound::pruneByBound(double bound) {
  ++res_.pruned_bound;
  if (!has_inc_ || bound >= inc_) return;
  if (obj_step_ > 0.0 &&
      bound > inc_ - obj_step_ + opt_.integral_objective_margin + 1e-9 * std::abs(inc_))
    return;
  gap_pruned_min_ = std::min(gap_pruned_min_, bound);
}

bool BranchAndBound::nodeProbingPays() const {
  const double lp_work =
      lpIterationWork() * static_cast<double>(lp_.iterations + pump_iterations_);
  const double probing_work = static_cast<double>(res_.node_probing_work);
  return opt_.probing_node_work_share > 0.0 &&
         probing_work <= opt_.probing_node_work_share * (lp_work + probing_work) &&
         (res_.node_probings < opt_.probing_node_trial ||
          res_.node_probing_gains >=
              opt_.probing_node_min_success * static_cast<double>(res_.node_probings));
}

double BranchAndBound::lpIterationWork() const {
  return opt_.lp_iteration_work +
         opt_.lp_iteration_nonzero_work * static_cast<double>(work_.matrix().nonzeros());
}

bool BranchAndBound::probeIntegralAtNodes() const {
  return opt_.probing_node_integral &&
         (res_.node_probings < opt_.probing_node_trial ||
          res_.node_probing_prunes >=
              opt_.probing_node_min_prunes * static_cast<double>(res_.node_probings));
}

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
      if (opt_.verbosity > 1) std::fprintf(stderr, "milp: candidate rejected: %s\n", c.message.c_str());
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

void BranchAndBound::progress(bool force, const std::optional<Node>& current) {
  if (opt_.verbosity <= 0) return;
  const double t = elapsed();
  if (!force && t - last_log_ < opt_.progress_interval) return;
  last_log_ = t;
  // The same bound and gap as the result's: |incumbent - bound| / max(1, |incumbent|).
  double bound = std::min({queue_.bestBound(), gap_pruned_min_, unfinished_bound_,
                           has_inc_ ? inc_ : kInf});
  if (current) bound = std::min(bound, current->bound);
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
    NodeProcessor(*this, std::move(node)).run(current);
    if (opt_.feasibility_mode && has_inc_) stop_ = true;
    if (current && stop_) queue_.push(std::move(*current)), current.reset();
    progress(false, current);
  }
  progress(true, current);

  finish();
  return res_;
}

void BranchAndBound::finish() {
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
    bound = std::min({queue_.bestBound(), gap_pruned_min_, unfinished_bound_, inc_});
  } else if (opt_.feasibility_mode && has_inc_) {
    res_.status = core::Status::Feasible;
    bound = std::min({queue_.bestBound(), gap_pruned_min_, unfinished_bound_, inc_});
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
}


}  // namespace discern::milp
