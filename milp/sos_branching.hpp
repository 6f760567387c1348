#pragma once
/// \file sos_branching.hpp
/// Branching on special ordered sets (Beale & Tomlin 1970, "Special facilities in a general
/// mathematical programming system for non-convex problems using ordered sets of variables"). For a violated set with members x_1..x_n in weight order
/// (w_1 < ... < w_n) and LP values x*, the weighted centre
///     wbar = sum_k w_k |x*_k| / sum_k |x*_k|
/// picks a split index r (w_r <= wbar < w_{r+1}, clamped so that both children cut x* off):
///   SOS-1:  left child  x_k = 0 for k > r,      right child  x_k = 0 for k <= r;
///   SOS-2:  left child  x_k = 0 for k > r,      right child  x_k = 0 for k < r
///           (x_r stays free in both, so every adjacent pair lies in one child).
/// A two-member SOS-1 {a, s} thus branches a = 0 | s = 0 ... precisely: left s = 0, right a = 0.
/// "Fix to zero" is the bound [0, 0]; a member whose bounds exclude 0 makes that child empty,
/// which propagation detects.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/model.hpp"
#include "lp/lp_result.hpp"
#include "milp/node_lp.hpp"

namespace discern::milp {

struct SosSetView {
  core::SosType type;
  std::vector<int> members;  ///< in weight order
  std::vector<double> weights;
  int priority = 0;
};

std::vector<SosSetView> buildSosViews(const core::Model& model);

struct SosBranch {
  int set = -1;
  int split = -1;     ///< r
  double score = 0.0; ///< larger is better
  /// left: members [split+1, n) to zero; right: members [0, split] (SOS-1) or [0, split)
  /// (SOS-2) to zero.
  std::vector<int> left_zero, right_zero;
};

/// True if x violates the set (more than one nonzero for SOS-1, not two adjacent for SOS-2).
bool sosViolated(const SosSetView& s, std::span<const double> x, double zero_tol);

/// The support x "wants": the first member of the window of 1 (SOS-1) or 2 (SOS-2) consecutive
/// members with the largest sum of |x| (the first such window on ties). Heuristics settle a set
/// by zeroing every member outside it.
int heaviestSupport(const SosSetView& s, std::span<const double> x);
/// The window width of heaviestSupport: 1 for SOS-1, 2 for SOS-2.
inline int supportWidth(const SosSetView& s) { return s.type == core::SosType::One ? 1 : 2; }

/// Chooses the violated set with the largest score (the smaller of the LP mass |x*| on the two
/// sides of the split, so the branch moves the LP solution most; ties by priority then index)
/// and computes its split. Returns set = -1 if every set holds.
SosBranch selectSosBranch(const std::vector<SosSetView>& sets, std::span<const double> x,
                          double zero_tol);

/// Up to `max_candidates` violated sets with their splits, best score first.
std::vector<SosBranch> sosCandidates(const std::vector<SosSetView>& sets, std::span<const double> x,
                                     double zero_tol, int max_candidates);

/// Strong branching on SOS candidates: both children of each candidate are solved with an
/// iteration limit from the node basis (restored after each probe); the candidate with the
/// largest product of the two LP gains (Achterberg 2007, eq. (5.2)) is chosen. A child found
/// empty (LP infeasible, or a member whose bounds exclude zero, or LP value >= cutoff) makes
/// its sibling's fixings valid at this node: they are returned in `fix_zero` instead.
struct SosStrongResult {
  int chosen = -1;                     ///< index into the candidates
  bool node_infeasible = false;        ///< both children of some candidate are empty
  std::vector<int> fix_zero;           ///< columns to fix to zero at this node, then re-solve
  double left_bound = -std::numeric_limits<double>::infinity();   ///< min form, if solved
  double right_bound = -std::numeric_limits<double>::infinity();
};
SosStrongResult strongBranchSos(const std::vector<SosBranch>& candidates, NodeLp& lp,
                                const lp::Basis& basis, double z, double cutoff, double sigma,
                                std::int64_t iteration_limit, double time_left,
                                std::int64_t& lps);

}  // namespace discern::milp
