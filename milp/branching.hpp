#pragma once
/// \file branching.hpp
/// Choosing the integer column to branch on.
///  - Most fractional: the column maximising min(f_j, 1 - f_j) (baseline).
///  - Pseudocost: the product score of pseudocosts.hpp.
///  - Reliability branching (Achterberg, Koch, Martin 2005, "Branching rules revisited",
///    Oper. Res. Letters 33): pseudocost branching, except that a column whose pseudocosts
///    rest on fewer than `reliability` observations on a side is evaluated by strong branching
///    (both child LPs solved with a small iteration limit, the gains then also recorded as
///    pseudocost observations). Candidates are visited in order of their pseudocost score, at
///    most `strong_branch_candidates` of them, stopping after `strong_branch_lookahead` strong
///    branchings without a new best. A child found infeasible (or cut off) by strong branching
///    fixes the column to the other side at this node (a valid deduction); both children so
///    makes the node infeasible.
#include <cstdint>
#include <vector>

#include "lp/lp_result.hpp"
#include "milp/milp_options.hpp"
#include "milp/node_lp.hpp"
#include "milp/node_queue.hpp"
#include "milp/pseudocosts.hpp"

namespace discern::milp {

struct BranchCandidate {
  int col;
  double value;  ///< x*_j
  double frac;   ///< x*_j - floor(x*_j)
};

struct BranchDecision {
  int col = -1;          ///< column to branch on (-1: none chosen)
  double value = 0.0;
  double down_bound = -std::numeric_limits<double>::infinity();  ///< child bound (min form)
  double up_bound = -std::numeric_limits<double>::infinity();
  // deductions of strong branching: tighten these columns, then re-solve the node
  std::vector<BoundChange> fixings;
  bool node_infeasible = false;
};

/// Fills the fractional integer columns of x (with lo < up) into `out`.
void collectCandidates(const std::vector<double>& x, const std::vector<char>& is_int,
                       const std::vector<double>& lo, const std::vector<double>& up,
                       double integrality_tol, std::vector<BranchCandidate>& out);

/// The most fractional candidate (ties: the first).
int selectMostFractional(const std::vector<BranchCandidate>& candidates);

/// Pseudocost (use_strong = false) or reliability branching.
/// `node_objective` and `cutoff` are in minimisation form; sigma = +1 (min) / -1 (max)
/// converts LP objectives; `basis` is the node's optimal basis, restored after each probe.
struct StrongBranchStats {
  std::int64_t lps = 0;
};
BranchDecision selectByPseudocosts(std::vector<BranchCandidate>& candidates, NodeLp& lp,
                                   const lp::Basis& basis, double node_objective, double cutoff,
                                   double sigma, Pseudocosts& pc, const Options& options,
                                   bool use_strong, double time_left, StrongBranchStats& stats);

}  // namespace discern::milp
