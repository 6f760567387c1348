#pragma once
/// \file pseudocosts.hpp
/// Pseudocosts (Benichou et al. 1971; Achterberg 2007, Sec. 5.3): per column the average
/// objective gain per unit change observed when branching down and up,
///     Psi_j^- = (sum of (z_child - z_parent) / f_j) / n_j^-,
///     Psi_j^+ = (sum of (z_child - z_parent) / (1 - f_j)) / n_j^+,
/// with f_j the fractional part of x*_j. A column whose count is zero uses the average over all
/// initialised columns. The branching score combines both predictions by the product rule
///     score = max(q^-, eps) * max(q^+, eps),   q^- = f_j Psi_j^-,  q^+ = (1 - f_j) Psi_j^+
/// (Achterberg 2007, Sec. 5.4, eq. (5.2), eps = 1e-6).
///
/// Between columns of the same product score (a feasibility problem, where every gain is zero)
/// two more histories decide, as in hybrid branching (Achterberg & Berthold 2009, "Hybrid
/// branching", CPAIOR), each as its product score relative to its average, mapped to [0, 1)
/// by s -> s / (1 + s):
///     score = product * (1 + 1e-6 (w_c map(conflicts / avg^2) + w_i map(inferences / avg^2)))
///   - conflicts: how often a side's bound took part in a conflict (conflict_analysis.hpp),
///     each one weighing 1.02 times the one before (recent conflicts count more; the weights
///     are rescaled before they overflow);
///   - inferences: the average number of bounds propagation tightened in a side's child.
#include <vector>

namespace discern::milp {

class Pseudocosts {
 public:
  /// w_c = conflict_weight, w_i = inference_weight.
  Pseudocosts(int columns, double conflict_weight, double inference_weight);

  /// Records one observation: gain >= 0 of the child LP over its parent, per unit of change.
  void update(int col, bool up, double unit_gain);
  double value(int col, bool up) const;  ///< Psi (average if no observation yet)
  int count(int col, bool up) const { return up ? n_up_[col] : n_down_[col]; }
  bool reliable(int col, int threshold) const {
    return n_up_[col] >= threshold && n_down_[col] >= threshold;
  }
  /// A conflict used col's upper bound (up = false: the column was pushed down) or its lower
  /// bound (up = true).
  void addConflict(int col, bool up);
  /// The child of a branching on col in direction up had `count` bounds tightened by propagation.
  void addInferences(int col, bool up, int count);

  /// The branching score of column col at fractional part f (predicted gains).
  double score(int col, double f) const;
  /// The branching score of column col with the gains of its two children (strong branching).
  double score(int col, double down_gain, double up_gain) const;

  static double productScore(double down_gain, double up_gain);

 private:
  std::vector<double> sum_down_, sum_up_;
  std::vector<int> n_down_, n_up_;
  double total_down_ = 0.0, total_up_ = 0.0;
  long count_down_ = 0, count_up_ = 0;
  double conflict_weight_, inference_weight_;
  std::vector<double> conflict_down_, conflict_up_;
  double conflict_total_ = 0.0;     ///< sum of both sides over all columns
  double conflict_increment_ = 1.0; ///< the weight of the next conflict
  std::vector<double> inference_down_, inference_up_;  ///< sums
  std::vector<int> n_inference_down_, n_inference_up_;
  double inference_total_ = 0.0;
  long inference_count_ = 0;
};

}  // namespace discern::milp
