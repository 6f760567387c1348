#pragma once
/// \file node_lp.hpp
/// The one LP solver of the tree search, with a mirror of the column bounds it holds, so that
/// moving from one node to another passes only the bounds that differ (each a cheap warm-start
/// change; the factorization is kept). Counts iterations and time spent in the LP.
#include <cstdint>
#include <vector>

#include "core/model.hpp"
#include "lp/solver.hpp"

namespace discern::milp {

class NodeLp {
 public:
  NodeLp(const core::Model& model, const lp::Options& options);

  void setBounds(int col, double lower, double upper);
  /// Makes the LP bounds equal to [lo, up] (O(n) comparison, changes only what differs).
  void syncBounds(const std::vector<double>& lo, const std::vector<double>& up);
  /// Solves from the current basis within the given time and iteration limits.
  lp::Result solve(double time_limit, std::int64_t iteration_limit);
  void setBasis(const lp::Basis& basis) { solver_.setBasis(basis); }
  /// Changes the bounds of a row (e.g. relaxes a cut to (-inf, +inf) and back).
  void setRowBounds(int row, double lower, double upper) { solver_.setRowBounds(row, lower, upper); }
  /// Appends a row (a cut) to the LP; the current basis extends with its logical basic.
  void addRow(double lower, double upper, const std::vector<int>& cols,
              const std::vector<double>& values) {
    solver_.addRow(lower, upper, cols, values);
  }
  /// Appends several rows with one rebuild of the LP's matrix (cut rounds).
  void addRows(const std::vector<lp::Solver::NewRow>& rows) { solver_.addRows(rows); }

  const std::vector<double>& lower() const { return lo_; }
  const std::vector<double>& upper() const { return up_; }
  std::int64_t iterations = 0;
  double seconds = 0.0;
  std::int64_t solves = 0;

 private:
  lp::Solver solver_;
  std::vector<double> lo_, up_;
};

}  // namespace discern::milp
