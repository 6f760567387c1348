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
#include <vector>

namespace discern::milp {

class Pseudocosts {
 public:
  explicit Pseudocosts(int columns);

  /// Records one observation: gain >= 0 of the child LP over its parent, per unit of change.
  void update(int col, bool up, double unit_gain);
  double value(int col, bool up) const;  ///< Psi (average if no observation yet)
  int count(int col, bool up) const { return up ? n_up_[col] : n_down_[col]; }
  bool reliable(int col, int threshold) const {
    return n_up_[col] >= threshold && n_down_[col] >= threshold;
  }
  /// The product score of column col at fractional part f.
  double score(int col, double f) const;

  static double productScore(double down_gain, double up_gain);

 private:
  std::vector<double> sum_down_, sum_up_;
  std::vector<int> n_down_, n_up_;
  double total_down_ = 0.0, total_up_ = 0.0;
  long count_down_ = 0, count_up_ = 0;
};

}  // namespace discern::milp
