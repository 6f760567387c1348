#pragma once
/// \file domain_propagation.hpp
/// Domain propagation at a node: tightens the local column bounds [lo, up] with
///  1. activity-based bound tightening on the linear rows (Savelsbergh 1994; Achterberg 2007,
///     thesis Sec. 7.1): with the minimal and maximal activities of row i,
///        minact_i = sum_{a_ij>0} a_ij l_j + sum_{a_ij<0} a_ij u_j,   maxact_i likewise,
///     every x in the box and in rl_i <= a_i x <= ru_i satisfies, for a_ij > 0,
///        x_j <= (ru_i - (minact_i - a_ij l_j)) / a_ij,   x_j >= (rl_i - (maxact_i - a_ij u_j)) / a_ij
///     (for a_ij < 0 the two right-hand sides bound x_j from the other side); integer bounds are
///     rounded (floor / ceil with the integrality tolerance). minact_i > ru_i or maxact_i < rl_i
///     proves the node empty. Infinite contributions are counted, so a residual activity is
///     finite whenever only x_j's own contribution is infinite.
///  2. SOS fixing (Beale & Tomlin 1970): a member forced nonzero (l_j > 0 or u_j < 0) fixes
///     every other member of an SOS-1 to [0, 0], every member of an SOS-2 that is not adjacent
///     to it; two forced members of an SOS-1 (or non-adjacent ones of an SOS-2) empty the node.
///  3. the conflict constraints of a ConflictPool (conflict_pool.hpp), attached with
///     attachConflicts: rows  a x >= lower  propagated as in 1.
/// Tightenings feed back: a column whose bounds moved makes its rows (sets, conflicts) dirty
/// again. A row whose slack to a side exceeds the largest |a_ij| (u_j - l_j) of its columns
/// tightens nothing from that side, and its columns are not visited. Work arrays are sized
/// once at construction (and when a pool is attached).
#include <cstdint>
#include <span>
#include <vector>

#include "core/model.hpp"
#include "core/sparse_matrix.hpp"
#include "milp/conflict_pool.hpp"
#include "milp/milp_options.hpp"

namespace discern::milp {

class DomainPropagator {
 public:
  enum class Outcome { Feasible, Infeasible, InfeasibleSos };

  DomainPropagator(const core::Model& model, const Options& options);

  /// Propagates the pool's conflicts too (the pool must outlive the propagator's use).
  void attachConflicts(ConflictPool* pool);

  /// Propagates starting from the rows and SOS sets of the `seeds` columns (or from everything
  /// if `all` is set). Tightened columns are appended to `changed` (possibly repeated).
  Outcome propagate(std::vector<double>& lo, std::vector<double>& up, std::span<const int> seeds,
                    bool all, std::vector<int>& changed);

  /// After an Infeasible outcome: the model row (or the conflict slot) found empty, else -1.
  int failedRow() const { return failed_row_; }
  int failedConflict() const { return failed_conflict_; }

  /// The work done so far, deterministic: the lengths of all row passes (rows and conflicts)
  /// plus the members read by all SOS passes. The search weighs node probing against the LP with it.
  std::int64_t work() const { return work_; }

 private:
  /// One pass over the row rl <= sum_k vals[k] x_{cols[k]} <= ru; false if it is empty.
  bool propagateLinear(std::span<const int> cols, std::span<const double> vals, double rl,
                       double ru, std::vector<double>& lo, std::vector<double>& up,
                       std::vector<int>& changed);
  bool propagateRow(int row, std::vector<double>& lo, std::vector<double>& up,
                    std::vector<int>& changed);
  bool propagateConflict(int slot, std::vector<double>& lo, std::vector<double>& up,
                         std::vector<int>& changed);
  Outcome propagateSos(int set, std::vector<double>& lo, std::vector<double>& up,
                       std::vector<int>& changed);
  void markColumn(int col);
  void clearQueues();
  /// Sets a tighter bound; returns false if the domain becomes empty.
  bool tightenUpper(int col, double value, std::vector<double>& lo, std::vector<double>& up,
                    std::vector<int>& changed);
  bool tightenLower(int col, double value, std::vector<double>& lo, std::vector<double>& up,
                    std::vector<int>& changed);

  const Options& options_;
  core::SparseMatrix rows_;  ///< row-wise copy of A (CSC of A^T)
  core::SparseMatrix cols_;  ///< column-wise A
  std::vector<double> row_lower_, row_upper_;
  std::vector<char> is_int_;
  std::vector<core::SosType> sos_type_;
  std::vector<std::vector<int>> sos_members_;  ///< in weight order
  std::vector<std::vector<int>> col_sos_;      ///< sets containing each column
  ConflictPool* pool_ = nullptr;
  std::vector<char> row_dirty_, sos_dirty_, conflict_dirty_;
  std::vector<int> row_queue_, sos_queue_, conflict_queue_, row_work_, sos_work_, conflict_work_;
  int failed_row_ = -1, failed_conflict_ = -1;
  std::int64_t work_ = 0;
};

/// Reduced-cost tightening (Achterberg 2007, Sec. 7.7; Nemhauser & Wolsey): in minimisation form
/// with node LP value z, cutoff c and reduced cost d_j of a column at its lower bound l_j
/// (d_j > 0), every solution better than c has x_j <= l_j + (c - z) / d_j; at the upper bound
/// (d_j < 0), x_j >= u_j - (c - z) / (-d_j). Applied to integer columns only (rounded).
/// `d_min` holds reduced costs in minimisation form. Returns the number of tightened bounds.
int reducedCostTightening(const std::vector<double>& x, const std::vector<double>& d_min,
                          double z, double cutoff, const std::vector<char>& is_int,
                          double integrality_tol, double reduced_cost_tol,
                          std::vector<double>& lo, std::vector<double>& up,
                          std::vector<int>& changed);

}  // namespace discern::milp
