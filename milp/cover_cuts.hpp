#pragma once
/// \file cover_cuts.hpp
/// Knapsack cover cuts at the root (Crowder, Johnson, Padberg 1983; Wolsey 1998, "Integer
/// Programming", Sec. 9.3). Every row side is read as a knapsack
///     sum_j a_j x_j <= b
/// over its binary columns: columns fixed at the root, and non-binary columns at the bound that
/// minimises their term, move into b (a relaxation of the row); a binary with a_j < 0 is
/// complemented (x_j = 1 - xbar_j, b -= a_j). A cover C (sum_{C} a_j > b) gives the valid cut
///     sum_{j in E(C)} x_j <= |C| - 1,   E(C) = C plus every j with a_j >= max_{i in C} a_i
/// (the extended cover). C is chosen greedily by increasing (1 - x*_j) / a_j, which makes the
/// cut violated by the LP point x* whenever sum_{C} (1 - x*_j) < 1. Complemented columns are
/// mapped back (coefficient -1, right-hand side -1).
#include <vector>

#include "core/model.hpp"
#include "milp/cut.hpp"

namespace discern::milp {

class CoverSeparator {
 public:
  explicit CoverSeparator(const core::Model& model);
  /// Appends violated extended cover cuts (violation > min_violation) for x, using the global
  /// bounds [lo, up]; at most max_cuts.
  void separate(const std::vector<double>& x, const std::vector<double>& lo,
                const std::vector<double>& up, double min_violation, int max_cuts,
                std::vector<Cut>& out) const;

 private:
  core::SparseMatrix rows_;
  std::vector<double> row_lower_, row_upper_;
  std::vector<char> is_int_;
};

}  // namespace discern::milp
