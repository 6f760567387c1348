#include "milp/branching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace discern::milp {

void collectCandidates(const std::vector<double>& x, const std::vector<char>& is_int,
                       const std::vector<double>& lo, const std::vector<double>& up,
                       double integrality_tol, std::vector<BranchCandidate>& out) {
  out.clear();
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (!is_int[j] || lo[j] == up[j]) continue;
    const double f = x[j] - std::floor(x[j]);
    if (f > integrality_tol && f < 1.0 - integrality_tol)
      out.push_back({static_cast<int>(j), x[j], f});
  }
}

int selectMostFractional(const std::vector<BranchCandidate>& candidates) {
  int best = -1;
  double best_score = -1.0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const double s = std::min(candidates[k].frac, 1.0 - candidates[k].frac);
    if (s > best_score) {
      best_score = s;
      best = static_cast<int>(k);
    }
  }
  return best;
}

BranchDecision selectByPseudocosts(std::vector<BranchCandidate>& cands, NodeLp& lp,
                                   const lp::Basis& basis, double z, double cutoff, double sigma,
                                   Pseudocosts& pc, const Options& opt, bool use_strong,
                                   double time_left, StrongBranchStats& stats) {
  BranchDecision d;
  if (cands.empty()) return d;
  // Order by pseudocost score, ties by fractionality (which decides when all gains are zero,
  // as in the feasibility problems).
  auto closeness = [](const BranchCandidate& c) { return std::min(c.frac, 1.0 - c.frac); };
  std::vector<double> score(cands.size());
  std::vector<int> order(cands.size());
  for (std::size_t k = 0; k < cands.size(); ++k) {
    score[k] = pc.score(cands[k].col, cands[k].frac);
    order[k] = static_cast<int>(k);
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (score[a] != score[b]) return score[a] > score[b];
    return closeness(cands[a]) > closeness(cands[b]);
  });
  int best = -1;
  double best_score = -1.0;
  std::vector<double> down_bound(cands.size(), -std::numeric_limits<double>::infinity());
  std::vector<double> up_bound(cands.size(), -std::numeric_limits<double>::infinity());
  int strong_done = 0, since_improvement = 0;
  const auto t_start = lp.seconds;
  for (int k : order) {
    const BranchCandidate& c = cands[k];
    const bool unreliable = !pc.reliable(c.col, opt.reliability);
    if (!use_strong || !unreliable || strong_done >= opt.strong_branch_candidates ||
        since_improvement >= opt.strong_branch_lookahead ||
        lp.seconds - t_start > 0.5 * time_left) {
      if (score[k] > best_score) {
        best_score = score[k];
        best = k;
      }
      continue;
    }
    // Strong branching on c: both children with the iteration limit, then back to the node.
    const double lo = lp.lower()[c.col], up = lp.upper()[c.col];
    const double down_ub = std::floor(c.value), up_lb = std::ceil(c.value);
    double gain[2] = {0.0, 0.0};
    bool cut[2] = {false, false};
    for (int side = 0; side < 2; ++side) {
      if (side == 0) lp.setBounds(c.col, lo, down_ub);
      else lp.setBounds(c.col, up_lb, up);
      const lp::Result r = lp.solve(std::max(0.0, time_left), opt.strong_branch_iterations);
      ++stats.lps;
      lp.setBounds(c.col, lo, up);
      lp.setBasis(basis);
      const double delta = side == 0 ? c.frac : 1.0 - c.frac;
      if (r.status == core::Status::Infeasible) {
        cut[side] = true;
      } else if (r.status == core::Status::Optimal || r.status == core::Status::IterationLimit) {
        const double obj = sigma * r.objective;
        gain[side] = std::max(0.0, obj - z);
        if (r.status == core::Status::Optimal && obj >= cutoff) cut[side] = true;
        pc.update(c.col, side == 1, gain[side] / delta);
        if (r.status == core::Status::Optimal) (side == 0 ? down_bound : up_bound)[k] = obj;
      }
    }
    ++strong_done;
    if (cut[0] && cut[1]) {
      d.node_infeasible = true;
      return d;
    }
    if (cut[0] || cut[1]) {
      // one child is empty: the column moves to the other side at this node
      if (cut[0]) d.fixings.push_back({c.col, up_lb, up});
      else d.fixings.push_back({c.col, lo, down_ub});
      continue;
    }
    const double s = pc.score(c.col, gain[0], gain[1]);
    score[k] = s;
    if (s > best_score) {
      best_score = s;
      best = k;
      since_improvement = 0;
    } else {
      ++since_improvement;
    }
  }
  if (!d.fixings.empty()) return d;  // re-solve the node first
  if (best < 0) best = order[0];
  d.col = cands[best].col;
  d.value = cands[best].value;
  d.down_bound = down_bound[best];
  d.up_bound = up_bound[best];
  return d;
}

}  // namespace discern::milp
